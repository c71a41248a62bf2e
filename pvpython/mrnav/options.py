# SPDX-License-Identifier: BSD-3-Clause
"""The study's options: the command line, the study file and the checks that every input passes
before anything runs (`mrnav.study` reads them; no ParaView here). Every refusal is a StudyError
of one sentence that names the problem and the fix."""
import argparse
import json
import math
import os

import mrnav
from mrnav import pipeline, verdict


NAVIGABLE_AND_SAFE, NOT_NAVIGABLE_OR_UNSAFE, BAD_INPUT, FAILED = 0, 1, 2, 3


CURVATURE_METHODS = ("Smooth", "SeedPCHIP", "Discrete")


SMOOTHING_METHODS = ("Automatic", "None", "Laplacian", "Spline")
FLOW_SPLITS = ("Murray", "Conserved")


SAFETY_MODES = ("None", "Normal", "FirstLevel")


SCANNER_PROFILES = ("Clinical", "HighGradientInsert")  # the presets; their limits live in the plugin


SCREEN_BAND, SCREEN_TOP = (0.1, 0.9), 2  # --screen: the borderline probabilities, the top candidates


# The options that are the study's settings (mrnav.pipeline.StudyConfig, where their defaults are).
CONFIG_OPTIONS = ("flows", "tracking_periods", "sphere_radius", "gravity", "safety_mode", "scanner_profiles",
                  "scales", "threshold", "grow_to_edge", "maximum_growth",
                  "step_length", "curvature_method", "smoothing_method", "spline_tolerance", "smoothing_iterations",
                  "flow_split", "runs", "most_runs", "probability_level", "ensemble_seed")


class StudyError(Exception):
    """Bad input: the message is one sentence that says what is wrong and what to do."""


def point(text):
    """X,Y,Z as three numbers."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != 3:
        raise argparse.ArgumentTypeError(f"'{text}' is not three comma-separated numbers X,Y,Z")
    return values


def server_address(text):
    """HOST:PORT of a running pvserver."""
    host, _, port = text.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise argparse.ArgumentTypeError(f"'{text}' is not HOST:PORT (e.g. localhost:11111)")
    return host, int(port)


class Parser(argparse.ArgumentParser):
    def error(self, message):  # one sentence and exit 2, as for any bad input
        raise StudyError(f"{message} (see --help).")


def parse_arguments(argv):
    d = pipeline.current()
    parser = Parser(prog="pvpython -m mrnav.study", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_argument_group("what to plan (default: --study Data/phantom-study.json)")
    source.add_argument("--study", help="a saved study (JSON: image, start, targets, and any option below)")
    source.add_argument("--image", help="an angiogram: NIfTI, NRRD, MetaImage or a DICOM series")
    source.add_argument("--start", type=point, metavar="X,Y,Z",
                        help="where the sphere starts (mm, the image's LPS frame); write --start=X,Y,Z "
                             "when X is negative (pvpython takes -12.5 for one of its own options); none: "
                             "the inlet of the largest vessel tree, the end whose own branch is the widest")
    source.add_argument("--target", type=point, action="append", metavar="X,Y,Z",
                        help="where it must go (mm); repeat for several targets; none: every outlet of the "
                             "tree reached from the start")
    source.add_argument("--centerline", help="plan on a centerline polydata (.vtp, mm) instead of an image")
    parser.add_argument("--output", default="mrnav-output",
                        help="output folder (default: %(default)s); a new or empty folder is written, a folder "
                             "holding an earlier study gets a new numbered one beside it (NAME-2, ...), any other "
                             "non-empty folder or a file is refused")
    parser.add_argument("--force", action="store_true",
                        help="replace an earlier MRNav study in --output instead (only when the folder holds "
                             "nothing but that study's own files)")
    parser.add_argument("--server", type=server_address, metavar="HOST:PORT",
                        help="run the filters on a running pvserver (e.g. mpiexec -n 4 pvserver "
                             "--server-port=11111) that reads the same paths; MRNav is loaded there too")
    parser.add_argument("--flows", nargs="+", choices=pipeline.FLOWS,
                        help=f"flow presets (default: {' '.join(d.flows)})")
    parser.add_argument("--tracking-periods", type=float, nargs="+",
                        help=f"Tp in s (default: {' '.join(f'{t:g}' for t in d.tracking_periods)})")
    parser.add_argument("--sphere-radius", type=float, help=f"mm (default {d.sphere_radius:g}, the seed's sphere)")
    parser.add_argument("--gravity", type=point, metavar="GX,GY,GZ",
                        help=f"m/s^2 in the image frame (default {','.join(f'{g:g}' for g in d.gravity)}; "
                             "0,9.81,0 is a supine patient, LPS)")
    parser.add_argument("--scanner-profiles", nargs="+", metavar="PROFILE",
                        help=f"scanners to answer for: {', '.join(SCANNER_PROFILES)} (default: "
                             f"{' '.join(d.scanner_profiles)}); the exit status is 0 when the path is navigable "
                             "and safe on at least one of them")
    parser.add_argument("--screen", action="store_true", default=None,
                        help="predict every line x flow x Tp x profile with the Navigation Predictor first and "
                             "simulate only the top candidates, the borderline ones and those outside the "
                             "predictor's training; the others are answered by the prediction")
    parser.add_argument("--screen-band", type=float, nargs=2, metavar=("LOW", "HIGH"),
                        help="--screen: clean-arrival probabilities from LOW to HIGH are borderline and simulated "
                             f"(default: {SCREEN_BAND[0]:g} {SCREEN_BAND[1]:g})")
    parser.add_argument("--screen-top", type=int, metavar="N",
                        help="--screen: the N scenarios most likely to arrive cleanly are simulated too (default: "
                             f"{SCREEN_TOP})")
    probability = parser.add_argument_group("the verdict as a probability (mrnav.verdict)")
    probability.add_argument("--runs", type=int, metavar="N",
                             help=f"runs of each scenario over the procedure's uncertainty (default {d.runs}; "
                                  "35 clean of 35 is the least that shows 0.9)")
    probability.add_argument("--most-runs", type=int, metavar="N",
                             help=f"a scenario whose interval straddles its answer is run on, its runs doubled, up "
                                  f"to N (default {d.most_runs})")
    probability.add_argument("--probability-level", type=float, metavar="P",
                             help=f"a line is navigable when the lower bound of its clean-arrival probability's "
                                  f"95 %% interval is at least P in every scenario (default {d.probability_level:g})")
    probability.add_argument("--flow-scale", type=float, metavar="F",
                             help="every preset's mean flow times F, for sensitivity studies (default 1)")
    probability.add_argument("--ensemble-seed", type=int, metavar="S",
                             help=f"the seed of the uncertainty's draws (default {d.ensemble_seed})")
    parser.add_argument("--safety-mode", choices=SAFETY_MODES,
                        help=f"IEC 60601-2-33 mode the gradient ramps are planned in (default {d.safety_mode})")
    segmentation = parser.add_argument_group("the Vessel Segmentation (an image)")
    segmentation.add_argument("--scales", type=scales, metavar="auto|MIN,MAX,STEPS",
                              help="vesselness scales: auto (the default: from the image, from 1.5 voxels to a "
                                   "third of the largest lumen radius around the start) or sigmas in mm and a "
                                   "number of steps, e.g. 1,15,6")
    segmentation.add_argument("--threshold", type=threshold, metavar="otsu|VALUE",
                              help="vesselness threshold: otsu (the default) or a value")
    segmentation.add_argument("--grow-to-edge", action=argparse.BooleanOptionalAction, default=None,
                              help="grow the vesselness core to the lumen's half-maximum edge (default: on)")
    segmentation.add_argument("--maximum-growth", type=float, metavar="MM",
                              help=f"how far that growth may reach in mm (default {d.maximum_growth:g})")
    parser.add_argument("--step-length", type=float, help=f"resampling step in mm (default {d.step_length:g})")
    parser.add_argument("--curvature-method", choices=CURVATURE_METHODS, help=f"default {d.curvature_method}")
    parser.add_argument("--smoothing-method", choices=SMOOTHING_METHODS,
                        help=f"smoothing of the centerline before the path is fitted (default "
                             f"{d.smoothing_method}; Automatic: for a centerline from the image, the spline at "
                             "the vessel's own scale, 8 radii and at least 12 voxels; none for a given one)")
    parser.add_argument("--spline-tolerance", type=float,
                        help=f"Spline: RMS scatter of the centerline points in mm (default "
                             f"{d.spline_tolerance:g}; 0: from the voxel size, else cross-validation)")
    parser.add_argument("--smoothing-iterations", type=int,
                        help=f"Laplacian: passes of the path (default {d.smoothing_iterations}; needs "
                             "--smoothing-method Laplacian)")
    parser.add_argument("--flow-split", choices=FLOW_SPLITS,
                        help=f"how the inlet's flow divides among the lines of a tree (default {d.flow_split}: as "
                             "the cubes of the branches' radii; Conserved: the whole flow along every line)")
    parser.set_defaults(uncertainty=None)  # a study file's "uncertainty" object; no option of its own
    options = parser.parse_args(argv)
    if not (options.study or options.image or options.centerline):
        options.study = mrnav.sample_path("phantom-study.json")
    if options.study:
        load_study_file(options)
    if options.centerline and options.image:
        raise StudyError("give either an image or a centerline, not both.")
    return fill_defaults(options)


def fill_defaults(options):
    """The study's settings that neither the command line nor the study file gave, from
    mrnav.pipeline's defaults."""
    defaults = pipeline.current()
    for key in CONFIG_OPTIONS:
        if getattr(options, key) is None:
            value = getattr(defaults, key)
            setattr(options, key, list(value) if isinstance(value, tuple) else value)
    options.flow_scale = 1.0 if options.flow_scale is None else options.flow_scale
    options.uncertainty = {**verdict.UNCERTAINTY, **(getattr(options, "uncertainty", None) or {})}
    return options


def scales(text):
    """--scales: auto, or MIN,MAX,STEPS (mm, mm, a count)."""
    if text.strip().lower() == "auto":
        return ()
    try:
        minimum, maximum, steps = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not auto or MIN,MAX,STEPS (e.g. 1,15,6)")
    return [minimum, maximum, steps]


def threshold(text):
    """--threshold: otsu, or a vesselness value > 0."""
    if text.strip().lower() == "otsu":
        return 0.0
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not otsu or a number")


def study_config(options):
    """The checked options as the pipeline's StudyConfig."""
    defaults = pipeline.current()
    return defaults.with_options(mean_flow_rate=defaults.mean_flow_rate * options.flow_scale,
                                 **{key: getattr(options, key) for key in CONFIG_OPTIONS})


def _number(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise StudyError(f"{what} must be a finite number, not {value!r}.")
    return float(value)


def _point(value, what):
    if not isinstance(value, list) or len(value) != 3:
        raise StudyError(f"{what} must be three numbers [x, y, z], not {value!r}.")
    return [_number(v, what) for v in value]


def _list(value, what, item):
    if not isinstance(value, list) or not value:
        raise StudyError(f"{what} must be a non-empty list, not {value!r}.")
    return [item(v, what) for v in value]


def _typed(ok, description):
    """A study-file reader that takes a value when `ok(value)`, else says what it must be."""
    def read(value, what):
        if not ok(value):
            raise StudyError(f"{what} must be {description}, not {value!r}.")
        return value
    return read


_text = _typed(lambda v: isinstance(v, str) and bool(v), "a text")
_flag = _typed(lambda v: isinstance(v, bool), "true or false")
_count = _typed(lambda v: isinstance(v, int) and not isinstance(v, bool) and v >= 0, "a whole number >= 0")
_object = _typed(lambda v: isinstance(v, dict), "an object of named values")


# What a study file may hold: its key, the option it fills, and how its value is read.
STUDY_KEYS = {
    "image": ("image", _text), "centerline": ("centerline", _text), "start": ("start", _point),
    "targets": ("target", lambda v, w: _list(v, w, _point)), "flows": ("flows", lambda v, w: _list(v, w, _text)),
    "tracking_periods": ("tracking_periods", lambda v, w: _list(v, w, _number)),
    "sphere_radius": ("sphere_radius", _number), "gravity": ("gravity", _point), "safety_mode": ("safety_mode", _text),
    "step_length": ("step_length", _number), "curvature_method": ("curvature_method", _text),
    "smoothing_iterations": ("smoothing_iterations", _count), "description": (None, _text),
    "smoothing_method": ("smoothing_method", _text), "spline_tolerance": ("spline_tolerance", _number),
    "flow_split": ("flow_split", _text),
    "scanner_profiles": ("scanner_profiles", lambda v, w: _list(v, w, _text)),
    "screen": ("screen", _flag), "screen_band": ("screen_band", lambda v, w: _list(v, w, _number)),
    "screen_top": ("screen_top", _count),
    "scales": ("scales", lambda v, w: [] if v == "auto" else _list(v, w, _number)),
    "threshold": ("threshold", lambda v, w: 0.0 if v == "otsu" else _number(v, w)),
    "grow_to_edge": ("grow_to_edge", _flag), "maximum_growth": ("maximum_growth", _number),
    "runs": ("runs", _count), "most_runs": ("most_runs", _count), "probability_level": ("probability_level", _number),
    "flow_scale": ("flow_scale", _number), "ensemble_seed": ("ensemble_seed", _count),
    "uncertainty": ("uncertainty", _object),
}


def load_study_file(options):
    """Fills the options a study file gives and the command line does not (paths relative to it)."""
    if not os.path.isfile(options.study):
        raise StudyError(f"the study file {options.study} does not exist; pass --study FILE.json or --image.")
    try:
        with open(options.study) as stream:
            study = json.load(stream)
    except (OSError, ValueError) as error:
        raise StudyError(f"cannot read the study file {options.study} ({error}); it must be JSON.")
    if not isinstance(study, dict):
        raise StudyError(f"the study file {options.study} must hold a JSON object with image, start and targets.")
    unknown = sorted(set(study) - set(STUDY_KEYS))
    if unknown:
        raise StudyError(f"the study file {options.study} has the unknown key {unknown[0]!r}; "
                         f"the keys are {', '.join(STUDY_KEYS)}.")
    folder = os.path.dirname(os.path.abspath(options.study))
    for key, value in study.items():
        option, read = STUDY_KEYS[key]
        value = read(value, f"{key} in {options.study}")
        if key in ("image", "centerline"):
            value = os.path.join(folder, value)
        if option and getattr(options, option) is None:
            setattr(options, option, value)


def check_inputs(options):
    """Every input checked before anything runs (the command line's and a study file's alike)."""
    if not (options.image or options.centerline):
        raise StudyError("nothing to plan: give --image (with --start or none for the tree's inlet, and --target "
                         "or none for every outlet) or --centerline.")
    if options.image:
        if not os.path.exists(options.image):
            raise StudyError(f"the image {options.image} does not exist; pass --image FILE (or a DICOM folder).")
        options.target = list(options.target or [])  # none: every outlet
        for p in ([options.start] if options.start is not None else []) + options.target:  # no start: the inlet
            _point(p, "a start or target point (mm)")
    elif not os.path.isfile(options.centerline):
        raise StudyError(f"the centerline file {options.centerline} does not exist; pass --centerline FILE.vtp.")
    elif not options.centerline.lower().endswith(".vtp"):
        raise StudyError(f"{options.centerline} is not a .vtp polydata file; convert it or pass another.")
    if not (_number(options.step_length, "--step-length") > 0):
        raise StudyError(f"--step-length {options.step_length} must be a length in mm greater than 0.")
    if not (_number(options.sphere_radius, "--sphere-radius") > 0):
        raise StudyError(f"--sphere-radius {options.sphere_radius} must be a radius in mm greater than 0.")
    if not all(tp > 0 for tp in _list(options.tracking_periods, "--tracking-periods", _number)):
        raise StudyError(f"--tracking-periods {options.tracking_periods} must all be greater than 0 s.")
    _point(options.gravity, "--gravity (m/s^2)")
    if _count(options.smoothing_iterations, "--smoothing-iterations") > 10000:
        raise StudyError(f"--smoothing-iterations {options.smoothing_iterations} is more than 10000 passes; "
                         "use --smoothing-method Spline for a smoother path.")
    if options.smoothing_iterations and options.smoothing_method != "Laplacian":
        raise StudyError("--smoothing-iterations applies to --smoothing-method Laplacian; add it, or drop the passes.")
    if options.scales:
        minimum, maximum, steps = options.scales if len(options.scales) == 3 else (0, 0, 0)
        if not (0 < minimum <= maximum and math.isfinite(maximum) and steps == int(steps) and 1 <= steps <= 20):
            raise StudyError(f"--scales {','.join(f'{v:g}' for v in options.scales)} must be MIN,MAX,STEPS with "
                             "0 < MIN <= MAX mm and 1 to 20 steps, or auto.")
    if not (_number(options.threshold, "--threshold") >= 0):
        raise StudyError(f"--threshold {options.threshold:g} must be a vesselness value > 0, or otsu.")
    if not (_number(options.maximum_growth, "--maximum-growth") >= 0):
        raise StudyError(f"--maximum-growth {options.maximum_growth:g} must be a length in mm >= 0.")
    if not (_number(options.spline_tolerance, "--spline-tolerance") >= 0):
        raise StudyError(f"--spline-tolerance {options.spline_tolerance} must be a length in mm >= 0 "
                         "(0: from the voxel size).")
    if not options.screen and (options.screen_band is not None or options.screen_top is not None):
        raise StudyError("--screen-band and --screen-top set how --screen chooses; add --screen, or drop them.")
    options.screen = bool(options.screen)
    options.screen_band = options.screen_band or list(SCREEN_BAND)
    options.screen_top = SCREEN_TOP if options.screen_top is None else options.screen_top
    band = _list(options.screen_band, "--screen-band", _number)
    if len(band) != 2 or not 0.0 <= band[0] <= band[1] <= 1.0:
        raise StudyError(f"--screen-band {' '.join(f'{v:g}' for v in band)} must be two probabilities, "
                         "0 <= LOW <= HIGH <= 1.")
    if _count(options.screen_top, "--screen-top") > 1000:
        raise StudyError(f"--screen-top {options.screen_top} is more than 1000 scenarios; drop --screen to "
                         "simulate every one.")
    if not (_number(options.flow_scale, "--flow-scale") > 0):
        raise StudyError(f"--flow-scale {options.flow_scale:g} must be greater than 0: it multiplies every mean flow, "
                         "and a flow of zero or less has no direction to plan against.")
    _number(options.probability_level, "--probability-level")
    _count(options.runs, "--runs")
    _count(options.most_runs, "--most-runs")
    _count(options.ensemble_seed, "--ensemble-seed")
    options.config = study_config(options)  # once: the stages read it from here
    try:
        verdict.check_uncertainty(options.uncertainty, options.config)
    except ValueError as error:
        raise StudyError(str(error))
    for what, given, choices in (("flow preset", _list(options.flows, "--flows", _text), pipeline.FLOWS),
                                 ("safety mode", [options.safety_mode], SAFETY_MODES),
                                 ("scanner profile", _list(options.scanner_profiles, "--scanner-profiles", _text),
                                  SCANNER_PROFILES),
                                 ("curvature method", [options.curvature_method], CURVATURE_METHODS),
                                 ("smoothing method", [options.smoothing_method], SMOOTHING_METHODS),
                                 ("flow split", [options.flow_split], FLOW_SPLITS)):
        unknown = [g for g in given if g not in choices]
        if unknown:
            raise StudyError(f"unknown {what} {unknown[0]!r}; choose among {', '.join(choices)}.")

