# SPDX-License-Identifier: BSD-3-Clause
"""Real anatomy, seeded, from a real tree: the Lausanne TOF-MRA label's tree as MRNav extracts it
(mrnav_anatomy.tof_lines), cut per seed to a connected sub-tree (a ball of 25-40 mm around a point
of the tree, re-rooted where that point's line enters it, 2-6 outlets, radii of 0.3 mm and up,
branches at least five radii long, each tip out of the rest's lumen by its own radius) and turned
into an angiogram as the aorta families are (mrnav_anatomy.tree_family: the whole sub-tree scaled
by 0.5-3, voxels of 0.3-1.0 mm isotropic or 1:2 with at least 1.2 across the narrowest radius, a
random orientation, grey with bias and Rician noise, or a binary label), each through the study's
own chain with every default but the start and the targets, and scored against the generating
lines.

Reserved seeds only: the sub-tree's constants were tried on seeds 1-8 (Testing/README.md). The
aims are the real-anatomy issue's: axis mean within 0.5 mm and half a voxel, median radius within
10 %, median curvature within 15 % and its 95th percentile error within 0.05 /mm; without targets,
the tree from the start finds every outlet (a line ending within four end radii of each).
Measured on 2001-2008 (2026-12-24, since the segmentation takes the lumen's intensity along the
vesselness's ridge where the core's interior is mostly blur, LumenSegmentation.cxx): every aim but
the curvature met by all 8 (asserted for each); the curvature aims by 5 (every median within 15 %;
the 95th percentile misses in 2001, 2003 and 2005, 0.06-0.16 /mm), held by a floor one under.
Before that change the radius aim was met by 5 (the thin grey cases 20 % wide) and every outlet
found in 6 (2003 and 2005, contrast-to-noise under 1, grew 14 and 74 lines without targets). Seeds
2009-2016, run first on 2026-12-24 after the change of the automatic ends, are a second reserved
set: the axis aim and every outlet met by all 8 (asserted for each), the radius aim by 7 (2009 a
grey case 9 % wide, 2015 a label 14 % narrow) and the curvature aims by 6, held by floors one
under (before the segmentation's change: radius 4, outlets 6, with 29 and 738 lines grown from
noise in 2012 and 2013). The extra lines are reported, not asserted."""
import sys
import tempfile

import numpy as np

import mrnav
import mrnav_anatomy as ma
import mrnav_testing as mt

mt.require_data(*ma.TOF_LABEL)
lines = ma.tof_lines(mrnav.data_dir())

# Per reserved set, regression floors one under what was measured (not aims); an aim every case met
# (the axis in both sets, the radius in the first, every outlet in both) is asserted for each.
RESERVED = {range(2001, 2009): dict(axis=8, radius=8, curvature=4, outlets=8),
            range(2009, 2017): dict(axis=8, radius=6, curvature=5, outlets=8)}
work = tempfile.mkdtemp()
print(f"the TOF-MRA tree: {len(lines)} lines")


def table(seeds):
    """The seeds' sub-trees through the chain, a row each: the counts of each aim met and of the
    extra lines without targets."""
    met = dict(axis=0, radius=0, curvature=0, outlets=0, extra=0)
    print("| seed | scale | voxel (mm) | kind | lines | radii (mm) | voxels | axis (mm) | axis (voxels) | radius | "
          "curvature median | p95 error (1/mm) | outlets found, nearest end (radii) | lines without targets |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for seed in seeds:
        scale, voxel, grey, tree = ma.tree_family(seed, lines)
        case = ma.make_anatomy(tree, scale, voxel, grey, seed=seed)
        path, errors, tree = ma.through_the_chain(case, work, f"tree-{seed}")
        mt.check(not errors and path.GetNumberOfLines() == len(case.lines),
                 f"seed {seed}: one path per line ({errors})")
        if errors or path.GetNumberOfLines() != len(case.lines):
            continue
        reach, found, ends = ma.outlets(case, tree)
        met["extra"] += max(0, ends - found)
        r = ma.score(case, path)
        mean_voxel = sum(voxel) / 3.0
        low, high = case.radius_range
        print(f"| {seed} | {scale:.2f} | {voxel[0]:.2f} x {voxel[2] / voxel[0]:.0f} | {'grey' if grey else 'label'} | "
              f"{len(case.lines)} | {low:.2f}-{high:.2f} | {np.prod(case.grid()[1], dtype=float):.1e} | "
              f"{r['axis']:.3f} | {r['axis'] / mean_voxel:.2f} | {r['radius']:.3f} | {100 * r['curvature']:+.0f} % | "
              f"{r['curvature_p95']:.3f} | {found} of {len(case.targets)}, {' '.join(f'{d:.1f}' for d in reach)} | "
              f"{ends} |", flush=True)
        for aim, done in ma.aims(r, voxel).items():
            met[aim] += done
        met["outlets"] += found == len(case.targets)
    print(f"of {len(seeds)}: axis aim met by {met['axis']}, radius {met['radius']}, curvature {met['curvature']}, "
          f"every outlet found in {met['outlets']}; {met['extra']} extra lines without targets")
    return met


ma.check_reserved(table, RESERVED, sys.argv[1:])  # seeds on the command line (the tuning 1-8): a table only
mt.finish()
