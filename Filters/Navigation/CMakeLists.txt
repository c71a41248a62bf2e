# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkMRNavBloodFlowWaveform
  vtkMRNavEnsembleStudy
  vtkMRNavNavigationPredictor
  vtkMRNavMRbotNavigationSimulator
  vtkMRNavNavigabilityMap
  vtkMRNavSphereModel
  vtkMRNavVirtualFixtureTube)
vtk_module_add_module(MRNav::Navigation
  CLASSES ${classes}
  PRIVATE_HEADERS mrnavNavigationInput.h)
vtk_module_link(MRNav::Navigation PRIVATE MRNavCore MRNavPredictor ${CMAKE_DL_LIBS})
# The bundled model of the Navigation Predictor, when the plugin runs from the build tree.
vtk_module_definitions(MRNav::Navigation PRIVATE
  MRNAV_PREDICTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}/Data/NavigationPredictor")
vtk_module_include(MRNav::Navigation PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Support")
