# SPDX-License-Identifier: BSD-3-Clause
"""The bundled Navigation Predictor on runs it never saw, and retraining's determinism (plain
Python with XGBoost; the training-set program is the first argument).

- Fresh runs: seeds 2001-2040 of every family, two draws of conditions each, simulated now. The
  area under the ROC curve of the clean-arrival probability must reach 0.97 on the families it was
  trained on and the issue's 0.95 on the family left out of training, and the median relative
  error of the time to target the issue's 10 % (measured when the model was trained: 0.994, 0.967
  and 2.5 %); the calibration bins of 50 runs or more within 0.05 of the observed share.
- Retraining twice with one seed gives the same model files, byte for byte; another seed does not.
"""
import filecmp
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import xgboost as xgb

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "..", "..", "Data", "NavigationPredictor")
sys.path.insert(0, HERE)
import train_predictor as tp  # noqa: E402

generator = sys.argv[1]
work = tempfile.mkdtemp(prefix="mrnav-predictor-")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


fresh = os.path.join(work, "fresh.csv")
subprocess.run([generator, fresh, "2001", "2040", "2"], check=True)
card = json.load(open(os.path.join(MODEL, "card.json")))
names, X, Y, families, _, _ = tp.read(fresh)
check(names == card["features"], "the generator's features are the model's")
models = {}
for role in ("CleanArrival", "TimeToTarget", "TimeToTargetSpread", "RMSError", "RMSErrorSpread"):
    models[role] = xgb.Booster()
    models[role].load_model(os.path.join(MODEL, role + ".json"))
held = np.array([f not in card["training"]["families"] for f in families])
trained, _ = tp.report(models, names, X[~held], {k: v[~held] for k, v in Y.items()})
left_out, _ = tp.report(models, names, X[held], {k: v[held] for k, v in Y.items()})
print(json.dumps({"trained families": trained, "family left out": left_out}, indent=1))
check(trained["auc_clean"] >= 0.97, f"AUC on fresh seeds of the trained families {trained['auc_clean']:.3f} >= 0.97")
check(trained["median_relative_error_time"] <= 0.10,
      f"median relative error of the time {trained['median_relative_error_time']:.3f} <= 0.10")
check(left_out["auc_clean"] >= 0.95, f"AUC on the family left out {left_out['auc_clean']:.3f} >= 0.95")
# Calibration where there are runs enough to tell (the middle bins hold a few each: there the
# model was measured under-confident, 0.3-0.7 predicted against 0.33-1.0 observed).
for title, rep in (("trained families", trained), ("family left out", left_out)):
    for b in rep["calibration"]:
        if b["runs"] >= 50:
            check(abs(b["predicted"] - b["observed"]) <= 0.05,
                  f"{title}: {b['runs']} runs predicted {b['predicted']:.2f}, observed {b['observed']:.2f} clean")

# Determinism: a small model trained twice with one seed, and once with another.
small = os.path.join(work, "small.csv")
subprocess.run([generator, small, "1", "30", "1"], check=True)
outputs = []
for name, seed in (("a", "5"), ("b", "5"), ("c", "6")):
    out = os.path.join(work, name)
    subprocess.run([sys.executable, os.path.join(HERE, "train_predictor.py"), "--training", small, "--validation",
                    small, "--out", out, "--seed", seed, "--rounds", "20", "--no-figure"], check=True)
    outputs.append(out)
files = ["CleanArrival.json", "TimeToTarget.json", "RMSError.json", "card.json"]
same = filecmp.cmpfiles(outputs[0], outputs[1], files, shallow=False)
check(same[0] == files, f"the same seed retrains the same files ({same})")
check(not filecmp.cmp(os.path.join(outputs[0], "CleanArrival.json"), os.path.join(outputs[2], "CleanArrival.json"),
                      shallow=False), "another seed trains another model (the seed is used)")
sys.exit(1 if failures else 0)
