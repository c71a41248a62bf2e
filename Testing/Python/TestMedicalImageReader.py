# SPDX-License-Identifier: BSD-3-Clause
"""The Medical Image Reader (ITK) in pvpython: aorta.mha in LPS and RAS with its direction
matrix, the Lausanne TOF-MRA label (NIfTI, .nii.gz), voxels equal to ParaView's own MetaImage
reader; and damaged files — missing, truncated, an absurd header, an unknown type, a folder
without DICOM — each give one error naming the file, an empty image and no crash."""
import os
import shutil
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkMetaImageReader

import mrnav
import mrnav_testing as mt

aorta = mt.require_data("vmtk-aorta", "aorta.mha")
tof = mt.require_data("lausanne-tof-mra", "sub-000_segmentation.nii.gz")
mrnav.load_plugin()
from paraview import simple  # noqa: E402


def direction(image):
    m = image.GetDirectionMatrix()
    return np.array([[m.GetElement(r, c) for c in range(3)] for r in range(3)])


image = simple.servermanager.Fetch(simple.MedicalImageReader(FileName=aorta))
mt.check(image.GetDimensions() == (157, 393, 34), f"aorta dimensions {image.GetDimensions()}")
mt.check(np.allclose(image.GetSpacing(), (0.878906, 0.878906, 1.50009), atol=1e-5), "aorta spacing")
mt.check(np.allclose(image.GetOrigin(), (-156.445, -24.6094, 0.0), atol=1e-3), "aorta origin (LPS)")
mt.check(np.allclose(direction(image), np.diag([-1, -1, 1])), "aorta direction (TransformMatrix)")
reference = vtkMetaImageReader()
reference.SetFileName(aorta)
reference.Update()
mt.check(np.array_equal(vtk_to_numpy(image.GetPointData().GetScalars()).astype(float),
                        vtk_to_numpy(reference.GetOutput().GetPointData().GetScalars()).astype(float)),
         "voxels equal ParaView's MetaImage reader's")
ras = simple.servermanager.Fetch(simple.MedicalImageReader(FileName=aorta, OutputRAS=1))
mt.check(np.allclose(ras.GetOrigin(), (156.445, 24.6094, 0.0), atol=1e-3) and np.allclose(direction(ras), np.eye(3)),
         "RAS: x and y negated")

label = simple.servermanager.Fetch(simple.MedicalImageReader(FileName=tof))
mt.check(label.GetDimensions() == (350, 448, 160), f"TOF-MRA label dimensions {label.GetDimensions()}")
mt.check(np.allclose(label.GetSpacing(), (0.469, 0.469, 0.7), atol=2e-3), f"TOF-MRA spacing {label.GetSpacing()}")
values = vtk_to_numpy(label.GetPointData().GetScalars())
mt.check(set(np.unique(values)) <= {0.0, 1.0} and values.sum() > 1000, "a binary vessel label")

# Damaged files, each in its own pvpython so that a crash would show as one.
work = tempfile.mkdtemp(prefix="mrnav-reader-")
truncated = os.path.join(work, "truncated.mha")
with open(aorta, "rb") as source, open(truncated, "wb") as target:
    target.write(source.read()[: os.path.getsize(aorta) // 3])
absurd = os.path.join(work, "absurd.mhd")
with open(absurd, "w") as stream:
    stream.write("ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_FLOAT\n"
                 "ElementDataFile = absurd.raw\n")
unknown = os.path.join(work, "unknown.nrrd")
with open(unknown, "w") as stream:
    stream.write("this is not an image\n")
bad_size = os.path.join(work, "bad-size.mha")
with open(bad_size, "wb") as stream:
    stream.write(b"ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nCompressedData = True\n"
                 b"CompressedDataSize = 99999999999999999999999\nElementDataFile = LOCAL\n" + bytes(64))
four_d = os.path.join(work, "four-d.mhd")
with open(four_d, "w") as stream:
    stream.write("ObjectType = Image\nNDims = 4\nDimSize = 4 4 4 3\nElementType = MET_UCHAR\n"
                 "ElementDataFile = four-d.raw\n")
with open(os.path.join(work, "four-d.raw"), "wb") as stream:
    stream.write(bytes(4 * 4 * 4 * 3))
empty_folder = os.path.join(work, "no-dicom")
os.makedirs(empty_folder)
script = ("import sys; sys.path[:0] = {path!r}; import mrnav; mrnav.load_plugin(); from paraview import simple; "
          "r = simple.MedicalImageReader(FileName={name!r}); r.UpdatePipeline(); "
          "print('POINTS', r.GetDataInformation().GetNumberOfPoints())")
for name, fragment in ((os.path.join(work, "missing.nii"), "does not exist"), (truncated, "is truncated"),
                       (absurd, "not a plausible image"), (unknown, "it is not a NRRD file"),
                       (empty_folder, "holds no DICOM series"), (bad_size, "is not a byte count"),
                       (four_d, "has 4 dimensions")):
    run = mt.pvpython("-c", script.format(path=sys.path[:3], name=name), timeout=120)
    errors = run.stderr.count("MedicalImageReader:")
    mt.check(run.returncode == 0 and "POINTS 0" in run.stdout and errors == 1 and fragment in run.stderr,
             f"{os.path.basename(name)}: one error with '{fragment}', empty, no crash "
             f"(exit {run.returncode}, {errors} error(s)): {run.stderr[-600:]}")
shutil.rmtree(work, ignore_errors=True)
mt.finish()
