# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkMRNavCenterlineBranches
  vtkMRNavCenterlinePCHIP)
vtk_module_add_module(MRNav::Centerline
  CLASSES ${classes})
vtk_module_link(MRNav::Centerline PRIVATE MRNavCore)
vtk_module_include(MRNav::Centerline PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Support")
