# SPDX-License-Identifier: BSD-3-Clause
# MRNav's imaging algorithms (ITK, so outside the VTK- and ITK-free numerical core): algorithms on itk::Image with plain option structs, no VTK (the VTK
# filters of MRNav::Imaging bridge images, handle pieces and report errors around it).
add_library(MRNavImagingAlgorithms STATIC CenterlinePaths.cxx Distribution.cxx LumenSegmentation.cxx LumenWall.cxx VesselScales.cxx Vesselness.cxx)
target_include_directories(MRNavImagingAlgorithms PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" ${ITK_INCLUDE_DIRS})
target_link_libraries(MRNavImagingAlgorithms PUBLIC ${ITK_LIBRARIES})
set_target_properties(MRNavImagingAlgorithms PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(MRNavImagingAlgorithms PRIVATE -Wall -Wextra)
