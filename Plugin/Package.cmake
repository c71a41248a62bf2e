# SPDX-License-Identifier: BSD-3-Clause
# The Debian package: `cpack -G DEB` in the build folder writes mrnav_<version>_<arch>.deb from the
# install's runtime component (the plugin, its modules and core, the mrnav package, mrnav-study,
# the samples, the documentation and the start-up loading; no headers, no static archives).
set(CPACK_PACKAGE_NAME "mrnav")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "MRNav")
set(CPACK_PACKAGE_CONTACT "MRNav developers <mrnav@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "MRI-guided magnetic micro-robot navigation planning for ParaView")
# The extended description in lines of Debian's 80 columns.
set(CPACK_PACKAGE_DESCRIPTION "A ParaView plugin (loaded at start-up) with filters from an MR angiogram to a
safety-checked navigation plan: vessel segmentation, centerline and PCHIP path,
virtual fixture corridor, MRbot navigation simulator, navigability map and
dB/dt against IEC 60601-2-33; the mrnav Python package for pvpython and
pvbatch, and the mrnav-study command.")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_STRIP_FILES ON) # as Debian ships its libraries: no symbol tables in the package
# Debian 12's runtime packages of what the plugin links (the C and C++ libraries, ParaView 5.11
# with its VTK and Qt 5, ITK 5.2, zlib, XGBoost for the Navigation Predictor) and of what the
# mrnav package imports; xvfb and xauth for pictures without a display.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libc6, libstdc++6, paraview (>= 5.11), paraview (<< 5.12), python3, python3-paraview, libinsighttoolkit5.2, libqt5widgets5, zlib1g, libxgboost0, python3-numpy, python3-matplotlib, xvfb, xauth")
# Debian's changelog of a native package, compressed as Debian's policy asks (gzip -9n: no name,
# no time stamp).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/changelog")
execute_process(COMMAND gzip -9nc "${CMAKE_CURRENT_LIST_DIR}/changelog"
  OUTPUT_FILE "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz" COMMAND_ERROR_IS_FATAL ANY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mrnav"
  COMPONENT runtime)
# The profile script is the administrator's to edit: a conffile.
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_LIST_DIR}/conffiles")
include(CPack)
