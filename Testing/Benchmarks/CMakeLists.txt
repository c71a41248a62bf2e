# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks are programs, not tests: `cmake --build build --target benchmark` prints them.
add_executable(BenchmarkCenterlinePCHIP BenchmarkCenterlinePCHIP.cxx)
target_link_libraries(BenchmarkCenterlinePCHIP PRIVATE MRNav::Centerline MRNavCore)
add_executable(BenchmarkNavigation BenchmarkNavigation.cxx)
target_link_libraries(BenchmarkNavigation PRIVATE MRNavCore)
add_executable(BenchmarkControllers BenchmarkControllers.cxx)
target_link_libraries(BenchmarkControllers PRIVATE MRNavControllerSuite)
add_executable(BenchmarkOracle BenchmarkOracle.cxx)
target_link_libraries(BenchmarkOracle PRIVATE MRNavControllerSuite)
add_executable(BenchmarkVerdict BenchmarkVerdict.cxx)
target_link_libraries(BenchmarkVerdict PRIVATE MRNavControllerSuite)
add_executable(BenchmarkPredictor BenchmarkPredictor.cxx)
target_link_libraries(BenchmarkPredictor PRIVATE MRNavControllerSuite MRNavPredictor)
add_executable(BenchmarkDbDt BenchmarkDbDt.cxx)
target_link_libraries(BenchmarkDbDt PRIVATE MRNav::Safety MRNavCore)
add_executable(BenchmarkImaging BenchmarkImaging.cxx)
target_link_libraries(BenchmarkImaging PRIVATE MRNav::Imaging MRNavCore ${ITK_LIBRARIES})
target_include_directories(BenchmarkImaging PRIVATE ${ITK_INCLUDE_DIRS} ../Support)
add_executable(BenchmarkSpreadSegmentation BenchmarkSpreadSegmentation.cxx)
target_link_libraries(BenchmarkSpreadSegmentation PRIVATE MRNav::Imaging VTK::ParallelMPI ${ITK_LIBRARIES})
target_include_directories(BenchmarkSpreadSegmentation PRIVATE ${ITK_INCLUDE_DIRS} ../Support)
add_executable(BenchmarkVesselness BenchmarkVesselness.cxx)
target_link_libraries(BenchmarkVesselness PRIVATE MRNavImagingAlgorithms)
target_include_directories(BenchmarkVesselness PRIVATE ../Support)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_target(benchmark
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.py" "${CMAKE_BINARY_DIR}"
  DEPENDS BenchmarkCenterlinePCHIP BenchmarkNavigation BenchmarkControllers BenchmarkOracle BenchmarkVerdict BenchmarkPredictor BenchmarkDbDt
    BenchmarkImaging
    BenchmarkSpreadSegmentation BenchmarkVesselness
  USES_TERMINAL)
