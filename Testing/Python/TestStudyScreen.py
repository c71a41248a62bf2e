# SPDX-License-Identifier: BSD-3-Clause
"""The study's --screen: the Navigation Predictor first, the simulator on the chosen scenarios.

- The bundled phantom study: all 24 scenarios (2 lines x 3 flows x 2 Tp x 2 profiles) predicted;
  simulated exactly the --screen-top most likely, those in --screen-band and those the predictor
  refused, and no other; the simulated ones are study.json's scenarios, each beside its
  prediction; the verdict counts a scenario predicted not clean and not simulated as a reason,
  and says how many the predictor answered alone; screening.png is drawn; the predicted time of
  the simulated runs within 15 % of the simulator's in the median (measured 8.6 % on 2026-12-22,
  13.8 % on 2026-12-24).
- The first half of the seed vessel with a band that takes nothing and no top candidate: nothing
  simulated, the verdict from the predictions (navigable with the band at 0, every scenario
  predicted clean; not with the band at 1, every one predicted not clean), the figures not drawn; with a sphere
  outside the training (0.5 mm): every scenario refused by the predictor and simulated, the
  reason kept; the screen asked for in a study file.
- Bad input: --screen-band or --screen-top without --screen, a band that is not two ordered
  probabilities, a negative --screen-top: one sentence, exit 2.
"""
import json
import os
import shutil
import statistics
import tempfile

import mrnav
import mrnav_testing as mt

work = tempfile.mkdtemp(prefix="mrnav-screen-test-")


def run_study(name, *arguments, screen=("--screen",)):
    output = os.path.join(work, name)
    run = mt.study(*screen, "--output", output, *arguments)
    mt.check(run.returncode in (0, 1), f"{name}: the study completes ({run.returncode}): {run.stderr[-1500:]}")
    if not os.path.exists(os.path.join(output, "study.json")):
        raise SystemExit(f"{name}: no study.json (exit {run.returncode}); its output:\n{run.stdout[-3000:]}\n"
                         f"{run.stderr[-3000:]}")
    with open(os.path.join(output, "study.json")) as stream:
        return run, output, json.load(stream)


def key(record):
    return record["Line"], record["ScannerProfile"], record["Flow"], record["TrackingPeriod"]


run, output, study = run_study("phantom")
mt.check("[13/13]" in run.stdout and "screening: the Navigation Predictor on all 24 scenarios" in run.stdout,
         "progress shows the screening step")
screening = study["screening"]
records = screening["scenarios"]
mt.check(len(records) == 24 and all("CleanArrivalProbability" in r and "LimitedMostBy" in r for r in records),
         f"every line x flow x Tp x profile predicted ({len(records)})")
low, high = screening["band"]
mt.check((low, high, screening["top"]) == (0.1, 0.9, 2), f"the default band and top ({screening})")
ranked = sorted(records, key=lambda r: -r["CleanArrivalProbability"])
top = {key(r) for r in ranked[:2]}
for r in records:
    p = r["CleanArrivalProbability"]
    mt.check(r["Simulated"] == (key(r) in top or low <= p <= high),
             f"{key(r)}: simulated iff a top candidate or borderline (p {p:.2f}, {r['Screen']})")
simulated = {key(r) for r in records if r["Simulated"]}
mt.check({key(s) for s in study["scenarios"]} == simulated and len(simulated) >= 2,
         f"study.json's scenarios are the simulated ones ({len(simulated)} of 24)")
for r in records:
    mt.check(("SimulatedClean" in r) == r["Simulated"], f"{key(r)}: a simulated outcome beside the prediction")
timed = [r for r in records if r.get("TimeToTarget")]
error = statistics.median(abs(r["PredictedTimeToTarget"] - r["TimeToTarget"]) / r["TimeToTarget"] for r in timed)
mt.check(error <= 0.15, f"median relative error of the predicted time {error:.3f} <= 0.15 ({len(timed)} runs)")
mt.check(screening["agreement"]["simulated"] == len(simulated) and
         screening["agreement"]["not_simulated"] == 24 - len(simulated), f"the agreement ({screening['agreement']})")
print(f"phantom: {len(simulated)} of 24 simulated, the time's median error {error:.3f}, {screening['agreement']}")
mt.check_verdict(study, run.returncode)
for profile, answer in study["verdict"]["profiles"].items():
    alone = sum(1 for r in records if r["ScannerProfile"] == profile and not r["Simulated"])
    mt.check(bool(alone) == any("answered by the Navigation Predictor alone" in n for n in answer["notes"]),
             f"{profile}: the verdict says that {alone} scenario(s) were not simulated ({answer['notes']})")
dims, spread = mt.picture(os.path.join(output, "screening.png"))
mt.check(dims == (800, 360) and spread > 50, f"screening.png is drawn ({dims})")

# The first half of the seed's tube: its whole 135 mm is longer than the predictor's training
# (which refuses it, as the sphere below).
half = mt.read_vtp(mrnav.sample_path("seed-path.vtp"))
points = half.GetNumberOfPoints() // 2
half.GetLines().Initialize()
half.GetLines().InsertNextCell(points)
for k in range(points):
    half.GetLines().InsertCellPoint(k)
seed = ["--centerline", mt.write_vtp(half, work), "--gravity=0,0,0", "--flows", "Steady",
        "--tracking-periods", "0.1"]
for band, answer in ((("0", "0"), "predicted clean, not simulated"), (("1", "1"), "predicted not clean, not simulated")):
    run, output, study = run_study(f"band-{band[0]}", *seed, "--screen-band", *band, "--screen-top", "0")
    records = study["screening"]["scenarios"]
    mt.check(len(records) == 2 and all(r["Screen"] == answer for r in records) and not study["scenarios"],
             f"band {band}, no top candidate: nothing simulated, {answer} ({[r['Screen'] for r in records]})")
    mt.check(os.listdir(os.path.join(output, "figures", "line-0")) == ["required-gradient.png"],
             "no seed figures for scenarios not simulated")
    mt.check_verdict(study, run.returncode)
    mt.check(run.returncode == (0 if band == ("0", "0") else 1), f"band {band}: the exit status ({run.returncode})")

run, output, study = run_study("outside", *seed, "--sphere-radius", "0.5")
records = study["screening"]["scenarios"]
mt.check(len(records) == 2 and all(r["Simulated"] and "SphereRadiusMm" in r["Refused"] for r in records) and
         len(study["scenarios"]) == 2,
         f"a sphere outside the training: refused by the predictor, simulated ({[r.get('Refused') for r in records]})")

def study_file(name, content):
    """A study file of the seed vessel with `content` added."""
    path = os.path.join(work, name)
    with open(path, "w") as stream:
        json.dump(dict(content, centerline=mrnav.sample_path("seed-path.vtp")), stream)
    return ["--study", path]


# A study file may ask for the screen as the command line does.
run, output, study = run_study("file", *study_file("screen.json", {"screen": True, "screen_top": 0,
                                                                  "screen_band": [1, 1], "gravity": [0, 0, 0],
                                                                  "flows": ["Steady"], "tracking_periods": [0.1]}),
                                screen=())
mt.check(study["inputs"]["screen"] and study["screening"]["top"] == 0 and study["screening"]["band"] == [1, 1],
         f"--screen from a study file ({study['screening'] and study['screening']['band']})")

for arguments, fragment in ((["--screen-top", "3"], "add --screen"),
                            (["--screen-band", "0.2", "0.8"], "add --screen"),
                            (["--screen", "--screen-band", "0.9", "0.1"], "0 <= LOW <= HIGH <= 1"),
                            (["--screen", "--screen-band", "0.1", "1.5"], "0 <= LOW <= HIGH <= 1"),
                            (["--screen", "--screen-top", "-1"], "whole number >= 0"),
                            (study_file("three.json", {"screen": True, "screen_band": [0.1, 0.5, 0.9]}),
                             "must be two probabilities"),
                            (study_file("flag.json", {"screen": "yes"}), "must be true or false")):
    bad_output = os.path.join(work, "bad")
    run = mt.study(*seed, *arguments, "--output", bad_output)
    message = run.stderr.strip().splitlines()
    mt.check(run.returncode == 2 and len(message) == 1 and fragment in message[0],
             f"{arguments}: one sentence with '{fragment}', exit 2 ({run.returncode}, {message})")
    mt.check(not os.path.exists(bad_output), f"{arguments}: no output folder")

shutil.rmtree(work, ignore_errors=True)
mt.finish()
