# SPDX-License-Identifier: BSD-3-Clause
"""Centerline Branches on the bundled phantom: its true tree (Data/phantom-centerline.vtp, two
lines from the inlet sharing the trunk) splits into a trunk, one bifurcation and two branches,
with VMTK's arrays; the lines that the chain extracts from the phantom's angiogram split the same
way, their bifurcation within 2 mm of the true one and each group as long as the true one (within
5 %); a ParaView user can extract a branch by its GroupIds; VMTK's own aorta centerlines split into
the same four groups (validation data: without it the whole test is skipped, or fails under CI).
Centerline PCHIP divides the flow among the lines as Murray's law and the branches' radii say, and
leaves out the lines narrower than its Minimum Lumen Radius.
Bad input: one error, empty outputs."""
import numpy as np

import mrnav
import mrnav_testing as mt

VMTK_LINES = mt.require_data("vmtk-aorta", "reference", "test_vmtkcenterlines_test_idlist_centerlines.vtp")
mrnav.load_plugin()
from paraview import simple  # noqa: E402


def split(source, **properties):
    branches = simple.CenterlineBranches(Input=source, **properties)
    tracts = simple.servermanager.Fetch(branches)
    forks = simple.servermanager.Fetch(branches, idx=1)
    groups = {name: mt.cell_array(tracts, name).astype(int) for name in ("CenterlineIds", "TractIds", "GroupIds",
                                                                         "Blanking")}
    return branches, tracts, forks, groups, mt.cell_array(tracts, "Length")


def group_lengths(groups, lengths):
    """Per group, its length along the first line through it."""
    result = {}
    for g in np.unique(groups["GroupIds"]):
        first_line = groups["CenterlineIds"][groups["GroupIds"] == g].min()
        result[g] = lengths[(groups["GroupIds"] == g) & (groups["CenterlineIds"] == first_line)].sum()
    return result


truth = simple.XMLPolyDataReader(FileName=[mrnav.sample_path("phantom-centerline.vtp")])
_, tracts, forks, groups, lengths = split(truth)
mt.check(tracts.GetNumberOfCells() == 6, f"true tree: three tracts per line ({tracts.GetNumberOfCells()})")
mt.check(len(set(groups["GroupIds"])) == 4 and groups["Blanking"].sum() == 2,
         f"true tree: trunk, bifurcation, two branches ({sorted(set(groups['GroupIds']))}, {groups['Blanking']})")
mt.check(forks.GetNumberOfPoints() == 1, "true tree: one bifurcation")
true_fork = mt.points(forks)[0]
true_lengths = group_lengths(groups, lengths)
mt.check(np.array_equal(groups["TractIds"], [0, 1, 2, 0, 1, 2]), "TractIds count along each line")
print(f"true tree: fork at {np.round(true_fork, 2)} mm, group lengths {[round(v, 1) for v in true_lengths.values()]} mm")

# The chain on the phantom's angiogram, as the study runs it.
image = simple.MedicalImageReader(FileName=mrnav.sample_path("phantom-mra.mha"))
vessel = simple.VesselSegmentation(Input=image, UseSeedPoint=1, SeedPoint=[0, 1, 0])
extraction = simple.CenterlineExtraction(Input=vessel, UseSourcePoint=1, SourcePoint=[0, 1, 0],
                                         TargetPoints=[12.2, 122, 16.6, -37, 105, 7.9])
path = simple.CenterlinePCHIP(Input=extraction, StepLength=0.1)
branches, tracts, forks, groups, lengths = split(path)
found = group_lengths(groups, lengths)
mt.check(len(found) == 4 and forks.GetNumberOfPoints() == 1, f"image path: four groups, one fork ({len(found)})")
if forks.GetNumberOfPoints() == 1:
    offset = np.linalg.norm(mt.points(forks)[0] - true_fork)
    print(f"image path: fork {offset:.2f} mm from the true one, group lengths {[round(v, 1) for v in found.values()]} mm")
    mt.check(offset < 2.0, f"image path: the fork within 2 mm of the true one ({offset:.2f} mm)")
    for g in (0, 2, 3):  # trunk and branches (the ends differ by the snapped start and targets)
        mt.check(abs(found[g] / true_lengths[g] - 1) < 0.05,
                 f"image path: group {g} {found[g]:.1f} mm long, the true one {true_lengths[g]:.1f} mm")
    mt.check(tracts.GetPointData().GetArray("Curvature") is not None, "the path's point arrays carried over")

# The flow through the branches (Centerline PCHIP's FlowSplit Murray): the trunk carries all of it,
# each branch the cube of its median radius (measured here on Centerline Branches' own groups)
# over the two branches' cubes; Conserved writes no FlowShare; Minimum Lumen Radius between the two
# branches' narrowest leaves the narrower line out, lists it, and keeps the other's share.
radius = mt.point_array(tracts, "MaximumInscribedSphereRadius")
tract_ids = mt.line_ids(tracts)
cubes = {}
for g in (2, 3):
    first = int(np.flatnonzero(groups["GroupIds"] == g)[0])
    ordered = np.sort(radius[tract_ids[first]])
    cubes[groups["CenterlineIds"][first]] = ordered[len(ordered) // 2] ** 3  # the upper median, as the core takes
resampled = simple.servermanager.Fetch(path)
shares = mt.point_array(resampled, "FlowShare")
line_ids = mt.line_ids(resampled)
expected = {line: cube / sum(cubes.values()) for line, cube in cubes.items()}
mt.check(all(shares[ids[0]] == 1.0 and abs(shares[ids[-1]] - expected[k]) < 1e-9 and np.all(np.diff(shares[ids]) <= 0)
             for k, ids in enumerate(line_ids)),
         f"FlowShare: 1 on the trunk, falling across the fork to each branch's Murray share "
         f"({[shares[ids[-1]] for ids in line_ids]}, expected {expected})")
conserved = simple.servermanager.Fetch(simple.CenterlinePCHIP(Input=extraction, StepLength=0.1, FlowSplit="Conserved"))
mt.check(conserved.GetPointData().GetArray("FlowShare") is None, "FlowSplit Conserved: no FlowShare array")
narrowest = [radius_of.min() for radius_of in (mt.point_array(resampled, "MaximumInscribedSphereRadius")[ids]
                                               for ids in line_ids)]
between = 0.5 * (min(narrowest) + max(narrowest))
kept = simple.servermanager.Fetch(simple.CenterlinePCHIP(Input=extraction, StepLength=0.1, MinimumLumenRadius=between))
left = kept.GetFieldData().GetArray("LeftOutNarrowestRadius")
wide = int(np.argmax(narrowest))
mt.check(kept.GetNumberOfCells() == 1 and left is not None and left.GetNumberOfTuples() == 1 and
         abs(left.GetValue(0) - min(narrowest)) < 1e-12 and
         np.allclose(mt.point_array(kept, "FlowShare"), shares[line_ids[wide]]),
         f"Minimum Lumen Radius {between:.3f} mm: the narrower line left out and listed, the other kept with its "
         f"share ({kept.GetNumberOfCells()} line)")
data, errors = mrnav.update(simple.CenterlinePCHIP(Input=extraction, MinimumLumenRadius=max(narrowest) + 0.01))
mt.check(len(errors) == 1 and "narrows to the Minimum Lumen Radius" in errors[0] and data.GetNumberOfPoints() == 0,
         f"a Minimum Lumen Radius no line passes: one error, an empty output ({errors})")

# A user extracts one branch by its GroupIds.
branch = simple.Threshold(Input=branches, Scalars=["CELLS", "GroupIds"], LowerThreshold=2, UpperThreshold=2)
one = simple.servermanager.Fetch(branch)
mt.check(one.GetNumberOfCells() == 1, f"Threshold on GroupIds 2 extracts one branch ({one.GetNumberOfCells()} cells)")

# VMTK's own centerlines of the aorta (RAS as written) split into the same four groups.
_, tracts, forks, groups, _ = split(simple.XMLPolyDataReader(FileName=[VMTK_LINES]))
mt.check(len(set(groups["GroupIds"])) == 4 and forks.GetNumberOfPoints() == 1,
         f"VMTK's aorta centerlines: four groups, one fork ({sorted(set(groups['GroupIds']))})")

# Bad input: one error, empty outputs.
bad = simple.CenterlineBranches(Input=truth, SharedTolerance=-1.0)
data, errors = mrnav.update(bad)
mt.check(len(errors) == 1 and "SharedTolerance" in errors[0] and data.GetNumberOfPoints() == 0,
         f"a negative SharedTolerance: one error, an empty output ({errors})")
bad = simple.CenterlineBranches(Input=truth, RadiusArrayName="Missing")
data, errors = mrnav.update(bad)
mt.check(len(errors) == 1 and "Missing" in errors[0] and data.GetNumberOfPoints() == 0,
         f"a missing radius array: one error, an empty output ({errors})")
mt.finish()
