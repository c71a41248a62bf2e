# SPDX-License-Identifier: BSD-3-Clause
"""--screen: the Navigation Predictor on every scenario first, the simulator on the chosen ones,
and how the two compare; and the reachability atlas, which ranks the outlets by what they take."""
import statistics

import mrnav
from mrnav import pipeline


PREDICTED = ("CleanArrivalProbability", "PredictedTimeToTarget", "PredictedRMSError")


RANGE = "PredictedTimeToTargetRange"


def screen(path, line_count, options):
    """--screen: the Navigation Predictor on every line x flow x Tp x profile, one record each,
    with the prediction (or the predictor's refusal, as outside its training) and whether it is
    simulated: the --screen-top most likely to arrive cleanly, those in --screen-band and the
    refused ones are; the others are answered by the prediction."""
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    config = options.config
    records = []
    for flow in options.flows:
        waveform = pipeline.waveform(flow, config)
        for tp in options.tracking_periods:
            for profile in options.scanner_profiles:
                proxy = pipeline.predict(path, waveform, config, tp, ScannerProfile=profile)
                data, errors = mrnav.update(proxy)
                cells = data.GetCellData()
                columns = {} if errors else {n: vtk_to_numpy(cells.GetArray(n)) for n in PREDICTED + (RANGE,)}
                for line in range(line_count):
                    record = {"Line": line, "ScannerProfile": profile, "Flow": flow, "TrackingPeriod": tp}
                    if errors:
                        record["Refused"] = errors[0]
                    else:
                        record.update({n: float(columns[n][line]) for n in PREDICTED})
                        record[RANGE] = columns[RANGE][line].tolist()
                        record["LimitedMostBy"] = cells.GetAbstractArray("LimitedMostBy").GetValue(line)
                    records.append(record)
                simple.Delete(proxy)
        simple.Delete(waveform)
    low, high = options.screen_band
    ranked = sorted((r for r in records if "Refused" not in r), key=lambda r: -r["CleanArrivalProbability"])
    top = {id(r) for r in ranked[:options.screen_top]}
    for r in records:
        p = r.get("CleanArrivalProbability")
        r["Screen"] = ("simulated: outside the predictor's training" if p is None else
                       "simulated: a top candidate" if id(r) in top else
                       "simulated: borderline" if low <= p <= high else
                       "predicted clean, not simulated" if p > high else "predicted not clean, not simulated")
        r["Simulated"] = r["Screen"].startswith("simulated")
    return records


def scenario_key(record):
    return record["Line"], record["ScannerProfile"], record["Flow"], record["TrackingPeriod"]


def compare_screen(screened, scenarios):
    """Writes each simulated scenario's outcome beside its prediction."""
    simulated = {scenario_key(s): s for s in scenarios}
    for record in screened:
        run = simulated.get(scenario_key(record))
        if run is not None:
            record["SimulatedClean"] = bool(run["Reached"] and not run["WallContacts"] and not run["CorridorViolations"])
            record["TimeToTarget"] = run["TimeToTarget"] if run["Reached"] else None
            record["RMSError"] = run["RMSError"]


def simulated_and_predicted(screened):
    """The screened scenarios with both a prediction and a simulation."""
    return [r for r in screened if "SimulatedClean" in r and "CleanArrivalProbability" in r]


def screen_agreement(screened):
    """How the predictions of the simulated scenarios compare with their simulations."""
    compared = simulated_and_predicted(screened)
    timed = [r for r in compared if r["TimeToTarget"]]
    errors = [abs(r["PredictedTimeToTarget"] - r["TimeToTarget"]) / r["TimeToTarget"] for r in timed]
    return {"simulated": len(compared), "not_simulated": sum(not r["Simulated"] for r in screened),
            "agree_at_one_half": sum((r["CleanArrivalProbability"] >= 0.5) == r["SimulatedClean"] for r in compared),
            "median_relative_error_time": statistics.median(errors) if errors else None}


def reachability_atlas(lines, profiles, predicted):
    """The reachability atlas: per outlet (each line's end), what it takes from the injection
    point — the gradient the Navigability Map requires on the first profile, whether each profile
    is navigable, and the Navigation Predictor's clean-arrival probability under each of the
    study's flows and tracking periods on the first profile (None where it refused the line,
    with its reason) — sorted by the gradient it requires, then by the least probability."""
    first = profiles[0]
    atlas = []
    for index, line in enumerate(lines):
        mine = [r for r in predicted if r["Line"] == index and r["ScannerProfile"] == first]
        probability = {f"{r['Flow']}, Tp {r['TrackingPeriod']:g} s": r.get("CleanArrivalProbability") for r in mine}
        known = [p for p in probability.values() if p is not None]
        atlas.append({"line": index, "outlet_mm": [float(c) for c in line["points"][-1]],
                      "length_mm": line["length_mm"], "min_radius_mm": float(min(line["radius"])),
                      "flow_share": line["outlet_flow_share"],
                      "required_max_gradient_mT_per_m": line["requirements"]["RequiredMaxGradient"],
                      "navigable": {p: bool(line["navigability"][p]["Navigable"]) for p in profiles},
                      "predicted_on": first, "clean_arrival_probability": probability,
                      "least_clean_arrival_probability": min(known) if known else None,
                      "predictor_refused": next((r["Refused"] for r in mine if "Refused" in r), None)})
    atlas.sort(key=lambda a: (a["required_max_gradient_mT_per_m"], -(a["least_clean_arrival_probability"] or 0.0)))
    return atlas

