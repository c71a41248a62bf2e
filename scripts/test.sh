#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The tests: installs what is missing, builds, and runs every test layer with CTest
# (labels unit, filters, fuzz, python, mpi, gui, validation). Extra arguments go to ctest.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
mrnav_install
mrnav_build
mrnav_start_display
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$MRNAV_BUILD"
# A skipped test leaves ctest green: the last line says how many were skipped and why (from the
# "SKIPPED: why: detail" line each prints, in either case, else ctest's reason); the exit status
# stays ctest's.
junit="$MRNAV_BUILD/Testing/Temporary/mrnav-junit.xml"
rm -f "$junit"
status=0
ctest --output-on-failure --timeout 900 --output-junit "$junit" "$@" || status=$?
python3 - "$junit" <<'SUMMARY' || echo "Skipped tests: unknown ($junit is unreadable)"
import collections
import sys
import xml.etree.ElementTree as ElementTree

reasons = collections.Counter()
for case in ElementTree.parse(sys.argv[1]).iter("testcase"):
    if case.get("status") not in ("notrun", "disabled"):
        continue
    said = [line[len("SKIPPED: "):] for line in (case.findtext("system-out") or "").splitlines()
            if line.upper().startswith("SKIPPED: ")]
    ctest_reason = case.find("skipped").get("message") if case.find("skipped") is not None else None
    reasons[said[-1].rsplit(": ", 1)[0] if said else ctest_reason or case.get("status")] += 1
print(f"Skipped tests: {sum(reasons.values())}" + "".join(f"; {n} for {why}" for why, n in reasons.most_common()))
SUMMARY
exit "$status"
