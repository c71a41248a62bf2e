# SPDX-License-Identifier: BSD-3-Clause
vtk_add_test_cxx(MRNavReadersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestFlowWaveformReader.cxx)
vtk_test_cxx_executable(MRNavReadersCxxTests tests)
target_include_directories(MRNavReadersCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
