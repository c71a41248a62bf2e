#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Debian package as a user meets it: builds mrnav_<version>_<arch>.deb with CPack, installs it
# with apt-get (dependencies resolved by apt) into a clean minimal Debian 12 root, and there, in
# new login shells with nothing set by hand, runs mrnav-study on the bundled phantom, a plain
# pvpython script that uses the filters, and the ParaView GUI (the MRNav menu and the toolbar's
# study, played from Package.xml) — and the GUI once more without the start-up loading, which must fail.
# Usage: test_package.sh BUILD_DIR. Needs root (debootstrap, chroot, mounts); exit 125 (skipped)
# without it. The base root is made once and kept in $MRNAV_TEST_ROOT_CACHE.
set -euo pipefail
build=$(cd "${1:?usage: test_package.sh BUILD_DIR}" && pwd)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ "$(id -u)" -ne 0 ] || ! command -v debootstrap >/dev/null; then
  echo "skipped: the package test needs root and debootstrap (apt-get install debootstrap)"
  exit 125
fi

(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls -t "$build"/mrnav_*.deb | head -1)
echo "package: $(basename "$deb")"

base=${MRNAV_TEST_ROOT_CACHE:-/var/cache/mrnav/debian-12-root}
if [ ! -x "$base/bin/bash" ]; then
  echo "making a minimal Debian 12 root in $base (once)"
  rm -rf "$base.partial"
  mkdir -p "$(dirname "$base")"
  debootstrap --variant=minbase bookworm "$base.partial" http://deb.debian.org/debian >"$base.log" 2>&1
  mv "$base.partial" "$base"
fi
root=$(mktemp -d /tmp/mrnav-package-root.XXXX)
mounts=()
cleanup() {
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do umount -l "${mounts[i]}" 2>/dev/null || true; done
  for m in "${mounts[@]}"; do mountpoint -q "$m" && { echo "still mounted: $m; $root left" >&2; return; }; done
  rm -rf --one-file-system "$root"
}
trap cleanup EXIT
cp -a "$base/." "$root/"
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
# The machine's own Debian sources (its updates and security suites), so apt picks the versions
# this machine's cache already holds.
if ls /etc/apt/sources.list.d/*.sources >/dev/null 2>&1; then rm -f "$root/etc/apt/sources.list"; fi
cp -a /etc/apt/sources.list "$root/etc/apt/" 2>/dev/null || true
cp -a /etc/apt/sources.list.d/. "$root/etc/apt/sources.list.d/" 2>/dev/null || true
for m in proc sys dev; do mount --bind "/$m" "$root/$m"; mounts+=("$root/$m"); done
if [ -d /var/cache/apt/archives ]; then
  mount --bind /var/cache/apt/archives "$root/var/cache/apt/archives"
  mounts+=("$root/var/cache/apt/archives")
fi
mkdir -p "$root/srv/test"
cp "$deb" "$here/plain_pvpython.py" "$here/Package.xml" "$root/srv/test/"

# In the root: a login shell with an empty environment, as a new user session.
in_root() {
  chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -lc "$1"
}
echo "installing with apt-get"
in_root "apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends /srv/test/$(basename "$deb") >/srv/test/apt.log 2>&1" \
  || { tail -20 "$root/srv/test/apt.log"; exit 1; }

echo "the licence where Debian looks for it"
in_root "grep -q 'BSD 3-Clause License' /usr/share/doc/mrnav/copyright" \
  || { echo "FAIL: /usr/share/doc/mrnav/copyright is missing or not the BSD 3-Clause licence"; exit 1; }

echo "mrnav-study on the bundled phantom"
set +e
in_root "cd /srv/test && mrnav-study --output study > study.log 2>&1"
status=$?
set -e
tail -3 "$root/srv/test/study.log"
# 0: navigable and safe on a profile, 1: on none; either way a finished study with its verdict.
if [ $status -gt 1 ] || [ ! -f "$root/srv/test/study/study.json" ]; then
  echo "FAIL: mrnav-study exited $status without a study"
  exit 1
fi
grep -q '"verdict"' "$root/srv/test/study/study.json" || { echo "FAIL: study.json has no verdict"; exit 1; }

echo "a plain pvpython script"
in_root "cd /srv/test && pvpython plain_pvpython.py"

# The GUI under a private X server: the MRNav menu and toolbar, then the same without the start-up
# loading (PV_PLUGIN_CONFIG_FILE emptied), which must fail to find them. --dr: no settings, no
# welcome dialog.
gui='f=$(mktemp); Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp -noreset 3>"$f" >/dev/null 2>&1 & x=$!;'
gui+=' for i in $(seq 100); do [ -s "$f" ] && break; sleep 0.1; done;'
gui+=' DISPLAY=":$(cat "$f")" timeout 300 paraview --dr --test-script=/srv/test/Package.xml --exit > /srv/test/gui.log 2>&1;'
gui+=' s=$?; kill $x; exit $s'
echo "paraview: the MRNav menu and toolbar"
in_root "$gui" || { tail -20 "$root/srv/test/gui.log"; echo "FAIL: the GUI did not show MRNav"; exit 1; }
# The study button reports a failure in the log (and a dialog), not in the exit status.
if grep -E "Traceback|MRNav Study:" "$root/srv/test/gui.log"; then
  echo "FAIL: the MRNav toolbar's study did not build in the installed GUI"
  exit 1
fi
echo "paraview without the start-up loading (must fail)"
if in_root "PV_PLUGIN_CONFIG_FILE= ; $gui"; then
  echo "FAIL: the GUI check passed without MRNav loaded: it cannot fail"
  exit 1
fi
echo "package test passed"
