# SPDX-License-Identifier: BSD-3-Clause
"""One run of the Vessel Segmentation with its defaults under `mpiexec -n N pvbatch`:

    pvbatch segment_spread.py OUT.json SOURCE [check]

SOURCE is NXxNYxNZ (a Synthetic Angiogram of that size, made before the clock starts) or an image
file (the Medical Image Reader, which reads each process's slab). Writes the seconds of the
segmentation, process 0's peak memory before it (MB) and, with `check`, digests of the Label, Vesselness and LumenLevel put together from
every process's piece, their voxel counts and the surface's triangle count."""
import hashlib
import json
import os
import resource
import sys
import time

import numpy as np

import mrnav

mrnav.load_plugin()
from paraview import simple  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

out, source_name, check = sys.argv[1], sys.argv[2], "check" in sys.argv[3:]
if os.path.exists(source_name):
    source = simple.MedicalImageReader(FileName=source_name)
else:
    source = simple.SyntheticAngiogram(Dimensions=[int(n) for n in source_name.split("x")])
source.UpdatePipeline()
segmentation = simple.VesselSegmentation(Input=source)
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
start = time.perf_counter()
segmentation.UpdatePipeline()
result = {"seconds": time.perf_counter() - start, "megabytes_before": before,
          "processes": simple.servermanager.ActiveConnection.GetNumberOfDataPartitions()}
if check:
    whole = segmentation.GetDataInformation().GetExtent()
    shape = [whole[2 * c + 1] - whole[2 * c] + 1 for c in (2, 1, 0)]
    arrays = {name: np.full(shape, np.nan) for name in ("Label", "Vesselness", "LumenLevel")}
    for rank in range(result["processes"]):
        piece = simple.servermanager.Fetch(segmentation, rank)
        e = piece.GetExtent()
        for name, array in arrays.items():
            values = vtk_to_numpy(piece.GetPointData().GetArray(name))
            array[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1] = values.reshape(
                e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    for name, array in arrays.items():
        result[name] = hashlib.sha256(array.astype(np.float32).tobytes()).hexdigest()
        result[name + "Unset"] = int(np.isnan(array).sum())
    result["LabelVoxels"] = int(np.nansum(arrays["Label"]))
    result["SurfaceTriangles"] = simple.servermanager.Fetch(segmentation, idx=1).GetNumberOfCells()
with open(out, "w") as f:
    json.dump(result, f)
