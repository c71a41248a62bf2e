"""The bundled Navigation Predictor on real vessels it never saw: the centerline of a real TOF-MRA
vessel label (Lausanne cohort, sub-000, through the Centerline Extraction and CenterlinePCHIP)
cut into 15 mm windows (where the lumen keeps 0.25 mm beside a 0.2 mm sphere), and VMTK's aorta centerlines cut into 30 mm windows, each navigated by
the simulator under 12 conditions inside the training ranges (steady and normal flow at three
mean flows, Tp 0.1 and 0.2 s; gravity off, 0.1 mm of noise), and predicted by the filter. Reports the area under the ROC curve of the clean-arrival
probability and the median relative error of the time to target against the simulations; the
checks are floors below what is measured (README: Navigation Predictor), so that a model that has
lost what it learned fails here."""
import numpy as np

import mrnav
import mrnav_testing as mt

label_file = mt.require_data("lausanne-tof-mra", "sub-000_segmentation.nii.gz")
mrnav.load_plugin()
from paraview import simple  # noqa: E402

def windows_of(path, length, narrowest):
    """Consecutive windows of `length` mm of every line whose lumen stays above `narrowest` mm."""
    points, radius = mt.points(path), mt.point_array(path, "MaximumInscribedSphereRadius")
    steps = int(round(length / 0.1))
    found = []
    for ids in mt.line_ids(path):
        for start in range(0, len(ids) - steps + 1, steps):
            window = ids[start:start + steps]
            if radius[window].min() > narrowest:
                found.append((points[window], radius[window]))
    return found


tof = simple.servermanager.Fetch(simple.CenterlinePCHIPResample(
    Input=simple.CenterlineExtraction(Input=simple.MedicalImageReader(FileName=label_file)), StepLength=0.1))
aorta = simple.servermanager.Fetch(simple.CenterlinePCHIPResample(
    Input=simple.XMLPolyDataReader(FileName=[mt.require_data("vmtk-aorta", "aorta-centerline.vtp")]), StepLength=0.1))
# The cerebral arteries with a 0.2 mm sphere in 0.1-0.4 ml/s; the aorta's branches with the seed's
# 0.3 mm sphere in 0.3-1 ml/s.
vessels = [("TOF-MRA", windows_of(tof, 15.0, 0.45), 0.2, (0.1, 0.2, 0.4)),
           ("aorta", windows_of(aorta, 30.0, 0.6), 0.3, (0.3, 0.6, 1.0))]
clean, probability, time, predicted_time = [], [], [], []
for name, windows, sphere, flows in vessels:
    radii = np.concatenate([r for _, r in windows])
    print(f"{name}: {len(windows)} windows, lumen {radii.min():.2f}-{radii.max():.2f} mm")
    mt.check(len(windows) >= 3, f"{name}: at least three windows ({len(windows)})")
    lines = simple.XMLPolyDataReader(FileName=[mt.write_vtp(mt.polylines([p for p, _ in windows],
                                                                         {"Radius": [r for _, r in windows]}))])
    resampled = simple.CenterlinePCHIPResample(Input=lines, StepLength=0.1)  # with its Curvature
    for flow in ("Steady", "Normal"):
        for mean in flows:
            waveform = simple.BloodFlowWaveform(Preset=flow, MeanFlowRate=mean, Duration=60)
            for tp in (0.1, 0.2):
                conditions = dict(Path=resampled, Flow=waveform, MeanFlowRate=mean, TrackingPeriod=tp,
                                  TrackingNoise=0.1, SphereRadius=sphere, Gravity=[0, 0, 0], MaxTime=60)
                prediction, errors = mrnav.update(simple.NavigationPredictor(**conditions))
                mt.check(not errors, f"{name} {flow} {mean} ml/s Tp {tp}: predicted ({errors})")
                if errors:
                    continue
                p = mt.cell_array(prediction, "CleanArrivalProbability")
                t = mt.cell_array(prediction, "PredictedTimeToTarget")
                for line in range(len(windows)):
                    run = simple.servermanager.Fetch(simple.MRbotNavigationSimulator(
                        PathIndex=line, OutputEvery=100000, **conditions))
                    reached = mt.field(run, "Reached") == 1
                    clean.append(reached and mt.field(run, "WallContacts") == 0 and
                                 mt.field(run, "CorridorViolations") == 0)
                    probability.append(p[line])
                    time.append(mt.field(run, "TimeToTarget") if reached else np.nan)
                    predicted_time.append(t[line])

clean, probability = np.array(clean), np.array(probability)
time, predicted_time = np.array(time), np.array(predicted_time)
positives, negatives = probability[clean], probability[~clean]
auc = (np.mean([(p > negatives).mean() + 0.5 * (p == negatives).mean() for p in positives])
       if len(positives) and len(negatives) else float("nan"))
reached = ~np.isnan(time)
relative = np.median(np.abs(predicted_time[reached] - time[reached]) / time[reached])
print(f"{len(clean)} runs, {clean.mean():.0%} clean; AUC {auc:.3f}; median relative error of the time {relative:.3f}; "
      f"mean predicted probability {probability.mean():.2f}")
# The calibration: per fifth of the predicted probability, the runs and their observed clean share.
for low in np.arange(0.0, 1.0, 0.2):
    inside = (probability >= low) & ((probability < low + 0.2) | (low >= 0.8))
    if inside.any():
        print(f"calibration {low:.1f}-{low + 0.2:.1f}: {inside.sum()} runs, predicted {probability[inside].mean():.2f}, "
              f"observed {clean[inside].mean():.2f} clean")
mt.check(auc >= 0.7, f"AUC {auc:.3f} >= 0.7 on the real windows")
mt.check(relative <= 0.10, f"median relative error of the time {relative:.3f} <= 0.10 (the issue's aim)")
mt.finish()
