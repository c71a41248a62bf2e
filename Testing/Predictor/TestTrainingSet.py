# SPDX-License-Identifier: BSD-3-Clause
"""The Navigation Predictor's training set under MPI, and its bad input (plain Python; the
training-set program is the first argument, mpiexec the second).

- One process, two and three write the same file, byte for byte (runs split as the Ensemble
  Study splits its scenarios), with lines of a --lines file as the family "real".
- Every run has its outcomes: a peak dB/dt at 0.5 m that is positive where the sphere arrived,
  and a clean run is one that arrived.
- A lines file that is not one or has a coordinate that is not a number, a family that is unknown
  and "real" without --lines each get one line that names the problem, exit code 2 and no file.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

generator, mpiexec = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp(prefix="mrnav-training-set-")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


# Two "real" lines: a quarter circle of radius 20 mm and a helix, every 0.1 mm, lumen 1.5 mm.
lines = os.path.join(work, "lines.csv")
with open(lines, "w") as f:
    f.write("line,x,y,z,radius,curvature\n")
    for i in range(315):
        t = i * 0.1 / 20.0
        f.write(f"0,{20 * math.cos(t)!r},{20 * math.sin(t)!r},0.0,1.5,0.05\n")
    for i in range(400):
        t = i * 0.1 / math.sqrt(116.0)
        f.write(f"1,{10 * math.cos(t)!r},{10 * math.sin(t)!r},{4 * t!r},1.5,{10 / 116.0!r}\n")

environment = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                   OMPI_MCA_rmaps_base_oversubscribe="1")
arguments = ["1", "6", "1", "S-bend", "helix", "real", "--lines", lines]
outputs = []
for processes in (1, 2, 3):
    out = os.path.join(work, f"set-{processes}.csv")
    run = subprocess.run([mpiexec, "-n", str(processes), generator, out, *arguments], capture_output=True,
                         text=True, env=environment, timeout=300)
    check(run.returncode == 0, f"{processes} process(es): written ({run.stderr.strip()[-300:]})")
    outputs.append(open(out).read() if os.path.exists(out) else "")
check(outputs[0] != "" and outputs[1] == outputs[0], "two processes write the one-process file, byte for byte")
check(outputs[0] != "" and outputs[2] == outputs[0], "three processes write the one-process file, byte for byte")

rows = list(csv.DictReader(outputs[0].splitlines()[1:]))
families = [r["family"] for r in rows]
check(len(rows) == 18 and families.count("real") == 6, f"6 seeds of each of three families ({len(rows)} rows)")
check(all(float(r["PeakDbDtTPerS"]) > 0 for r in rows if r["Reached"] == "1"), "a peak dB/dt for every run that arrived")
check(all(r["Reached"] == "1" for r in rows if r["Clean"] == "1"), "a clean run arrived")
real_lengths = sorted({round(float(r["LengthMm"])) for r in rows if r["family"] == "real"})
check(all(l <= 40 for l in real_lengths), f"the real runs are on the given lines or windows of them ({real_lengths})")

nan_lines = os.path.join(work, "nan-lines.csv")
with open(nan_lines, "w") as f:
    f.write("line,x,y,z,radius,curvature\n0,0.0,nan,0.0,1.5,0.0\n")
for name, extra, expected in (
        ("a file that is not a lines file", ["--lines", generator], "not a lines file"),
        ("a lines file with a coordinate that is not a number", ["--lines", nan_lines], "bad row"),
        ("an unknown family", ["spiral"], "unknown family 'spiral': give 'S-bend',"),
        ("real without --lines", ["real"], "or 'real' with --lines")):
    out = os.path.join(work, "bad.csv")
    run = subprocess.run([generator, out, "1", "2", "1", *extra], capture_output=True, text=True, timeout=60)
    check(run.returncode == 2 and expected in run.stderr and not os.path.exists(out),
          f"{name}: exit 2, '{expected}' said, no file ({run.returncode}: {run.stderr.strip()[:200]})")
sys.exit(1 if failures else 0)
