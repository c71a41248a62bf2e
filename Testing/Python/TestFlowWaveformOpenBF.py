# SPDX-License-Identifier: BSD-3-Clause
"""The waveform reader on openBF's Boileau 2015 common carotid inlet (m3/s), in pvpython:
100 samples over one 1.1 s cycle, time-averaged flow 6.50 ml/s, peak 13.30 ml/s at 0.2 s,
minimum 3.80 ml/s (the values of the file itself, computed with numpy.trapz in the notes of
the physics facts), and the same numbers as numpy reading the file directly."""
import numpy as np

import mrnav
import mrnav_testing as mt
from vtkmodules.util.numpy_support import vtk_to_numpy

inlet = mt.require_data("waveforms", "boileau2015_cca_inlet.dat")
mrnav.load_plugin()
from paraview import simple  # noqa: E402

reader = simple.FlowWaveformReader(FileName=inlet, FlowUnit="m3/s")
table = simple.servermanager.Fetch(reader)
t = vtk_to_numpy(table.GetColumnByName("Time"))
q = vtk_to_numpy(table.GetColumnByName("FlowRate"))
reference = np.loadtxt(inlet)

for ok, what in ((len(t) == 100 and abs(t[-1] - 1.1) < 1e-12, "100 samples over 1.1 s"),
                 (np.array_equal(t, reference[:, 0]), "times as in the file"),
                 (np.allclose(q, reference[:, 1] * 1e6, rtol=1e-15), "flow converted m3/s -> ml/s"),
                 (abs(np.trapz(q, t) / (t[-1] - t[0]) - 6.50) < 0.005, "time-averaged flow 6.50 ml/s"),
                 (abs(q.max() - 13.30) < 0.005 and abs(t[q.argmax()] - 0.2) < 1e-9, "peak 13.30 ml/s at 0.2 s"),
                 (abs(q.min() - 3.80) < 0.01, "minimum 3.80 ml/s")):
    mt.check(ok, what)
mt.finish()
