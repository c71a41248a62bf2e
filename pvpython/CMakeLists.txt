# SPDX-License-Identifier: BSD-3-Clause
# What the Debian package installs besides the plugin: the mrnav package where Debian's pvpython
# imports it, the mrnav-study command, the sample data, the documentation, and the start-up
# loading of the plugin (README: Install).
set(MRNAV_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING
  "Where the mrnav Python package is installed (Debian's pvpython imports from lib/python3/dist-packages)")
set(MRNAV_SAMPLES_DESTINATION "${CMAKE_INSTALL_DATADIR}/mrnav")
install(DIRECTORY mrnav DESTINATION "${MRNAV_PYTHON_DESTINATION}" COMPONENT runtime
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
# Where the package put the plugin and the samples, for the installed mrnav (a checkout has none).
set(MRNAV_PLUGIN_FILE "${CMAKE_INSTALL_PREFIX}/${MRNAV_PLUGINS_DIR}/MRNav/MRNav.so")
set(MRNAV_SAMPLES_DIR "${CMAKE_INSTALL_PREFIX}/${MRNAV_SAMPLES_DESTINATION}")
configure_file(installed.py.in "${CMAKE_CURRENT_BINARY_DIR}/installed.py" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/installed.py" DESTINATION "${MRNAV_PYTHON_DESTINATION}/mrnav"
  COMPONENT runtime)
install(PROGRAMS mrnav-study DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

install(FILES
  "${PROJECT_SOURCE_DIR}/Data/phantom-mra.mha" "${PROJECT_SOURCE_DIR}/Data/phantom-study.json"
  "${PROJECT_SOURCE_DIR}/Data/phantom-centerline.vtp" "${PROJECT_SOURCE_DIR}/Data/seed-path.vtp"
  DESTINATION "${MRNAV_SAMPLES_DESTINATION}" COMPONENT runtime)
install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mrnav" COMPONENT runtime)
# The licence where Debian looks for a package's (/usr/share/doc/PACKAGE/copyright).
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mrnav" RENAME copyright
  COMPONENT runtime)
# The guide's docs beside it, so that the README's links hold in the installed copy too.
file(GLOB mrnav_docs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")
install(FILES ${mrnav_docs} DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mrnav/docs" COMPONENT runtime)

# Start-up loading: MRNav.plugins.xml (written by paraview_plugin_build) named by
# PV_PLUGIN_CONFIG_FILE, for login shells, for systemd user sessions (desktop launchers) and in
# MRNav's own desktop entry; ParaView's own plugin list belongs to its package and is left alone.
set(MRNAV_PLUGINS_FILE "${CMAKE_INSTALL_PREFIX}/${MRNAV_PLUGINS_DIR}/MRNav.plugins.xml")
configure_file("${PROJECT_SOURCE_DIR}/Plugin/profile.sh.in" "${CMAKE_CURRENT_BINARY_DIR}/mrnav.sh" @ONLY)
configure_file("${PROJECT_SOURCE_DIR}/Plugin/environment.conf.in" "${CMAKE_CURRENT_BINARY_DIR}/90-mrnav.conf" @ONLY)
configure_file("${PROJECT_SOURCE_DIR}/Plugin/mrnav.desktop.in" "${CMAKE_CURRENT_BINARY_DIR}/mrnav.desktop" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mrnav.sh" DESTINATION "/etc/profile.d" COMPONENT runtime)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/90-mrnav.conf" DESTINATION "lib/environment.d" COMPONENT runtime)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mrnav.desktop" DESTINATION "${CMAKE_INSTALL_DATADIR}/applications"
  COMPONENT runtime)
