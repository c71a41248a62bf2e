# SPDX-License-Identifier: BSD-3-Clause
"""Trains the Navigation Predictor's gradient-boosted trees (XGBoost) on a training set written by
MRNavTrainingSet and validates them on sets it never saw.

    python3 train_predictor.py --training T.csv --validation V.csv --out DIR [--seed 1] [--rounds 100]
                               [--held-out-family branch] [--leave-out VESSEL T.vessels V.vessels]
    python3 train_predictor.py --record-ranges --training T.csv --out DIR

Writes to DIR: CleanArrival.json (binary:logistic, the probability of a clean arrival),
TimeToTarget.json and RMSError.json (regressions of the log of the time over the speed plan's
PlannedTimeS and of the log RMS error on the runs that arrive), TimeToTargetSpread.json and
RMSErrorSpread.json (the absolute error of those on folds they were not fitted on: the
uncertainty the filter reports), card.json (the feature names, the conditions' and the path
features' training ranges, the hyper-parameters, the set's size and seeds, the validation report) and calibration.png. The
held-out family is left out of training entirely; the validation set's seeds are not the
training set's, and its real family holds the real vessels' blocks that training never saw.
--leave-out VESSEL also leaves out of training, and of the validation report, every real run on
a line of VESSEL (both files name the vessel of each line of the --lines file the set was
written from, as mrnav_real_vessels.py writes them beside it): a model that never saw that vessel,
for Testing/Python/TestPredictorVesselLeftOut.py to test on all of it.
--record-ranges writes only the training ranges of T.csv into the model already in DIR (its
boosters' attributes and card.json), leaving its trees as they are: for a model trained before a
range was recorded.
Deterministic for a given seed: one thread, exact trees.
"""
import argparse
import csv
import json
import os
import sys

import numpy as np
import xgboost as xgb

# The features that are conditions, not geometry: a query outside their training range is refused.
CONDITIONS = ["MeanFlowMlPerS", "Pulsatility", "HeartRateBpm", "TrackingPeriodS", "TrackingNoiseMm",
              "SphereRadiusMm", "MaxGradientMTPerM", "MaxSlewRateTPerMPerS", "FullRampMs",
              "GravityAcrossMPerS2"]
# The path's own features: a path outside the span the training saw (a 40 mm lumen, a 10 m path)
# is refused too, as trees would answer it as their nearest leaf.
PATH = ["LengthMm", "Tortuosity", "MaxCurvaturePerMm", "MeanCurvaturePerMm", "TotalTurningRad",
        "MaxTorsionPerMm", "MeanTorsionPerMm", "MinRadiusMm", "MedianRadiusMm", "StenosisDepth",
        "TightestCorridorMm"]
OUTCOMES = ["Clean", "Reached", "TimeToTargetS", "RMSErrorMm", "MaxErrorMm", "PeakDbDtTPerS",
            "CompliantNormal"]
REAL = "real"  # the family of real vessels' blocks (mrnav_real_vessels.py): held-out blocks in validation
PLANNED = "PlannedTimeS"  # TimeToTarget.json predicts log(time / this feature)
ROLES = ["CleanArrival", "TimeToTarget", "TimeToTargetSpread", "RMSError", "RMSErrorSpread"]


def read(path):
    """The set's features, outcomes, families and seeds, and the ranges its conditions were drawn
    from (its first line: "# condition ranges: Name low high; ...")."""
    with open(path) as f:
        header = f.readline()
        rows = list(csv.DictReader(f))
    if not header.startswith("# condition ranges:") or not rows:
        sys.exit(f"{path}: not a training set written by MRNavTrainingSet")
    drawn = {}
    for entry in header.split(":", 1)[1].split(";"):
        if entry.strip():
            name, low, high = entry.split()
            drawn[name] = [float(low), float(high)]
    names = [k for k in rows[0] if k not in ("family", "seed", "draw") and k not in OUTCOMES]
    X = np.array([[float(r[k]) for k in names] for r in rows])
    Y = {k: np.array([float(r[k]) for r in rows]) for k in OUTCOMES}
    return names, X, Y, [r["family"] for r in rows], [int(r["seed"]) for r in rows], drawn


def vessel_rows(families, seeds, vessels_file, vessel):
    """The real runs on a line of `vessel`: MRNavTrainingSet gives seed s the line s modulo the
    lines' number, and `vessels_file` names each line's vessel, one a line."""
    with open(vessels_file) as f:
        lines = f.read().splitlines()
    if vessel not in lines:
        sys.exit(f"{vessels_file}: no line of the vessel {vessel!r} (it names {sorted(set(lines))})")
    return np.array([family == REAL and lines[seed % len(lines)] == vessel for family, seed in zip(families, seeds)])


def auc(labels, scores):
    """The area under the ROC curve: the chance that a clean run scores above an unclean one
    (ties count one half), by ranks."""
    order = np.argsort(scores, kind="mergesort")
    ranks = np.empty(len(scores))
    sorted_scores = scores[order]
    i = 0
    while i < len(scores):
        j = i
        while j + 1 < len(scores) and sorted_scores[j + 1] == sorted_scores[i]:
            j += 1
        ranks[order[i:j + 1]] = 0.5 * (i + j) + 1
        i = j + 1
    positive = labels == 1
    n_pos, n_neg = positive.sum(), (~positive).sum()
    if n_pos == 0 or n_neg == 0:
        return float("nan")
    return float((ranks[positive].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def params(seed, objective):
    return {"objective": objective, "max_depth": 5, "eta": 0.08, "subsample": 0.8, "colsample_bytree": 0.8,
            "min_child_weight": 2, "lambda": 1.0, "tree_method": "exact", "nthread": 1, "seed": seed}


def fit(X, y, seed, objective, rounds, names):
    return xgb.train(params(seed, objective), xgb.DMatrix(X, label=y, feature_names=names), num_boost_round=rounds)


def out_of_fold(X, y, seed, rounds, names, folds=5):
    """Each row's prediction by a model fitted without its fold (the spread models learn from these)."""
    index = np.random.default_rng(seed).permutation(len(y))
    predicted = np.empty(len(y))
    for k in range(folds):
        held = index[k::folds]
        kept = np.setdiff1d(index, held)
        model = fit(X[kept], y[kept], seed + k + 1, "reg:squarederror", rounds, names)
        predicted[held] = model.predict(xgb.DMatrix(X[held], feature_names=names))
    return predicted


def report(models, names, X, Y):
    d = xgb.DMatrix(X, feature_names=names)
    probability = models["CleanArrival"].predict(d)
    reached = Y["Reached"] == 1
    time = np.exp(models["TimeToTarget"].predict(d)) * X[:, names.index(PLANNED)]
    rms = np.exp(models["RMSError"].predict(d))
    relative_time = np.abs(time[reached] - Y["TimeToTargetS"][reached]) / Y["TimeToTargetS"][reached]
    relative_rms = np.abs(rms[reached] - Y["RMSErrorMm"][reached]) / Y["RMSErrorMm"][reached]
    bins = np.linspace(0, 1, 6)
    calibration = []
    for low, high in zip(bins[:-1], bins[1:]):
        inside = (probability >= low) & (probability < high if high < 1 else probability <= high)
        if inside.any():
            calibration.append({"predicted": float(probability[inside].mean()),
                                "observed": float(Y["Clean"][inside].mean()), "runs": int(inside.sum())})
    return {"runs": int(len(probability)), "clean_share": float(Y["Clean"].mean()),
            "auc_clean": auc(Y["Clean"], probability),
            "median_relative_error_time": float(np.median(relative_time)) if reached.any() else None,
            "median_relative_error_rms": float(np.median(relative_rms)) if reached.any() else None,
            "calibration": calibration}, probability


def training_ranges(names, Xt, drawn):
    """The conditions' ranges: those they were drawn from; those that follow from the draws (the
    flow's pulsatility and heart rate, the safety mode's full-scale ramp) as the training set spans
    them, 1 % wider: the same preset sampled at another interval peaks up to 0.2 % higher. The
    path features' ranges: as the training set spans them, 1 % of the span wider (so that a
    straight path, whose curvature is 0, is inside when the training reached 1e-6 /mm)."""
    def spanned(n, relative):
        column = Xt[:, names.index(n)]
        low, high = float(column.min()), float(column.max())
        if relative:
            return [low - 0.01 * (high - low), high + 0.01 * (high - low)]
        return [low - 0.01 * abs(low), high + 0.01 * abs(high)]
    return {n: drawn.get(n) or spanned(n, False) for n in CONDITIONS}, {n: spanned(n, True) for n in PATH}


def label(model, name, conditions, paths):
    """What the filter reads from each model: its role, its target, and the training ranges."""
    def attribute(ranges):
        return ";".join(f"{n} {low!r} {high!r}" for n, (low, high) in ranges.items())
    model.set_attr(mrnav_role=name, mrnav_condition_ranges=attribute(conditions), mrnav_path_ranges=attribute(paths),
                   mrnav_target=f"log(TimeToTargetS / {PLANNED})" if name == "TimeToTarget" else None)


def record_ranges(a):
    """--record-ranges: the training ranges of --training written into the model in --out (its
    boosters' attributes and card.json), its trees left as they are."""
    names, X, _, families, _, drawn = read(a.training)
    keep = np.array([f != a.held_out_family for f in families])
    conditions, paths = training_ranges(names, X[keep], drawn)
    for name in ROLES:
        path = os.path.join(a.out, name + ".json")
        model = xgb.Booster(model_file=path)
        if model.feature_names != names or model.attr("mrnav_role") != name:
            sys.exit(f"{path}: not a {name} model over the training set's features")
        label(model, name, conditions, paths)
        model.save_model(path)
    card_path = os.path.join(a.out, "card.json")
    with open(card_path) as f:
        card = json.load(f)
    if card["condition_ranges"] != conditions:
        sys.exit(f"{a.training}: its conditions' ranges are not the model's, so it is not the model's training set")
    card["path_ranges"] = paths
    with open(card_path, "w") as f:
        json.dump(card, f, indent=1, sort_keys=True)
        f.write("\n")
    print(f"path ranges of {int(keep.sum())} training runs written to {a.out}")


def main(arguments=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--training", required=True)
    parser.add_argument("--validation")
    parser.add_argument("--record-ranges", action="store_true",
                        help="only write the training ranges of --training into the model in --out, not refitted")
    parser.add_argument("--out", required=True)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=100)
    parser.add_argument("--held-out-family", default="branch")
    parser.add_argument("--leave-out", nargs=3, metavar=("VESSEL", "TRAINING_VESSELS", "VALIDATION_VESSELS"),
                        help="leave out the real runs on the lines of VESSEL, named per line by the two files")
    parser.add_argument("--no-figure", action="store_true")
    a = parser.parse_args(arguments)
    if a.record_ranges:
        return record_ranges(a)
    if not a.validation:
        parser.error("--validation is required to train")

    names, X, Y, families, seeds, drawn = read(a.training)
    held_family = np.array([f == a.held_out_family for f in families])
    keep = ~held_family
    if a.leave_out:
        keep &= ~vessel_rows(families, seeds, a.leave_out[1], a.leave_out[0])
    Xt, Yt = X[keep], {k: v[keep] for k, v in Y.items()}
    reached = Yt["Reached"] == 1
    models = {"CleanArrival": fit(Xt, Yt["Clean"], a.seed, "binary:logistic", a.rounds, names)}
    # The time as a factor on the speed plan's own time: the plan carries the path's length and
    # speeds to lengths and lumens the trees never saw (alone it is within 5-8 % in the median).
    baseline = {"TimeToTarget": np.log(np.maximum(Xt[reached, names.index(PLANNED)], 1e-6)), "RMSError": 0.0}
    for name, column in (("TimeToTarget", "TimeToTargetS"), ("RMSError", "RMSErrorMm")):
        target = np.log(np.maximum(Yt[column][reached], 1e-6)) - baseline[name]
        models[name] = fit(Xt[reached], target, a.seed, "reg:squarederror", a.rounds, names)
        residual = np.abs(out_of_fold(Xt[reached], target, a.seed, a.rounds, names) - target)
        models[name + "Spread"] = fit(Xt[reached], residual, a.seed, "reg:squarederror", a.rounds // 2, names)

    vnames, VX, VY, vfamilies, vseeds, _ = read(a.validation)
    if vnames != names:
        sys.exit("the validation set's features are not the training set's")
    vfamilies = np.array(vfamilies)
    unseen_seeds = (vfamilies != a.held_out_family) & (vfamilies != REAL)
    validation = {}
    validation["seeds not used, trained families"], probability = report(
        models, names, VX[unseen_seeds], {k: v[unseen_seeds] for k, v in VY.items()})
    family = vfamilies == a.held_out_family
    family_X = np.vstack([X[held_family], VX[family]])
    family_Y = {k: np.concatenate([Y[k][held_family], VY[k][family]]) for k in OUTCOMES}
    validation[f"family not used ({a.held_out_family})"], family_probability = report(models, names, family_X, family_Y)
    real = vfamilies == REAL
    real_title = "real vessels, blocks not used"
    if a.leave_out:  # the vessel left out is the test's, not the validation's
        real &= ~vessel_rows(vfamilies, vseeds, a.leave_out[2], a.leave_out[0])
        real_title = f"real vessels but the {a.leave_out[0]}, blocks not used"
    if real.any():
        validation[real_title], _ = report(
            models, names, VX[real], {k: v[real] for k, v in VY.items()})

    os.makedirs(a.out, exist_ok=True)
    conditions, paths = training_ranges(names, Xt, drawn)
    for name, model in models.items():
        label(model, name, conditions, paths)
        model.save_model(os.path.join(a.out, name + ".json"))
    card = {
        "model": "XGBoost " + xgb.__version__ + " gradient-boosted trees",
        "features": names,
        "condition_ranges": conditions,
        "path_ranges": paths,
        "hyper_parameters": dict(params(a.seed, "see each model"), rounds=a.rounds, spread_rounds=a.rounds // 2),
        "training": {"file": os.path.basename(a.training), "runs": int(keep.sum()),
                     "families": sorted(set(f for f, k in zip(families, keep) if k)),
                     "seeds": [int(min(seeds)), int(max(seeds))], "clean_share": float(Yt["Clean"].mean()),
                     "dbdt_compliant_share": float(Yt["CompliantNormal"].mean())},
        "validation": validation,
    }
    if REAL in card["training"]["families"]:
        card["training"]["real"] = ("blocks of 30 mm along the centerlines of the Lausanne TOF-MRA label (sub-000) "
                                    "and of VMTK's aorta.mha through MRNav's pipeline: the even blocks trained on, "
                                    "the odd ones validated on (Testing/Python/mrnav_real_vessels.py)")
    if a.leave_out:
        card["training"]["vessel_left_out"] = a.leave_out[0] + ": none of its blocks trained or validated on"
    with open(os.path.join(a.out, "card.json"), "w") as f:
        json.dump(card, f, indent=1, sort_keys=True)
        f.write("\n")
    if not a.no_figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(4.5, 4.5))
        for title, rep in validation.items():
            points = rep["calibration"]
            ax.plot([p["predicted"] for p in points], [p["observed"] for p in points], "o-",
                    label=f"{title}: AUC {rep['auc_clean']:.3f}")
        ax.plot([0, 1], [0, 1], "k:", lw=1)
        ax.set_xlabel("predicted probability of a clean arrival")
        ax.set_ylabel("observed share of clean arrivals")
        ax.legend(fontsize=7, loc="upper left")
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "calibration.png"), dpi=110)
    for title, rep in validation.items():
        print(f"{title}: {rep['runs']} runs, AUC {rep['auc_clean']:.3f}, median relative error of the time "
              f"{rep['median_relative_error_time']:.3f}, of the RMS error {rep['median_relative_error_rms']:.3f}")


if __name__ == "__main__":
    main()
