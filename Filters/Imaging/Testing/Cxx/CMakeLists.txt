# SPDX-License-Identifier: BSD-3-Clause
vtk_add_test_cxx(MRNavImagingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestCenterlineExtraction.cxx
  TestVesselSegmentation.cxx)
vtk_test_cxx_executable(MRNavImagingCxxTests tests)
target_include_directories(MRNavImagingCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
