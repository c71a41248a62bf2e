"""A ParaView Python trace of building the study replays: the toolbar's pipeline
(mrnav.pipeline.build_gui_study, what the MRNav Study button runs in the GUI's Python) is built
under ParaView's trace (the GUI's Tools > Start Trace records through the same vtkSMTrace), the
trace is replayed unchanged in a fresh pvpython that loads MRNav at start-up (as the installed
package does, through PV_PLUGIN_CONFIG_FILE), and its navigation ends exactly as the original."""
import glob
import os
import tempfile

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple, smtrace  # noqa: E402
from mrnav import pipeline  # noqa: E402

RESULTS = ("Reached", "EndReason", "TimeToTarget", "RMSError", "MaxError", "WallContacts", "PeakGradient")

smtrace.start_trace()
angiogram = simple.SyntheticAngiogram(registrationName="Angiogram")
run = pipeline.build_gui_study(angiogram)
trace = smtrace.stop_trace()
original = simple.servermanager.Fetch(run)
expected = [str(mt.field(original, name)) for name in RESULTS]
print("the original navigation:", dict(zip(RESULTS, expected)))
mt.check("SyntheticAngiogram(" in trace and "MRbotNavigationSimulator(" in trace and "LoadPlugin" not in trace,
         "the trace holds the study's stages and no plugin path")

print(f"trace: {len(trace.splitlines())} lines")
work = tempfile.mkdtemp()
script = os.path.join(work, "study-trace.py")
with open(script, "w") as stream:
    stream.write(trace)
    stream.write("\nfrom paraview import servermanager\n"
                 "data = servermanager.Fetch(FindSource('Navigation'))\n"
                 f"print('RESULT', *[str(data.GetFieldData().GetAbstractArray(n).GetValue(0)) for n in {RESULTS!r}])\n")
plugin_list = glob.glob(os.path.join(os.path.dirname(os.path.dirname(mrnav.plugin_path())), "MRNav.plugins.xml"))
environment = {k: v for k, v in os.environ.items() if k not in ("MRNAV_PLUGIN", "PYTHONPATH")}
environment["PV_PLUGIN_CONFIG_FILE"] = plugin_list[0] if plugin_list else ""
replay = mt.pvpython("--force-offscreen-rendering", script, env=environment, cwd=work)
lines = [line.split()[1:] for line in replay.stdout.splitlines() if line.startswith("RESULT")]
mt.check(replay.returncode == 0 and lines, f"the trace replays in a fresh pvpython (exit {replay.returncode}; "
         f"{replay.stderr.strip().splitlines()[-1:] if replay.returncode else 'ok'})")
mt.check(lines and lines[0] == expected, f"the replayed navigation ends as the original: {lines[:1]} == {expected}")
mt.finish()
