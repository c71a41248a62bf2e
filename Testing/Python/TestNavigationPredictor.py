# SPDX-License-Identifier: BSD-3-Clause
"""The Navigation Predictor filter in pvpython: three lines (straight, S-bend, tight helix) through
CenterlinePCHIP, gravity off.

- Its XGBoost C API predictions equal XGBoost's Python ones on the features the filter reports
  (the time: the time model's factor on PlannedTimeS), and each line's contributions sum to the
  log-odds of its probability.
- The straight line's predicted time to target lies within 15 % of the simulator's, and within the
  predicted range; the straight line is more likely to arrive cleanly than the tight helix.
- Bad input: a missing model folder, a file that is not an XGBoost model, a model of another kind,
  conditions outside the training ranges (600 mT/m: the field OutsideTrainingRanges says which and
  OutsideTrainingRangesBy by how much), an option the training kept at its default (SeedPID), and
  lines without a radius: each one error naming it and an empty output. Supine (the default
  gravity) is inside the training.
- Paths outside the training's path features (a 40 mm lumen, a 0.1 mm lumen, a 10 m path): each
  one error naming the feature, its value and its range (card.json's path_ranges); and the study's
  --screen simulates a path the predictor refuses (the seed's tube widened to 40 mm).
"""
import json
import math
import os
import shutil
import tempfile

import numpy as np
import xgboost as xgb

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402

MODEL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "NavigationPredictor")
straight = np.array([[s, 0.0, 0.0] for s in np.arange(0.0, 60.0, 1.0)])
sbend = np.array([[s, 8.0 * math.sin(2 * math.pi * s / 60.0), 0.0] for s in np.arange(0.0, 75.0, 0.5)])
helix = np.array([[6 * math.cos(a), 6 * math.sin(a), 15 * a / (2 * math.pi)] for a in np.arange(0, 3 * math.pi, 0.08)])
lines = [straight, sbend, helix]
radius = [np.full(len(line), r) for line, r in zip(lines, (2.3, 2.2, 2.1))]
reader = simple.XMLPolyDataReader(FileName=[mt.write_vtp(mt.polylines(lines, {"Radius": radius}))])
path = simple.CenterlinePCHIP(Input=reader, StepLength=0.1)
conditions = dict(Gravity=[0, 0, 0], MeanFlowRate=0.5, TrackingPeriod=0.1, MaxGradient=[40, 40, 40])

predictor = simple.NavigationPredictor(Path=path, **conditions)
data, errors = mrnav.update(predictor)
mt.check(not errors and data.GetNumberOfCells() == 3, f"three lines predicted ({errors})")
probability = mt.cell_array(data, "CleanArrivalProbability")
time = mt.cell_array(data, "PredictedTimeToTarget")
time_range = mt.cell_array(data, "PredictedTimeToTargetRange")
contributions = mt.cell_array(data, "CleanArrivalContributions")
features = mt.cell_array(data, "NavigationFeatures")
print("probability", probability, "time", time, "range", time_range.tolist())

booster = xgb.Booster()
booster.load_model(os.path.join(MODEL, "CleanArrival.json"))
names = [data.GetCellData().GetArray("NavigationFeatures").GetComponentName(k) for k in range(features.shape[1])]
python = booster.predict(xgb.DMatrix(features.astype(np.float32), feature_names=names))
mt.check(np.allclose(probability, python, atol=1e-6), f"the C API's probabilities are XGBoost's ({python})")
timer = xgb.Booster()
timer.load_model(os.path.join(MODEL, "TimeToTarget.json"))
planned = features[:, names.index("PlannedTimeS")]
python_time = np.exp(timer.predict(xgb.DMatrix(features.astype(np.float32), feature_names=names))) * planned
mt.check(np.allclose(time, python_time, rtol=1e-5), f"the time is XGBoost's factor on the planned time ({python_time})")
logit = np.log(probability / (1 - probability))
mt.check(np.allclose(contributions.sum(axis=1), logit, atol=1e-3),
         f"the contributions sum to the log-odds ({contributions.sum(axis=1)} vs {logit})")
limits = data.GetCellData().GetAbstractArray("LimitedMostBy")
mt.check([limits.GetValue(k) for k in range(3)] == [names[int(c[:-1].argmin())] for c in contributions],
         "LimitedMostBy names the feature of the lowest contribution")
mt.check(probability[0] > probability[2], "the straight line is likelier to arrive cleanly than the tight helix")

simulated = simple.servermanager.Fetch(simple.MRbotNavigationSimulator(Path=path, PathIndex=0, OutputEvery=1000,
                                                                        **conditions))
truth = mt.field(simulated, "TimeToTarget")
mt.check(abs(time[0] - truth) <= 0.15 * truth and time_range[0, 0] <= truth * 1.15 and time_range[0, 1] >= truth * 0.85,
         f"the straight line's time: predicted {time[0]:.2f} s (range {time_range[0]}), simulated {truth:.2f} s")


def expect_error(what, fragment, **properties):
    settings = dict(conditions, **properties)
    data, errors = mrnav.update(simple.NavigationPredictor(Path=settings.pop("Path", path), **settings))
    mt.check(len(errors) == 1 and fragment in errors[0] and data.GetNumberOfCells() == 0,
             f"{what}: one error naming '{fragment}' and an empty output ({errors})")
    return data


work = tempfile.mkdtemp(prefix="mrnav-predictor-")
expect_error("a missing model folder", "is missing", ModelDirectory=os.path.join(work, "none"))
broken = os.path.join(work, "broken")
shutil.copytree(MODEL, broken)
shutil.copy(os.path.join(MODEL, "card.json"), os.path.join(broken, "TimeToTarget.json"))
expect_error("a file that is not an XGBoost model", "is not an XGBoost model", ModelDirectory=broken)
other = os.path.join(work, "other")
shutil.copytree(MODEL, other)
shutil.copy(os.path.join(MODEL, "RMSError.json"), os.path.join(other, "TimeToTarget.json"))
expect_error("a model of another role", "is not a Navigation Predictor TimeToTarget model", ModelDirectory=other)
outside = expect_error("a gradient limit beyond the training's 450 mT/m", "lies outside the training range",
                       MaxGradient=[600, 600, 600])
mt.check("MaxGradientMTPerM" in mt.field(outside, "OutsideTrainingRanges") and
         abs(mt.field(outside, "OutsideTrainingRangesBy") - 150 / 430) < 1e-6,
         "the field data say which condition and by how much (150 mT/m past a 430 mT/m range)")
supine, errors = mrnav.update(simple.NavigationPredictor(Path=path, **dict(conditions, Gravity=[0, -9.81, 0])))
mt.check(not errors and supine.GetNumberOfCells() == 3, f"supine (the filter's default gravity) is predicted ({errors})")
expect_error("the seed's controller, which the training kept at the default", "ControllerMode", ControllerMode="SeedPID")
bare = simple.XMLPolyDataReader(FileName=[mt.write_vtp(mt.polylines([straight]))])
expect_error("a line without a radius", "radius", Path=bare)

# Paths outside the training's span of path features (card.json's path_ranges): refused, naming
# the feature, its value and its range, before the options' checks (no sphere fits 0.1 mm).
with open(os.path.join(MODEL, "card.json")) as stream:
    path_ranges = json.load(stream)["path_ranges"]


def outside(feature, value):
    low, high = path_ranges[feature]
    return f"{feature} {value:g} lies outside the training range [{low:g}, {high:g}]"


for what, line, lumen, feature, value in (
        ("a 40 mm lumen", straight, 40.0, "MedianRadiusMm", 40.0),
        ("a 0.1 mm lumen", straight, 0.1, "MedianRadiusMm", 0.1),
        ("a 10 m path", np.array([[s, 0.0, 0.0] for s in np.arange(0.0, 10001.0, 1.0)]), 2.3, "LengthMm", 1e4)):
    tube = simple.XMLPolyDataReader(FileName=[mt.write_vtp(mt.polylines([line], {"Radius": [np.full(len(line), lumen)]}))])
    refused = expect_error(what, outside(feature, value), Path=tube)
    mt.check(feature in mt.field(refused, "OutsideTrainingRanges"), f"{what}: the field data name {feature}")

# The study's --screen simulates what the predictor refuses: the seed's tube widened to 40 mm.
seed_tube = mt.read_vtp(mrnav.sample_path("seed-path.vtp"))
widened = seed_tube.GetPointData().GetArray("MaximumInscribedSphereRadius")
for k in range(widened.GetNumberOfTuples()):
    widened.SetValue(k, 40.0)
screened = mt.study("--screen", "--centerline", mt.write_vtp(seed_tube, work), "--gravity=0,0,0", "--flows", "Steady",
                    "--tracking-periods", "0.1", "--output", os.path.join(work, "screen"))
mt.check(screened.returncode in (0, 1), f"--screen on a 40 mm lumen completes ({screened.returncode}: "
                                        f"{screened.stderr[-800:]})")
if screened.returncode in (0, 1):
    with open(os.path.join(work, "screen", "study.json")) as stream:
        study = json.load(stream)
    records = study["screening"]["scenarios"]
    mt.check(len(records) == 2 and all(r["Simulated"] and "MedianRadiusMm" in r["Refused"] for r in records) and
             len(study["scenarios"]) == 2,
             f"--screen: the refused lumen simulated, not predicted ({[r.get('Refused', r['Screen']) for r in records]})")

# A script that ends on SystemExit with a predictor in its pipeline exits with its own status:
# boosters held by the filter were freed after XGBoost's statics at exit, and the process aborted.
script = os.path.join(work, "exits.py")
with open(script, "w") as stream:
    stream.write("import mrnav\nmrnav.load_plugin()\nfrom paraview import simple\n"
                 f"reader = simple.XMLPolyDataReader(FileName=[{reader.FileName[0]!r}])\n"
                 "path = simple.CenterlinePCHIP(Input=reader, StepLength=0.1)\n"
                 "simple.NavigationPredictor(Path=path, Gravity=[0, 0, 0]).UpdatePipeline()\n"
                 "raise SystemExit(3)\n")
ended = mt.pvpython("--force-offscreen-rendering", script, timeout=120)
mt.check(ended.returncode == 3, f"a script ending on SystemExit(3) exits 3 ({ended.returncode}: {ended.stderr[-300:]})")
mt.finish()
