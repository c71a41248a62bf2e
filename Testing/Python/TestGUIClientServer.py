# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView GUI connected to a pvserver: `mpiexec -n 2 pvserver` on a free local port and the
GUI started with `--url=cs://127.0.0.1:PORT`, MRNav loaded at start-up on both sides (as the
installed package loads it, through PV_PLUGIN_CONFIG_FILE). The GUI plays the study of
Testing/XML/StudyTrace.xml (Synthetic Angiogram, the toolbar's study button) on the server's two
processes; no server process reports an error (a process that holds no part of the centerline
gives empty pieces silently), and the GUI's trace, replayed in the built-in session, ends the
navigation as the remote one did."""
import os
import select
import shutil
import socket
import subprocess
import tempfile
import time

import mrnav
import mrnav_testing as mt

plugins_file = os.path.join(os.path.dirname(os.path.dirname(mrnav.plugin_path())), "MRNav.plugins.xml")
work = tempfile.mkdtemp()
environment = {k: v for k, v in os.environ.items() if k not in ("MRNAV_PLUGIN", "PYTHONPATH")}
environment["PV_PLUGIN_CONFIG_FILE"] = plugins_file
with socket.socket() as probe:
    probe.bind(("127.0.0.1", 0))  # not "localhost": a minimal Debian root has no /etc/hosts
    port = probe.getsockname()[1]
server_environment = mt.child_mpi_environment(environment)
server = subprocess.Popen([shutil.which("mpiexec"), "-n", "2", shutil.which("pvserver"), f"--server-port={port}",
                           "--force-offscreen-rendering"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=server_environment)
said = []
try:
    deadline = time.time() + 60
    while not any("Accepting connection" in line or "Connection URL" in line for line in said) \
            and time.time() < deadline and server.poll() is None:
        if select.select([server.stdout], [], [], 1.0)[0]:
            said.append(server.stdout.readline())
    gui, trace_file, remote = mt.gui_study_trace(work, environment, f"--url=cs://127.0.0.1:{port}")
finally:
    server.terminate()
    try:
        said += server.communicate(timeout=30)[0].splitlines(keepends=True)
    except subprocess.TimeoutExpired:
        server.kill()
mt.check(gui.returncode == 0 and remote is not None, f"the GUI connected, played the study and wrote its trace "
         f"(exit {gui.returncode}: {(gui.stdout + gui.stderr).strip().splitlines()[-3:]})")
if remote is not None:
    print(f"the GUI's navigation on the server: {remote}")
    mt.check(remote["remote"] and remote["partitions"] == 2, "the study ran on the server's two processes")
    errors = [line.strip() for line in said if " ERR| " in line]
    mt.check(not errors, f"no server process reported an error ({errors[:2]})")
    replay, local = mt.replay_trace(trace_file, {k: v for k, v in environment.items()}, work)
    mt.check(replay.returncode == 0 and local == [remote[n] for n in mt.GUI_RESULTS],
             f"the trace replayed in the built-in session ends as on the server: {local}")
shutil.rmtree(work, ignore_errors=True)
mt.finish()
