# SPDX-License-Identifier: BSD-3-Clause
vtk_add_test_cxx(MRNavSafetyCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestDbDtCalculator.cxx)
vtk_test_cxx_executable(MRNavSafetyCxxTests tests)
target_include_directories(MRNavSafetyCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
