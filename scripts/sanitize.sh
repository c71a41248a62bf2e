#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# The numerical core, the imaging algorithms and the image header checks under AddressSanitizer and UndefinedBehaviorSanitizer:
# builds their unit tests in build-sanitize/ (MRNAV_SANITIZE=ON) and runs them. The VTK/ParaView
# layers are not built here: ParaView's own libraries are not instrumented, and its Python and
# plugin loading under ASan need a preloaded runtime that Debian's ParaView does not expect.
source "$(dirname "$0")/common.sh"
mrnav_install
MRNAV_SANITIZE_BUILD=${MRNAV_SANITIZE_BUILD:-$MRNAV_SOURCE/build-sanitize}
if [ ! -f "$MRNAV_SANITIZE_BUILD/build.ninja" ]; then
  cmake -S "$MRNAV_SOURCE" -B "$MRNAV_SANITIZE_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRNAV_SANITIZE=ON \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
fi
cmake --build "$MRNAV_SANITIZE_BUILD" --target MRNavCoreTests MRNavControllerSuiteTests MRNavImagingAlgorithmsTests MRNavImageHeadersTests \
  -- -j "$(nproc)"
# Any report fails the run, except those Testing/ubsan-suppressions.txt names (other projects' code).
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$MRNAV_SOURCE/Testing/ubsan-suppressions.txt"
status=0
for test in MRNavCoreTests MRNavControllerSuiteTests MRNavImagingAlgorithmsTests MRNavImageHeadersTests; do
  echo "== $test under ASan + UBSan"
  "$MRNAV_SANITIZE_BUILD/bin/$test" --gtest_brief=1 || status=1
done
exit $status
