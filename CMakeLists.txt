# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
# The version is written once, in the Python package (pvpython/mrnav/version.py).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pvpython/mrnav/version.py" mrnav_version_line REGEX "^VERSION = ")
string(REGEX REPLACE "^VERSION = \"([0-9.]+)\".*" "\\1" mrnav_version "${mrnav_version_line}")
# C is needed too: ITK's HDF5 probe compiles C.
project(MRNav VERSION ${mrnav_version} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Installed where Debian's ParaView keeps its own plugins (/usr/lib/<multiarch>/paraview-5.11/plugins),
# so that ParaView finds MRNav by name; the Debian package is built from this install (README: Install).
if (CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX "/usr" CACHE PATH "Install prefix (Debian's, as the package)" FORCE)
endif ()
include(GNUInstallDirs)
# ParaView plugins are shared modules; their VTK modules shared libraries beside them.
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Debian's ParaView: MPI first (its VTK references MPI::MPI_C), then explicit components
# (a bare find_package(ParaView) fails on missing OGG/THEORA files). Never find VTK on its
# own: ParaView ships its own VTK and the system libvtk9 must not be linked.
find_package(MPI REQUIRED COMPONENTS C)
# The client modules (pqCore, RemotingViews) link VTK modules whose third-party targets ParaView's
# package does not create itself: find them first (VTK's FindNetCDF is in its package folder).
find_path(MRNAV_PARAVIEW_VTK_CMAKE_DIR FindNetCDF.cmake REQUIRED
  PATH_SUFFIXES "lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk")
list(APPEND CMAKE_MODULE_PATH "${MRNAV_PARAVIEW_VTK_CMAKE_DIR}")
find_package(LibXml2 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(NetCDF REQUIRED)
find_package(Boost REQUIRED)
find_package(Freetype REQUIRED)
find_package(ParaView REQUIRED COMPONENTS
  RemotingCore RemotingServerManager RemotingClientServerStream RemotingViews pqCore pqComponents
  pqApplicationComponents pqPython)
# The GUI's MRNav toolbar is Qt 5, as Debian's ParaView client.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# ITK 5.2 (Debian), for the image filters; there is no ITKVtkGlue, so MRNav bridges images itself.
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKImageFeature ITKThresholding ITKConnectedComponents ITKLabelMap ITKImageStatistics
  ITKIOImageBase ITKIOMeta ITKIONIFTI ITKIONRRD ITKIOGDCM ITKFastMarching ITKDistanceMap ITKSmoothing)

# AddressSanitizer + UndefinedBehaviorSanitizer on MRNav's own code (docs/developing.md: Sanitizers).
option(MRNAV_SANITIZE "Build MRNav with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if (MRNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

option(MRNAV_BUILD_TESTING "Build MRNav's tests" ON)
if (MRNAV_BUILD_TESTING)
  include(CTest)
  enable_testing()
endif ()

# Where the plugin, its modules and its MRNav.plugins.xml go, in the build tree and installed.
set(mrnav_plugins_subdir "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
set(MRNAV_PLUGINS_DIR "${CMAKE_INSTALL_LIBDIR}/${mrnav_plugins_subdir}")

# The VTK-free numerical core, the imaging algorithms (ITK, no VTK) and the image header checks
# (neither).
add_subdirectory(Filters/Core)
add_subdirectory(Filters/Imaging/Algorithms)
add_subdirectory(Filters/Imaging/Headers)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${mrnav_plugins_subdir}"
  PLUGINS ${plugins}
  AUTOLOAD ${plugins}
  # MRNav.plugins.xml: the list PV_PLUGIN_CONFIG_FILE names for loading MRNav at start-up.
  PLUGINS_FILE_NAME "MRNav.plugins.xml"
  PLUGINS_COMPONENT runtime
  TARGET_COMPONENT runtime # the component of MRNav.plugins.xml
  INSTALL_HEADERS OFF)

# The mrnav Python package, the mrnav-study command, the sample data and the documentation.
add_subdirectory(pvpython)

if (MRNAV_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

include(Plugin/Package.cmake)
