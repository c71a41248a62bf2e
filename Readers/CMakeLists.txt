# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkMRNavFlowWaveformReader)
vtk_module_add_module(MRNav::Readers
  CLASSES ${classes})
vtk_module_link(MRNav::Readers PRIVATE MRNavCore)
