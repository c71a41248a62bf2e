# SPDX-License-Identifier: BSD-3-Clause
"""CenterlinePCHIP in pvpython against SciPy on the same parameter.

Positions and radius must equal scipy.interpolate.PchipInterpolator to 1e-9 mm; the Smooth
curvature must equal the one from scipy's not-a-knot CubicSpline, and SeedPCHIP the seed's
eq (1) on PchipInterpolator's derivatives.
"""
import numpy as np
from scipy.interpolate import CubicSpline, PchipInterpolator

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402

rng = np.random.default_rng(7)
a, b = 5.0, 2.0
arc = np.cumsum(np.exp(rng.uniform(np.log(1e-4), np.log(1.2), 400)))
theta = arc / np.hypot(a, b)
helix = np.c_[a * np.cos(theta), a * np.sin(theta), b * theta]
helix = np.insert(helix, 50, helix[50], axis=0)  # a duplicate point, to be dropped
radius = 1.5 + 0.5 * np.sin(arc / 7.0)
radius = np.insert(radius, 50, radius[50])
wiggle = np.c_[np.linspace(0, 30, 25), 3 * np.sin(np.linspace(0, 9, 25)), np.zeros(25)]
source = mt.polylines([helix, wiggle], {"Radius": [radius, np.full(25, 2.0)]})
reader = simple.XMLPolyDataReader(FileName=[mt.write_vtp(source)])



for step in (0.1, 0.0, 0.37):
    for method in ("Smooth", "SeedPCHIP"):
        resampled = simple.CenterlinePCHIP(Input=reader, StepLength=step, CurvatureMethod=method,
                                           RadiusArrayName="Radius")
        out = simple.servermanager.Fetch(resampled)
        ids = mt.line_ids(out)
        mt.check(len(ids) == 2, "two lines out")
        for line, (points, r) in enumerate([(np.delete(helix, 50, 0), np.delete(radius, 50)),
                                            (wiggle, np.full(25, 2.0))]):
            knots = np.r_[0, np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))]
            s = mt.point_array(out, "Abscissa")[ids[line]]
            if step == 0.0:
                mt.check(np.allclose(s, knots, rtol=0, atol=1e-12), f"step 0 keeps the knots (line {line})")
            else:
                grid = np.arange(0, knots[-1], step)
                mt.check(len(s) in (len(grid), len(grid) + 1) and np.allclose(s[:len(grid)], grid, atol=1e-9)
                      and s[-1] == knots[-1], f"grid 0, h, 2h, ..., L (line {line}, step {step})")
            pchip = PchipInterpolator(knots, points)
            error = np.abs(mt.points(out)[ids[line]] - pchip(s)).max()
            mt.check(error <= 1e-9, f"positions within 1e-9 mm of SciPy (line {line}, step {step}): {error:.2e}")
            radius_error = np.abs(mt.point_array(out, "Radius")[ids[line]] - PchipInterpolator(knots, r)(s)).max()
            mt.check(radius_error <= 1e-9, f"radius within 1e-9 mm of SciPy: {radius_error:.2e}")

            if line == 0:
                fit = CubicSpline(knots, points) if method == "Smooth" else pchip
                kappa, _ = mt.curvature_torsion(fit(s, 1), fit(s, 2), fit(s, 3))
                got = mt.point_array(out, "Curvature")[ids[line]]
                inner = (s > 1) & (s < knots[-1] - 1)
                relative = np.abs(got[inner] / kappa[inner] - 1).max()
                mt.check(relative < 1e-6, f"{method} curvature equals SciPy's ({relative:.1e}, step {step})")
        length = mt.cell_array(out, "Length")
        mt.check(abs(length[1] - np.linalg.norm(np.diff(wiggle, axis=0), axis=1).sum()) < 1e-9, "Length")
        simple.Delete(resampled)

mt.finish()
