# SPDX-License-Identifier: BSD-3-Clause
"""The Vessel Segmentation spread over 1, 2 and 3 processes (`mpiexec -n N pvbatch
segment_spread.py`): on a Synthetic Angiogram and on the bundled phantom angiogram (read slab by
slab) the label, the vesselness and the lumen level put together from the pieces are the same,
voxel for voxel, at every process count, every voxel is written, and the surfaces have the same
number of triangles."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import mrnav
import mrnav_testing as mt

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "segment_spread.py")
ENVIRONMENT = mt.child_mpi_environment()
# A hang guard per run (s): a run takes 3 to 10 s; the six add up within the CTest TIMEOUT.
RUN_TIMEOUT = 120


def run(processes, source, folder):
    out = os.path.join(folder, f"{processes}.json")
    command = [shutil.which("mpiexec"), "--oversubscribe", "-n", str(processes), shutil.which("pvbatch"),
               "--force-offscreen-rendering", SCRIPT, out, source, "check"]
    done = subprocess.run(command, env=ENVIRONMENT, capture_output=True, text=True, timeout=RUN_TIMEOUT)
    if done.returncode != 0 or not os.path.exists(out):
        sys.stdout.write(done.stdout[-3000:] + done.stderr[-3000:])
        mt.check(False, f"{processes} processes on {source} ran")
    with open(out) as f:
        return json.load(f)


with tempfile.TemporaryDirectory() as folder:
    for source in ("96x72x60", mrnav.sample_path("phantom-mra.mha")):
        runs = {n: run(n, source, folder) for n in (1, 2, 3)}
        one = runs[1]
        print(os.path.basename(source), {n: {k: (v[:12] if isinstance(v, str) else v) for k, v in r.items()}
                                         for n, r in runs.items()}, flush=True)
        mt.check(one["LabelVoxels"] > 1000, f"{source}: one process finds a vessel ({one['LabelVoxels']} voxels)")
        for n in (2, 3):
            mt.check(runs[n]["processes"] == n, f"{source}: {n} processes ran")
            for name in ("Label", "Vesselness", "LumenLevel"):
                mt.check(runs[n][name + "Unset"] == 0, f"{source}, {n} processes: every voxel of {name} is written")
                mt.check(runs[n][name] == one[name], f"{source}, {n} processes: {name} equals one process's, voxel for voxel")
            mt.check(runs[n]["SurfaceTriangles"] == one["SurfaceTriangles"],
                     f"{source}, {n} processes: the surface has one process's {one['SurfaceTriangles']} triangles")
mt.finish()
