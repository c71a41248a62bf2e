# SPDX-License-Identifier: BSD-3-Clause
"""Vessel Segmentation on VMTK's aorta (aorta.mha, read by ParaView's MetaImage reader): with
vmtkimagevesselenhancement's defaults (sigma 1 mm, one step, alpha = beta = 0.5, gamma 5,
unscaled, bright) the vesselness equals VMTK's reference to 1e-5; with the filter's own defaults
the label covers at least 95 % of the vessel segment VMTK's level sets found
(aorta-final-levelset.mha, negative inside), without swelling past it: within that segment's
slab (the level set stops at two cuts across the aorta) the label's voxels outside the level set
are under 20 % of its volume (a one-voxel shell around this segment is 38 %, so the bound
says the growth stops at the wall). Without GrowToEdge the label is the vesselness core, which
falls short of 95 % (85 % measured)."""
import numpy as np
from scipy import ndimage
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkMetaImageReader

import mrnav
import mrnav_testing as mt


def read(path):
    reader = vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(float)


image_file = mt.require_data("vmtk-aorta", "aorta.mha")
vesselness_reference = read(mt.require_data(
    "vmtk-aorta", "reference", "test_vmtkimagevesselenhancement_test_enhancement_methods_with_default_params_0.mha"))
level_set = read(mt.require_data("vmtk-aorta", "reference", "aorta-final-levelset.mha"))
mrnav.load_plugin()
from paraview import simple  # noqa: E402

image = simple.MetaFileSeriesReader(FileNames=[image_file])
vmtk = simple.servermanager.Fetch(simple.VesselSegmentation(Input=image, AutomaticScales=0, SigmaMinimum=1, SigmaMaximum=1,
                                                            NumberOfSigmaSteps=1, ScaleVesselness=0))
ours = vtk_to_numpy(vmtk.GetPointData().GetArray("Vesselness")).astype(float)
difference = np.abs(ours - vesselness_reference).max()
print(f"vesselness: largest difference from VMTK {difference:.2e} (VMTK's own tolerance 0.1)")
mt.check(ours.shape == vesselness_reference.shape and difference <= 1e-5, "VMTK's vesselness to 1e-5")

inside = level_set < 0
shape = image.GetDataInformation().GetExtent()[1::2]
segment = inside.reshape(shape[2] + 1, shape[1] + 1, shape[0] + 1)  # z, y, x
cuts = np.flatnonzero(segment.any(axis=(0, 2)))  # the y-range the level set spans
slab = np.zeros_like(segment)
slab[:, cuts[0] + 2:cuts[-1] - 1, :] = True
near = (ndimage.binary_dilation(segment, iterations=6) & slab).ravel()
coverage = {}
for grow in (0, 1):
    segmentation = simple.VesselSegmentation(Input=image, GrowToEdge=grow)
    label = vtk_to_numpy(simple.servermanager.Fetch(segmentation).GetPointData().GetArray("Label")) > 0
    covered = label[inside].mean()
    extra = (label & near & ~inside).sum() / (inside & near).sum()
    coverage[grow] = covered
    print(f"GrowToEdge {grow}: covers {covered:.1%} of VMTK's level-set segment ({inside.sum()} voxels); "
          f"{extra:.1%} more outside it within its slab")
mt.check(covered >= 0.95, "the default label covers at least 95 % of VMTK's segment (the issue's aim)")
mt.check(extra < 0.2, "and swells less than 20 % past it")
mt.check(coverage[0] < 0.95 <= coverage[1], "the vesselness core alone falls short of 95 %: the growth is what reaches it")
surface = simple.servermanager.Fetch(segmentation, idx=1)
mt.check(surface.GetNumberOfPoints() > 1000, "a lumen surface")
mt.finish()
