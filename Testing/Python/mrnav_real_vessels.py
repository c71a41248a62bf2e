# SPDX-License-Identifier: BSD-3-Clause
"""The real vessels the Navigation Predictor learns from and is validated on: the centerline of a
real TOF-MRA vessel label (Lausanne cohort, sub-000) and that of VMTK's aorta.mha, both through
MRNav's own pipeline (Vessel Segmentation, which takes the label as it is, Centerline Extraction
from a fixed source, mrnav_anatomy.TOF_SOURCE and AORTA_SOURCE, CenterlinePCHIP every 0.1 mm),
cut along their length into blocks of BLOCK_MM. The even blocks (the first, the third, ...) are
the training family "real"; the odd blocks are held out for validation, so that no point of a
validation window was ever trained on.

    pvpython mrnav_real_vessels.py [--held-out] LINES.csv

writes the training blocks (or the held-out ones) as MRNavTrainingSet's --lines file, and the
vessel of each of its lines, one a line, to LINES.csv.vessels (train_predictor.py --leave-out).

navigate() gives the Navigation Predictor and the simulator blocks to navigate under the
conditions Validation.PredictorRealBranches and Validation.PredictorVesselLeftOut measure them on.
"""
import functools
import json
import os
import sys

import numpy as np

import mrnav
import mrnav_testing as mt
from mrnav_anatomy import AORTA_SOURCE, TOF_SOURCE

# The predictor's training script holds the AUC its validation reports: one definition for both.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Predictor"))
from train_predictor import auc  # noqa: E402

BLOCK_MM = 30.0
STEP_MM = 0.1


@functools.lru_cache(maxsize=None)  # the pipeline once per process, however many blocks are asked for
def _centerlines():
    """Each real vessel's name and its resampled centerline (a vtkPolyData with its radius and
    curvature arrays)."""
    mrnav.load_plugin()
    from paraview import simple
    label = simple.MedicalImageReader(FileName=mt.require_data("lausanne-tof-mra", "sub-000_segmentation.nii.gz"))
    image = simple.MedicalImageReader(FileName=mt.require_data("vmtk-aorta", "aorta.mha"))
    found = []
    # The study's chain for both: the Vessel Segmentation takes the label as it is, with its wall.
    for name, vessel, start in (("TOF-MRA", simple.VesselSegmentation(Input=label), TOF_SOURCE),
                                ("aorta", simple.VesselSegmentation(Input=image), AORTA_SOURCE)):
        extraction = simple.CenterlineExtraction(Input=vessel, UseSourcePoint=1, SourcePoint=list(start))
        path = simple.CenterlinePCHIP(Input=extraction, StepLength=STEP_MM)
        found.append((name, simple.servermanager.Fetch(path)))
    return found


def blocks(held_out):
    """The held-out (odd) or training (even) blocks of every real vessel, or with None all of
    them: (vessel, points, radius, curvature), in mm and 1/mm."""
    steps = int(round(BLOCK_MM / STEP_MM))
    found = []
    for name, path in _centerlines():
        points, radius = mt.points(path), mt.point_array(path, "MaximumInscribedSphereRadius")
        curvature = mt.point_array(path, "Curvature")
        # The longest line only (the extraction's first): the tree's other lines share its trunk.
        for ids in mt.line_ids(path)[:1]:
            for number, start in enumerate(range(0, len(ids) - steps + 1, steps)):
                if held_out is None or number % 2 == int(held_out):
                    block = ids[start:start + steps]
                    found.append((name, points[block], radius[block], curvature[block]))
    return found


def write_lines(path, held_out):
    """The training (or held-out) blocks as MRNavTrainingSet's --lines file."""
    chosen = blocks(held_out)
    with open(path, "w") as f:
        f.write("line,x,y,z,radius,curvature\n")
        for line, (_, points, radius, curvature) in enumerate(chosen):
            for p, r, k in zip(points, radius, curvature):
                f.write(f"{line},{p[0]!r},{p[1]!r},{p[2]!r},{r!r},{k!r}\n")
    names = [name for name, *_ in chosen]
    with open(path + ".vessels", "w") as f:
        f.write("".join(name + "\n" for name in names))
    print(f"{len(chosen)} {'held-out' if held_out else 'training'} blocks of {BLOCK_MM:g} mm written to {path}: "
          + ", ".join(f"{names.count(n)} of the {n}" for n in sorted(set(names))))


# Each vessel's windows and conditions: the cerebral arteries in 10 mm windows where a 0.2 mm
# sphere keeps 0.25 mm of room, in 0.1-0.4 ml/s; the aorta's whole blocks with the seed's 0.3 mm
# sphere in 0.3-1 ml/s (window mm, narrowest lumen mm, sphere mm, mean flows ml/s).
CONDITIONS = {"TOF-MRA": (10.0, 0.45, 0.2, (0.1, 0.2, 0.4)), "aorta": (30.0, 0.6, 0.3, (0.3, 0.6, 1.0))}


def windows_of(chosen, vessel, length, narrowest):
    """Consecutive windows of `length` mm of the vessel's blocks among `chosen` (blocks()) where
    the lumen stays above `narrowest` mm."""
    steps = int(round(length / STEP_MM))
    found = []
    for name, points, radius, _ in chosen:
        for start in range(0, len(radius) - steps + 1, steps) if name == vessel else ():
            if radius[start:start + steps].min() > narrowest:
                found.append((points[start:start + steps], radius[start:start + steps]))
    return found


def navigate(chosen, vessels=tuple(CONDITIONS), model_directory=""):
    """The vessels' windows of `chosen` blocks, each under 12 conditions inside the training ranges
    (steady and normal flow at the vessel's three mean flows, Tp 0.1 and 0.2 s; gravity off, 0.1
    mm of noise), predicted by the Navigation Predictor (the model in `model_directory`, empty:
    the bundled one) one window at a time and simulated. A window the predictor refuses must be
    refused for a path feature outside its training (the conditions are inside), and is left out
    (the study simulates it). Returns the runs' clean arrival, probability, time (NaN when not
    reached) and predicted time as arrays, and the refused windows with the features named."""
    from paraview import simple
    card_directory = model_directory or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data",
                                                     "NavigationPredictor")
    with open(os.path.join(card_directory, "card.json")) as stream:
        card = json.load(stream)
    clean, probability, time, predicted_time = [], [], [], []
    refused = {}  # window: the path features the predictor named
    for name in vessels:
        length, narrowest, sphere, flows = CONDITIONS[name]
        windows = windows_of(chosen, name, length, narrowest)
        radii = np.concatenate([r for _, r in windows]) if windows else np.zeros(1)
        print(f"{name}: {len(windows)} windows, lumen {radii.min():.2f}-{radii.max():.2f} mm")
        mt.check(len(windows) >= 3, f"{name}: at least three windows ({len(windows)})")
        # One window per input, so that the predictor's refusal of one (a path feature outside its
        # training) leaves the others predicted.
        resampled = [simple.CenterlinePCHIP(  # with its Curvature
            Input=simple.XMLPolyDataReader(FileName=[mt.write_vtp(mt.polylines([p], {"Radius": [r]}))]),
            StepLength=0.1) for p, r in windows]
        for flow in ("Steady", "Normal"):
            for mean in flows:
                waveform = simple.BloodFlowWaveform(Preset=flow, MeanFlowRate=mean, Duration=60)
                for tp in (0.1, 0.2):
                    for line, path in enumerate(resampled):
                        conditions = dict(Path=path, Flow=waveform, MeanFlowRate=mean, TrackingPeriod=tp,
                                          TrackingNoise=0.1, SphereRadius=sphere, Gravity=[0, 0, 0], MaxTime=60)
                        prediction, errors = mrnav.update(simple.NavigationPredictor(
                            ModelDirectory=model_directory, **conditions))
                        if errors:  # what the study's --screen simulates instead
                            named = [f for f in card["path_ranges"] if f in errors[0]]
                            mt.check(named and not any(c in errors[0] for c in card["condition_ranges"]),
                                     f"{name} window {line} {flow} {mean} ml/s Tp {tp}: predicted, or refused for a "
                                     f"path feature only ({errors})")
                            refused.setdefault(f"{name} window {line}", set()).update(named)
                            continue
                        run = simple.servermanager.Fetch(simple.MRbotNavigationSimulator(
                            OutputEvery=100000, **conditions))
                        reached = mt.field(run, "Reached") == 1
                        clean.append(reached and mt.field(run, "WallContacts") == 0 and
                                     mt.field(run, "CorridorViolations") == 0)
                        probability.append(mt.cell_array(prediction, "CleanArrivalProbability")[0])
                        time.append(mt.field(run, "TimeToTarget") if reached else np.nan)
                        predicted_time.append(mt.cell_array(prediction, "PredictedTimeToTarget")[0])
    print("refused as outside the training's path features:",
          {window: sorted(features) for window, features in refused.items()} or "none")
    return np.array(clean, bool), np.array(probability), np.array(time), np.array(predicted_time), refused


def summary(clean, probability, time, predicted_time):
    """The runs' AUC of the clean-arrival probability and median relative error of the time to
    target (on the runs that arrive), printed with the calibration per fifth of the probability."""
    area = auc(clean, probability)
    reached = ~np.isnan(time)
    relative = float(np.median(np.abs(predicted_time[reached] - time[reached]) / time[reached])) if reached.any() \
        else float("nan")
    print(f"{len(clean)} runs, {clean.mean():.0%} clean; AUC {area:.3f}; median relative error of the time "
          f"{relative:.3f}; mean predicted probability {probability.mean():.2f}")
    for low in np.arange(0.0, 1.0, 0.2):
        inside = (probability >= low) & ((probability < low + 0.2) | (low >= 0.8))
        if inside.any():
            print(f"calibration {low:.1f}-{low + 0.2:.1f}: {inside.sum()} runs, predicted "
                  f"{probability[inside].mean():.2f}, observed {clean[inside].mean():.2f} clean")
    return area, relative


if __name__ == "__main__":
    arguments = sys.argv[1:]
    held_out = "--held-out" in arguments
    if held_out:
        arguments.remove("--held-out")
    if len(arguments) != 1:
        sys.exit(__doc__)
    write_lines(arguments[0], held_out)
