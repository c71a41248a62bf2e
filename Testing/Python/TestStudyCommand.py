# SPDX-License-Identifier: BSD-3-Clause
"""The main job, `pvpython -m mrnav.study`. With no arguments (the bundled phantom study: the
synthetic angiogram, its inlet and both outlets) every file is there, the pictures are real PNGs
of the expected size, the CSV agrees with the path it wrote, study.json holds both lines, the
twelve scenarios and a verdict whose reasons follow from them, and the state file reloads the
whole pipeline. On the seed vessel without gravity the verdict is navigable and safe, exit 0.
Bad input gives one sentence, exit 2 and no output folder."""
import csv
import json
import os
import shutil
import tempfile

import numpy as np

import mrnav
import mrnav_testing as mt


study = mt.study  # each run on an X server of its own


work = tempfile.mkdtemp(prefix="mrnav-study-test-")
output = os.path.join(work, "out")
run = study("--output", output)
# On failure show the start of stderr (VTK's message), not only the backtrace that ends it.
mt.check(run.returncode in (0, 1), f"the study completes (got {run.returncode}): {run.stderr[:1500]} ... {run.stderr[-500:]}")
mt.check("[12/12]" in run.stdout, "progress is shown")
expected = [".mrnav-output.json", "atlas.png", "centerline-geometry.csv", "curvature.png", "figures", "path.vtp", "study.json",
            "study.pvsm", "view.png"]
mt.check(sorted(os.listdir(output)) == expected if os.path.isdir(output) else False, f"files {expected}")
mt.check(sorted(os.listdir(os.path.join(output, "figures"))) == ["line-0", "line-1"], "figures per line")
for line in ("line-0", "line-1"):
    folder = os.path.join(output, "figures", line)
    mt.check(sorted(os.listdir(folder)) == ["Clinical", "HighGradientInsert", "required-gradient.png"],
             f"{line}: the seed's figures per scanner profile and the required gradient ({os.listdir(folder)})")
    mt.check(os.path.isfile(os.path.join(folder, "Clinical", "report.html")), f"{line}: a report per profile")
mt.check(not [f for f in os.listdir(work) if ".partial-" in f], "no partial folder left behind")

for picture, size in (("view.png", (1200, 800)), ("curvature.png", (800, 600)), ("atlas.png", None),
                      ("figures/line-0/required-gradient.png", (720, 360))):
    dims, spread = mt.picture(os.path.join(output, picture))
    mt.check(size is None or dims == size, f"{picture} is a {size} PNG (got {dims})")
    mt.check(spread > 50, f"{picture} is not a blank image")

path = mt.read_vtp(os.path.join(output, "path.vtp"))
with open(os.path.join(output, "centerline-geometry.csv")) as stream:
    rows = list(csv.DictReader(stream))
mt.check(len(rows) == path.GetNumberOfPoints(), "one CSV row per sample")
ids = np.concatenate(mt.line_ids(path))
for column, values in (("Abscissa_mm", mt.point_array(path, "Abscissa")),
                       ("Curvature_per_mm", mt.point_array(path, "Curvature")),
                       ("Radius_mm", mt.point_array(path, "MaximumInscribedSphereRadius")),
                       ("FlowShare", mt.point_array(path, "FlowShare")),
                       ("X_mm", mt.points(path)[:, 0])):
    got = np.array([float(r[column]) for r in rows])
    mt.check(np.allclose(got, values[ids], rtol=1e-10, atol=1e-12), f"CSV column {column} equals path.vtp")

# The spline removes the voxel staircase: the path's curvature is the vessel's (the true tree's
# through the same resampling), not the image's.
mrnav.load_plugin()
from paraview import simple  # noqa: E402
from mrnav.verdict import wilson  # noqa: E402
truth = simple.CenterlinePCHIP(
    Input=simple.XMLPolyDataReader(FileName=[mrnav.sample_path("phantom-centerline.vtp")]), StepLength=0.1)
true_curvature = np.median(mt.point_array(simple.servermanager.Fetch(truth), "Curvature"))
study_curvature = np.median([float(r["Curvature_per_mm"]) for r in rows])
mt.check(abs(study_curvature - true_curvature) < 0.005,
         f"the path's median curvature {study_curvature:.4f} 1/mm is within 0.005 of the true tree's {true_curvature:.4f}")
print(f"median curvature: study {study_curvature:.4f}, true tree {true_curvature:.4f} 1/mm")

with open(os.path.join(output, "study.json")) as stream:
    result = json.load(stream)
lengths = mt.cell_array(path, "Length")
mt.check(len(result["lines"]) == 2 and np.allclose([l["length_mm"] for l in result["lines"]], lengths),
         "study.json's lengths equal the Length cell array")
# make_phantom.py: a 70 mm trunk (by its y abscissa; its bends add a few mm) and 55 mm branches.
mt.check(120 < lengths.min() and lengths.max() < 135, f"phantom lines are 120-135 mm long ({lengths})")
branches = result["branches"]
mt.check(len(branches) == 4 and sum(b["bifurcation"] for b in branches) == 1 and branches[0]["lines"] == [0, 1],
         f"study.json: the trunk both lines share, one bifurcation, a branch each ({branches})")
mt.check(all(b["length_mm"] > 0 and b["min_radius_mm"] > 0 for b in branches), "each branch has a length and a radius")
scenarios = result["scenarios"]
mt.check(len(scenarios) == 24 and all(r["SafetyMode"] == "Normal" for r in scenarios),
         "24 scenarios (2 lines x 3 flows x 2 Tp x 2 scanner profiles), ramps planned in normal mode")
verdict = result["verdict"]
mt.check_verdict(result, run.returncode)
# The reachability atlas: one entry per outlet, sorted by the gradient it requires, which is the
# line's own requirement; the predictor's probabilities under each of the study's flows and Tp.
atlas = result["atlas"]
needs = [a["required_max_gradient_mT_per_m"] for a in atlas]
mt.check(sorted(a["line"] for a in atlas) == [0, 1] and needs == sorted(needs) and
         all(a["required_max_gradient_mT_per_m"] == result["lines"][a["line"]]["requirements"]["RequiredMaxGradient"] and
             len(a["clean_arrival_probability"]) == 6 and a["predicted_on"] == "Clinical" for a in atlas),
         f"the atlas: each outlet once, sorted by what it takes, with six predictions ({atlas})")
print("atlas: " + "; ".join(f"line {a['line']} {a['required_max_gradient_mT_per_m']:.0f} mT/m, least p "
                              f"{a['least_clean_arrival_probability']}" for a in atlas))
# At the peak of 1 ml/s in the Normal flow the phantom's narrow branches need more than 40 mT/m to hold
# the sphere back: the flow sweeps it on.
clinical = verdict["profiles"]["Clinical"]
mt.check(not clinical["navigable"] and ("need more than the maximum gradient" in clinical["reasons"][0] or
                                        "swept on by the flow" in clinical["reasons"][0]),
         f"the phantom is not navigable on a clinical scanner, and says why ({clinical['reasons'][:1]})")
mt.check("it would take" in clinical["reasons"][0], "the reason says what it would take")
# The phantom's verdict, asserted: navigable and safe on no profile, exit 1. Its trunk's flow divides
# between the branches (Murray: 0.54 and 0.46 of it). The map is taken at the peak of the Normal flow
# (the hardest asked for) and at the narrowest lumen the uncertainty allows (half a 0.5 mm voxel less):
# on the insert it asks more than 443 mT/m for line 0 (about 560; 285 at the lumen as segmented) and
# less for line 1 (about 410). The simulator agrees: line 1 arrives cleanly at the probability level
# in every scenario, line 0 does not (0.8-0.9 of its pulsatile runs), so the insert's answer is no.
insert = verdict["profiles"]["HighGradientInsert"]
shares = [min(mt.point_array(path, "FlowShare")[ids]) for ids in mt.line_ids(path)]
mt.check(all(0.3 < f < 0.7 for f in shares) and abs(sum(shares) - 1) < 0.02 and
         [line["outlet_flow_share"] for line in result["lines"]] == shares and
         all(a["flow_share"] == shares[a["line"]] for a in atlas),
         f"each branch carries its share of the trunk's flow, the two about the whole, as study.json and the "
         f"atlas say ({shares})")
insert_maps = [line["navigability"]["HighGradientInsert"] for line in result["lines"]]
insert_runs = [[s for s in result["scenarios"] if s["ScannerProfile"] == "HighGradientInsert" and s["Line"] == k]
               for k in range(len(result["lines"]))]
mt.check(all(m["lumen_radius_offset_mm"] == -result["inputs"]["lumen_radius_uncertainty_mm"] for m in insert_maps)
         and [m["Navigable"] for m in insert_maps] == [0, 1] and insert_maps[0]["RequiredMaxGradient"] > 443 and
         all(s["clean_interval"][0] >= 0.9 for s in insert_runs[1]) and
         not all(s["clean_interval"][0] >= 0.9 for s in insert_runs[0]),
         f"on the insert, at the narrowest lumen, the map and the simulator agree: line 0 no, line 1 yes "
         f"({[(m['Navigable'], m['RequiredMaxGradient']) for m in insert_maps]})")
mt.check(verdict["navigable_and_safe_on"] == [] and run.returncode == 1 and insert["navigable"] is False and
         insert["lines_navigable"] == [False, True] and any(r.startswith("line 0:") for r in insert["reasons"]),
         f"the phantom's verdict: navigable and safe on no profile, exit 1; on the insert line 1 alone "
         f"({insert['navigable']}, {insert['lines_navigable']}, {insert['reasons'][:1]})")
print(f"phantom verdict: navigable and safe on {verdict['navigable_and_safe_on']}; {clinical['reasons'][0]}")
# ... and what it would take: on the clinical scanner more than its 40 mT/m (less than the insert's
# 443), a sphere that fits, a flow fraction; the map's estimate checked by simulation there first.
for line in result["lines"]:
    needs, maps = line["requirements"], line["navigability"]
    simulated = (needs["confirmation"]["flow"], needs["confirmation"]["tracking_period_s"])
    mt.check(all((m["flow"], m["tracking_period_s"]) == simulated == ("Normal", 0.2) for m in maps.values()),
             f"the map is taken in the scenario the confirmation simulates, the hardest ({simulated}, {maps})")
    mt.check(40 < needs["RequiredMaxGradient"] and 0 < needs["LargestSphereRadius"] <= line["min_radius_mm"] and
             0 <= needs["RequiredFlowFraction"]["Clinical"] < 1 and
             maps["Clinical"]["MaxGradient"] == 40 and maps["HighGradientInsert"]["MaxGradient"] == 443,
             f"what it would take is in study.json ({needs})")
    confirmation = needs["confirmation"]
    runs = confirmation["runs"]
    mt.check(runs and runs[0]["max_gradient_mT_per_m"] == min(needs["RequiredMaxGradient"], 443),
             "the simulator is tried at the map's estimate first, or at the strongest limit where the map asks more")
    # At the probability level: each limit's ensemble meets it when its interval's lower bound does.
    level = confirmation["probability_level"]
    mt.check(level == result["inputs"]["probability_level"] and
             all(r["runs"] == result["inputs"]["runs"] and (r["clean_interval"][0] >= level) == r["meets_level"] and
                 np.allclose(r["clean_interval"], wilson(r["clean"], r["runs"]), atol=1e-9) for r in runs),
             f"each limit tried is an ensemble of the study's runs, judged at its probability level ({runs})")
    found = confirmation["required_max_gradient_mT_per_m"]
    if found is not None:  # bracketed: the level met at the answer, and not just below it (2 %)
        below = [r for r in runs if r["max_gradient_mT_per_m"] < found]
        mt.check(any(r["meets_level"] and r["max_gradient_mT_per_m"] == found for r in runs) and
                 (found == needs["RequiredMaxGradient"] or
                  any(not r["meets_level"] and r["max_gradient_mT_per_m"] >= found / 1.021 for r in below)),
                 f"the confirmed requirement is bracketed by the runs ({runs})")
    else:
        mt.check(not any(r["meets_level"] for r in runs), "no requirement found only when no limit met the level")
        # ... and a scenario that more runs never decide says that a stronger gradient alone does not.
        for answer in verdict["profiles"].values():
            for told in (u for u in answer["undecided"] if u.startswith(f"line {result['lines'].index(line)},")
                         and "more runs never decide" in u):
                mt.check("a stronger gradient alone does not" in told, f"the undecided say what the gradient does ({told})")
    print(f"line requirement: map {needs['RequiredMaxGradient']:.0f} mT/m, simulator {found} mT/m "
          f"({confirmation['flow']} flow, Tp {confirmation['tracking_period_s']} s)")
    # The flow cut at the probability level, on each profile where the line is not navigable as it is
    # (and only there): the full flow first, down by halves, the first that meets the level refined
    # to 10 % towards the one above; the verdict's notes quote it.
    index = result["lines"].index(line)
    cuts = needs["flow_fraction_confirmation"]
    not_navigable = sorted(p for p, a in verdict["profiles"].items() if a["lines_navigable"][index] is not True)
    mt.check("Clinical" in not_navigable and sorted(cuts) == not_navigable,
             f"a flow cut confirmed on each profile where line {index} is not navigable ({sorted(cuts)}, {not_navigable})")
    for profile, cut in cuts.items():
        fractions = [r["flow_fraction"] for r in cut["runs"]]
        fraction = cut["required_flow_fraction"]
        mt.check(fractions[0] == 1.0 and not cut["runs"][0]["meets_level"] and
                 all((r["clean_interval"][0] >= level) == r["meets_level"] for r in cut["runs"]),
                 f"{profile}: the full flow first, each fraction judged at the level ({cut['runs']})")
        if fraction is not None:
            above = [f for f, r in zip(fractions, cut["runs"]) if f > fraction and not r["meets_level"]]
            mt.check(any(r["meets_level"] and f == fraction for f, r in zip(fractions, cut["runs"])) and
                     min(above) <= 1.1 * fraction * 1.0001,
                     f"{profile}: the confirmed flow cut is bracketed to 10 % ({fraction}, {fractions})")
            said = [n for n in verdict["profiles"][profile]["notes"] if n.startswith(f"line {index},")]
            mt.check(said and f"{100 * fraction:.0f} %" in said[0], f"{profile}: the notes say the cut ({said})")
        else:
            mt.check(not any(r["meets_level"] for r in cut["runs"]), f"{profile}: none found only when none met it")
        print(f"line {index} on {profile}: a flow cut to {fraction} at the level ({len(fractions)} fractions tried)")

# The state reopens the pipeline (with the plugin loaded first, as in the GUI).
simple.LoadState(os.path.join(output, "study.pvsm"))
names = {key[0] for key in simple.GetSources()}
wanted = {"Image", "Vessel", "Centerline", "Path", "Corridor", "Navigation0", "Navigation1"}
mt.check(wanted <= names, f"the state holds the whole pipeline {sorted(wanted)} ({sorted(names)})")
reloaded = simple.FindSource("Path")
reloaded.UpdatePipeline()
mt.check(reloaded.GetDataInformation().GetNumberOfPoints() == path.GetNumberOfPoints(), "the state's path re-executes")
simple.FindSource("Navigation0").UpdatePipelineInformation()
steps = simple.GetTimeKeeper().TimestepValues
mt.check(len(steps) > 10, f"the sphere is animated over time ({len(steps)} steps)")

# Only --image and --start: every outlet of the phantom's tree, each a line (the targets' ends, by
# make_phantom.py: one branch towards +x, one towards -x, each beyond y = 100 mm).
outlets_output = os.path.join(work, "outlets")
run = study("--image", mrnav.sample_path("phantom-mra.mha"), "--start=0,1,0", "--flows", "Steady",
            "--tracking-periods", "0.1", "--scanner-profiles", "Clinical", "--output", outlets_output)
mt.check(run.returncode in (0, 1), f"the study with only --image and --start completes: {run.stderr[-1500:]}")
if run.returncode in (0, 1):
    with open(os.path.join(outlets_output, "study.json")) as stream:
        outlets = json.load(stream)
    planned = mt.read_vtp(os.path.join(outlets_output, "path.vtp"))
    ends = sorted(mt.points(planned)[ids[-1]][0] for ids in mt.line_ids(planned))
    mt.check(len(outlets["lines"]) == 2 and outlets["inputs"]["targets_mm"] == [] and ends[0] < -20 and ends[1] > 5
             and outlets["inputs"]["start_from"] == "given" and outlets["inputs"]["start_mm"] == [0, 1, 0],
             f"with only --image and --start, both outlets are planned ({ends})")

# Only --image: the start is the inlet of the largest tree, the trunk's end (make_phantom.py: the
# trunk rises from y = 0 along the axis), and study.json says so; both outlets again.
inlet_output = os.path.join(work, "inlet")
run = study("--image", mrnav.sample_path("phantom-mra.mha"), "--flows", "Steady", "--tracking-periods", "0.1",
            "--scanner-profiles", "Clinical", "--output", inlet_output)
mt.check(run.returncode in (0, 1) and "the tree's inlet at" in run.stdout,
         f"the study with only --image completes and says where it starts: {run.stderr[-1500:]}")
if run.returncode in (0, 1):
    with open(os.path.join(inlet_output, "study.json")) as stream:
        inputs = json.load(stream)["inputs"]
    planned = mt.read_vtp(os.path.join(inlet_output, "path.vtp"))
    ends = sorted(mt.points(planned)[ids[-1]][0] for ids in mt.line_ids(planned))
    offset = float(np.linalg.norm(np.subtract(inputs["start_mm"], (0.0, 1.0, 0.0))))
    mt.check(inputs["start_from"] == "inlet" and offset < 2.0 and ends[0] < -20 and ends[1] > 5,
             f"with only --image, the lines run from the trunk's end ({inputs['start_mm']}, {offset:.2f} mm from "
             f"it) to both outlets ({ends})")

# A sphere wider than one branch's narrowest lumen (0.88 mm; the other's is 1.06): that outlet is
# left out and listed with its narrowest radius, the other planned. (Wider than both: bad input below.)
# The other's lumen less its uncertainty (half of the phantom's 0.5 mm voxel) leaves the sphere no
# room: its map is of the lumen as given, and the sphere's fit rules it out.
narrow_output = os.path.join(work, "narrow")
run = study("--image", mrnav.sample_path("phantom-mra.mha"), "--sphere-radius", "0.95", "--flows", "Steady",
            "--tracking-periods", "0.1", "--scanner-profiles", "Clinical", "--output", narrow_output)
mt.check(run.returncode == 1 and "does not fit on the way to 1 of 2 outlets" in run.stdout,
         f"a sphere too wide for one branch: the study plans the other and says so ({run.stdout[-600:]}, "
         f"{run.stderr[-600:]})")
if run.returncode in (0, 1):
    with open(os.path.join(narrow_output, "study.json")) as stream:
        narrow = json.load(stream)
    left_out = narrow["too_narrow"]
    mt.check(len(narrow["lines"]) == 1 and narrow["lines"][0]["min_radius_mm"] > 0.95 and len(left_out) == 1 and
             left_out[0]["min_radius_mm"] <= 0.95 and left_out[0]["outlet_mm"][0] > 5 and
             narrow["lines"][0]["navigability"]["Clinical"]["lumen_radius_offset_mm"] == 0 and
             narrow["lines"][0]["navigability"]["Clinical"]["FitsNarrowestLumen"] == 0 and
             narrow["lines"][0]["min_radius_mm"] - 0.25 <= 0.95 and
             any(r.startswith("line 0: the sphere does not fit where the lumen is as narrow as its uncertainty allows")
                 and "less 0.25)" in r for r in narrow["verdict"]["profiles"]["Clinical"]["reasons"]) and
             [a["line"] for a in narrow["atlas"]] == [0],
             f"the branch too narrow for the sphere is left out and listed ({left_out}, {len(narrow['lines'])} line)")

# The verdict as a probability: the phantom at 0.99 and 1.01 of its mean flow gives the same
# answer per scanner profile and per line and the same exit status (the draws are common to both,
# and a scenario whose interval straddles its answer is run on until it is decided).
for scale in ("0.99", "1.01"):
    scaled_output = os.path.join(work, f"scaled-{scale}")
    scaled = study("--flow-scale", scale, "--output", scaled_output)
    with open(os.path.join(scaled_output, "study.json")) as stream:
        scaled_study = json.load(stream)
    mt.check_verdict(scaled_study, scaled.returncode)
    answers = {p: (a["navigable"], a["lines_navigable"]) for p, a in scaled_study["verdict"]["profiles"].items()}
    mt.check(answers == {p: (a["navigable"], a["lines_navigable"]) for p, a in verdict["profiles"].items()} and
             scaled.returncode == 1 and scaled_study["inputs"]["mean_flow_rate_ml_per_s"] == float(scale),
             f"--flow-scale {scale}: the same verdict per profile and line ({answers}), exit 1")
    print(f"--flow-scale {scale}: " + "; ".join(f"{p} {a['navigable']} (lines {a['lines_navigable']})"
                                                  for p, a in scaled_study["verdict"]["profiles"].items()))

# The seed's vessel without gravity, in every flow: navigable and safe, exit 0. At the Normal flow's
# peak the map asks more than the clinical 40 mT/m (about 63: the flow sweeps the sphere on there),
# but the simulator's hardest scenario is clean at the level with far less, and the verdict says so.
seed_output = os.path.join(work, "seed")
run = study("--centerline", mrnav.sample_path("seed-path.vtp"), "--gravity=0,0,0", "--output", seed_output)
with open(os.path.join(seed_output, "study.json")) as stream:
    seed_study = json.load(stream)
seed_verdict, seed_line = seed_study["verdict"], seed_study["lines"][0]
mt.check_verdict(seed_study, run.returncode)
mt.check(run.returncode == 0 and seed_verdict["navigable_and_safe_on"] == ["Clinical", "HighGradientInsert"] and
         not any(a["reasons"] for a in seed_verdict["profiles"].values()),
         f"the seed vessel without gravity is navigable and safe on both scanners, exit 0 (got {run.returncode}, "
         f"{seed_verdict})")
found = seed_line["requirements"]["confirmation"]["required_max_gradient_mT_per_m"]
mt.check(not seed_line["navigability"]["Clinical"]["Navigable"] and found is not None and found <= 40 and
         any(n.startswith("line 0: the map asks") for n in seed_verdict["profiles"]["Clinical"]["notes"]),
         f"where the map is the more cautious, the simulator's confirmation decides and the notes say so "
         f"({found}, {seed_verdict['profiles']['Clinical']['notes']})")

# The output folder: an earlier study gets a numbered folder beside it, --force replaces it, and a
# user's file survives every way of naming the output (the rule itself: TestStudyOutput.py).
seed = ["--centerline", mrnav.sample_path("seed-path.vtp"), "--gravity=0,0,0", "--flows", "Steady",
        "--tracking-periods", "0.1"]
run = study(*seed, "--output", seed_output)
mt.check(run.returncode == 0 and f"writing {seed_output}-2 instead" in run.stdout and
         os.path.isfile(os.path.join(seed_output + "-2", "study.json")) and
         os.path.isfile(os.path.join(seed_output, "figures", "line-0", "Clinical", "report.html")),
         f"a second study beside the first, which is kept, and says where ({run.returncode}, {run.stdout[-300:]}, "
         f"{run.stderr[:600]})")
run = study(*seed, "--output", seed_output, "--force")
with open(os.path.join(seed_output, "study.json")) as stream:
    replaced = json.load(stream)
mt.check(run.returncode == 0 and replaced["inputs"]["tracking_periods_s"] == [0.1],
         f"--force replaces the earlier study ({run.returncode}, {run.stderr[:600]})")
user_folder = os.path.join(work, "user")
os.makedirs(user_folder)
user_file = os.path.join(user_folder, "notes.txt")
with open(user_file, "w") as stream:
    stream.write("mine")
with open(os.path.join(seed_output, "notes.txt"), "w") as stream:
    stream.write("mine")
for where, arguments, fragment in ((user_folder, ["--output", user_folder], "MRNav did not write"),
                                   (user_folder, ["--output", user_folder, "--force"], "MRNav did not write"),
                                   (user_folder, ["--output", "."], "MRNav did not write"),
                                   (work, ["--output", user_file], "is a file"),
                                   (work, ["--output", seed_output, "--force"], "notes.txt")):
    run = study(*seed, *arguments, cwd=where)
    mt.check(run.returncode == 2 and fragment in run.stderr,
             f"--output {arguments[1:]}: refused before anything runs, exit 2 ({run.returncode}, {run.stderr[-300:]})")
mt.check(open(user_file).read() == "mine" and os.listdir(user_folder) == ["notes.txt"] and
         os.path.isfile(os.path.join(seed_output, "notes.txt")), "the user's files survive")

# Bad input: one sentence, exit 2, nothing written.
phantom = mrnav.sample_path("phantom-mra.mha")
inlet = ["--image", phantom, "--start=0,1,0"]
outlet = "--target=12.2,122,16.6"
not_a_folder = os.path.join(work, "a-file")
open(not_a_folder, "w").close()


def study_file(name, content):
    path = os.path.join(work, name)
    with open(path, "w") as stream:
        json.dump(content, stream)
    return ["--study", path]


good = {"image": phantom, "start": [0, 1, 0], "targets": [[12.2, 122, 16.6]]}
for arguments, fragment in ((["--image", os.path.join(work, "missing.nii.gz"), "--start=0,0,0", "--target=1,1,1"],
                             "does not exist"),
                            (["--study", os.path.join(work, "missing.json")], "does not exist"),
                            (inlet + ["--target=500,0,0"], "lies outside the image"),
                            (["--image", phantom, "--start=500,0,0", outlet], "lies outside the image"),
                            (inlet + [outlet, "--scales", "1,500,3"], "cannot fit the image"),
                            (["--image", phantom, "--start=-30,20,20", outlet], "is not in a vessel"),
                            (["--image", phantom, "--sphere-radius", "1.2"], "narrows to the Minimum Lumen Radius (1.2 mm)"),
                            (inlet + ["--target=1,2"], "not three comma-separated numbers"),
                            (inlet + [outlet, "--step-length", "-1"], "greater than 0"),
                            (inlet + [outlet, "--output", os.path.join(not_a_folder, "out")],
                             "cannot write the output folder"),
                            (study_file("empty.json", {}), "nothing to plan"),
                            (study_file("typed.json", dict(good, tracking_periods=0.1)), "must be a non-empty list"),
                            (study_file("infinite.json", dict(good, step_length=1e999)), "must be a finite number"),
                            (study_file("typo.json", dict(good, target=[1, 2, 3])), "unknown key 'target'"),
                            (study_file("mode.json", dict(good, safety_mode="Off")), "unknown safety mode"),
                            (study_file("split.json", dict(good, flow_split="Even")), "unknown flow split"),
                            (inlet + [outlet, "--spline-tolerance", "-1"], "must be a length in mm >= 0"),
                            (inlet + [outlet, "--smoothing-iterations", "20"], "applies to --smoothing-method Laplacian"),
                            (inlet + [outlet, "--scales", "3,1,2"], "0 < MIN <= MAX mm and 1 to 20 steps"),
                            (inlet + [outlet, "--scales", "1,x"], "is not auto or MIN,MAX,STEPS"),
                            (study_file("scales.json", dict(good, scales=[1, 2])), "0 < MIN <= MAX mm"),
                            (inlet + [outlet, "--threshold", "-0.5"], "must be a vesselness value > 0"),
                            (inlet + [outlet, "--maximum-growth", "-1"], "must be a length in mm >= 0"),
                            (inlet + [outlet, "--smoothing-method", "Laplacian", "--smoothing-iterations", "1000000000"],
                             "more than 10000 passes"),
                            (inlet + [outlet, "--probability-level", "1"], "strictly between 0 and 1"),
                            (inlet + [outlet, "--flow-scale", "-0.5"], "must be greater than 0"),
                            (inlet + [outlet, "--most-runs", "20000"], "more than the budget"),
                            (inlet + [outlet, "--runs", "400"], "no more than --most-runs"),
                            (study_file("range.json", dict(good, uncertainty={"mean_flow": -0.1})),
                             "from 0 up to (not including) 1"),
                            (study_file("flow.json", dict(good, uncertainty={"mean_flow": 1.2})), "zero or negative"),
                            (study_file("noise.json", dict(good, uncertainty={"tracking_noise_mm": -1})), ">= 0"),
                            (study_file("key.json", dict(good, uncertainty={"flow": 0.1})), "unknown key 'flow'")):
    bad_output = arguments[-1] if "--output" in arguments else os.path.join(work, "bad")
    run = study(*arguments) if "--output" in arguments else study(*arguments, "--output", bad_output)
    message = run.stderr.strip().splitlines()
    mt.check(run.returncode == 2, f"{arguments}: exit 2 (got {run.returncode})")
    mt.check(len(message) == 1 and fragment in message[0], f"{arguments}: one sentence with '{fragment}': {message}")
    mt.check(not os.path.exists(bad_output), f"{arguments}: no output folder")

shutil.rmtree(work, ignore_errors=True)
mt.finish()
