# SPDX-License-Identifier: BSD-3-Clause
# unit: the VTK-free core on its own (GoogleTest).
find_package(GTest REQUIRED)

# The controller benchmark suite's generator, shared by its test and its benchmark.
add_library(MRNavControllerSuite STATIC ../Support/ControllerSuite.cxx)
target_include_directories(MRNavControllerSuite PUBLIC ../Support)
target_link_libraries(MRNavControllerSuite PUBLIC MRNavCore)
add_executable(MRNavCoreTests
  TestCenterlineBranches.cxx
  TestCenterlineResampler.cxx
  TestEnsembleUncertainty.cxx
  TestFlowWaveform.cxx
  TestGradientSafety.cxx
  TestNavigationControl.cxx
  TestNavigationFeatures.cxx
  TestNavigationParts.cxx
  TestNavigationPhysics.cxx
  TestPiecewiseCubic.cxx
  TestSmoothingSpline.cxx
  TestSyntheticAngiogram.cxx
  TestVirtualFixture.cxx)
target_link_libraries(MRNavCoreTests PRIVATE MRNavCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(MRNavCoreTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(MRNavControllerSuiteTests TestControllerSuite.cxx)
target_link_libraries(MRNavControllerSuiteTests PRIVATE MRNavControllerSuite GTest::gtest GTest::gtest_main)
gtest_discover_tests(MRNavControllerSuiteTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The imaging algorithms (ITK, no VTK) on small synthetic images.
find_package(Threads REQUIRED)
add_executable(MRNavImagingAlgorithmsTests TestImagingAlgorithms.cxx TestLumenWall.cxx TestSpreadSegmentation.cxx
  TestVesselness.cxx)
target_link_libraries(MRNavImagingAlgorithmsTests PRIVATE MRNavImagingAlgorithms MRNavCore Threads::Threads GTest::gtest
  GTest::gtest_main)
target_include_directories(MRNavImagingAlgorithmsTests PRIVATE ../Support)
gtest_discover_tests(MRNavImagingAlgorithmsTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The image header checks (plain C++ and zlib) on headers built in memory.
add_executable(MRNavImageHeadersTests TestImageHeaders.cxx)
target_link_libraries(MRNavImageHeadersTests PRIVATE MRNavImageHeaders GTest::gtest GTest::gtest_main)
gtest_discover_tests(MRNavImageHeadersTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
