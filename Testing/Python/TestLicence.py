# SPDX-License-Identifier: BSD-3-Clause
"""MRNav is released under the BSD 3-Clause licence: LICENSE at the top holds it, and every source
file git tracks (C++, Python, CMake, shell, XML, and the scripts without a suffix) names it in an
SPDX line within its first three lines (after a shebang or an XML declaration). Plain Python,
run from the source tree; only what git tracks is read."""
import re
import subprocess
import sys

TAG = "SPDX-License-Identifier: BSD-3-Clause"
SOURCES = re.compile(r"\.(cxx|h|py|cmake|xml|sh)$|CMakeLists\.txt$|\.py\.in$|\.sh\.in$|^\.ci/run$|^pvpython/mrnav-study$")

try:
    tracked = subprocess.run(["git", "ls-files"], capture_output=True, text=True, check=True).stdout.split()
except (OSError, subprocess.CalledProcessError) as error:
    sys.exit(f"FAILED: the licence check reads what git tracks, and git ls-files failed ({error}); run it in a checkout")
failures = []
with open("LICENSE") as stream:
    if not stream.read().startswith("BSD 3-Clause License"):
        failures.append("LICENSE does not hold the BSD 3-Clause licence")
checked = 0
for name in tracked:
    if not SOURCES.search(name):
        continue
    checked += 1
    with open(name, errors="replace") as stream:
        head = [stream.readline() for _ in range(3)]
    if not any(TAG in line for line in head):
        failures.append(f"{name}: no '{TAG}' in its first three lines")
print(f"{checked} source files checked")
for failure in failures:
    print("FAILED:", failure)
sys.exit(1 if failures or checked < 200 else 0)
