# SPDX-License-Identifier: BSD-3-Clause
# One plugin, MRNav.so, loading every MRNav VTK module with one proxy XML per filter.
set(mrnav_module_files
  "${PROJECT_SOURCE_DIR}/Filters/Centerline/vtk.module"
  "${PROJECT_SOURCE_DIR}/Filters/Imaging/vtk.module"
  "${PROJECT_SOURCE_DIR}/Filters/Navigation/vtk.module"
  "${PROJECT_SOURCE_DIR}/Filters/Safety/vtk.module"
  "${PROJECT_SOURCE_DIR}/Readers/vtk.module")
set(mrnav_proxies
  "${PROJECT_SOURCE_DIR}/Proxies/CenterlinePCHIP.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/CenterlinePCHIPResample.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/CenterlineBranches.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/SphereModel.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/NavigationProperties.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/MRbotNavigationSimulator.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/EnsembleStudy.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/NavigationPredictor.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/NavigabilityMap.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/BloodFlowWaveform.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/DbDtCalculator.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/VirtualFixtureTube.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/VesselSegmentation.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/MedicalImageReader.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/SyntheticAngiogram.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/CenterlineExtraction.xml"
  "${PROJECT_SOURCE_DIR}/Proxies/FlowWaveformReader.xml")

# The GUI part: the MRNav toolbar (built into the same plugin; pvpython and pvbatch skip it).
paraview_plugin_add_toolbar(
  CLASS_NAME pqMRNavStudyToolbar
  INTERFACES mrnav_toolbar_interfaces
  SOURCES mrnav_toolbar_sources)

paraview_add_plugin(MRNav
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES MRNav::Centerline MRNav::Imaging MRNav::Navigation MRNav::Readers MRNav::Safety
  MODULE_FILES ${mrnav_module_files}
  SERVER_MANAGER_XML ${mrnav_proxies}
  UI_INTERFACES ${mrnav_toolbar_interfaces}
  SOURCES pqMRNavStudyToolbar.cxx pqMRNavStudyToolbar.h ${mrnav_toolbar_sources})
set_target_properties(MRNav PROPERTIES AUTOMOC ON)
# The toolbar's button runs mrnav.pipeline in ParaView's embedded Python.
target_link_libraries(MRNav PRIVATE ParaView::pqApplicationComponents ParaView::pqComponents ParaView::pqCore
  ParaView::pqPython VTK::PythonInterpreter Qt5::Widgets)
# The Navigation Predictor's bundled model, beside the plugin, where the filter looks first.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/Data/NavigationPredictor" DESTINATION "${MRNAV_PLUGINS_DIR}/MRNav"
  COMPONENT runtime)
