# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkMRNavDbDtCalculator)
vtk_module_add_module(MRNav::Safety
  CLASSES ${classes})
vtk_module_link(MRNav::Safety PRIVATE MRNavCore)
vtk_module_include(MRNav::Safety PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Support")
