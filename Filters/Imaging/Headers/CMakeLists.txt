# SPDX-License-Identifier: BSD-3-Clause
# The Medical Image Reader's header checks: plain C++ and zlib (no VTK, no ITK), so that the
# fuzz targets (Testing/Fuzz) run exactly what the reader runs.
find_package(ZLIB REQUIRED)
add_library(MRNavImageHeaders STATIC ImageHeaders.cxx)
target_include_directories(MRNavImageHeaders PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MRNavImageHeaders PUBLIC ZLIB::ZLIB)
set_target_properties(MRNavImageHeaders PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(MRNavImageHeaders PRIVATE -Wall -Wextra)
