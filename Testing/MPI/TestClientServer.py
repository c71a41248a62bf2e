# SPDX-License-Identifier: BSD-3-Clause
"""A client-server session: `mpiexec -n 2 pvserver` on a free local port, pvpython connected to it
(Connect), MRNav loaded on both sides (mrnav.load_plugin), and the study's stages (mrnav.pipeline:
reader, segmentation from the start, extraction to both outlets, PCHIP path, the simulator) run
on the server — the segmentation spread over its two processes — on the bundled phantom and on
VMTK's aorta.mha (validation data: without it the whole test is skipped, or fails under CI);
the paths and the navigations equal the built-in session's, and a bad input on the server gets
the filter's sentence on the client (mrnav.update).
Then the study command itself against the same server (`--server 127.0.0.1:PORT`): its lines,
scenarios and verdict equal a study run in the built-in session; a --server that is not HOST:PORT
or where no server answers gets exit 2 and one sentence."""
import json
import os
import select
import shutil
import socket
import subprocess
import tempfile
import time

import numpy as np

import mrnav
import mrnav_testing as mt
from paraview import simple
from mrnav import pipeline

# Image, start and targets (mm): Data/phantom-study.json's, and the aorta's of Validation.StudyAorta.
CASES = [(mrnav.sample_path("phantom-mra.mha"), (0.0, 1.0, 0.0), ((12.2, 122.0, 16.6), (-37.0, 105.0, 7.9))),
         (mt.require_data("vmtk-aorta", "aorta.mha"), (-222.1, -175.9, 21.7),
          ((-234.4, -101.3, 29.0), (-210.2, -103.0, 31.7)))]
RESULTS = ("Reached", "EndReason", "TimeToTarget", "RMSError", "WallContacts")
HOST = "127.0.0.1"  # not "localhost": a minimal Debian root has no /etc/hosts to resolve it
# Hang guards (s): a study takes about 25 s, a refused --server a few. They add up to 980 s with the
# server's 60 + 60 + 20, within the CTest TIMEOUT (Testing/CMakeLists.txt).
STUDY_TIMEOUT, BAD_TIMEOUT = 300, 120


def build():
    """The stages on the active connection, per case; returns the fetched paths and navigations."""
    results = []
    for image, start, targets in CASES:
        reader = simple.MedicalImageReader(FileName=image)
        vessel = pipeline.segment(reader, start)
        path = pipeline.resample(pipeline.extract_centerline(vessel, start, targets))
        run = pipeline.navigate(path, pipeline.waveform("Normal"), MaxTime=20.0)
        results.append((simple.servermanager.Fetch(path), simple.servermanager.Fetch(run)))
        for proxy in (run, path, vessel, reader):
            simple.Delete(proxy)
    return results


def free_port():
    with socket.socket() as probe:
        probe.bind((HOST, 0))
        return probe.getsockname()[1]


port = free_port()
environment = mt.child_mpi_environment()
server = subprocess.Popen([shutil.which("mpiexec"), "-n", "2", shutil.which("pvserver"), f"--server-port={port}",
                           "--force-offscreen-rendering", "--multi-clients"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=environment)
try:
    # The server says where it listens (its "Accepting connection(s)" line may stay in its buffer);
    # Connect retries until it is there.
    said, deadline = [], time.time() + 60
    while not any("Connection URL" in line for line in said) and time.time() < deadline and server.poll() is None:
        if select.select([server.stdout], [], [], 1.0)[0]:
            said.append(server.stdout.readline())
    if simple.Connect(HOST, port, timeout=60) is None:
        said += server.stdout.readlines() if server.poll() is not None else []
        raise SystemExit(f"no connection to pvserver on port {port}: {''.join(said[-8:])}")
    mt.check(simple.servermanager.ActiveConnection.IsRemote()
             and simple.servermanager.ActiveConnection.GetNumberOfDataPartitions() == 2,
             "connected to a pvserver of two processes")
    mrnav.load_plugin()  # on the client and on every server process
    remote_results = build()
    # A stage the server refuses: its one sentence reaches the client through the output window.
    _, errors = mrnav.update(pipeline.resample(simple.Line(), pipeline.StudyConfig(step_length=-1.0)))
    mt.check(any("StepLength is -1 mm" in e for e in errors),
             f"a bad input on the server gets the filter's own sentence on the client ({errors[:1]})")
    simple.Disconnect()
    work = tempfile.mkdtemp()
    remote_study = mt.study("--server", f"{HOST}:{port}", "--output", os.path.join(work, "remote"),
                            timeout=STUDY_TIMEOUT)
finally:
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()

simple.Connect()  # the built-in session
for (image, _, _), (remote_path, remote_run), (local_path, local_run) in zip(CASES, remote_results, build()):
    name = os.path.basename(image)
    mt.check(local_path.GetNumberOfPoints() > 100 and local_path.GetNumberOfPoints() == remote_path.GetNumberOfPoints()
             and np.allclose(mt.points(local_path), mt.points(remote_path), atol=1e-9),
             f"{name}: the remote path equals the built-in one ({remote_path.GetNumberOfPoints()} points)")
    remote, local = [[str(mt.field(r, n)) for n in RESULTS] for r in (remote_run, local_run)]
    print(f"{name} navigation: remote {remote}, built-in {local}")
    mt.check(remote == local, f"{name}: the remote navigation ends as the built-in one")

local_study = mt.study("--output", os.path.join(work, "local"), timeout=STUDY_TIMEOUT)
mt.check(remote_study.returncode == local_study.returncode and remote_study.returncode in (0, 1),
         f"the study with --server finishes as without (exit {remote_study.returncode}: "
         f"{remote_study.stderr.strip().splitlines()[-1:]})")
studies = []
for name in ("remote", "local"):
    path = os.path.join(work, name, "study.json")
    studies.append(json.load(open(path)) if os.path.isfile(path) else None)
if all(studies):
    def scenarios(study):
        return [(s["Line"], s["ScannerProfile"], s["Flow"], s["TrackingPeriod"], s["Reached"], s["TimeToTarget"],
                 s["RMSError"], s["WallContacts"], s["PeakDbDt"]) for s in study["scenarios"]]
    remote_study, local_study = studies
    mt.check(remote_study["software"]["server"] == f"{HOST}:{port}", "study.json names the server")
    mt.check([l["length_mm"] for l in remote_study["lines"]] == [l["length_mm"] for l in local_study["lines"]]
             and scenarios(remote_study) == scenarios(local_study) and len(scenarios(local_study)) == 24
             and remote_study["verdict"] == local_study["verdict"],
             "the study on the server has the built-in study's lines, 24 scenarios and verdict")
# Bad --server values: exit 2 and one sentence, before anything is written.
for value, says in ((HOST, "is not HOST:PORT"), (f"{HOST}:{free_port()}", "no pvserver answers")):
    bad = mt.study("--server", value, "--output", os.path.join(work, "bad"), timeout=BAD_TIMEOUT)
    mt.check(bad.returncode == 2 and says in bad.stderr and not os.path.exists(os.path.join(work, "bad")),
             f"--server {value}: exit 2 with '{says}' and no output ({bad.returncode}: "
             f"{bad.stderr.strip().splitlines()[-1:]})")
shutil.rmtree(work, ignore_errors=True)
mt.finish()
