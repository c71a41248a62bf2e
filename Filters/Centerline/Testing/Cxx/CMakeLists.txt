# SPDX-License-Identifier: BSD-3-Clause
vtk_add_test_cxx(MRNavCenterlineCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestCenterlinePCHIPArrays.cxx
  TestCenterlinePCHIPBadInput.cxx)
vtk_test_cxx_executable(MRNavCenterlineCxxTests tests)
target_include_directories(MRNavCenterlineCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
