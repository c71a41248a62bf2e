# SPDX-License-Identifier: BSD-3-Clause
"""The Virtual Fixture Tube's sampled function with FunctionRadius Lumen reproduces VMTK's
vmtkcenterlinemodeller (default parameters: 64^3 over the bounds padded by twice the largest
radius) on the aorta centerline: test_vmtkcenterlinemodeller_test_default_params.vti, voxel
for voxel (both in RAS)."""
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import mrnav
import mrnav_testing as mt

centerline = mt.require_data("vmtk-aorta", "aorta-centerline.vtp")
dims, origin, spacing, theirs = mt.read_vti(
    mt.require_data("vmtk-aorta", "reference", "test_vmtkcenterlinemodeller_test_default_params.vti"))
mrnav.load_plugin()
from paraview import simple  # noqa: E402

tube = simple.VirtualFixtureTube(Input=simple.XMLPolyDataReader(FileName=[centerline]), SampleFunction=1,
                                 FunctionRadius="Lumen", RadiusArrayName="MaximumInscribedSphereRadius")
image = simple.servermanager.Fetch(tube, idx=2)
mt.check(image.GetDimensions() == dims, f"grid {image.GetDimensions()}")
mt.check(np.allclose(image.GetOrigin(), origin, atol=1e-4), "same origin")
mt.check(np.allclose(image.GetSpacing(), spacing, rtol=1e-6), "same spacing")
ours = vtk_to_numpy(image.GetPointData().GetArray("TubeFunction"))
error = np.max(np.abs(ours - theirs) / np.maximum(1.0, np.abs(theirs)))
print(f"{ours.size} voxels, largest relative difference {error:.2e}")
mt.check(error < 1e-6, "the tube function equals VMTK's to 1e-6 relative")
mt.check(np.array_equal(ours < 0, theirs < 0), "the same voxels inside")

# The corridor lies inside the lumen: its function is never below the lumen's.
corridor = simple.servermanager.Fetch(simple.VirtualFixtureTube(
    Input=simple.XMLPolyDataReader(FileName=[centerline]), SampleFunction=1,
    RadiusArrayName="MaximumInscribedSphereRadius"), idx=2)
inside = vtk_to_numpy(corridor.GetPointData().GetArray("TubeFunction")) < 0
mt.check(corridor.GetDimensions() == dims, "the corridor is sampled on the same grid")
mt.check(inside.sum() > 1000 and not (inside & ~(theirs < 0)).any(),
         f"all {inside.sum()} corridor voxels are lumen voxels ({(theirs < 0).sum()} in the lumen)")
mt.finish()
