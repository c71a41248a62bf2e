# SPDX-License-Identifier: BSD-3-Clause
vtk_add_test_cxx(MRNavNavigationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestNavigationFilters.cxx)
vtk_test_cxx_executable(MRNavNavigationCxxTests tests)
target_include_directories(MRNavNavigationCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
