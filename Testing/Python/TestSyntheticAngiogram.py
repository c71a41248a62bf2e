# SPDX-License-Identifier: BSD-3-Clause
"""The Synthetic Angiogram source and the image filters on it: the image has the asked size and
spacing, the lumen is bright (1000) and the background dark (100) as documented, the true
centerlines are two lines from the inlet to each outlet with the documented radii; Vessel
Segmentation and Centerline Extraction (from the true inlet to both true outlets) recover the
centerlines within one voxel (mean) and the trunk's radius within 20 %; without noise the two
levels are exact; a too-small size or an infinite noise gives one error and an empty image."""
import numpy as np
from scipy.spatial import cKDTree

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402

source = simple.SyntheticAngiogram(Dimensions=[100, 80, 60], Spacing=0.5, Seed=4)
image = simple.servermanager.Fetch(source)
truth = simple.servermanager.Fetch(source, idx=1)
mt.check(image.GetDimensions() == (100, 80, 60) and image.GetSpacing() == (0.5, 0.5, 0.5), "size and spacing")
intensity = mt.point_array(image, "Intensity")
points, radius = mt.points(truth), mt.point_array(truth, "MaximumInscribedSphereRadius")
lines = mt.line_ids(truth)
mt.check(len(lines) == 2 and set(np.round(radius, 6)) == {4.0, 2.5, 1.5}, "two true lines with radii 4, 2.5, 1.5 mm")
voxels = np.stack(np.meshgrid(*[0.5 * np.arange(n) for n in (100, 80, 60)], indexing="ij"), -1)
voxels = voxels.transpose(2, 1, 0, 3).reshape(-1, 3)
distance, nearest = cKDTree(points).query(voxels)
deep, far = distance < radius[nearest] - 1.0, distance > radius[nearest] + 1.0
print(f"median intensity {np.median(intensity[deep]):.0f} in the lumen, {np.median(intensity[far]):.0f} outside")
mt.check(abs(np.median(intensity[deep]) - 1000) < 10 and abs(np.median(intensity[far]) - 100) < 10,
         "lumen 1000 and background 100")

inlet, outlets = points[lines[0][0]], [points[line[-1]] for line in lines]
extraction = simple.CenterlineExtraction(Input=simple.VesselSegmentation(Input=source), UseSourcePoint=1,
                                         SourcePoint=list(inlet), TargetPoints=[c for p in outlets for c in p])
found = simple.servermanager.Fetch(extraction)
error, nearest = cKDTree(points).query(mt.points(found))
trunk = radius[nearest] == 4.0
ratio = np.median(mt.point_array(found, "MaximumInscribedSphereRadius")[trunk] / 4.0)
print(f"extracted: {found.GetNumberOfLines()} lines, mean distance {error.mean():.2f} mm, trunk radius ratio {ratio:.3f}")
mt.check(found.GetNumberOfLines() == 2 and error.mean() < 0.5, "the centerlines within one voxel (mean)")
mt.check(abs(ratio - 1) < 0.2, "the trunk's radius within 20 %")

bad, errors = mrnav.update(simple.SyntheticAngiogram(Dimensions=[4, 80, 60]))
mt.check(bad.GetNumberOfPoints() == 0 and len(errors) == 1 and "at least 8 voxels" in errors[0],
         f"fewer than 8 voxels: one error and an empty image ({errors})")
bad, errors = mrnav.update(simple.SyntheticAngiogram(Noise=float("inf")))
mt.check(bad.GetNumberOfPoints() == 0 and len(errors) == 1 and "finite" in errors[0],
         f"infinite noise: one error and an empty image ({errors})")
quiet = simple.servermanager.Fetch(simple.SyntheticAngiogram(Dimensions=[16, 16, 16], Noise=0))
levels = mt.point_array(quiet, "Intensity")
mt.check(levels.min() == 100 and levels.max() == 1000, "without noise: exactly the background and lumen levels")
mt.finish()
