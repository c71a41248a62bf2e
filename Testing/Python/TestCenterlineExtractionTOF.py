# SPDX-License-Identifier: BSD-3-Clause
"""Centerline Extraction on a real TOF-MRA vessel label (Lausanne cohort, sub-000, NIfTI read by
the Medical Image Reader) with automatic endpoints: every centerline point lies inside the mask,
and the radius never exceeds the distance map (SciPy's exact Euclidean distance transform of the
label, computed here) by more than one voxel. Then the study's chain with every default (Vessel
Segmentation, which takes the label as it is, Centerline Extraction, Centerline PCHIP):
the path's curvature is a cerebral artery's, not the label's staircase — the real-anatomy issue's
aims, a median within 0.15 /mm and a 99th percentile within 0.8 /mm (0.57 and 2.6 /mm before the
smoothing at the vessel's scale), on the longest line and on the whole tree from its inlet. It
draws the tree coloured by its curvature, each outlet a dot (Temporary/tof-tree.png in the test
folder)."""
import numpy as np
from scipy import ndimage

import mrnav
import mrnav_testing as mt

label_file = mt.require_data("lausanne-tof-mra", "sub-000_segmentation.nii.gz")
mrnav.load_plugin()
from paraview import simple  # noqa: E402
from mrnav import pictures  # noqa: E402

reader = simple.MedicalImageReader(FileName=label_file)
image = simple.servermanager.Fetch(reader)
out = simple.servermanager.Fetch(simple.CenterlineExtraction(Input=reader))
points, radius = mt.points(out), mt.point_array(out, "MaximumInscribedSphereRadius")
length = mt.cell_array(out, "Length")
print(f"{len(points)} points, length {length.sum():.0f} mm, radius {radius.min():.2f}-{radius.max():.2f} mm")
# Without targets, every outlet of the tree: only floors, the tree's own count is not known (69
# lines measured from the inlet; 71 from the farthest end, the longest 385 mm joining two distant
# arteries).
print(f"{out.GetNumberOfCells()} outlets, {mt.field(out, 'OutletsPassedOver')} ends passed over as bulges or tips")
mt.check(out.GetNumberOfCells() >= 10 and length.max() > 50, "a tree of centerlines through the arteries")

dims = image.GetDimensions()
mask = mt.point_array(image, "ImageScalars").reshape(dims[::-1]) > 0.5
spacing = image.GetSpacing()
distance = ndimage.distance_transform_edt(mask, sampling=spacing[::-1])  # to the nearest background voxel
ids = [image.FindPoint(p) for p in points]
inside = np.array([i >= 0 and mask.ravel()[i] for i in ids])
mt.check(inside.all(), f"every point inside the mask ({inside.sum()} of {len(inside)})")
excess = radius - distance.ravel()[ids]
mt.check(excess.max() <= max(spacing), f"radius at most one voxel over the distance map (max {excess.max():.3f} mm)")
# The study's chain, every default.
path = simple.servermanager.Fetch(simple.CenterlinePCHIP(Input=simple.CenterlineExtraction(
    Input=simple.VesselSegmentation(Input=reader))))
curvature = mt.point_array(path, "Curvature")
# The aims on the longest line (the one line this test measured before the extraction found the whole
# tree) and on the whole tree, each trunk counted once per line that shares it. The tree's 99th
# percentile missed (0.85 /mm) while the automatic source was the end farthest from the widest voxel
# and lines turned at junctions from one branch into another; from the tree's inlet, 0.62 /mm
# (docs/results.md, "Every outlet, measured").
ids = mt.line_ids(path)
longest = curvature[ids[0]]
for what, values in (("the longest line", longest), ("the whole tree", curvature)):
    print(f"{what} with every default: {len(values)} samples, curvature median {np.median(values):.3f} /mm, "
          f"99th percentile {np.percentile(values, 99):.3f} /mm, largest {values.max():.2f} /mm")
# The picture of the tree: each line by its curvature, each outlet a dot (Temporary/tof-tree.png).
path_points = mt.points(path)
picture = mt.shared_file("tof-tree.png")
pictures.plot_tree(picture, [path_points[i] for i in ids], [np.minimum(curvature[i], 0.8) for i in ids],
                   "curvature (1/mm; 0.8, the aim's 99th percentile, and above alike)",
                   f"The TOF-MRA label with every default: {len(ids)} outlets; curvature median "
                   f"{np.median(curvature):.2f} /mm, 99th percentile {np.percentile(curvature, 99):.2f} /mm",
                   [(path_points[i[-1]], "") for i in ids])
size, spread = mt.picture(picture)
mt.check(size[0] > 300 and spread > 50, f"the tree's picture is drawn ({picture}: {size}, spread {spread})")
for what, values in (("the longest line", longest), ("the whole tree", curvature)):
    median, p99 = np.median(values), np.percentile(values, 99)
    mt.check(median <= 0.15 and p99 <= 0.8,
             f"{what} has the curvature of cerebral arteries: median {median:.3f} <= 0.15 /mm, p99 {p99:.3f} <= 0.8 /mm")
mt.finish()
