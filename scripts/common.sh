# SPDX-License-Identifier: BSD-3-Clause
# Shared by MRNav's scripts: install what a fresh Debian 12 lacks, then configure and build.
# Idempotent and quick when nothing changed. Source it; it sets MRNAV_SOURCE and MRNAV_BUILD.
set -euo pipefail
MRNAV_SOURCE=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
MRNAV_BUILD=${MRNAV_BUILD:-$MRNAV_SOURCE/build}

# Debian 12 packages: ParaView 5.11 with its VTK, ITK 5.2, Eigen, MPI, the Qt parts ParaView's CMake
# package asks for (and the -dev files its VTK config looks for, the GUI toolbar's too), Xvfb for rendering and GUI tests, XGBoost for the Navigation Predictor, and the tools the tests use
# (git lists the tracked sources for the checks that read the source tree).
MRNAV_PACKAGES=(
  paraview paraview-dev python3-paraview libinsighttoolkit5-dev libeigen3-dev libopenmpi-dev openmpi-bin
  qtbase5-dev libqt5svg5-dev qttools5-dev qttools5-dev-tools libqt5x11extras5-dev qtxmlpatterns5-dev-tools
  libqt5opengl5-dev libglew-dev libxml2-dev libhdf5-dev libnetcdf-dev libboost-dev libfreetype-dev
  libutfcpp-dev libdouble-conversion-dev libexpat1-dev liblzma-dev zlib1g-dev libpython3-dev
  xvfb xauth ninja-build cmake g++ make libgtest-dev clang-format git
  python3-scipy python3-numpy python3-matplotlib ccache clang libclang-rt-14-dev debootstrap
  libxgboost-dev python3-xgboost
)

mrnav_install() {
  local missing=()
  for package in "${MRNAV_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

mrnav_build() {
  if [ ! -f "$MRNAV_BUILD/build.ninja" ]; then
    cmake -S "$MRNAV_SOURCE" -B "$MRNAV_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
  fi
  cmake --build "$MRNAV_BUILD" -- -j "$(nproc)"
}

# Starts a private X server (Xvfb) for rendering and the GUI tests, stopped on exit. -noreset:
# an X server resets when its last client disconnects, and a client that connects during the
# reset fails (VTK then aborts): ParaView opens and closes a probe window before its real one.
mrnav_start_display() {
  local file
  file=$(mktemp)
  Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp -noreset 3>"$file" >/dev/null 2>&1 &
  MRNAV_XVFB_PID=$!
  trap 'kill "$MRNAV_XVFB_PID" 2>/dev/null || true' EXIT
  for _ in $(seq 50); do [ -s "$file" ] && break; sleep 0.1; done
  if [ ! -s "$file" ]; then
    echo "Xvfb did not start (is the xvfb package installed?); the pictures and GUI tests need it." >&2
    exit 1
  fi
  export DISPLAY=":$(cat "$file")"
  rm -f "$file"
}
