# SPDX-License-Identifier: BSD-3-Clause
"""Real anatomy, seeded: VMTK's two aorta centerlines turned into angiograms (mrnav_anatomy: the
inscribed spheres swept along the lines, the whole anatomy scaled by 0.2-3, voxels of 0.3-1.0 mm
isotropic or 1:2, a random orientation, grey with bias and Rician noise, or a binary label), each
through the study's own chain with every default but the start and the targets — Vessel
Segmentation (its scales from the image), Centerline Extraction, Centerline PCHIP — and
scored against the generating lines.

Reserved seeds only: no constant was chosen on them (the smoothing's were chosen on 1-12,
Testing/README.md). The aims are the real-anatomy issue's: axis mean within 0.5 mm and half a
voxel, median radius within 10 %, median curvature within 15 % and its 95th percentile error within
0.05 /mm. Seeds 1001-1012: every case must meet the axis aim; the radius aim is met by 11 of the 12
and the curvature aims by 7 (measured), and the test holds floors one under them, named as floors:
the misses are small vessels (0.8-2.5 mm radius), mostly in 1:2 voxels. Those seeds drew no scale
above 1.05, so seeds 1013-1024 were added (2026-12-24, run first then): scales 0.2-2.4 (radii up to
14 mm at the inlet), voxels up to 0.99 mm; measured, the axis aim met by 11 of 12 (1020, 0.44 mm
but 0.94 voxel in 0.35 x 0.7 mm voxels, its lines off their axes through the fork's shared lumen),
the radius aim by 9 and the curvature aims by 6, held by floors one under. Without targets, the tree
from the start must find both outlets in each case of both sets (a line ending within four end
radii of each); the extra lines are counted and reported."""
import sys
import tempfile

import mrnav
import mrnav_anatomy as ma
import mrnav_testing as mt

mt.require_data("vmtk-aorta", "aorta-centerline.vtp")
lines = ma.aorta_lines(mrnav.data_dir())
mrnav.load_plugin()

# Per reserved set, regression floors one under what was measured (the aims are not met by all);
# an aim every case met (the outlets in both, the axis in the first) is asserted for each.
RESERVED = {range(1001, 1013): dict(axis=12, radius=10, curvature=6, outlets=12),
            range(1013, 1025): dict(axis=10, radius=8, curvature=5, outlets=12)}
work = tempfile.mkdtemp()


def table(seeds):
    """The seeds' cases through the chain, a row each: the counts of each aim met and of the cases
    with every outlet found, and the extra lines."""
    met = dict(axis=0, radius=0, curvature=0, outlets=0, extra=0)
    print("| seed | scale | voxel (mm) | kind | axis (mm) | axis (voxels) | radius | curvature median | "
          "p95 error (1/mm) | outlets found, nearest end (radii) | lines without targets |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for seed in seeds:
        scale, voxel, grey = ma.family(seed)
        case = ma.make_anatomy(lines, scale, voxel, grey, seed=seed)
        path, errors, tree = ma.through_the_chain(case, work, f"anatomy-{seed}")
        mt.check(not errors and path.GetNumberOfLines() == len(case.lines),
                 f"seed {seed}: one path per line ({errors})")
        if errors:
            continue
        # Without targets, the tree from the start: each generating line's outlet found (ma.outlets).
        reach, found, count = ma.outlets(case, tree)
        met["outlets"] += found == len(case.targets)
        met["extra"] += max(0, count - found)
        r = ma.score(case, path)
        mean_voxel = sum(voxel) / 3.0
        print(f"| {seed} | {scale:.2f} | {voxel[0]:.2f} x {voxel[2] / voxel[0]:.0f} | {'grey' if grey else 'label'} | "
              f"{r['axis']:.3f} | {r['axis'] / mean_voxel:.2f} | {r['radius']:.3f} | {100 * r['curvature']:+.0f} % | "
              f"{r['curvature_p95']:.3f} | {found} of {len(case.targets)}, {' '.join(f'{d:.1f}' for d in reach)} | "
              f"{count} |", flush=True)
        for aim, done in ma.aims(r, voxel).items():
            met[aim] += done
    print(f"of {len(seeds)}: the axis aim met by {met['axis']}, the radius aim by {met['radius']}, the curvature "
          f"aims by {met['curvature']}; every outlet found in {met['outlets']}, {met['extra']} extra lines")
    return met


ma.check_reserved(table, RESERVED, sys.argv[1:])
mt.finish()
