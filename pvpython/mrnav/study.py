"""The MRNav planning study: `pvpython -m mrnav.study [options]` (pvpython/ on PYTHONPATH).

From an angiogram, a start point and one or more targets (mm, the image's LPS frame; without
targets, every outlet of the vessel tree reached from the start), or a saved study file, or a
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
                            the predictor's clean-arrival probabilities) and the verdict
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
Map's estimate, confirmed by simulating the hardest scenario at it and bisecting up to the
strongest profile), the largest sphere, and the share of the flow an occlusion must leave. Each simulated scenario is also run over the procedure's uncertainty (mrnav.verdict), and a line
is navigable when its clean-arrival probability's 95 % interval is at least --probability-level
(0.9) in every scenario. Exit
status: 0 navigable and safe on at least one profile, 1 on none (the reasons are in study.json
and on stdout), 2 bad input (one sentence on stderr), 3 the study itself failed (its error on
stderr).
"""
import argparse
import json
import math
import os
import shutil
import signal
import statistics
import subprocess
import sys

import mrnav
from mrnav import pipeline, verdict
from mrnav.output import Output, OutputRefused
from mrnav.version import VERSION

NAVIGABLE_AND_SAFE, NOT_NAVIGABLE_OR_UNSAFE, BAD_INPUT, FAILED = 0, 1, 2, 3
CURVATURE_METHODS = ("Smooth", "SeedPCHIP", "Discrete")
SMOOTHING_METHODS = ("Automatic", "None", "Laplacian", "Spline")
SAFETY_MODES = ("None", "Normal", "FirstLevel")
SCANNER_PROFILES = ("Clinical", "HighGradientInsert")  # the presets; their limits live in the plugin
SCREEN_BAND, SCREEN_TOP = (0.1, 0.9), 2  # --screen: the borderline probabilities, the top candidates
# The options that are the study's settings (mrnav.pipeline.StudyConfig, where their defaults are).
CONFIG_OPTIONS = ("flows", "tracking_periods", "sphere_radius", "gravity", "safety_mode", "scanner_profiles",
                  "scales", "threshold", "grow_to_edge", "maximum_growth",
                  "step_length", "curvature_method", "smoothing_method", "spline_tolerance", "smoothing_iterations",
                  "runs", "most_runs", "probability_level", "ensemble_seed")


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


def connect_server(address):
    """Connects to the pvserver at `address`; the plugin is then loaded on both sides."""
    from paraview import simple
    host, port = address
    if simple.Connect(host, port, timeout=10) is None:
        raise StudyError(f"no pvserver answers at {host}:{port}; start one (e.g. mpiexec -n 2 pvserver "
                         f"--server-port={port}) or leave out --server.")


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
                             "when X is negative (pvpython takes -12.5 for one of its own options)")
    source.add_argument("--target", type=point, action="append", metavar="X,Y,Z",
                        help="where it must go (mm); repeat for several targets; none: every outlet of the "
                             "tree reached from --start")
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


def _text(value, what):
    if not isinstance(value, str) or not value:
        raise StudyError(f"{what} must be a text, not {value!r}.")
    return value


def _flag(value, what):
    if not isinstance(value, bool):
        raise StudyError(f"{what} must be true or false, not {value!r}.")
    return value


def _count(value, what):
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise StudyError(f"{what} must be a whole number >= 0, not {value!r}.")
    return value


def _object(value, what):
    if not isinstance(value, dict):
        raise StudyError(f"{what} must be an object of named values, not {value!r}.")
    return value


# What a study file may hold: its key, the option it fills, and how its value is read.
STUDY_KEYS = {
    "image": ("image", _text), "centerline": ("centerline", _text), "start": ("start", _point),
    "targets": ("target", lambda v, w: _list(v, w, _point)), "flows": ("flows", lambda v, w: _list(v, w, _text)),
    "tracking_periods": ("tracking_periods", lambda v, w: _list(v, w, _number)),
    "sphere_radius": ("sphere_radius", _number), "gravity": ("gravity", _point), "safety_mode": ("safety_mode", _text),
    "step_length": ("step_length", _number), "curvature_method": ("curvature_method", _text),
    "smoothing_iterations": ("smoothing_iterations", _count), "description": (None, _text),
    "smoothing_method": ("smoothing_method", _text), "spline_tolerance": ("spline_tolerance", _number),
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


def progress(step, total, message):
    print(f"[{step}/{total}] {message}", flush=True)


def x_display_answers(attempts=5):
    """Whether the X server of $DISPLAY accepts a connection (tried a few times: a busy server can
    refuse one, and VTK aborts the process when its window cannot connect)."""
    import ctypes
    import ctypes.util
    import time
    library = ctypes.util.find_library("X11")
    if not library:
        return True  # cannot check here; VTK will try
    x11 = ctypes.cdll.LoadLibrary(library)
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    for attempt in range(attempts):
        display = x11.XOpenDisplay(None)
        if display:
            x11.XCloseDisplay(display)
            return True
        time.sleep(0.5 * (attempt + 1))
    return False


def start_private_display():
    """Starts an Xvfb of this study's own (Xvfb picks a free display and tells it through
    -displayfd, so parallel runs never share or race for one); returns the server's process."""
    import select
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        raise StudyError("no X display for the pictures: set DISPLAY or install xvfb (apt-get install xvfb).")
    read, write = os.pipe()
    # -noreset: an X server resets when its last client leaves, and one that connects meanwhile
    # fails (VTK aborts); ParaView closes a probe window just before it opens its real one.
    server = subprocess.Popen([xvfb, "-displayfd", str(write), "-screen", "0", "1600x1000x24", "-nolisten", "tcp",
                               "-noreset"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    number = b""
    while not number.endswith(b"\n") and select.select([read], [], [], 10)[0]:
        chunk = os.read(read, 16)
        if not chunk:
            break
        number += chunk
    os.close(read)
    display = f":{number.strip().decode()}"
    os.environ["DISPLAY"] = display  # this process only: to see that the server answers
    if not (number.strip().isdigit() and x_display_answers(attempts=10)):
        server.kill()
        raise StudyError("Xvfb did not start (or answer) within 10 s; set DISPLAY to a running X server.")
    return server, display


def ensure_display(argv, destination):
    """Rendering needs an X server: when $DISPLAY has none that answers, re-run the study with a
    private Xvfb and stop that server afterwards (and remove what a killed run left)."""
    if os.environ.get("MRNAV_PRIVATE_DISPLAY") or (os.environ.get("DISPLAY") and x_display_answers()):
        return
    pvpython = shutil.which("pvpython") or sys.executable
    server, display = start_private_display()
    environment = dict(os.environ, DISPLAY=display, MRNAV_PRIVATE_DISPLAY="1")
    study = subprocess.Popen([pvpython, "-m", "mrnav.study"] + argv, env=environment)
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))  # so that `finally` runs
    try:
        code = study.wait()
    finally:
        if study.poll() is None:
            study.terminate()
            study.wait()
        server.terminate()
        server.wait()
        destination.clean()
    if code < 0:  # killed by a signal: the study itself failed
        print(f"mrnav.study: the study's process was ended by signal {signal.Signals(-code).name}; no output was "
              "written.", file=sys.stderr)
        code = FAILED
    sys.exit(code)


def check_inputs(options):
    """Every input checked before anything runs (the command line's and a study file's alike)."""
    if not (options.image or options.centerline):
        raise StudyError("nothing to plan: give --image (with --start, and --target or none for every outlet) or "
                         "--centerline.")
    if options.image:
        if not os.path.exists(options.image):
            raise StudyError(f"the image {options.image} does not exist; pass --image FILE (or a DICOM folder).")
        if options.start is None:
            raise StudyError("an image needs a start point: --start=X,Y,Z (and --target=X,Y,Z for each target, or "
                             "none to plan every outlet).")
        options.target = list(options.target or [])  # none: every outlet
        for p in [options.start] + options.target:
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
    try:
        verdict.check_uncertainty(options.uncertainty, study_config(options))
    except ValueError as error:
        raise StudyError(str(error))
    for what, given, choices in (("flow preset", _list(options.flows, "--flows", _text), pipeline.FLOWS),
                                 ("safety mode", [options.safety_mode], SAFETY_MODES),
                                 ("scanner profile", _list(options.scanner_profiles, "--scanner-profiles", _text),
                                  SCANNER_PROFILES),
                                 ("curvature method", [options.curvature_method], CURVATURE_METHODS),
                                 ("smoothing method", [options.smoothing_method], SMOOTHING_METHODS)):
        unknown = [g for g in given if g not in choices]
        if unknown:
            raise StudyError(f"unknown {what} {unknown[0]!r}; choose among {', '.join(choices)}.")


def update(proxy, what):
    """Updates a pipeline stage; a VTK error of the filter becomes the study's one sentence."""
    try:
        return mrnav.update_or_raise(proxy, what)
    except mrnav.PipelineError as error:
        raise StudyError(str(error))


def check_point_in_image(image, extent, point, name):
    """Whether `point` (mm) lies in the image of whole extent `extent` (the image's frame read from
    `image`, which may be one server process's piece)."""
    ijk = [0.0, 0.0, 0.0]
    image.TransformPhysicalPointToContinuousIndex(point, ijk)
    dims = [extent[2 * c + 1] - extent[2 * c] + 1 for c in range(3)]
    if not all(extent[2 * c] - 0.5 <= ijk[c] <= extent[2 * c + 1] + 0.5 for c in range(3)):
        origin = image.GetOrigin()
        raise StudyError(f"the {name} ({', '.join(f'{v:g}' for v in point)}) mm lies outside the image "
                         f"(voxel {', '.join(f'{v:.0f}' for v in ijk)} of {dims[0]} x {dims[1]} x {dims[2]}, origin "
                         f"{', '.join(f'{v:g}' for v in origin)} mm); give it in the image's LPS frame.")


def plot_curvature(path, lines):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot

    figure, (top, bottom) = pyplot.subplots(2, 1, sharex=True, figsize=(8, 6))
    for index, line in enumerate(lines):
        top.plot(line["abscissa"], line["curvature"], label=f"line {index}")
        bottom.plot(line["abscissa"], line["radius"], label=f"line {index}")
    top.set_ylabel("curvature (1/mm)")
    bottom.set_ylabel("lumen radius (mm)")
    bottom.set_xlabel("abscissa along the path (mm)")
    top.set_title("Centerline geometry (PCHIP path)")
    top.legend()
    for axes in (top, bottom):
        axes.grid(True, alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    pyplot.close(figure)


def plan_path(options, steps):
    """The stages up to the resampled path; returns the path proxy, its data, the vessel surface
    (None from a centerline) and the name of the radius array."""
    from paraview import simple
    if options.centerline:
        progress(1, steps, f"reading {options.centerline}")
        centerline = simple.XMLPolyDataReader(registrationName="Centerline",
                                              FileName=[os.path.abspath(options.centerline)])
        update(centerline, f"cannot read {options.centerline}")
        surface = None
        options.voxel_mm = 0.0  # a centerline's lumen has no voxel to be uncertain by
    else:
        progress(1, steps, f"reading {options.image}")
        reader = simple.MedicalImageReader(registrationName="Image", FileName=os.path.abspath(options.image))
        image = update(reader, f"cannot read the image {options.image}")
        options.voxel_mm = sum(image.GetSpacing()) / 3.0
        extent = reader.GetDataInformation().GetExtent()  # the whole image's, on every server process
        check_point_in_image(image, extent, options.start, "start point")
        for k, target in enumerate(options.target):
            check_point_in_image(image, extent, target, f"target {k + 1}")
        progress(2, steps, "segmenting the vessel that holds the start point")
        vessel = pipeline.segment(reader, options.start, study_config(options), name="Vessel")
        field = update(vessel, "the segmentation of the start point's vessel").GetFieldData()
        used = {n: field.GetArray(n).GetValue(0) for n in ("InputIsLabel", "SigmaMinimumUsed", "SigmaMaximumUsed",
                                                           "NumberOfSigmaStepsUsed") if field.GetArray(n)}
        options.segmentation_used = {"image_is_label": bool(used.get("InputIsLabel")),
                                     "scales_mm": [used.get("SigmaMinimumUsed"), used.get("SigmaMaximumUsed")],
                                     "scale_steps": int(used.get("NumberOfSigmaStepsUsed", 0))}
        surface = simple.OutputPort(vessel, 1)
        progress(3, steps, f"extracting the centerline from the start to {len(options.target)} target(s)"
                 if options.target else "extracting the centerline from the start to every outlet")
        centerline = pipeline.extract_centerline(vessel, options.start, options.target, name="Centerline")
        update(centerline, "no path through the vessel")
    progress(4, steps, f"resampling every {options.step_length} mm ({options.curvature_method} curvature)")
    arrays = centerline.PointData.keys()
    # the filters' own order (mrnavRadiusArray.h): Radius, else MaximumInscribedSphereRadius
    radius_name = next((n for n in ("Radius", "MaximumInscribedSphereRadius") if n in arrays), "None")
    path = pipeline.resample(centerline, study_config(options), radius_name, name="Path")
    data = update(path, "the centerline cannot be resampled")
    if data.GetNumberOfPoints() == 0:
        raise StudyError("the centerline holds no usable line; check that it has polylines of two distinct points.")
    return path, data, surface, radius_name


def write_geometry(folder, data, radius_name):
    """path.vtp, centerline-geometry.csv and curvature.png; returns per-line arrays."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    # Inline binary, not VTK's default appended data: Debian 12's expat security update (2.5.0-1+deb12u2,
    # reparse deferral) breaks ParaView 5.11's reading of appended XML files (VTK issue 19258).
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(folder, "path.vtp"))
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    if not writer.Write():
        raise StudyError(f"could not write {writer.GetFileName()}; check the free space of the output folder.")
    points = vtk_to_numpy(data.GetPoints().GetData())
    point_data = data.GetPointData()

    def column(name):
        array = point_data.GetArray(name) if name else None
        return vtk_to_numpy(array) if array is not None else None

    abscissa, curvature, torsion, radius = (column(n) for n in ("Abscissa", "Curvature", "Torsion", radius_name))
    offsets = vtk_to_numpy(data.GetLines().GetOffsetsArray())
    connectivity = vtk_to_numpy(data.GetLines().GetConnectivityArray())
    length = vtk_to_numpy(data.GetCellData().GetArray("Length"))
    tortuosity = vtk_to_numpy(data.GetCellData().GetArray("Tortuosity"))
    lines, table = [], []
    for index in range(len(offsets) - 1):
        ids = connectivity[offsets[index]:offsets[index + 1]]
        line_radius = radius[ids] if radius is not None else [float("nan")] * len(ids)
        lines.append({"abscissa": abscissa[ids], "curvature": curvature[ids], "radius": line_radius,
                      "points": points[ids], "length_mm": float(length[index]),
                      "tortuosity": float(tortuosity[index])})
        for j, i in enumerate(ids):
            table.append((index, abscissa[i], *points[i], line_radius[j], curvature[i], torsion[i]))
    from mrnav.figures import write_csv
    write_csv(os.path.join(folder, "centerline-geometry.csv"), ["Line", "Abscissa_mm", "X_mm", "Y_mm", "Z_mm",
                                                               "Radius_mm", "Curvature_per_mm", "Torsion_per_mm"], table)
    plot_curvature(os.path.join(folder, "curvature.png"), lines)
    return lines


def branch_geometry(path, radius_name):
    """The path split at its bifurcations (Centerline Branches): per branch group, the lines
    through it, whether it is a bifurcation, its length and its curvature and radius."""
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy as np
    branches = simple.CenterlineBranches(registrationName="Branches", Input=path,
                                         RadiusArrayName=radius_name)
    data = update(branches, "the branches of the path")
    cells = data.GetCellData()
    group, line, blanked, length = (vtk_to_numpy(cells.GetArray(n)) for n in ("GroupIds", "CenterlineIds", "Blanking",
                                                                           "Length"))
    curvature = vtk_to_numpy(data.GetPointData().GetArray("Curvature"))
    radius = data.GetPointData().GetArray(radius_name) if radius_name != "None" else None
    radius = vtk_to_numpy(radius) if radius is not None else None
    offsets = vtk_to_numpy(data.GetLines().GetOffsetsArray())
    result = []
    for g in np.unique(group):
        tracts = np.flatnonzero(group == g)
        first = tracts[line[tracts] == line[tracts].min()][0]  # the group along its first line
        ids = np.arange(offsets[first], offsets[first + 1])
        result.append({"group": int(g), "lines": sorted(int(v) for v in set(line[tracts])),
                       "bifurcation": bool(blanked[first]), "length_mm": float(length[first]),
                       "median_curvature_per_mm": float(np.median(curvature[ids])),
                       "max_curvature_per_mm": float(curvature[ids].max()),
                       "min_radius_mm": float(radius[ids].min()) if radius is not None else None})
    return result


def navigability(path, index, options, profile):
    """The Navigability Map of a line on a scanner profile: its field data, whether the sphere fits,
    and the required per-axis gradient along the line (for the figure)."""
    from paraview import simple
    from mrnav.figures import _field
    from vtkmodules.util.numpy_support import vtk_to_numpy
    proxy = simple.NavigabilityMap(registrationName=f"Navigability{index}-{profile}", Path=path, PathIndex=index,
                                   SphereRadius=options.sphere_radius,
                                   Gravity=list(options.gravity), ScannerProfile=profile)
    data = update(proxy, f"the navigability map of line {index}")
    result = {name: _field(data, name) for name in ("Navigable", "CanLevitate", "WorstMargin", "WorstAbscissa",
                                                    "NonNavigableLength", "MaxGradient", "MaxSlewRate",
                                                    "RequiredMaxGradient", "LargestSphereRadius",
                                                    "RequiredFlowFraction")}
    fits = data.GetPointData().GetArray("CorridorRadius")
    result["Fits"] = int(fits is None or fits.GetRange()[0] > 0)
    along = {name: vtk_to_numpy(data.GetPointData().GetArray(name)).tolist()
             for name in ("Abscissa", "PointRequiredMaxGradient")}
    if profile != options.scanner_profiles[0]:
        simple.Delete(proxy)  # the first profile's maps stay, for the state's atlas view
    return result, along


def confirm_requirement(path, index, options, estimate, ceiling):
    """The smallest per-axis gradient limit at which the simulator, in the hardest scenario, brings
    the sphere to the target without touching the wall: from the map's estimate up to `ceiling`
    (the strongest profile), by bisection on a log scale to 2 %. None when even the ceiling fails."""
    from paraview import simple
    from mrnav.figures import _column, _field
    # The hardest scenario: the flow with the highest peak among those asked for, the longest Tp.
    config = study_config(options)
    waveforms = {flow: pipeline.waveform(flow, config) for flow in options.flows}
    peaks = {flow: _column(simple.servermanager.Fetch(w), "FlowRate").max() for flow, w in waveforms.items()}
    flow, tp = max(peaks, key=peaks.get), max(options.tracking_periods)
    waveform = waveforms[flow]
    runs = []

    def clean(limit):
        run = pipeline.navigate(path, waveform, config, tp, index, ScannerProfile="Custom", MaxGradient=[limit] * 3)
        data = simple.servermanager.Fetch(run)
        ok = bool(_field(data, "Reached")) and int(_field(data, "WallContacts")) == 0
        simple.Delete(run)
        runs.append({"max_gradient_mT_per_m": limit, "clean": ok})
        return ok

    found = None
    if math.isfinite(estimate) and estimate <= ceiling:
        if clean(estimate):
            found = estimate
        elif clean(ceiling):
            low, high = estimate, ceiling
            while high / low > 1.02:
                middle = math.sqrt(low * high)
                (low, high) = (low, middle) if clean(middle) else (middle, high)
            found = high
    for w in waveforms.values():
        simple.Delete(w)
    return {"flow": flow, "tracking_period_s": tp, "required_max_gradient_mT_per_m": found, "runs": runs}


PREDICTED = ("CleanArrivalProbability", "PredictedTimeToTarget", "PredictedRMSError")
RANGE = "PredictedTimeToTargetRange"


def screen(path, line_count, options):
    """--screen: the Navigation Predictor on every line x flow x Tp x profile, one record each,
    with the prediction (or the predictor's refusal, as outside its training) and whether it is
    simulated: the --screen-top most likely to arrive cleanly, those in --screen-band and the
    refused ones are; the others are answered by the prediction."""
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    config = study_config(options)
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


def _scenario(record):
    return record["Line"], record["ScannerProfile"], record["Flow"], record["TrackingPeriod"]


def compare_screen(screened, scenarios):
    """Writes each simulated scenario's outcome beside its prediction."""
    simulated = {_scenario(s): s for s in scenarios}
    for record in screened:
        run = simulated.get(_scenario(record))
        if run is not None:
            record["SimulatedClean"] = bool(run["Reached"] and not run["WallContacts"] and not run["CorridorViolations"])
            record["TimeToTarget"] = run["TimeToTarget"] if run["Reached"] else None
            record["RMSError"] = run["RMSError"]


def _compared(screened):
    """The screened scenarios with both a prediction and a simulation."""
    return [r for r in screened if "SimulatedClean" in r and "CleanArrivalProbability" in r]


def screen_agreement(screened):
    """How the predictions of the simulated scenarios compare with their simulations."""
    compared = _compared(screened)
    timed = [r for r in compared if r["TimeToTarget"]]
    errors = [abs(r["PredictedTimeToTarget"] - r["TimeToTarget"]) / r["TimeToTarget"] for r in timed]
    return {"simulated": len(compared), "not_simulated": sum(not r["Simulated"] for r in screened),
            "agree_at_one_half": sum((r["CleanArrivalProbability"] >= 0.5) == r["SimulatedClean"] for r in compared),
            "median_relative_error_time": statistics.median(errors) if errors else None}


def plot_screening(folder, screened):
    """screening.png: each simulated scenario's predicted clean-arrival probability against its
    simulated outcome, and the predicted time to target (with its range) against the simulated."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot
    compared = _compared(screened)
    figure, (left, right) = pyplot.subplots(1, 2, figsize=(10, 4.5))
    for k, r in enumerate(compared):
        colour = "tab:green" if r["SimulatedClean"] else "tab:red"
        left.plot(r["CleanArrivalProbability"], int(r["SimulatedClean"]) + 0.04 * (k % 5 - 2), "o", color=colour)
        if r["TimeToTarget"]:
            low, high = r[RANGE]
            right.errorbar(r["TimeToTarget"], r["PredictedTimeToTarget"], fmt="o", color=colour,
                           yerr=[[r["PredictedTimeToTarget"] - low], [high - r["PredictedTimeToTarget"]]])
    left.set_xlim(-0.05, 1.05)
    left.set_ylim(-0.5, 1.5)
    left.set_yticks([0, 1], ["not clean", "clean"])
    left.set_xlabel("predicted probability of a clean arrival")
    left.set_ylabel("simulated")
    left.set_title(f"{len(compared)} simulated of {len(screened)} screened")
    times = [t for r in compared if r["TimeToTarget"] for t in (r["TimeToTarget"], r["PredictedTimeToTarget"])]
    if times:
        span = [0.8 * min(times), 1.25 * max(times)]
        right.plot(span, span, "k:", lw=1)
    right.set_xlabel("simulated time to target (s)")
    right.set_ylabel("predicted time to target (s)")
    right.set_title("green: clean arrival, red: not")
    figure.tight_layout()
    figure.savefig(os.path.join(folder, "screening.png"), dpi=80)
    pyplot.close(figure)


def plot_requirements(folder, index, line, profiles):
    """required-gradient.png: the per-axis gradient the line needs along its length, beside each
    profile's limit and the simulator's confirmed requirement."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot
    first = profiles[0]
    along = line["along"][first]
    figure, axes = pyplot.subplots(figsize=(9, 4.5))
    axes.semilogy(along["Abscissa"], along["PointRequiredMaxGradient"], color="black",
                  label="the limit each point needs (Navigability Map)")
    for profile, colour in zip(profiles, ("tab:blue", "tab:red", "tab:green")):
        limit = line["navigability"][profile]["MaxGradient"]
        axes.axhline(limit, color=colour, linestyle="--", label=f"{profile} limit {limit:.0f} mT/m")
    confirmed = line["requirements"]["confirmation"]["required_max_gradient_mT_per_m"]
    if confirmed:
        axes.axhline(confirmed, color="tab:orange", linestyle=":",
                     label=f"simulator: arrives cleanly from {confirmed:.0f} mT/m")
    axes.set_xlabel("abscissa along the path (mm)")
    axes.set_ylabel("gradient per axis (mT/m)")
    axes.set_title(f"line {index}: the gradient it takes, against each scanner")
    axes.legend(loc="best", fontsize=8)
    figure.tight_layout()
    os.makedirs(folder, exist_ok=True)
    figure.savefig(os.path.join(folder, "required-gradient.png"), dpi=80)
    pyplot.close(figure)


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
                      "required_max_gradient_mT_per_m": line["requirements"]["RequiredMaxGradient"],
                      "navigable": {p: bool(line["navigability"][p]["Navigable"]) for p in profiles},
                      "predicted_on": first, "clean_arrival_probability": probability,
                      "least_clean_arrival_probability": min(known) if known else None,
                      "predictor_refused": next((r["Refused"] for r in mine if "Refused" in r), None)})
    atlas.sort(key=lambda a: (a["required_max_gradient_mT_per_m"], -(a["least_clean_arrival_probability"] or 0.0)))
    return atlas


def plot_atlas(folder, lines, atlas, profile):
    """atlas.png: every line of the tree seen along the axis in which it is thinnest, coloured by the
    per-axis gradient each point needs on `profile` (the Navigability Map's), each outlet numbered
    by its rank in the atlas with what it takes and the predictor's least clean-arrival probability."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import colors, pyplot
    from matplotlib.collections import LineCollection
    import numpy as np
    every = np.concatenate([line["points"] for line in lines])
    shown = np.sort(np.argsort(np.ptp(every, axis=0))[1:])  # the two widest axes
    needs = np.concatenate([line["along"][profile]["PointRequiredMaxGradient"] for line in lines])
    finite = needs[np.isfinite(needs) & (needs > 0)]
    scale = colors.LogNorm(*(finite.min(), max(finite.max(), finite.min() * 1.01)) if finite.size else (1.0, 10.0))
    extent = np.ptp(every[:, shown], axis=0)
    wide = float(np.clip(extent[0] / max(extent[1], 1e-9), 0.4, 2.5))  # the figure takes the tree's shape
    figure, axes = pyplot.subplots(figsize=(2.5 + 6.0 * wide, 7.5))
    for line in lines:
        xy = line["points"][:, shown]
        need = np.asarray(line["along"][profile]["PointRequiredMaxGradient"], dtype=float)
        segments = LineCollection(np.stack([xy[:-1], xy[1:]], axis=1), cmap="viridis", norm=scale, linewidths=2.5)
        segments.set_array(np.where(np.isfinite(need[:-1]), need[:-1], finite.max() if finite.size else 1.0))
        axes.add_collection(segments)
    for rank, outlet in enumerate(atlas, start=1):
        x, y = np.asarray(outlet["outlet_mm"])[shown]
        chance = outlet["least_clean_arrival_probability"]
        axes.annotate(f"{rank}: {outlet['required_max_gradient_mT_per_m']:.0f} mT/m"
                      + (f", p {chance:.2f}" if chance is not None else ""), (x, y), fontsize=7,
                      xytext=(3, 3), textcoords="offset points")
        axes.plot([x], [y], "o", color="black", markersize=3)
    axes.autoscale()
    axes.set_aspect("equal")
    names = "xyz"
    axes.set_xlabel(f"{names[shown[0]]} (mm)")
    axes.set_ylabel(f"{names[shown[1]]} (mm)")
    axes.set_title(f"Reachability from the start: the gradient each point needs ({profile}); "
                   "outlets by what they take", fontsize=9)
    figure.colorbar(pyplot.cm.ScalarMappable(norm=scale, cmap="viridis"), ax=axes,
                    label="gradient per axis the point needs (mT/m)")
    figure.tight_layout()
    figure.savefig(os.path.join(folder, "atlas.png"), dpi=80)
    pyplot.close(figure)


def show_state(folder, path, surface, options, line_count):
    """The 3-D view and the state: vessel surface, white path and corridor, red actual paths, and
    the sphere of line 0 (Normal flow if asked, fastest tracking) animated over time; and a second
    view, the reachability atlas."""
    from paraview import simple
    view = simple.CreateView("RenderView")
    view.ViewSize = [1200, 800]
    view.OrientationAxesVisibility = 1
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    simple.SetActiveView(view)
    config = study_config(options)
    corridor = pipeline.corridor(path, config, name="Corridor")
    flow = config.animated_flow
    waveform = pipeline.waveform(flow, config, name=f"{flow}Flow")
    runs = [pipeline.navigate(path, waveform, config, index=index, name=f"Navigation{index}")
            for index in range(line_count)]
    pipeline.show_study(view, surface, path, corridor, runs)
    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = scene.EndTime
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(folder, "view.png"), view, ImageResolution=[1200, 800])
    # The reachability atlas as a view of its own: every line by the gradient each point needs
    # (the first profile's Navigability Maps, a log scale from the easiest to the hardest point).
    atlas = simple.CreateView("RenderView")
    for index in range(line_count):
        display = simple.Show(simple.FindSource(f"Navigability{index}-{options.scanner_profiles[0]}"), atlas)
        simple.ColorBy(display, ("POINTS", "PointRequiredMaxGradient"))
        display.RescaleTransferFunctionToDataRange(index > 0, False)
        display.LineWidth = 4.0
        display.SetScalarBarVisibility(atlas, True)
    simple.GetColorTransferFunction("PointRequiredMaxGradient").UseLogScale = 1
    simple.Render(atlas)  # the representations' bounds, for the camera
    atlas.ResetCamera(False)
    simple.Render(atlas)
    simple.SetActiveView(view)
    simple.SaveState(os.path.join(folder, "study.pvsm"))


def run(options, folder):
    from paraview import servermanager
    from mrnav import figures

    steps = 12 if options.screen else 11
    profiles = options.scanner_profiles
    path, data, surface, radius_name = plan_path(options, steps)
    progress(5, steps, "writing path.vtp, centerline-geometry.csv and curvature.png")
    lines = write_geometry(folder, data, radius_name)

    branches = branch_geometry(path, radius_name)

    progress(6, steps, f"mapping navigability (corridor, required gradient) along every line on {', '.join(profiles)}")
    for index, line in enumerate(lines):
        line["navigability"], line["along"] = {}, {}
        for profile in profiles:
            line["navigability"][profile], line["along"][profile] = navigability(path, index, options, profile)

    ceiling = max(line["navigability"][p]["MaxGradient"] for line in lines for p in profiles)
    progress(7, steps, f"confirming what it would take by simulation (up to {ceiling:.0f} mT/m)")
    for index, line in enumerate(lines):
        nav = line["navigability"][profiles[0]]
        line["requirements"] = {"RequiredMaxGradient": nav["RequiredMaxGradient"],
                                "LargestSphereRadius": nav["LargestSphereRadius"],
                                "RequiredFlowFraction": {p: line["navigability"][p]["RequiredFlowFraction"]
                                                         for p in profiles},
                                "confirmation": confirm_requirement(path, index, options,
                                                                    nav["RequiredMaxGradient"], ceiling)}
        plot_requirements(os.path.join(folder, "figures", f"line-{index}"), index, line, profiles)

    step = 8
    total = len(lines) * len(options.flows) * len(options.tracking_periods) * len(profiles)
    screened = []
    if options.screen:
        progress(step, steps, f"screening: the Navigation Predictor on all {total} scenarios")
        screened = screen(path, len(lines), options)
        step += 1
    chosen = {_scenario(r) for r in screened if r["Simulated"]}
    scenarios = []
    periods = ", ".join(f"{tp:g}" for tp in options.tracking_periods)
    progress(step, steps, f"navigating: {len(chosen) if options.screen else total} of {total} runs ({len(lines)} "
                          f"line(s) x {', '.join(options.flows)} x Tp {periods} s x {', '.join(profiles)}), with dB/dt")
    for index in range(len(lines)):
        for profile in profiles:
            only = {(f, tp) for (i, p, f, tp) in chosen if (i, p) == (index, profile)} if options.screen else None
            if only == set():
                continue  # every scenario of this line and profile was answered by the predictor
            results, waveforms = figures.run_scenarios(path, study_config(options), index, profile, only)
            rows = figures.write_figures(os.path.join(folder, "figures", f"line-{index}", profile), data, results,
                                         waveforms, options.safety_mode, path_index=index)
            scenarios += [dict(zip(["Line", "ScannerProfile"] + figures.SUMMARY_COLUMNS, [index, profile] + row))
                          for row in rows]
    step += 1
    progress(step, steps, f"the verdict as a probability: each of the {len(scenarios)} scenarios {options.runs} times "
                          f"over the procedure's uncertainty (up to {options.most_runs} until decided)")
    lumen = options.uncertainty["lumen_radius_voxels"] * options.voxel_mm
    for index in range(len(lines)):
        for profile in profiles:
            mine = [s for s in scenarios if (s["Line"], s["ScannerProfile"]) == (index, profile)]
            if not mine:
                continue
            flows = [f for f in pipeline.FLOWS if any(s["Flow"] == f for s in mine)]
            periods = sorted({s["TrackingPeriod"] for s in mine})
            drawn = verdict.ensemble(path, index, profile, study_config(options), flows, periods,
                                     options.uncertainty, lumen)
            for s in mine:
                s.update(drawn[(s["Flow"], s["TrackingPeriod"])])
                verdict.decide(path, s, study_config(options), options.uncertainty, lumen)
    if options.screen:
        compare_screen(screened, scenarios)
        plot_screening(folder, screened)
    atlas = reachability_atlas(lines, profiles, screened if options.screen else screen(path, len(lines), options))
    plot_atlas(folder, lines, atlas, profiles[0])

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
                   "start_mm": options.start, "targets_mm": options.target, "flows": options.flows,
                   "tracking_periods_s": options.tracking_periods, "sphere_radius_mm": options.sphere_radius,
                   "gravity_m_per_s2": options.gravity, "safety_mode": options.safety_mode,
                   "scanner_profiles": profiles, "screen": options.screen,
                   "step_length_mm": options.step_length, "curvature_method": options.curvature_method,
                   "smoothing_method": options.smoothing_method, "spline_tolerance_mm": options.spline_tolerance,
                   "smoothing_iterations": options.smoothing_iterations, "radius_array": radius_name,
                   "scales": list(options.scales) or "auto", "threshold": options.threshold or "otsu",
                   "grow_to_edge": options.grow_to_edge, "maximum_growth_mm": options.maximum_growth,
                   "runs": options.runs, "most_runs": options.most_runs,
                   "probability_level": options.probability_level,
                   "flow_scale": options.flow_scale, "mean_flow_rate_ml_per_s": study_config(options).mean_flow_rate,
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
                   "navigability": line["navigability"],
                   "requirements": line["requirements"]} for line in lines],
        "branches": branches,
        "atlas": atlas,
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
