# SPDX-License-Identifier: BSD-3-Clause
"""The study is defined once (mrnav.pipeline): a default changed there reaches the GUI toolbar's
pipeline (build_gui_study, what its button runs in ParaView's Python), mrnav.study's options and
the figures' scenarios alike; and one stage is reused from a script of one's own."""
import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402
from mrnav import figures, options as study_options, pipeline  # noqa: E402

original = pipeline.DEFAULTS
changed = original.with_options(gravity=(0.0, 0.0, -9.81), sphere_radius=0.25, step_length=0.2,
                                 tracking_periods=(0.15,), flows=("Steady",), safety_mode="FirstLevel",
                                 waveform_duration=60.0)
mt.check(changed != original, "the changed defaults differ from the study's")
line = mrnav.sample_path("seed-path.vtp")

for config, what in ((original, "the study's defaults"), (changed, "one place's defaults changed")):
    pipeline.DEFAULTS = config
    # The toolbar's pipeline, as its button builds it.
    run = pipeline.build_gui_study(simple.SyntheticAngiogram())
    path = simple.FindSource("Path")
    tube = simple.FindSource("Corridor")
    flow = simple.FindSource(f"{config.animated_flow}Flow")
    mt.check(list(run.Gravity) == list(config.gravity) and abs(run.SphereRadius - config.sphere_radius) < 1e-12
             and abs(run.TrackingPeriod - min(config.tracking_periods)) < 1e-12
             and run.SafetyMode == config.safety_mode,
             f"{what}: the toolbar's navigation has the gravity, sphere, Tp and safety mode of the defaults")
    mt.check(abs(path.StepLength - config.step_length) < 1e-12
             and abs(tube.SphereRadius - config.sphere_radius) < 1e-12,
             f"{what}: the toolbar's path step and corridor sphere are the defaults'")
    mt.check(flow is not None and flow.Preset == config.animated_flow
             and abs(flow.Duration - config.waveform_duration) < 1e-12,
             f"{what}: the toolbar's flow waveform is the defaults' preset and duration")
    mt.check(run.GetDataInformation().GetNumberOfPoints() > 10, f"{what}: the toolbar's navigation ran")
    # mrnav.study's options.
    options = study_options.parse_arguments(["--centerline", line])
    mt.check(study_options.study_config(options) == config, f"{what}: mrnav.study's options are the defaults")
    # The figures' scenarios.
    results, waveforms = pipeline.run_scenarios(path)
    expected = {(f, tp) for f in config.flows for tp in config.tracking_periods}
    mt.check(set(results) == expected, f"{what}: the figures run {sorted(expected)} ({sorted(results)})")
    if config == original:  # the figures' summary is the Ensemble Study's table, column for column
        table = simple.servermanager.Fetch(simple.EnsembleStudy(
            Path=path, Flows=list(config.flows), TrackingPeriods=list(config.tracking_periods),
            SphereRadius=config.sphere_radius, Gravity=list(config.gravity), SafetyMode=config.safety_mode,
            MeanFlowRate=config.mean_flow_rate))
        shared = [c for c in figures.SUMMARY_COLUMNS if table.GetColumnByName(c) is not None]
        rows = {(f, tp): dict(zip(figures.SUMMARY_COLUMNS, figures.summary_row(f, tp, config.safety_mode, r)))
                for (f, tp), r in results.items()}
        differ = []
        for k in range(table.GetNumberOfRows()):
            ensemble = {c: table.GetColumnByName(c).GetValue(k) for c in shared}
            mine = rows[(ensemble["Flow"], ensemble["TrackingPeriod"])]
            for c in shared:
                a, b = mine[c], ensemble[c]
                a = {"yes": 1, "no": 0}.get(a, a)
                same = abs(float(a) - float(b)) <= 1e-9 * max(1.0, abs(float(b))) if not isinstance(b, str) else a == b
                if not same:
                    differ.append(f"{ensemble['Flow']} Tp {ensemble['TrackingPeriod']} {c}: {a} vs {b}")
        mt.check(table.GetNumberOfRows() == len(rows) and len(shared) >= 14 and not differ,
                 f"the figures' summary equals the Ensemble Study's table in its {len(shared)} shared columns "
                 f"({differ[:3]})")
    for proxy in list(simple.GetSources().values()):
        simple.Delete(proxy)
pipeline.DEFAULTS = original

# One stage in a user's script: a one-liner on a centerline of one's own.
reader = simple.XMLPolyDataReader(FileName=[mrnav.sample_path("seed-path.vtp")])
resampled = pipeline.resample(reader, pipeline.StudyConfig(step_length=0.5))
data = simple.servermanager.Fetch(resampled)
mt.check(resampled.StepLength == 0.5 and data.GetNumberOfPoints() > 20,
         f"pipeline.resample reused with a config of one's own ({data.GetNumberOfPoints()} points at 0.5 mm)")
mt.finish()
