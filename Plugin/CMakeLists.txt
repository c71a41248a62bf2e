# One plugin, MRNav.so, loading every MRNav VTK module with one proxy XML per filter.
set(mrnav_module_files
  "${PROJECT_SOURCE_DIR}/Filters/Centerline/vtk.module"
  "${PROJECT_SOURCE_DIR}/Filters/Imaging/vtk.module"
  "${PROJECT_SOURCE_DIR}/Filters/Navigation/vtk.module"
  "${PROJECT_SOURCE_DIR}/Filters/Safety/vtk.module"
  "${PROJECT_SOURCE_DIR}/Readers/vtk.module")
set(mrnav_proxies
  "${PROJECT_SOURCE_DIR}/Proxies/CenterlinePCHIP.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/SphereModel.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/NavigationModel.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/MRbotNavigationSimulator.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/EnsembleStudy.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/NavigabilityMap.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/BloodFlowWaveform.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/DbDtCalculator.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/VirtualFixtureTube.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/VesselSegmentation.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/MedicalImageReader.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/CenterlineExtraction.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/FlowWaveformReader.xml")

paraview_add_plugin(MRNav
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES MRNav::Centerline MRNav::Imaging MRNav::Navigation MRNav::Readers MRNav::Safety
  MODULE_FILES ${mrnav_module_files}
  SERVER_MANAGER_XML ${mrnav_proxies})
