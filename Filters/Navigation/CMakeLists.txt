set(classes
  vtkMRNavBloodFlowWaveform
  vtkMRNavEnsembleStudy
  vtkMRNavNavigationSimulator
  vtkMRNavNavigabilityMap
  vtkMRNavSphereModel
  vtkMRNavVirtualFixtureTube)
vtk_module_add_module(MRNav::Navigation
  CLASSES ${classes}
  PRIVATE_HEADERS mrnavNavigationInput.h)
vtk_module_link(MRNav::Navigation PRIVATE MRNavCore)
vtk_module_include(MRNav::Navigation PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Support")
