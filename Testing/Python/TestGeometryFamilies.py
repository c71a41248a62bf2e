# SPDX-License-Identifier: BSD-3-Clause
"""The image-to-path chain on angiograms nobody tuned it for (mrnav_phantoms.py): helices and
bends of known curvature and torsion, lumen radius 2 mm, in oblique grids (a seeded rotation per
case) of anisotropic voxels (0.3 / 0.5 / 0.8 mm, 1.2 x along the third axis), with noise
0 / 50 / 100 on a contrast of 900 — Medical Image Reader -> Vessel Segmentation -> Centerline
Extraction -> Centerline PCHIP with every default, as the study runs them. Per case: the
path's distance to the true axis, its radius, curvature, torsion and length against the truth,
10 mm away from the ends; every point of the Virtual Fixture Tube's corridor inside the
segmentation's sub-voxel wall, and with the sphere around it inside the true wall (but for the
last 2 mm of each end). The aims of 0.5 mm voxels and noise 50 are asserted
as the geometry issue states them; every other case has bounds that a regression breaks.
The whole table is printed (the README reproduces it)."""
import os
import tempfile

import numpy as np

import mrnav
import mrnav_phantoms
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402

SPHERE_RADIUS = 0.3
work = tempfile.mkdtemp(prefix="mrnav-geometry-")
random = np.random.default_rng(2026)
rows = []
for kind in ("helix", "bend"):
    for voxel in (0.3, 0.5, 0.8):
        for noise in (0.0, 50.0, 100.0):
            rotation = random.uniform(-45.0, 45.0, 3)
            case = mrnav_phantoms.make_case(kind, voxel=(voxel, voxel, 1.2 * voxel), noise=noise,
                                            rotation=rotation, seed=int(random.integers(1 << 30)))
            image_path = os.path.join(work, f"{kind}-{voxel}-{noise:g}.nrrd")
            case.write(image_path)
            image = simple.MedicalImageReader(FileName=image_path)
            vessel = simple.VesselSegmentation(Input=image, UseSeedPoint=1, SeedPoint=list(case.start))
            centerline = simple.CenterlineExtraction(Input=vessel, UseSourcePoint=1, SourcePoint=list(case.start),
                                                     TargetPoints=list(case.target))
            path = simple.CenterlinePCHIP(Input=centerline, StepLength=0.1)
            corridor = simple.VirtualFixtureTube(Input=path, SphereRadius=SPHERE_RADIUS)
            data = simple.servermanager.Fetch(path)
            where = f"{kind}, {voxel} mm voxels, noise {noise:g}"
            mt.check(data.GetNumberOfPoints() > 100, f"{where}: a path")
            if data.GetNumberOfPoints() <= 100:
                continue
            points = mt.points(data)
            abscissa = case.abscissa_at(points)
            inner = (abscissa > case.abscissa_at([case.start])[0] + 10) & (abscissa < case.abscissa_at([case.target])[0] - 10)
            distance = case.distance_to_axis(points)[inner]
            radius = mt.point_array(data, "MaximumInscribedSphereRadius")[inner]
            curvature = mt.point_array(data, "Curvature")[inner]
            torsion = mt.point_array(data, "Torsion")[inner]
            true_curvature, true_torsion = case.curvature_at(points)[inner], case.torsion_at(points)[inner]
            length = mt.cell_array(data, "Length")[0]
            true_length = abs(case.abscissa_at(points[-1:])[0] - case.abscissa_at(points[:1])[0])
            tube = mt.points(simple.servermanager.Fetch(corridor))
            wall = simple.servermanager.Fetch(vessel)  # the segmentation's sub-voxel wall
            in_wall = mt.probe(wall, tube, "LumenLevel") > wall.GetFieldData().GetArray("EdgeFraction").GetValue(0)
            # the true wall, away from the last 2 mm of each end (where the snapped ends and the
            # spline's free ends leave the path up to 0.2 mm off the axis)
            tube_abscissa = case.abscissa_at(tube)
            away = (tube_abscissa > case.abscissa_at(points[:1])[0] + 2) & (tube_abscissa < case.abscissa_at(points[-1:])[0] - 2)
            row = {"case": where, "axis_mean": distance.mean(), "axis_p95": np.percentile(distance, 95),
                   "radius": np.median(radius) / case.radius - 1, "length": length / true_length - 1,
                   "outside": float(np.max(case.distance_to_axis(tube[away])) + SPHERE_RADIUS - case.radius),
                   "in_wall": float(in_wall.mean())}
            if kind == "helix":  # relative errors of constants
                k_error, t_error = np.abs(curvature / true_curvature - 1), np.abs(torsion / true_torsion - 1)
            else:  # the bend's straight runs have zero curvature and it has no torsion: absolute, 1/mm
                k_error, t_error = np.abs(curvature - true_curvature), np.abs(torsion - true_torsion)
            row.update(k50=np.median(k_error), k95=np.percentile(k_error, 95), t50=np.median(t_error),
                       t95=np.percentile(t_error, 95))
            rows.append(row)
            for proxy in (corridor, path, centerline, vessel, image):
                simple.Delete(proxy)

print("| case | axis mean / p95 (mm) | radius | curvature median / p95 | torsion median / p95 | length | corridor + sphere beyond the true wall (mm) |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    unit = (lambda v: f"{100 * v:.1f} %") if r["case"].startswith("helix") else (lambda v: f"{v:.4f}")
    print(f"| {r['case']} | {r['axis_mean']:.3f} / {r['axis_p95']:.3f} | {100 * r['radius']:+.1f} % | "
          f"{unit(r['k50'])} / {unit(r['k95'])} | {unit(r['t50'])} / {unit(r['t95'])} | {100 * r['length']:+.2f} % | "
          f"{r['outside']:+.3f} |")

for r in rows:
    where, voxel = r["case"], float(r["case"].split(", ")[1].split(" ")[0])
    # every case: within half a voxel of the axis, radius 8 %, length 2 %, the corridor inside
    mt.check(r["axis_mean"] < 0.5 * voxel and r["axis_p95"] < 0.75 * voxel, f"{where}: on the axis")
    mt.check(abs(r["radius"]) < 0.08, f"{where}: radius within 8 % ({100 * r['radius']:+.1f} %)")
    mt.check(abs(r["length"]) < 0.02, f"{where}: length within 2 % ({100 * r['length']:+.2f} %)")
    mt.check(r["outside"] <= 0.0, f"{where}: the corridor with the sphere stays inside the true wall "
                                  f"({r['outside']:+.3f} mm)")
    mt.check(r["in_wall"] == 1.0, f"{where}: every corridor point inside the segmentation's sub-voxel wall "
                                  f"({100 * r['in_wall']:.2f} %)")
    if where.startswith("helix"):
        mt.check(r["k50"] < 0.05 and r["k95"] < 0.15, f"{where}: curvature within 5 % / 15 %")
        mt.check(r["t50"] < 0.15 and r["t95"] < 0.5, f"{where}: torsion within 15 % / 50 %")
    else:
        # the arc's ends step from 0 to 1/15 1/mm: the spline spreads the step over a few mm
        mt.check(r["k50"] < 0.005 and r["k95"] < 0.01 and r["t95"] < 0.01,
                 f"{where}: curvature within 0.005 / 0.01 1/mm and torsion within 0.01 1/mm (median / p95)")
    if ", 0.5 mm voxels, noise 50" in where:  # the aims
        mt.check(r["axis_mean"] < 0.15 and r["axis_p95"] < 0.3, f"{where}: axis within 0.15 / 0.3 mm")
        mt.check(abs(r["radius"]) < 0.05 and abs(r["length"]) < 0.01, f"{where}: radius 5 %, length 1 %")

mt.check(len(rows) == 18, f"all 18 cases ran ({len(rows)})")
import shutil  # noqa: E402
shutil.rmtree(work, ignore_errors=True)
mt.finish()
