# SPDX-License-Identifier: BSD-3-Clause
"""A trace of building the study in the GUI replays: the ParaView GUI, with MRNav loaded at
start-up, plays Testing/XML/StudyTrace.xml (Sources > Synthetic Angiogram, Apply, the MRNav
toolbar's study button) under the GUI's trace (record_gui_trace.py starts it, as Tools > Start
Trace does); the trace is replayed unchanged in a fresh pvpython that also loads MRNav at
start-up (as the installed package does), and its navigation ends exactly as the GUI's."""
import os
import shutil
import tempfile

import mrnav
import mrnav_testing as mt

plugins_file = os.path.join(os.path.dirname(os.path.dirname(mrnav.plugin_path())), "MRNav.plugins.xml")
work = tempfile.mkdtemp()
environment = {k: v for k, v in os.environ.items() if k not in ("MRNAV_PLUGIN", "PYTHONPATH")}
environment["PV_PLUGIN_CONFIG_FILE"] = plugins_file

gui, trace_file, expected = mt.gui_study_trace(work, environment)
mt.check(gui.returncode == 0 and expected is not None and "MRNav Study:" not in gui.stdout + gui.stderr,
         f"the GUI played the clicks and wrote its trace (exit {gui.returncode})")
if expected is not None:
    trace = open(trace_file).read()
    print(f"the GUI's trace: {len(trace.splitlines())} lines; its navigation: {expected}")
    mt.check("SyntheticAngiogram(" in trace and "MRbotNavigationSimulator(" in trace and "LoadPlugin" not in trace,
             "the trace holds the study's stages and no plugin path")
    replay, result = mt.replay_trace(trace_file, environment, work)
    mt.check(replay.returncode == 0 and result, f"the trace replays in a fresh pvpython (exit {replay.returncode}; "
             f"{replay.stderr.strip().splitlines()[-1:] if replay.returncode else 'ok'})")
    mt.check(result == [expected[n] for n in mt.GUI_RESULTS], f"the replayed navigation ends as the GUI's: {result}")
shutil.rmtree(work, ignore_errors=True)
mt.finish()
