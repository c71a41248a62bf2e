# SPDX-License-Identifier: BSD-3-Clause
"""Real anatomy, seeded: VMTK's two aorta centerlines turned into angiograms (mrnav_anatomy: the
inscribed spheres swept along the lines, the whole anatomy scaled by 0.2-3, voxels of 0.3-1.0 mm
isotropic or 1:2, a random orientation, grey with bias and Rician noise, or a binary label), each
through the study's own chain with every default but the start and the targets — Vessel
Segmentation (its scales from the image), Centerline Extraction, Centerline PCHIP — and
scored against the generating lines.

Seeds 1001-1012 only: no constant was chosen on them (the smoothing's were chosen on 1-12,
Testing/README.md). The aims are the real-anatomy issue's: axis mean within 0.5 mm and half a
voxel, median radius within 10 %, median curvature within 15 % and its 95th percentile error within
0.05 /mm. Every case must meet the axis aim; the radius aim is met by 11 of the 12 and the curvature
aims by 7 (measured), and the test holds floors one under them, named as floors: the misses are
small vessels (0.8-2.5 mm radius), mostly in 1:2 voxels, said in the README. Without targets, the
tree from the start must find both outlets in each case (a line ending within four end radii of
each); the extra lines are counted and reported."""
import tempfile

import mrnav
import mrnav_anatomy as ma
import mrnav_testing as mt

mt.require_data("vmtk-aorta", "aorta-centerline.vtp")
lines = ma.aorta_lines(mrnav.data_dir())
mrnav.load_plugin()

# Regression floors, one under what was measured (7 and 11 of 12): the aims are not met by all.
CURVATURE_FLOOR, RADIUS_FLOOR = 6, 10
work = tempfile.mkdtemp()
met = radius_met = outlets_found = extra = 0
print("| seed | scale | voxel (mm) | kind | axis (mm) | axis (voxels) | radius | curvature median | p95 error (1/mm) | "
      "outlets found, nearest end (radii) | lines without targets |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for seed in range(1001, 1013):
    scale, voxel, grey = ma.family(seed)
    case = ma.make_anatomy(lines, scale, voxel, grey, seed=seed)
    path, errors, tree = ma.through_the_chain(case, work, f"anatomy-{seed}")
    mt.check(not errors and path.GetNumberOfLines() == len(case.lines), f"seed {seed}: one path per line ({errors})")
    if errors:
        continue
    # Without targets, the tree from the start: each generating line's outlet found (ma.outlets).
    reach, found, count = ma.outlets(case, tree)
    outlets_found += found == len(case.targets)
    extra += max(0, count - found)
    r = ma.score(case, path)
    mean_voxel = sum(voxel) / 3.0
    print(f"| {seed} | {scale:.2f} | {voxel[0]:.2f} x {voxel[2] / voxel[0]:.0f} | {'grey' if grey else 'label'} | "
          f"{r['axis']:.3f} | {r['axis'] / mean_voxel:.2f} | {r['radius']:.3f} | {100 * r['curvature']:+.0f} % | "
          f"{r['curvature_p95']:.3f} | {found} of {len(case.targets)}, {' '.join(f'{d:.1f}' for d in reach)} | "
          f"{count} |")
    mt.check(r["axis"] <= 0.5 and r["axis"] <= 0.5 * mean_voxel, f"seed {seed}: axis within 0.5 mm and half a voxel")
    radius_met += abs(r["radius"] - 1.0) <= 0.1
    met += abs(r["curvature"]) <= 0.15 and r["curvature_p95"] <= 0.05
print(f"curvature aims met by {met} of 12, the radius aim by {radius_met}; every outlet found in {outlets_found} "
      f"of 12, {extra} extra lines")
mt.check(outlets_found == 12, f"every outlet found without targets in each of the 12 (the aim; {outlets_found})")
mt.check(met >= CURVATURE_FLOOR, f"the curvature aims met by at least {CURVATURE_FLOOR} of 12 (a floor; {met})")
mt.check(radius_met >= RADIUS_FLOOR, f"the radius aim met by at least {RADIUS_FLOOR} of 12 (a floor; {radius_met})")
mt.finish()
