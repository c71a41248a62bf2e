# MRNav's numerical core: plain C++17 (Eigen allowed), no VTK, no ITK. One shared library, so
# that the five VTK modules that use it share one copy of its code and state in a process.
add_library(MRNavCore SHARED
  BloodFlow.cxx
  CenterlineResampler.cxx
  EnsembleStudy.cxx
  FlowWaveform.cxx
  GradientSafety.cxx
  NavigationControllers.cxx
  NavigationModel.cxx
  NavigationParts.cxx
  NavigationSimulator.cxx
  PiecewiseCubic.cxx
  SmoothingSpline.cxx
  CenterlineBranches.cxx
  SyntheticAngiogram.cxx
  SpherePhysics.cxx
  VirtualFixture.cxx)
target_include_directories(MRNavCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MRNavCore PUBLIC Eigen3::Eigen)
target_compile_options(MRNavCore PRIVATE -Wall -Wextra)
# Beside the plugin's modules, which find it through their $ORIGIN run path.
install(TARGETS MRNavCore LIBRARY DESTINATION "${MRNAV_PLUGINS_DIR}/MRNav" COMPONENT runtime)
