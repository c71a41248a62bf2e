#!/usr/bin/env bash
# The tests: installs what is missing, builds, and runs every test layer with CTest
# (labels unit, filters, fuzz, python, mpi, gui, validation). Extra arguments go to ctest.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
mrnav_install
mrnav_build
mrnav_start_display
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$MRNAV_BUILD"
ctest --output-on-failure --timeout 900 "$@"
