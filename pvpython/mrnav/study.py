# SPDX-License-Identifier: BSD-3-Clause
"""The MRNav planning study: `pvpython -m mrnav.study [options]` (pvpython/ on PYTHONPATH).

From an angiogram, a start point and one or more targets (mm, the image's LPS frame; without
targets, every outlet of the vessel tree reached from the start; without a start, the inlet of the
largest tree, the end whose own branch is the widest), or a saved study file, or a
centerline: Medical Image Reader -> Vessel Segmentation (the component holding the start) ->
Centerline Extraction (start to every target or outlet) -> Centerline PCHIP -> Virtual
Fixture Tube -> Navigability Map -> the navigation of the sphere along every line under each
flow and tracking period asked for -> dB/dt against IEC 60601-2-33. With no arguments it runs
Data/phantom-study.json: the bundled synthetic angiogram, its inlet and both outlets.

Written into the output folder:
  study.pvsm                a ParaView state: vessel surface, the white intended path and
                            corridor, the red actual paths and the sphere animated over time
  view.png                  the 3-D view of that state
  study.json                inputs, software versions, per-line geometry and navigability,
                            the geometry of every branch (split at the bifurcations), every
                            scenario's results, the reachability atlas ("atlas": per outlet,
                            sorted by the gradient it requires, with each profile's answer and
                            the predictor's clean-arrival probabilities), the outlets left out
                            because the sphere does not fit on the way ("too_narrow": each
                            outlet, the narrowest lumen radius and where) and the verdict
  atlas.png                 every line coloured by the gradient each point needs, each outlet
                            numbered by its rank in the atlas
  path.vtp, centerline-geometry.csv, curvature.png   the planned path and its geometry
  figures/line-N/           required-gradient.png (what the line takes against each scanner's
                            limit, with the simulator's confirmation); PROFILE/: the seed's
                            figures, CSVs, safety-summary.csv and report.html per scanner profile
  screening.png             with --screen: the predictions against the simulations

With --screen the Navigation Predictor answers every scenario first and only the top candidates,
the borderline ones and those it refuses are simulated; study.json's "screening" holds every
prediction beside its simulation, and the verdict takes the others from the predictions.

The folder is written under a temporary name and moved into place when complete, so a failed run
never leaves a folder that looks finished. No file that MRNav did not write is ever deleted: a
new or empty --output is written, one that holds an earlier study gets a numbered folder beside
it (or, with --force, the earlier study's own files replaced), anything else is refused (see
mrnav/output.py). Each line is answered per scanner profile (--scanner-profiles: Clinical, 40 mT/m;
HighGradientInsert, 443 mT/m), with what it would take: the per-axis gradient (the Navigability
Map's estimate, confirmed at the probability level by an ensemble of the hardest scenario at it,
bisecting up to the strongest profile), the largest sphere, and the share of the flow an occlusion must leave. Each simulated scenario is also run over the procedure's uncertainty (mrnav.verdict), and a line
is navigable when its clean-arrival probability's 95 % interval is at least --probability-level
(0.9) in every scenario. Exit
status: 0 navigable and safe on at least one profile, 1 on none (the reasons are in study.json
and on stdout), 2 bad input (one sentence on stderr), 3 the study itself failed (its error on
stderr).
"""
import json
import os
import sys

import mrnav
from mrnav import pipeline, verdict
from mrnav.display import ensure_display
from mrnav.options import (BAD_INPUT, FAILED, NAVIGABLE_AND_SAFE, NOT_NAVIGABLE_OR_UNSAFE, StudyError, check_inputs,
                           parse_arguments)
from mrnav.output import Output, OutputRefused
from mrnav.pictures import plot_atlas, plot_requirements, plot_screening, show_state
from mrnav.screening import compare_screen, reachability_atlas, screen, screen_agreement, scenario_key
from mrnav.stages import (branch_geometry, confirm_flow_fraction, confirm_requirement, hardest_scenario,
                          lumen_radius_uncertainty, navigability, plan_path, progress, write_geometry)
from mrnav.version import VERSION


def connect_server(address):
    """Connects to the pvserver at `address`; the plugin is then loaded on both sides."""
    from paraview import simple
    host, port = address
    if simple.Connect(host, port, timeout=10) is None:
        raise StudyError(f"no pvserver answers at {host}:{port}; start one (e.g. mpiexec -n 2 pvserver "
                         f"--server-port={port}) or leave out --server.")


def run(options, folder):
    from paraview import servermanager
    from mrnav import figures

    steps = 13 if options.screen else 12
    profiles = options.scanner_profiles
    path, data, surface, radius_name = plan_path(options, steps)
    progress(5, steps, "writing path.vtp, centerline-geometry.csv and curvature.png")
    lines = write_geometry(folder, data, radius_name)

    branches = branch_geometry(path, radius_name)

    hardest = hardest_scenario(options)
    progress(6, steps, f"mapping navigability (corridor, required gradient) along every line on {', '.join(profiles)}, "
                       f"at the peak of the {hardest[0]} flow, Tp {hardest[1]:g} s")
    for index, line in enumerate(lines):
        line["navigability"], line["along"] = {}, {}
        for profile in profiles:
            line["navigability"][profile], line["along"][profile] = navigability(path, index, options, profile, hardest,
                                                                                min(line["radius"]))

    ceiling = max(line["navigability"][p]["MaxGradient"] for line in lines for p in profiles)
    progress(7, steps, f"confirming what it would take by simulation (up to {ceiling:.0f} mT/m, {options.runs} runs "
                       f"a limit, clean with probability at least {options.probability_level:g})")
    for index, line in enumerate(lines):
        nav = line["navigability"][profiles[0]]
        line["requirements"] = {"RequiredMaxGradient": nav["RequiredMaxGradient"],
                                "LargestSphereRadius": nav["LargestSphereRadius"],
                                "RequiredFlowFraction": {p: line["navigability"][p]["RequiredFlowFraction"]
                                                         for p in profiles},
                                "confirmation": confirm_requirement(path, index, options,
                                                                    nav["RequiredMaxGradient"], ceiling, hardest)}

    step = 8
    total = len(lines) * len(options.flows) * len(options.tracking_periods) * len(profiles)
    screened = []
    if options.screen:
        progress(step, steps, f"screening: the Navigation Predictor on all {total} scenarios")
        screened = screen(path, len(lines), options)
        step += 1
    chosen = {scenario_key(r) for r in screened if r["Simulated"]}
    scenarios = []
    periods = ", ".join(f"{tp:g}" for tp in options.tracking_periods)
    progress(step, steps, f"navigating: {len(chosen) if options.screen else total} of {total} runs ({len(lines)} "
                          f"line(s) x {', '.join(options.flows)} x Tp {periods} s x {', '.join(profiles)}), with dB/dt")
    for index in range(len(lines)):
        for profile in profiles:
            only = {(f, tp) for (i, p, f, tp) in chosen if (i, p) == (index, profile)} if options.screen else None
            if only == set():
                continue  # every scenario of this line and profile was answered by the predictor
            results, waveforms = pipeline.run_scenarios(path, options.config, index, profile, only)
            rows = figures.write_figures(os.path.join(folder, "figures", f"line-{index}", profile), data, results,
                                         waveforms, options.safety_mode, path_index=index)
            scenarios += [dict(zip(["Line", "ScannerProfile"] + figures.SUMMARY_COLUMNS, [index, profile] + row))
                          for row in rows]
    step += 1
    progress(step, steps, f"the verdict as a probability: each of the {len(scenarios)} scenarios {options.runs} times "
                          f"over the procedure's uncertainty (up to {options.most_runs} until decided)")
    lumen = lumen_radius_uncertainty(options)
    for index in range(len(lines)):
        for profile in profiles:
            mine = [s for s in scenarios if (s["Line"], s["ScannerProfile"]) == (index, profile)]
            if not mine:
                continue
            flows = [f for f in pipeline.FLOWS if any(s["Flow"] == f for s in mine)]
            periods = sorted({s["TrackingPeriod"] for s in mine})
            drawn = verdict.ensemble(path, index, profile, options.config, flows, periods,
                                     options.uncertainty, lumen)
            for s in mine:
                s.update(drawn[(s["Flow"], s["TrackingPeriod"])])
                verdict.decide(path, s, options.config, options.uncertainty, lumen)
    progress(step + 1, steps, "confirming the flow cut that would make each line not navigable as it is clean at "
                              f"the probability level ({options.runs} runs a fraction)")
    as_it_is = {p: verdict.verdict(lines, scenarios, options.safety_mode, p, options.probability_level, screened)
                for p in profiles}
    for index, line in enumerate(lines):
        line["requirements"]["flow_fraction_confirmation"] = cuts = {}
        for profile in (p for p in profiles if as_it_is[p]["lines_navigable"][index] is not True):
            # The line's least clean scenario on the profile (the hardest asked for, if none was simulated).
            worst = min((s for s in scenarios if (s["Line"], s["ScannerProfile"]) == (index, profile)),
                        key=lambda s: s["clean_probability"], default=None)
            scenario = (worst["Flow"], worst["TrackingPeriod"]) if worst else hardest
            cuts[profile] = confirm_flow_fraction(path, index, options, profile, scenario, worst)
        plot_requirements(os.path.join(folder, "figures", f"line-{index}"), index, line, profiles)
    step += 1
    if options.screen:
        compare_screen(screened, scenarios)
        plot_screening(folder, screened)
    atlas = reachability_atlas(lines, profiles, screened if options.screen else screen(path, len(lines), options))
    plot_atlas(folder, lines, atlas, profiles[0], len(options.too_narrow))

    progress(step + 1, steps, "rendering view.png and saving study.pvsm")
    show_state(folder, path, surface, options, len(lines))

    progress(step + 2, steps, "writing study.json")
    answers = {p: verdict.verdict(lines, scenarios, options.safety_mode, p, options.probability_level, screened)
               for p in profiles}
    good = [p for p in profiles if answers[p]["navigable"] is True and answers[p]["safe"]]
    outcome = {"navigable_and_safe_on": good, "profiles": answers,
               "uncertain_on": [p for p in profiles if answers[p]["navigable"] == "uncertain"],
               "exit_status": "0 when navigable (at the probability level) and safe on at least one profile, else 1",
               "reasons": [f"{p}: {r}" for p in profiles for r in answers[p]["reasons"]],
               "undecided": [f"{p}: {r}" for p in profiles for r in answers[p]["undecided"]]}
    study = {
        "inputs": {"image": options.image and os.path.abspath(options.image),
                   "centerline": options.centerline and os.path.abspath(options.centerline),
                   "study": options.study and os.path.abspath(options.study),
                   "start_mm": options.start, "start_from": getattr(options, "start_from", None),
                   "targets_mm": options.target, "flows": options.flows,
                   "tracking_periods_s": options.tracking_periods, "sphere_radius_mm": options.sphere_radius,
                   "gravity_m_per_s2": options.gravity, "safety_mode": options.safety_mode,
                   "scanner_profiles": profiles, "screen": options.screen,
                   "step_length_mm": options.step_length, "curvature_method": options.curvature_method,
                   "smoothing_method": options.smoothing_method, "spline_tolerance_mm": options.spline_tolerance,
                   "smoothing_iterations": options.smoothing_iterations, "radius_array": radius_name,
                   "flow_split": options.config.flow_split,
                   "scales": list(options.scales) or "auto", "threshold": options.threshold or "otsu",
                   "grow_to_edge": options.grow_to_edge, "maximum_growth_mm": options.maximum_growth,
                   "runs": options.runs, "most_runs": options.most_runs,
                   "probability_level": options.probability_level,
                   "flow_scale": options.flow_scale, "mean_flow_rate_ml_per_s": options.config.mean_flow_rate,
                   "ensemble_seed": options.ensemble_seed, "uncertainty": options.uncertainty,
                   "lumen_radius_uncertainty_mm": lumen,
                   "segmentation_used": getattr(options, "segmentation_used", None)},
        "software": {"mrnav": VERSION, "paraview": servermanager.vtkSMProxyManager.GetParaViewSourceVersion(),
                     "plugin": mrnav.plugin_path(),
                     "server": options.server and "%s:%d" % options.server},
        "lines": [{"length_mm": line["length_mm"], "tortuosity": line["tortuosity"],
                   "samples": int(len(line["abscissa"])),
                   "max_curvature_per_mm": float(line["curvature"].max()),
                   "min_radius_mm": float(min(line["radius"])),
                   "outlet_flow_share": line["outlet_flow_share"],
                   "navigability": line["navigability"],
                   "requirements": line["requirements"]} for line in lines],
        "branches": branches,
        "atlas": atlas,
        "too_narrow": options.too_narrow,
        "scenarios": scenarios,
        "screening": {"band": options.screen_band, "top": options.screen_top, "scenarios": screened,
                      "agreement": screen_agreement(screened)} if options.screen else None,
        "verdict": outcome,
    }
    with open(os.path.join(folder, "study.json"), "w") as stream:
        json.dump(study, stream, indent=2)
    return outcome


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        options = parse_arguments(argv)
        check_inputs(options)
        destination = Output(options.output, options.force)  # refused here, before anything runs
        ensure_display(argv, destination)
        if options.server:
            connect_server(options.server)
        mrnav.load_plugin()
        if destination.note:
            print(f"mrnav.study: {destination.note}")
        with destination:
            outcome = run(options, destination.partial)
            output = destination.install(VERSION)
    except (StudyError, OutputRefused, FileNotFoundError, mrnav.PipelineError) as error:
        print(f"mrnav.study: {error}", file=sys.stderr)
        return BAD_INPUT
    except Exception as error:  # a failure of the study itself, not a verdict: say so, and exit 3
        import traceback
        traceback.print_exc()
        print(f"mrnav.study: the study failed ({type(error).__name__}: {error}); no output was written.",
              file=sys.stderr)
        return FAILED
    print(f"Study written to {output}")
    for profile, answer in outcome["profiles"].items():
        navigable = {True: "yes", False: "no"}.get(answer["navigable"], "uncertain")
        print(f"{profile}: navigable {navigable} (clean-arrival probability at least {answer['probability_level']:g}, "
              f"95 % confidence); safe ({answer['iec_mode']} mode): {'yes' if answer['safe'] else 'no'}")
        for reason in answer["reasons"] + answer["notes"]:
            print(f"  - {reason}")
        for case in answer["undecided"]:
            print(f"  ? {case}")
    return NAVIGABLE_AND_SAFE if outcome["navigable_and_safe_on"] else NOT_NAVIGABLE_OR_UNSAFE



if __name__ == "__main__":
    sys.exit(main())
