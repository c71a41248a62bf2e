"""A trace of building the study in the GUI replays: the ParaView GUI, with MRNav loaded at
start-up, plays Testing/XML/StudyTrace.xml (Sources > Synthetic Angiogram, Apply, the MRNav
toolbar's study button) under the GUI's trace (record_gui_trace.py starts it, as Tools > Start
Trace does); the trace is replayed unchanged in a fresh pvpython that also loads MRNav at
start-up (as the installed package does), and its navigation ends exactly as the GUI's."""
import json
import os
import shutil
import subprocess
import tempfile

import mrnav
import mrnav_testing as mt

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = ("Reached", "EndReason", "TimeToTarget", "RMSError", "MaxError", "WallContacts", "PeakGradient")
plugins_file = os.path.join(os.path.dirname(os.path.dirname(mrnav.plugin_path())), "MRNav.plugins.xml")
work = tempfile.mkdtemp()
trace_file = os.path.join(work, "study-trace.py")
environment = {k: v for k, v in os.environ.items() if k not in ("MRNAV_PLUGIN", "PYTHONPATH")}
environment["PV_PLUGIN_CONFIG_FILE"] = plugins_file

gui = subprocess.run([shutil.which("paraview"), "--dr", f"--script={os.path.join(HERE, 'record_gui_trace.py')}",
                      f"--test-script={os.path.join(HERE, '..', 'XML', 'StudyTrace.xml')}", "--exit"],
                     env=dict(environment, PYTHONPATH=os.path.dirname(os.path.dirname(mrnav.__file__)),
                              MRNAV_TRACE_OUTPUT=trace_file),
                     capture_output=True, text=True, timeout=300, cwd=work)
recorded = os.path.isfile(trace_file)
mt.check(gui.returncode == 0 and recorded and "MRNav Study:" not in gui.stdout + gui.stderr,
         f"the GUI played the clicks and wrote its trace (exit {gui.returncode})")
if recorded:
    trace = open(trace_file).read()
    expected = json.load(open(os.path.splitext(trace_file)[0] + ".json"))
    print(f"the GUI's trace: {len(trace.splitlines())} lines; its navigation: {expected}")
    mt.check("SyntheticAngiogram(" in trace and "MRbotNavigationSimulator(" in trace and "LoadPlugin" not in trace,
             "the trace holds the study's stages and no plugin path")
    with open(trace_file, "a") as stream:
        stream.write("\nfrom paraview import servermanager\n"
                     "data = servermanager.Fetch(FindSource('Navigation'))\n"
                     f"print('RESULT', *[str(data.GetFieldData().GetAbstractArray(n).GetValue(0))\n"
                     f"                  for n in {RESULTS!r}])\n")
    replay = mt.pvpython("--force-offscreen-rendering", trace_file, env=environment, cwd=work)
    lines = [line.split()[1:] for line in replay.stdout.splitlines() if line.startswith("RESULT")]
    mt.check(replay.returncode == 0 and lines, f"the trace replays in a fresh pvpython (exit {replay.returncode}; "
             f"{replay.stderr.strip().splitlines()[-1:] if replay.returncode else 'ok'})")
    mt.check(lines and lines[0] == [expected[n] for n in RESULTS],
             f"the replayed navigation ends as the GUI's: {lines[:1]}")
shutil.rmtree(work, ignore_errors=True)
mt.finish()
