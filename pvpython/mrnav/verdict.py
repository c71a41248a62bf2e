# SPDX-License-Identifier: BSD-3-Clause
"""The study's verdict: each scenario (line x flow x Tp x scanner profile) as a probability.

One run of a system this sensitive is not a verdict: a systole's timing, the patient's flow and
heart rate, the sphere's tolerance and the lumen's half voxel each move it. So every scenario
that is simulated is also run `runs` times over what a procedure does not control (the Ensemble
Study's Uncertainty mode: mean flow, heart rate and magnetisation within their fractions, the
lumen radius within half a voxel, the release phase over the cycle, a new tracking-noise
sequence each run), and its clean-arrival probability (reached, no time step in contact with the
wall) comes with its Wilson 95 % interval; a scenario whose interval straddles its answer is run
on, its draws doubled, until it is decided or has `most_runs`. A line is navigable on a profile
when the interval's lower bound is at least the probability level in every one of its scenarios,
not navigable when an upper bound is below one half (or the Navigability Map says it cannot be
done, and neither the simulator's confirmation nor the scenarios themselves find the profile's
limit enough), and "uncertain" in between, with what it would take to decide.
"""
import math

Z95 = 1.959963984540054  # the two-sided 95 % normal quantile of the Wilson interval
NOT_NAVIGABLE_BELOW = 0.5  # an upper bound below this: more likely lost than not
ENSEMBLE_BUDGET = 100000  # runs per line and profile: the Ensemble Study's MaximumEnsembleRuns


def wilson(clean, runs, z=Z95):
    """The Wilson score interval (low, high) of `clean` of `runs`: the Ensemble Study's own
    (WilsonInterval), for counts merged over several of its ensembles."""
    p, z2 = clean / runs, z * z
    centre = (p + z2 / (2 * runs)) / (1 + z2 / runs)
    half = z / (1 + z2 / runs) * math.sqrt(p * (1 - p) / runs + z2 / (4 * runs * runs))
    return max(0.0, centre - half), min(1.0, centre + half)


def decided(record, level):
    """Whether a scenario's interval settles its answer: below one half, or at least the level."""
    low, high = record["clean_interval"]
    return high < NOT_NAVIGABLE_BELOW or low >= level


def runs_to_decide(probability, level, most=ENSEMBLE_BUDGET):
    """How many runs would decide a scenario if its clean share stayed `probability`: lift the
    interval's lower bound to `level` (a share above it) or bring its upper bound below one half
    (a share below one half); None for a share in between, which more runs never decide."""
    if probability > level:
        settled = lambda runs: wilson(probability * runs, runs)[0] >= level
    elif probability < NOT_NAVIGABLE_BELOW:
        settled = lambda runs: wilson(probability * runs, runs)[1] < NOT_NAVIGABLE_BELOW
    else:
        return None
    runs = 1
    while runs <= most and not settled(runs):
        runs *= 2
    low, high = runs // 2, runs
    while high - low > 1:
        middle = (low + high) // 2
        (low, high) = (low, middle) if settled(middle) else (middle, high)
    return high if high <= most else None


def ensemble(path, index, profile, config, flows, periods, uncertainty, lumen_radius, first=0, runs=None,
             max_gradient=None):
    """Line `index` on `profile` (with `max_gradient`, mT/m, at that limit) under every flow x Tp
    given, `runs` (config.runs) times each over the procedure's uncertainty, from draw `first` of
    the seed's sequence: {(flow, tp): {runs, clean, wall_contact, not_reached, clean_probability,
    clean_interval}}. The runs are spread over the cores, and over the server's MPI processes."""
    import mrnav
    from mrnav import pipeline
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    proxy = pipeline.uncertainty_ensemble(path, index, profile, config, flows, periods, uncertainty, lumen_radius,
                                          first, runs, max_gradient)
    mrnav.update_or_raise(proxy, f"the uncertainty ensemble of line {index} on {profile}")
    summary = simple.servermanager.Fetch(proxy, idx=1)
    simple.Delete(proxy)
    column = {name: vtk_to_numpy(summary.GetColumnByName(name)) for name in
              ("TrackingPeriod", "Runs", "Clean", "WallContact", "NotReached", "CleanProbability", "CleanIntervalLow",
               "CleanIntervalHigh")}
    names = summary.GetColumnByName("Flow")
    result = {}
    for row in range(summary.GetNumberOfRows()):
        c = {name: float(values[row]) for name, values in column.items()}
        result[(names.GetValue(row), c["TrackingPeriod"])] = {
            "runs": int(c["Runs"]), "clean": int(c["Clean"]), "wall_contact": int(c["WallContact"]),
            "not_reached": int(c["NotReached"]), "clean_probability": c["CleanProbability"],
            "clean_interval": [c["CleanIntervalLow"], c["CleanIntervalHigh"]]}
    return result


def decide(path, record, config, uncertainty, lumen_radius):
    """A scenario whose interval straddles its answer, run on (its draws doubled each time, the
    earlier ones kept: the draws are one sequence) until it is decided or has config.most_runs."""
    while not decided(record, config.probability_level) and record["runs"] < config.most_runs:
        more = min(record["runs"], config.most_runs - record["runs"])
        key = (record["Flow"], record["TrackingPeriod"])
        extra = ensemble(path, record["Line"], record["ScannerProfile"], config, [key[0]], [key[1]], uncertainty,
                         lumen_radius, first=record["runs"], runs=more)[key]
        for count in ("runs", "clean", "wall_contact", "not_reached"):
            record[count] += extra[count]
        record["clean_probability"] = record["clean"] / record["runs"]
        record["clean_interval"] = list(wilson(record["clean"], record["runs"]))


def _where(s):
    return f"line {s['Line']}, {s['Flow']} flow, Tp {s['TrackingPeriod']:g} s"


def _map_reasons(index, line, profile, simulated_clean):
    """What the Navigability Map rules out on `profile`: the sphere that does not fit, the weight the
    gradients cannot hold, and the gradient it lacks unless the simulator says otherwise — its
    confirmation arrives cleanly within the profile's limit, or every scenario of the line was
    simulated clean at the level (`simulated_clean`): the map's force balance at the flow's peak can
    ask more than the simulator needs, and a note then says so. (reasons, notes)"""
    nav = line["navigability"][profile]
    reasons = []
    if not nav["FitsNarrowestLumen"]:
        reasons.append(f"line {index}: the sphere does not fit where the lumen is as narrow as its uncertainty allows "
                       f"({nav['narrowest_radius_mm']:.2f} mm at its narrowest, less {nav['lumen_uncertainty_mm']:.2f})")
    elif not nav["Fits"]:
        reasons.append(f"line {index}: the sphere does not fit through the corridor everywhere")
    found = line.get("requirements", {}).get("confirmation", {}).get("required_max_gradient_mT_per_m")
    confirmed = found is not None and found <= nav["MaxGradient"]
    if not nav["CanLevitate"]:
        reasons.append(f"line {index}: the gradients cannot hold the sphere against gravity")
    elif not nav["Navigable"] and (confirmed or simulated_clean):
        simulator = (f"the simulator's hardest scenario is clean at the probability level with {found:.0f} mT/m"
                     if confirmed else "every scenario simulated is clean at the probability level")
        return reasons, [f"line {index}: the map asks {nav['RequiredMaxGradient']:.0f} mT/m per axis, more than "
                         f"{nav['MaxGradient']:.0f}, but {simulator}: the map's force balance at the flow's peak is "
                         "the more cautious here, and the scenarios decide"]
    elif not nav["Navigable"]:
        fraction = nav["RequiredFlowFraction"]
        flow = (f"or the flow cut to {100 * fraction:.0f} % upstream" if fraction > 0 else
                "and no cut of the flow suffices")
        swept = nav["SweptLength"]
        where = []
        if nav["NonNavigableLength"] > swept:
            where.append(f"{nav['NonNavigableLength'] - swept:.1f} mm need more than the maximum gradient (worst "
                         f"margin {nav['WorstMargin']:.1f} mT/m at {nav['WorstAbscissa']:.1f} mm)")
        if swept > 0:
            where.append(f"{swept:.1f} mm are swept on by the flow however hard the scanner brakes")
        reasons.append(f"line {index}: {' and '.join(where)}; it would take {nav['RequiredMaxGradient']:.0f} mT/m "
                       f"per axis, {flow}")
    return reasons, []


def _what_gradient_does(line):
    """What the simulator's confirmation at the probability level says a stronger gradient would do."""
    confirmation = line.get("requirements", {}).get("confirmation")
    if not confirmation or not confirmation["runs"]:
        return "a stronger gradient or a slower plan might make it navigable"
    found = confirmation["required_max_gradient_mT_per_m"]
    if found is not None:
        return f"a gradient of {found:.0f} mT/m per axis makes its hardest scenario clean at that level"
    best = max(confirmation["runs"], key=lambda r: r["clean_probability"])
    strongest = max(r["max_gradient_mT_per_m"] for r in confirmation["runs"])
    return (f"a stronger gradient alone does not: up to {strongest:.0f} mT/m its hardest scenario is clean in at most "
            f"{best['clean']} of {best['runs']} runs; a slower plan or faster tracking might")


def _what_a_flow_cut_does(index, line, profile):
    """What the simulator's flow-cut confirmation at the probability level says of a line that is not
    navigable on `profile` as it is, in its least clean scenario (None when it was not run)."""
    cut = line.get("requirements", {}).get("flow_fraction_confirmation", {}).get(profile)
    if not cut or not cut["runs"]:
        return None
    where = f"line {index}, {cut['flow']} flow, Tp {cut['tracking_period_s']:g} s"
    found = cut["required_flow_fraction"]
    if found is None:
        lowest = min(r["flow_fraction"] for r in cut["runs"])
        return f"{where}: no cut of the flow down to {100 * lowest:.0f} % upstream makes it clean at that level"
    if found < 1.0:
        return (f"{where}: a cut of the flow upstream to {100 * found:.0f} % (a balloon occlusion) makes it clean at "
                "that level")
    return (f"{where}, its least clean simulated scenario, is clean at that level with the full flow: no cut is "
            "needed there")


def _combined(answers):
    """True when every answer is, False when any is, else "uncertain"."""
    return False if False in answers else True if all(a is True for a in answers) else "uncertain"


def verdict(lines, scenarios, safety_mode, profile, level, screened=()):
    """On one scanner profile: per line `navigable` (True, False or "uncertain") from the map and its
    scenarios' clean-arrival intervals (the screened scenarios that were not simulated: as the
    Navigation Predictor says), the profile's own the same over its lines; safe when every
    simulated scenario's nominal run keeps within the IEC mode asked for (normal mode when the ramps
    are not planned). `reasons` say why a line is not navigable or a run not safe; `undecided`
    what it would take to decide an uncertain scenario."""
    unnavigable, unsafe, undecided, notes, per_line = [], [], [], [], []
    mode = "FirstLevel" if safety_mode == "FirstLevel" else "Normal"
    for index, line in enumerate(lines):
        mine = [s for s in scenarios if s["ScannerProfile"] == profile and s["Line"] == index]
        unsimulated = any(r["ScannerProfile"] == profile and r["Line"] == index and not r["Simulated"]
                          for r in screened)
        simulated_clean = bool(mine) and not unsimulated and all(s["clean_interval"][0] >= level for s in mine)
        hard, told_by_map = _map_reasons(index, line, profile, simulated_clean)
        answers = [False] if hard else []
        unnavigable += hard
        notes += told_by_map
        for s in mine:
            p, (low, high), runs = s["clean_probability"], s["clean_interval"], s["runs"]
            told = (f"{_where(s)}: clean in {s['clean']} of {runs} runs over the procedure's uncertainty "
                    f"(p = {p:.2f}, 95 % interval {low:.2f}-{high:.2f}; {s['wall_contact']} touched the wall, "
                    f"{s['not_reached']} did not arrive)")
            if high < NOT_NAVIGABLE_BELOW:
                answers.append(False)
                unnavigable.append(told)
            elif low >= level:
                answers.append(True)
            else:
                answers.append("uncertain")
                more = runs_to_decide(p, level)
                undecided.append(told + (
                    f": about {more} runs in all would decide it, if its share holds" if more else
                    f": its share lies between one half and {level:g}, which more runs never decide; "
                    + _what_gradient_does(line)))
        for r in (r for r in screened if r["ScannerProfile"] == profile and r["Line"] == index and not r["Simulated"]):
            if r["Screen"].startswith("predicted not clean"):
                answers.append(False)
                unnavigable.append(f"line {index}, {r['Flow']} flow, Tp {r['TrackingPeriod']:g} s: predicted not "
                                   f"to arrive cleanly (probability {r['CleanArrivalProbability']:.2f}, limited most "
                                   f"by {r['LimitedMostBy']}; not simulated)")
        per_line.append(_combined(answers))
        cut = _what_a_flow_cut_does(index, line, profile) if per_line[-1] is not True else None
        if cut:
            notes.append(cut)
    for s in (s for s in scenarios if s["ScannerProfile"] == profile):
        if s[f"Compliant{mode}"] != "yes":
            unsafe.append(f"{_where(s)}: dB/dt exceeds the IEC {mode} limit (margin {s[f'WorstMargin{mode}']:.1f} T/s)")
    predicted = [r for r in screened if r["ScannerProfile"] == profile and not r["Simulated"]]
    if predicted:
        notes.append(f"{len(predicted)} scenario(s) answered by the Navigation Predictor alone: not simulated, "
                     "their dB/dt not checked")
    return {"navigable": _combined(per_line), "lines_navigable": per_line, "safe": not unsafe, "iec_mode": mode,
            "probability_level": level, "reasons": unnavigable + unsafe, "undecided": undecided, "notes": notes}


UNCERTAINTY = {  # the procedure's uncertainty the ensemble draws from (study file: "uncertainty")
    "mean_flow": 0.15,          # fraction of the mean flow, +-
    "heart_rate": 0.10,         # fraction of the heart rate, +-
    "magnetization": 0.05,      # fraction of the sphere's magnetisation, +-
    "lumen_radius_voxels": 0.5,  # +- this many of the image's mean voxel (0 for a centerline: no voxel)
    "release_phase": True,      # the release phase over the whole cardiac cycle
    "tracking_noise_mm": 0.2,   # standard deviation per axis of the tracked position
}


def check_uncertainty(uncertainty, config):
    """One sentence for a range that is negative or would make a flow, rate or magnetisation zero,
    a level outside (0, 1), too few runs, or an ensemble beyond the Ensemble Study's budget, as
    ValueError (the study says it as its StudyError)."""
    unknown = sorted(set(uncertainty) - set(UNCERTAINTY))
    if unknown:
        raise ValueError(f"the uncertainty has the unknown key {unknown[0]!r}; the keys are {', '.join(UNCERTAINTY)}.")
    for key in ("mean_flow", "heart_rate", "magnetization"):
        value = uncertainty[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value < 1:
            raise ValueError(f"the uncertainty {key} is {value!r}: give a fraction from 0 up to (not including) 1; "
                             "at 1 or more a run's value would be zero or negative.")
    for key in ("lumen_radius_voxels", "tracking_noise_mm"):
        value = uncertainty[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value < math.inf:
            raise ValueError(f"the uncertainty {key} is {value!r}: give a finite number >= 0.")
    if not isinstance(uncertainty["release_phase"], bool):
        raise ValueError(f"the uncertainty release_phase is {uncertainty['release_phase']!r}: give true or false.")
    if not 0 < config.probability_level < 1:
        raise ValueError(f"--probability-level {config.probability_level:g} must be a probability strictly between "
                         "0 and 1 (0.9: a clean arrival in at least nine procedures of ten).")
    if not 1 <= config.runs <= config.most_runs:
        raise ValueError(f"--runs {config.runs} must be at least 1 run per scenario (35 clean of 35 is the least "
                         f"that shows 0.9) and no more than --most-runs ({config.most_runs}).")
    total = config.most_runs * len(config.flows) * len(config.tracking_periods)
    if total > ENSEMBLE_BUDGET:
        raise ValueError(f"--most-runs {config.most_runs} allows {total} runs per line and profile, more than the "
                         f"budget of {ENSEMBLE_BUDGET}; give fewer runs, flows or tracking periods.")

