# SPDX-License-Identifier: BSD-3-Clause
"""The seed scenario in pvpython: the bundled curved vessel (Data/seed-path.vtp, a rigid tube of
lumen radius 2.5 mm), resampled by CenterlinePCHIP, the seed's 0.3 mm permendur sphere, gravity
off, steady 1 ml/s: the MRbot Navigation Simulator reaches the end with no wall contact and no
corridor violation for Tp = 0.1 and 0.2 s. With gravity on and MaxGradient 20 mT/m both the
simulator (EndReason) and the Navigability Map say the sphere cannot be levitated. Open loop,
the Schiller-Naumann slip equals SciPy's root of 1/2 Cd(Re) rho A w^2 = F."""
import math

import numpy as np
from scipy.optimize import brentq

import mrnav
import mrnav_testing as mt
from vtkmodules.util.numpy_support import vtk_to_numpy

mrnav.load_plugin()
from paraview import simple  # noqa: E402




path = simple.CenterlinePCHIP(Input=simple.XMLPolyDataReader(FileName=[mrnav.sample_path("seed-path.vtp")]),
                              StepLength=0.1)
for tp in (0.1, 0.2):
    run = simple.servermanager.Fetch(simple.MRbotNavigationSimulator(Path=path, Gravity=[0, 0, 0], TrackingPeriod=tp))
    mt.check(mt.field(run, "EndReason") == "Reached", f"Tp {tp}: reaches the end ({mt.field(run, 'EndExplanation')})")
    mt.check(mt.field(run, "WallContacts") == 0, f"Tp {tp}: no wall contact")
    mt.check(mt.field(run, "CorridorViolations") == 0, f"Tp {tp}: no corridor violation")
    mt.check(mt.field(run, "MaxError") < 2.5 - 0.3 - 0.1, f"Tp {tp}: inside the corridor")
    gradient = vtk_to_numpy(run.GetPointData().GetArray("Gradient"))
    mt.check(np.abs(gradient).max() <= 40.0 + 1e-9, f"Tp {tp}: gradients within 40 mT/m per axis")
    print(f"Tp {tp}: reached in {mt.field(run, 'TimeToTarget'):.1f} s, RMS error {mt.field(run, 'RMSError'):.2f} mm")

heavy = dict(Path=path, MaxGradient=[20, 20, 20], Gravity=[0, -9.81, 0])
run = simple.servermanager.Fetch(simple.MRbotNavigationSimulator(**heavy))
mt.check(mt.field(run, "EndReason") == "CannotLevitate" and mt.field(run, "Reached") == 0,
      f"gravity with 20 mT/m: CannotLevitate, not success ({mt.field(run, 'EndReason')})")
mt.check("cannot be levitated" in mt.field(run, "EndExplanation"), "the reason is given")
navigability = simple.servermanager.Fetch(simple.NavigabilityMap(**heavy))
mt.check(mt.field(navigability, "Navigable") == 0 and mt.field(navigability, "CanLevitate") == 0,
      "the navigability map agrees: not navigable, cannot levitate")
# The map of a lumen narrowed by LumenRadiusOffset is the map of a path whose radius is that much
# smaller; a narrower lumen carries faster blood, which asks more gradient.
radius = simple.servermanager.Fetch(path).GetPointData().GetScalars().GetName()
plain = dict(Path=path, Gravity=[0, 0, 0])
narrowed = dict(plain, LumenRadiusOffset=-0.4)
smaller = dict(plain, Path=simple.Calculator(Input=path, ResultArrayName="Smaller", Function=f"{radius}-0.4"),
               RadiusArrayName="Smaller")
maps = [simple.servermanager.Fetch(simple.NavigabilityMap(**m)) for m in (plain, narrowed, smaller)]
needs = [mt.field(m, "RequiredMaxGradient") for m in maps]
mt.check(math.isclose(needs[1], needs[2], rel_tol=1e-9) and needs[1] > needs[0] and
         np.allclose(mt.point_array(maps[1], "CorridorRadius"), mt.point_array(maps[2], "CorridorRadius"), atol=1e-12),
         f"the map narrowed by 0.4 mm is the map of a radius 0.4 mm smaller, and asks more ({needs})")

# Open loop, plug flow, no gravity, Schiller-Naumann: terminal slip against SciPy.
line = np.c_[np.linspace(0, 300, 301), np.zeros(301), np.zeros(301)]
straight = simple.XMLPolyDataReader(FileName=[mt.write_vtp(mt.polylines([line], {"Radius": [np.full(301, 5.0)]}))])
run = simple.servermanager.Fetch(simple.MRbotNavigationSimulator(
    Path=straight, ControllerMode="OpenLoop", ConstantGradient=[10, 0, 0], Gravity=[0, 0, 0], FlowProfile="Plug",
    MaxTime=1.0))
R, rho, mu = 0.3e-3, 1025.0, 3.5e-3
force = 4 / 3 * math.pi * R ** 3 * 1.9496e6 * 0.010  # permendur's saturation, mu0 M = 2.45 T
area = math.pi * R ** 2


def imbalance(w):
    re = rho * w * 2 * R / mu
    return 0.5 * 24 / re * (1 + 0.15 * re ** 0.687) * rho * area * w * w - force


slip = brentq(imbalance, 1e-9, 10.0, xtol=1e-14)
mean = 1e-6 / (math.pi * 5e-3 ** 2)
velocity = vtk_to_numpy(run.GetPointData().GetArray("Velocity"))[-1, 0] * 1e-3
mt.check(abs((velocity - mean) / slip - 1) < 0.01, f"Schiller-Naumann slip {velocity - mean:.5f} vs SciPy {slip:.5f} m/s")

mt.finish()
