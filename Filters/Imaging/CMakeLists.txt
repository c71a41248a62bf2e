# SPDX-License-Identifier: BSD-3-Clause
# ITK-based image filters: ITK stays inside this module (bridged in mrnavITKBridge.h).
set(classes
  vtkMRNavCenterlineExtraction
  vtkMRNavMedicalImageReader
  vtkMRNavSyntheticAngiogram
  vtkMRNavVesselSegmentation)
vtk_module_add_module(MRNav::Imaging
  CLASSES ${classes}
  PRIVATE_HEADERS mrnavITKBridge.h mrnavProcesses.h)
find_package(ZLIB REQUIRED) # the NIfTI header check reads .nii.gz headers itself
vtk_module_link(MRNav::Imaging PRIVATE ${ITK_LIBRARIES} MRNavCore MRNavImagingAlgorithms MRNavImageHeaders ZLIB::ZLIB)
vtk_module_include(MRNav::Imaging PRIVATE ${ITK_INCLUDE_DIRS} "${PROJECT_SOURCE_DIR}/Filters/Support")
