# SPDX-License-Identifier: BSD-3-Clause
"""The chain from image to corridor on the bundled synthetic angiogram, Data/phantom-mra.mha
(scripts/make_phantom.py: the tree of Data/phantom-centerline.vtp drawn as a bright lumen with a
partial-volume wall, a half-voxel point spread and Rician noise, 0.5 mm voxels). Medical Image
Reader -> Vessel Segmentation (defaults) -> Centerline Extraction (inlet to both outlets) ->
Centerline PCHIP -> Virtual Fixture Tube, compared with the known geometry:
- the label matches the true lumen (Dice > 0.9, 95 % of it covered);
- the centerline lies within one voxel of the true one (mean) and its radius within 20 %;
- with a sphere too large for the stenosis, Fits marks the stenosis and passes the wide trunk;
- the corridor surface lies inside the segmented lumen.
It leaves the label, the surface's cell count and the centerline in Temporary/ for the
two-process test (MPI.ImagingParallel)."""
import numpy as np
from scipy.spatial import cKDTree

import mrnav
import mrnav_testing as mt

tree = mt.read_vtp(mrnav.sample_path("phantom-centerline.vtp"))
tree_points, tree_radius = mt.points(tree), mt.point_array(tree, "MaximumInscribedSphereRadius")
tree_lines = mt.line_ids(tree)
dense, dense_radius, dense_line = [], [], []
for k, line in enumerate(tree_lines):  # the generator's own densification: linear at 0.05 mm
    p, r = tree_points[line], tree_radius[line]
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))]
    fine = np.arange(0.0, s[-1], 0.05)
    dense.append(np.c_[[np.interp(fine, s, p[:, c]) for c in range(3)]].T)
    dense_radius.append(np.interp(fine, s, r))
    dense_line.append(np.full(len(fine), k))
dense, dense_radius = np.vstack(dense), np.concatenate(dense_radius)
dense_line = np.concatenate(dense_line)
nearest_true = cKDTree(dense)

mrnav.load_plugin()
from paraview import simple  # noqa: E402

reader = simple.MedicalImageReader(FileName=mrnav.sample_path("phantom-mra.mha"))
segmentation = simple.VesselSegmentation(Input=reader)
image = simple.servermanager.Fetch(segmentation)
label = mt.point_array(image, "Label") > 0
dims, origin, spacing = image.GetDimensions(), np.array(image.GetOrigin()), image.GetSpacing()[0]
axes = [origin[c] + spacing * np.arange(dims[c]) for c in range(3)]
voxels = np.stack(np.meshgrid(*axes, indexing="ij"), -1).transpose(2, 1, 0, 3).reshape(-1, 3)  # x fastest
distance, nearest = nearest_true.query(voxels)
truth = distance < dense_radius[nearest]
dice = 2 * (label & truth).sum() / (label.sum() + truth.sum())
covered = label[truth].mean()
print(f"segmentation: Dice {dice:.3f}, covers {covered:.1%} of the true lumen ({truth.sum()} voxels)")
mt.check(dice > 0.9 and covered > 0.95, "the label is the true lumen")

inlet, outlets = tree_points[tree_lines[0][0]], [tree_points[line[-1]] for line in tree_lines]
extraction = simple.CenterlineExtraction(Input=segmentation, UseSourcePoint=1, SourcePoint=list(inlet),
                                         TargetPoints=[c for p in outlets for c in p])
resampled = simple.CenterlinePCHIP(Input=extraction, StepLength=0.2)
centerline = simple.servermanager.Fetch(resampled)
points, radius = mt.points(centerline), mt.point_array(centerline, "MaximumInscribedSphereRadius")
error, nearest = nearest_true.query(points)
ratio = radius / dense_radius[nearest]
print(f"centerline: {centerline.GetNumberOfLines()} lines, mean distance to the true one {error.mean():.2f} mm "
      f"(max {error.max():.2f}), radius ratio median {np.median(ratio):.3f} (10-90 %: "
      f"{np.percentile(ratio, 10):.2f}-{np.percentile(ratio, 90):.2f})")
mt.check(centerline.GetNumberOfLines() == 2, "one line per outlet")
mt.check(error.mean() < spacing, "the centerline lies within one voxel of the true one (mean)")
mt.check(abs(np.median(ratio) - 1) < 0.2, "the radius within 20 % of the true one (median)")

# A sphere of 1.2 mm with a 0.1 mm margin needs a lumen radius of 1.3 mm; the stenosis narrows the
# first branch to 1.22 mm (that branch ends at 1.5 mm, so only the stenosis is narrower there).
tube = simple.VirtualFixtureTube(Input=resampled, SphereRadius=1.2, SafetyMargin=0.1)
marked = simple.servermanager.Fetch(tube, idx=1)
fits = mt.point_array(marked, "Fits")
corridor_radius = mt.point_array(marked, "CorridorRadius")
stenosis = (dense_line[nearest] == 0) & (dense_radius[nearest] < 1.3)
wide = dense_radius[nearest] > 1.8
print(f"Fits: 0 at {(fits[stenosis] == 0).sum()} of {stenosis.sum()} stenosis points, "
      f"1 at {fits[wide].mean():.1%} of the {wide.sum()} points where the true radius exceeds 1.8 mm")
mt.check(stenosis.sum() > 5 and not fits[stenosis].any(), "Fits marks the stenosis")
mt.check(fits[wide].mean() > 0.95, "the sphere fits where the vessel is wide")
mt.check(np.array_equal(fits > 0, corridor_radius > 0), "Fits is where the corridor radius is positive")

# The corridor surface (a smaller sphere that fits everywhere) inside the segmented lumen's
# sub-voxel wall: the lumen level, interpolated trilinearly, passes the edge at every corridor point.
corridor = simple.servermanager.Fetch(simple.VirtualFixtureTube(Input=resampled, SphereRadius=0.3))
edge = image.GetFieldData().GetArray("EdgeFraction").GetValue(0)
inside = mt.probe(image, mt.points(corridor), "LumenLevel") > edge
print(f"corridor: {inside.sum()} of {len(inside)} surface points inside the segmented lumen's wall")
mt.check(corridor.GetNumberOfPoints() > 1000 and inside.all(), "the corridor lies inside the lumen's wall")
np.savez(mt.shared_file("phantom-serial.npz"), label=mt.point_array(image, "Label"),
         surface_cells=simple.servermanager.Fetch(segmentation, idx=1).GetNumberOfCells(),
         centerline=mt.points(simple.servermanager.Fetch(extraction)))
mt.finish()
