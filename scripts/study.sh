#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The main job: installs what is missing, builds, and runs the MRNav study on the bundled
# sample data (or the options given, see `--help`), writing to ./mrnav-output by default (never
# deleting a file MRNav did not write).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
mrnav_install
mrnav_build
mrnav_start_display
export PYTHONPATH="$MRNAV_SOURCE/pvpython${PYTHONPATH:+:$PYTHONPATH}"
plugin=$(find "$MRNAV_BUILD/lib" -path '*/plugins/MRNav/MRNav.so' -print -quit)
export PV_PLUGIN_PATH="$(dirname "$plugin")${PV_PLUGIN_PATH:+:$PV_PLUGIN_PATH}"
# With no arguments (the main job) it refreshes its own earlier output; --force replaces only a
# folder that holds nothing but an earlier MRNav study (mrnav/output.py).
[ $# -eq 0 ] && set -- --force
pvpython -m mrnav.study "$@"
