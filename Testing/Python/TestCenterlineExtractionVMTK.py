# SPDX-License-Identifier: BSD-3-Clause
"""Centerline Extraction against VMTK's centerlines of the aorta
(test_vmtkcenterlines_test_idlist_centerlines.vtp, RAS: x and y negated to compare in the image's
LPS frame), on two lumens: the one VMTK's level sets found (aorta-final-levelset.mha < 0) and
MRNav's own Vessel Segmentation of aorta.mha with its defaults, both read by the Medical Image
Reader. From the reference's source to its two targets, the lines lie inside the lumen, their
mean distance to VMTK's lines is under 1 mm and the radius is within 20 %. On the segmentation,
the Virtual Fixture Tube's corridor (Centerline PCHIP, then the default sphere) lies inside the
lumen's sub-voxel wall: the LumenLevel, interpolated trilinearly, passes the edge at every
corridor point."""
import numpy as np
from scipy.spatial import cKDTree

import mrnav
import mrnav_testing as mt

reference = mt.read_vtp(mt.require_data("vmtk-aorta", "reference", "test_vmtkcenterlines_test_idlist_centerlines.vtp"))
level_set = mt.require_data("vmtk-aorta", "reference", "aorta-final-levelset.mha")
image_file = mt.require_data("vmtk-aorta", "aorta.mha")
mrnav.load_plugin()
from paraview import simple  # noqa: E402

points = mt.points(reference) * np.array([-1.0, -1.0, 1.0])  # RAS -> LPS
radius = mt.point_array(reference, "MaximumInscribedSphereRadius")
lines = mt.line_ids(reference)
# VMTK's lines densely sampled, radius interpolated along them.
dense, dense_radius = [], []
for line in lines:
    for a, b in zip(line[:-1], line[1:]):
        for t in np.linspace(0.0, 1.0, 10):
            dense.append(points[a] * (1 - t) + points[b] * t)
            dense_radius.append(radius[a] * (1 - t) + radius[b] * t)
vmtk_lines, dense_radius = cKDTree(np.array(dense)), np.array(dense_radius)

level_set_lumen = simple.PythonCalculator(Input=simple.MedicalImageReader(FileName=level_set), ArrayName="Label",
                                          Expression="(inputs[0].PointData['ImageScalars'] < 0) * 1.0")
segmentation = simple.VesselSegmentation(Input=simple.MedicalImageReader(FileName=image_file))
for name, lumen in (("level-set lumen", level_set_lumen), ("segmentation", segmentation)):
    extraction = simple.CenterlineExtraction(Input=lumen, UseSourcePoint=1, SourcePoint=list(points[lines[0][0]]),
                                             TargetPoints=[c for line in lines for c in points[line[-1]]])
    out = simple.servermanager.Fetch(extraction)
    mt.check(out.GetNumberOfLines() == 2, f"{name}: two lines ({out.GetNumberOfLines()})")
    ours, our_radius = mt.points(out), mt.point_array(out, "MaximumInscribedSphereRadius")
    distance, nearest = vmtk_lines.query(ours)
    ratio = np.median(our_radius / dense_radius[nearest])
    print(f"{name}: {len(ours)} points, mean distance to VMTK {distance.mean():.2f} mm "
          f"(max {distance.max():.2f}), median radius ratio {ratio:.3f}")
    mt.check(distance.mean() < 1.0, f"{name}: mean distance to VMTK's centerlines under 1 mm")
    mt.check(abs(ratio - 1.0) < 0.2, f"{name}: radius within 20 % of VMTK's")
    image = simple.servermanager.Fetch(lumen)
    # the segmentation's lumen is its sub-voxel wall; VMTK's is its level set's label
    wall = "LumenLevel" if image.GetPointData().GetArray("LumenLevel") else "Label"
    inside = mt.probe(image, ours, wall) > 0.5
    mt.check(inside.all(), f"{name}: every centerline point lies in the lumen ({inside.sum()} of {len(inside)})")

# The planned path with MRNav's defaults (the spline at the image's voxel) against VMTK's lines:
# the geometry issue's aims, 0.4 mm and 5 %.
path = simple.CenterlinePCHIP(Input=extraction)
planned = simple.servermanager.Fetch(path)
distance, nearest = vmtk_lines.query(mt.points(planned))
ratio = np.median(mt.point_array(planned, "MaximumInscribedSphereRadius") / dense_radius[nearest])
print(f"path: mean distance to VMTK {distance.mean():.3f} mm, median radius ratio {ratio:.3f}")
mt.check(distance.mean() <= 0.4, f"path: mean distance to VMTK's centerlines at most 0.4 mm ({distance.mean():.3f})")
mt.check(abs(ratio - 1.0) < 0.05, f"path: median radius within 5 % of VMTK's ({ratio:.3f})")
corridor = simple.servermanager.Fetch(simple.VirtualFixtureTube(Input=path))
inside = mt.probe(image, mt.points(corridor), "LumenLevel") > image.GetFieldData().GetArray("EdgeFraction").GetValue(0)
print(f"corridor: {inside.sum()} of {len(inside)} surface points inside the segmented lumen's sub-voxel wall")
mt.check(corridor.GetNumberOfPoints() > 1000 and inside.all(), "the corridor lies inside the segmentation's surface")
mt.finish()
