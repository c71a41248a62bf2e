"""A client-server session: `mpiexec -n 2 pvserver` on a free local port, pvpython connected to it
(Connect), MRNav loaded on both sides (mrnav.load_plugin), and the study's stages (mrnav.pipeline:
reader, segmentation from the start, extraction to both outlets, PCHIP path, the simulator) run
on the bundled phantom on the server; the path and the navigation equal the built-in session's."""
import os
import select
import shutil
import socket
import subprocess
import time

import numpy as np

import mrnav
import mrnav_testing as mt
from paraview import simple
from mrnav import pipeline

START, TARGETS = (0.0, 1.0, 0.0), ((12.2, 122.0, 16.6), (-37.0, 105.0, 7.9))  # Data/phantom-study.json
RESULTS = ("Reached", "EndReason", "TimeToTarget", "RMSError", "WallContacts")


def build():
    """The stages on the active connection; returns the fetched path and navigation."""
    reader = simple.MedicalImageReader(FileName=mrnav.sample_path("phantom-mra.mha"))
    vessel = pipeline.segment(reader, START)
    path = pipeline.resample(pipeline.extract_centerline(vessel, START, TARGETS))
    run = pipeline.navigate(path, pipeline.waveform("Normal"), MaxTime=20.0)
    return simple.servermanager.Fetch(path), simple.servermanager.Fetch(run)


def free_port():
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


port = free_port()
# Not this process's MPI (pvpython is an MPI singleton): a child mpiexec must start afresh.
environment = {k: v for k, v in os.environ.items()
               if not k.startswith(("OMPI_", "PMIX_", "OPAL_")) or k.startswith("OMPI_ALLOW_RUN_AS_ROOT")}
server = subprocess.Popen([shutil.which("mpiexec"), "-n", "2", shutil.which("pvserver"), f"--server-port={port}",
                           "--force-offscreen-rendering"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=environment)
try:
    # The server says where it listens (its "Accepting connection(s)" line may stay in its buffer);
    # Connect retries until it is there.
    said, deadline = [], time.time() + 60
    while not any("Connection URL" in line for line in said) and time.time() < deadline and server.poll() is None:
        if select.select([server.stdout], [], [], 1.0)[0]:
            said.append(server.stdout.readline())
    if simple.Connect("localhost", port, timeout=60) is None:
        said += server.stdout.readlines() if server.poll() is not None else []
        raise SystemExit(f"no connection to pvserver on port {port}: {''.join(said[-8:])}")
    mt.check(simple.servermanager.ActiveConnection.IsRemote()
             and simple.servermanager.ActiveConnection.GetNumberOfDataPartitions() == 2,
             "connected to a pvserver of two processes")
    mrnav.load_plugin()  # on the client and on every server process
    remote_path, remote_run = build()
    simple.Disconnect()
finally:
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()

simple.Connect()  # the built-in session
local_path, local_run = build()
mt.check(local_path.GetNumberOfPoints() > 100 and local_path.GetNumberOfPoints() == remote_path.GetNumberOfPoints()
         and np.allclose(mt.points(local_path), mt.points(remote_path), atol=1e-9),
         f"the remote path equals the built-in one ({remote_path.GetNumberOfPoints()} points)")
remote, local = [[str(mt.field(r, n)) for n in RESULTS] for r in (remote_run, local_run)]
print(f"navigation: remote {remote}, built-in {local}")
mt.check(remote == local, "the remote navigation ends as the built-in one")
mt.finish()
