# SPDX-License-Identifier: BSD-3-Clause
# MRNav's numerical core: plain C++17 (Eigen allowed), no VTK, no ITK. One shared library, so
# that the five VTK modules that use it share one copy of its code and state in a process.
# Its folders mirror the plugin's modules; the features feed the Navigation Predictor.
add_library(MRNavCore SHARED
  Centerline/CenterlineBranches.cxx
  Centerline/CenterlineResampler.cxx
  Centerline/PiecewiseCubic.cxx
  Centerline/SmoothingSpline.cxx
  Features/NavigationFeatures.cxx
  Imaging/SyntheticAngiogram.cxx
  Navigation/BloodFlow.cxx
  Navigation/EnsembleStudy.cxx
  Navigation/FlowWaveform.cxx
  Navigation/NavigationControllers.cxx
  Navigation/NavigationModel.cxx
  Navigation/NavigationParts.cxx
  Navigation/NavigationSimulator.cxx
  Navigation/PredictiveController.cxx
  Navigation/SpeedPlan.cxx
  Navigation/SpherePhysics.cxx
  Navigation/VirtualFixture.cxx
  Safety/GradientSafety.cxx)
# Headers are included by bare name from every folder.
target_include_directories(MRNavCore PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/Centerline"
  "${CMAKE_CURRENT_SOURCE_DIR}/Features"
  "${CMAKE_CURRENT_SOURCE_DIR}/Imaging"
  "${CMAKE_CURRENT_SOURCE_DIR}/Navigation"
  "${CMAKE_CURRENT_SOURCE_DIR}/Safety")
target_link_libraries(MRNavCore PUBLIC Eigen3::Eigen)
target_compile_options(MRNavCore PRIVATE -Wall -Wextra)
# Beside the plugin's modules, which find it through their $ORIGIN run path.
install(TARGETS MRNavCore LIBRARY DESTINATION "${MRNAV_PLUGINS_DIR}/MRNav" COMPONENT runtime)

# The Navigation Predictor: XGBoost's C API on the core's features, a library of its own so that
# the core needs no XGBoost.
# Not find_package(xgboost): Debian 12's config also imports the command-line tool /usr/bin/xgboost,
# which libxgboost-dev does not install, and fails without it.
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h REQUIRED)
find_library(XGBOOST_LIBRARY xgboost REQUIRED)
add_library(MRNavPredictor SHARED Features/NavigationPredictor.cxx)
target_include_directories(MRNavPredictor PRIVATE "${XGBOOST_INCLUDE_DIR}")
target_link_libraries(MRNavPredictor PUBLIC MRNavCore PRIVATE "${XGBOOST_LIBRARY}")
target_compile_options(MRNavPredictor PRIVATE -Wall -Wextra)
install(TARGETS MRNavPredictor LIBRARY DESTINATION "${MRNAV_PLUGINS_DIR}/MRNav" COMPONENT runtime)
