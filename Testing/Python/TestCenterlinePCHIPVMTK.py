# SPDX-License-Identifier: BSD-3-Clause
"""Discrete mode reproduces VMTK's vtkvmtkCenterlineGeometry on the aorta centerline.

Reference: vmtk-test-data's test_vmtkcenterlinegeometry_test_default_parameters.vtp, the
geometry of aorta-centerline.vtp (no smoothing). With StepLength 0 the filter keeps the
input points, so values compare point for point (VMTK keeps the line's point ids).

Line 0 ends on a zero-length segment (its last two points coincide). VMTK keeps both and
skips them in its finite differences, so its Frenet frame there is zero and its torsion one
point before uses the skipped point's zero x''. MRNav drops the duplicate, so those values are
left out of the comparison (the torsion at the third-last point, the frame at the second-last);
the frame there is checked against MRNav's own definition instead: copied from the neighbour,
as at any line end.
"""
import numpy as np

import mrnav
import mrnav_testing as mt

centerline = mt.require_data("vmtk-aorta", "aorta-centerline.vtp")
reference = mt.read_vtp(mt.require_data("vmtk-aorta", "reference",
                                        "test_vmtkcenterlinegeometry_test_default_parameters.vtp"))
mrnav.load_plugin()
from paraview import simple  # noqa: E402

reader = simple.XMLPolyDataReader(FileName=[centerline])
geometry = simple.CenterlinePCHIP(Input=reader, StepLength=0.0, CurvatureMethod="Discrete")
out = simple.servermanager.Fetch(geometry)



tolerance = 1e-9
reference_ids = mt.line_ids(reference)
output_ids = mt.line_ids(out)
mt.check(len(output_ids) == len(reference_ids) == 2, "two lines")
compared = 0
for line, (ref_ids, out_ids) in enumerate(zip(reference_ids, output_ids)):
    positions = mt.points(reference)[ref_ids]
    duplicate = np.where(np.linalg.norm(np.diff(positions, axis=0), axis=1) == 0)[0]
    keep = np.delete(np.arange(len(ref_ids)), duplicate + 1)  # MRNav keeps the first of a pair
    mt.check(len(keep) == len(out_ids), f"line {line}: {len(keep)} distinct points out")
    mt.check(np.abs(mt.points(out)[out_ids] - positions[keep]).max() == 0.0, f"line {line}: the input points kept")
    # Points whose VMTK value comes from a skipped zero-length segment d: the torsion at
    # d - 1 (from the zero x'' at d) and the frame at d (zero in VMTK); curvature is 0 there in both.
    skipped = {"Curvature": set()}
    skipped["Torsion"] = {d - 1 for d in duplicate}
    for name in ("FrenetTangent", "FrenetNormal", "FrenetBinormal"):
        skipped[name] = set(duplicate)
    for name, excluded in skipped.items():
        expected = mt.point_array(reference, name)[ref_ids][keep]
        got = mt.point_array(out, name)[out_ids]
        mask = np.array([k not in excluded for k in keep])
        error = np.abs(got[mask] - expected[mask]).max()
        compared += int(mask.sum())
        mt.check(error <= tolerance, f"line {line}: {name} within {tolerance} of VMTK (max {error:.2e})")
        if name.startswith("Frenet") and len(duplicate):
            mt.check(np.abs(got[-1] - got[-2]).max() == 0.0, f"line {line}: {name} at the end copied from its neighbour")
    for name in ("Length", "Tortuosity"):
        error = abs(mt.cell_array(out, name)[line] - mt.cell_array(reference, name)[line])
        mt.check(error <= tolerance, f"line {line}: {name} within {tolerance} of VMTK ({error:.2e})")

print(f"compared {compared} point values with VMTK")
mt.finish()
