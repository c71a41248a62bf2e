# SPDX-License-Identifier: BSD-3-Clause
"""Thin vessels alone in an image: a seeded family of single curved tubes 1.5-3.5 voxels in radius
(mrnav_anatomy's sweep of spheres, a random orientation, voxels of 0.3-0.8 mm isotropic or 1:2, a
grey angiogram with its half-voxel blur, Rician noise and a +-25 % bias field) through the
study's chain with every default but the start and the target (Vessel Segmentation, its scales
from the image, Centerline Extraction, Centerline PCHIP): the median radius within 10 % of the
tube's, the path the tube's whole length and the axis within half a voxel, in every case.

In an image that holds only thin vessels the vesselness, taken at scales of at least 1.5 voxels,
spreads past their wall: the core's interior was mostly the blur around them, and the lumen's
intensity taken from it set the half-maximum edge far out in that blur. Before the vesselness's
ridge gave the lumen's intensity, tubes of 1.8 and 2.4 voxels came out 1.3-1.7 and 1.25-1.4 times
as wide (measured by hand on one tube each), and three of these eight 1.17-1.22. These seeds
chose nothing (the rule's one constant was set on hand-made tubes and the tree families' tuning
seeds, Testing/README.md)."""
import sys
import tempfile

import numpy as np
from scipy.spatial.transform import Rotation

import mrnav
import mrnav_anatomy as ma
import mrnav_testing as mt

mrnav.load_plugin()
work = tempfile.mkdtemp()
SEEDS = range(3001, 3009)


def tube(seed):
    """(case, radius in voxels): a tube of constant radius along a gentle arc in a 3-D bend."""
    random = np.random.default_rng(seed)
    voxel = random.uniform(0.3, 0.8)
    sizes = (voxel, voxel, voxel * random.choice([1.0, 2.0]))
    voxels = random.uniform(1.5, 3.5)
    radius = voxels * max(sizes)  # in the coarsest voxel: a 1:2 tube's radius is 3-7 fine voxels
    length = 30.0 * radius
    t = np.linspace(0.0, length, 600)
    bend = length / random.uniform(0.25 * np.pi, np.pi)  # a turn of 45-180 degrees: the tube never meets itself
    points = np.c_[bend * np.sin(t / bend), bend * (1.0 - np.cos(t / bend)), 0.1 * t * random.uniform(-1, 1)]
    rotation = Rotation.random(random_state=seed).as_matrix()
    return ma.Anatomy([(points, np.full(len(t), radius))], 1.0, sizes, True, rotation, seed=seed), voxels


seeds = [int(a) for a in sys.argv[1:]] or SEEDS
print("| seed | voxel (mm) | radius (coarsest voxels) | axis (voxels) | radius ratio |")
print("|---|---|---|---|---|")
for seed in seeds:
    case, voxels = tube(seed)
    path, errors, _ = ma.through_the_chain(case, work, f"thin-{seed}")
    mt.check(not errors, f"seed {seed}: a path ({errors})")
    if errors:
        continue
    length = sum(np.linalg.norm(np.subtract(path.GetPoint(i + 1), path.GetPoint(i))) for i in range(path.GetNumberOfPoints() - 1))
    expected = case.lines[0][3][-1] - 3.0 * case.lines[0][1][0]  # the start and target 1.5 radii in
    mt.check(length >= 0.9 * expected, f"seed {seed}: the path runs the tube ({length:.1f} of {expected:.1f} mm)")
    if length < 0.9 * expected:
        continue
    r = ma.score(case, path)
    mean_voxel = float(np.mean(case.voxel))
    print(f"| {seed} | {case.voxel[0]:.2f} x {case.voxel[2] / case.voxel[0]:.0f} | {voxels:.2f} | "
          f"{r['axis'] / mean_voxel:.2f} | {r['radius']:.3f} |", flush=True)
    mt.check(abs(r["radius"] - 1.0) <= 0.1, f"seed {seed}: the median radius within 10 % ({r['radius']:.3f})")
    mt.check(r["axis"] <= 0.5 * mean_voxel, f"seed {seed}: the axis within half a voxel ({r['axis']:.3f} mm)")
mt.finish()
