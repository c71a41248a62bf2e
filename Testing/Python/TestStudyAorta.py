# SPDX-License-Identifier: BSD-3-Clause
"""The study end to end on a real angiogram: VMTK's aorta.mha, from the source of VMTK's reference
centerlines to its two targets (the points the README gives, LPS mm). The study reads, segments,
extracts, plans and navigates; study.json holds both lines (their lengths within 10 % of VMTK's
centerlines), the 24 scenarios (two scanner profiles), and a verdict per profile whose reasons follow from them; the exit status
is the verdict."""
import json
import os
import shutil
import tempfile

import numpy as np

import mrnav_testing as mt

image = mt.require_data("vmtk-aorta", "aorta.mha")
reference = mt.read_vtp(mt.require_data("vmtk-aorta", "reference", "test_vmtkcenterlines_test_idlist_centerlines.vtp"))
work = tempfile.mkdtemp(prefix="mrnav-study-aorta-")
output = os.path.join(work, "aorta")
run = mt.study("--image", image, "--start=-222.1,-175.9,21.7", "--target=-234.4,-101.3,29.0",
                  "--target=-210.2,-103.0,31.7", "--output", output, timeout=500)
print(run.stdout[-1500:])
mt.check(run.returncode in (0, 1), f"the study completes (exit {run.returncode}): {run.stderr[-1500:]}")
with open(os.path.join(output, "study.json")) as stream:
    study = json.load(stream)
points = mt.points(reference)
vmtk_lengths = [np.linalg.norm(np.diff(points[ids], axis=0), axis=1).sum() for ids in mt.line_ids(reference)]
ours = [line["length_mm"] for line in study["lines"]]
print(f"line lengths {np.round(ours, 1)} mm, VMTK's {np.round(vmtk_lengths, 1)} mm")
mt.check(len(ours) == 2 and np.allclose(ours, vmtk_lengths, rtol=0.1), "two lines as long as VMTK's (10 %)")
scenarios, verdict = study["scenarios"], study["verdict"]
mt.check(len(scenarios) == 24, "2 lines x 3 flows x 2 tracking periods x 2 scanner profiles")
mt.check_verdict(study, run.returncode)
print(f"aorta verdict: navigable and safe on {verdict['navigable_and_safe_on']}, {len(verdict['reasons'])} reason(s)")
shutil.rmtree(work, ignore_errors=True)
mt.finish()
