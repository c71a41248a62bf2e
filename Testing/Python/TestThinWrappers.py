# SPDX-License-Identifier: BSD-3-Clause
"""The house's size rules, over the files git tracks: every VTK filter's RequestData in Filters/
and Readers/ is at most 100 lines (input checks, one call, output assembly: the work lives in
the core and the algorithms), and no module of the pvpython package is over 400 lines. Plain
Python: the files are read as text."""
import os
import re
import subprocess
import sys

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LONGEST_REQUEST_DATA, LARGEST_MODULE = 100, 400

tracked = subprocess.run(["git", "ls-files"], cwd=SOURCE, capture_output=True, text=True, check=True).stdout.split()
failures, lengths = [], {}
for name in tracked:
    if re.match(r"(Filters|Readers)/.*\.cxx$", name):
        lines = open(os.path.join(SOURCE, name)).read().split("\n")
        for start, line in enumerate(lines):
            if re.match(r"int vtkMRNav\w+::RequestData\(", line):
                end = next(i for i in range(start, len(lines)) if lines[i] == "}")
                lengths[name] = end - start + 1
                if lengths[name] > LONGEST_REQUEST_DATA:
                    failures.append(f"{name}: RequestData is {lengths[name]} lines (at most {LONGEST_REQUEST_DATA})")
    elif re.match(r"pvpython/mrnav/\w+\.py$", name):
        count = len(open(os.path.join(SOURCE, name)).read().splitlines())
        if count > LARGEST_MODULE:
            failures.append(f"{name}: {count} lines (at most {LARGEST_MODULE})")
if len(lengths) < 14:
    failures.append(f"only {len(lengths)} RequestData found; the parsing has broken")
longest = max(lengths, key=lengths.get) if lengths else None
print(f"{len(lengths)} RequestData; the longest: {longest} ({lengths.get(longest)} lines)")
for failure in failures:
    print("FAIL " + failure)
sys.exit(1 if failures else 0)
