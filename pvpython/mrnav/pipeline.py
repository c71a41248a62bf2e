# SPDX-License-Identifier: BSD-3-Clause
"""The MRNav study, defined once: its defaults (`StudyConfig`) and its stages, each a function of
explicit inputs that makes one pipeline stage and returns its proxy. `mrnav.study`,
`mrnav.figures` and the GUI's MRNav toolbar (through ParaView's embedded Python:
`build_gui_study`) all build from these, so a default changed here changes all three.

One stage in a script of one's own:

    from mrnav import pipeline
    path = pipeline.resample(my_centerline, pipeline.StudyConfig(step_length=0.2))
"""
from dataclasses import dataclass, replace

FLOWS = ("Steady", "Normal", "Tachycardia")
SUPINE_GRAVITY = (0.0, 9.81, 0.0)  # m/s^2: a supine patient's posterior, +y in LPS
# The seed's colours: the intended path and its corridor white, the actual path red.
WHITE, RED, SPHERE, VESSEL = (1.0, 1.0, 1.0), (1.0, 0.1, 0.1), (1.0, 0.85, 0.2), (0.85, 0.45, 0.45)


@dataclass(frozen=True)
class StudyConfig:
    """The study's settings; every field's default is the study's default."""
    flows: tuple = FLOWS                     # flow presets
    tracking_periods: tuple = (0.1, 0.2)     # s, the seed's Tp
    mean_flow_rate: float = 1.0              # ml/s, the seed's mean flow
    waveform_duration: float = 120.0         # s of flow table (repeated beyond), as the simulator's Max Time
    sphere_radius: float = 0.3               # mm, the seed's sphere
    gravity: tuple = SUPINE_GRAVITY          # m/s^2 in the image frame
    safety_mode: str = "Normal"              # IEC 60601-2-33 mode of the gradient ramps
    scanner_profiles: tuple = ("Clinical", "HighGradientInsert")
    scales: tuple = ()                       # vesselness sigmas (min mm, max mm, steps); (): from the image
    threshold: float = 0.0                   # vesselness threshold; 0: Otsu's
    grow_to_edge: bool = True                # the vesselness core grown to the lumen's half-maximum edge
    maximum_growth: float = 2.0              # mm of that growth at most
    step_length: float = 0.1                 # mm between path samples
    curvature_method: str = "Smooth"
    smoothing_method: str = "Automatic"      # from an image: the spline at the vessel's own scale
    spline_tolerance: float = 0.0            # mm; 0: from the voxel size, else cross-validation
    smoothing_iterations: int = 0            # Laplacian passes
    flow_split: str = "Murray"               # a tree's flow divides as the cubes of its branches' radii
    shown_flow: str = "Normal"               # the flow the 3-D view animates (when asked for)
    runs: int = 40                           # per scenario over the procedure's uncertainty (mrnav.verdict)
    most_runs: int = 320                     # ... doubled while its interval straddles its answer, up to this
    probability_level: float = 0.9          # the clean-arrival probability a navigable line must show
    ensemble_seed: int = 1                   # the seed of the uncertainty's draws

    def with_options(self, **changes):
        """A copy with the given fields changed (None keeps the default)."""
        return replace(self, **{k: tuple(v) if isinstance(v, list) else v
                                for k, v in changes.items() if v is not None})

    @property
    def animated_flow(self):
        return self.shown_flow if self.shown_flow in self.flows else self.flows[0]


DEFAULTS = StudyConfig()


def current(config=None):
    """`config`, or the module's DEFAULTS as they are now (read at each call, not at import)."""
    return DEFAULTS if config is None else config


def seed_conditions(config=None):
    """The seed paper's conditions for its figures: no gravity, no IEC ramp limits."""
    return current(config).with_options(gravity=(0.0, 0.0, 0.0), safety_mode="None")


def read_centerline(file_name, name=None):
    """A centerline file (.vtp, as VMTK writes them)."""
    import os
    from paraview import simple
    return simple.XMLPolyDataReader(registrationName=name, FileName=[os.path.abspath(file_name)])


def read_image(file_name, name=None):
    """The Medical Image Reader on an angiogram or label (NIfTI, NRRD, MetaImage, DICOM)."""
    import os
    from paraview import simple
    return simple.MedicalImageReader(registrationName=name, FileName=os.path.abspath(file_name))


def waveform(flow, config=None, name=None):
    """A Blood Flow Waveform preset at the study's mean flow, long enough for a whole navigation."""
    config = current(config)
    from paraview import simple
    return simple.BloodFlowWaveform(registrationName=name, Preset=flow, MeanFlowRate=config.mean_flow_rate,
                                    Duration=config.waveform_duration)


def segment(image, start=None, config=None, name=None):
    """The Vessel Segmentation: the component that holds `start` (mm), else the largest, at the
    study's scales (chosen from the image by default), threshold and growth."""
    config = current(config)
    from paraview import simple
    options = {"UseSeedPoint": 1, "SeedPoint": list(start)} if start is not None else {}
    if config.scales:
        minimum, maximum, steps = config.scales
        options.update(AutomaticScales=0, SigmaMinimum=minimum, SigmaMaximum=maximum, NumberOfSigmaSteps=int(steps))
    if config.threshold > 0:
        options.update(ThresholdMode="Value", ThresholdValue=config.threshold)
    return simple.VesselSegmentation(registrationName=name, Input=image, GrowToEdge=int(config.grow_to_edge),
                                     MaximumGrowth=config.maximum_growth, **options)


def extract_centerline(vessel, start=None, targets=(), name=None):
    """The Centerline Extraction from `start` to every target (mm); without them, the two ends of
    the longest path."""
    from paraview import simple
    points = {"UseSourcePoint": 1, "SourcePoint": list(start)} if start is not None else {}
    if targets:
        points["TargetPoints"] = [c for t in targets for c in t]
    return simple.CenterlineExtraction(registrationName=name, Input=vessel, **points)


def resample(centerline, config=None, radius="Automatic", name=None):
    """The Centerline PCHIP: the planned path, with its curvature, radius and share of the flow."""
    config = current(config)
    from paraview import simple
    return simple.CenterlinePCHIP(registrationName=name, Input=centerline, StepLength=config.step_length,
                                  CurvatureMethod=config.curvature_method,
                                  SmoothingMethod=config.smoothing_method,
                                  SplineTolerance=config.spline_tolerance,
                                  SmoothingIterations=config.smoothing_iterations,
                                  FlowSplit=config.flow_split, RadiusArrayName=radius)


def branches(path, radius="Automatic", name=None):
    """The Centerline Branches: the path split at its bifurcations, with VMTK's group arrays."""
    from paraview import simple
    return simple.CenterlineBranches(registrationName=name, Input=path, RadiusArrayName=radius)


def path_from_image(image, start=None, targets=(), config=None):
    """The stages from an angiogram or label to the planned path, as the study and the toolbar
    name them: (vessel, centerline, path)."""
    vessel = segment(image, start, config, name="Vessel")
    centerline = extract_centerline(vessel, start, targets, name="Centerline")
    return vessel, centerline, resample(centerline, config, name="Path")


def corridor(path, config=None, name=None):
    """The Virtual Fixture Tube: where the sphere's centre may go."""
    config = current(config)
    from paraview import simple
    return simple.VirtualFixtureTube(registrationName=name, Input=path, SphereRadius=config.sphere_radius)


def _conditions(path, flow, config, tracking_period):
    """The navigation's inputs and conditions, which the simulator and the predictor share."""
    period = min(config.tracking_periods) if tracking_period is None else tracking_period
    return dict(Path=path, Flow=flow, TrackingPeriod=period, SphereRadius=config.sphere_radius,
                Gravity=list(config.gravity), SafetyMode=config.safety_mode)


def navigate(path, flow, config=None, tracking_period=None, index=0, name=None, **settings):
    """The MRbot Navigation Simulator on line `index` under the waveform `flow` (the fastest
    tracking period when none is given); `settings` are further simulator properties."""
    from paraview import simple
    return simple.MRbotNavigationSimulator(registrationName=name, PathIndex=index,
                                           **_conditions(path, flow, current(config), tracking_period), **settings)


def predict(path, flow, config=None, tracking_period=None, name=None, **settings):
    """The Navigation Predictor on every line under the conditions `navigate` would simulate."""
    from paraview import simple
    return simple.NavigationPredictor(registrationName=name, **_conditions(path, flow, current(config),
                                                                           tracking_period), **settings)


def navigability(path, flow, tracking_period, index=0, profile="Clinical", config=None, name=None,
                 lumen_radius_offset=0.0):
    """The Navigability Map of line `index` on a scanner profile under the waveform preset `flow` at
    the study's mean flow and a tracking period (s), for the study's sphere and gravity, of the lumen
    widened by `lumen_radius_offset` (mm; negative narrows it)."""
    config = current(config)
    from paraview import simple
    return simple.NavigabilityMap(registrationName=name, Path=path,
                                  Flow=waveform(flow, config, name=f"{name}-{flow}Flow" if name else None),
                                  TrackingPeriod=tracking_period, PathIndex=index, SphereRadius=config.sphere_radius,
                                  Gravity=list(config.gravity), ScannerProfile=profile,
                                  LumenRadiusOffset=lumen_radius_offset)


def uncertainty_ensemble(path, index, profile, config, flows, periods, uncertainty, lumen_radius, first=0, runs=None,
                         max_gradient=None):
    """The Ensemble Study of line `index` on `profile` under every flow x Tp given, `runs`
    (config.runs) draws each over the procedure's `uncertainty` (mrnav.verdict's keys), from draw
    `first` of the seed's sequence; with `max_gradient` (mT/m, every axis), at that limit."""
    from paraview import simple
    return simple.EnsembleStudy(
        Path=path, PathIndex=index, Flows=list(flows), TrackingPeriods=list(periods), MeanFlowRate=config.mean_flow_rate,
        MaxTime=config.waveform_duration, SphereRadius=config.sphere_radius, Gravity=list(config.gravity),
        SafetyMode=config.safety_mode, ScannerProfile=profile, TrackingNoise=uncertainty["tracking_noise_mm"],
        SamplingMode="Uncertainty", NumberOfSamples=runs or config.runs, FirstSample=first,
        RandomSeed=config.ensemble_seed,
        MeanFlowUncertainty=uncertainty["mean_flow"], HeartRateUncertainty=uncertainty["heart_rate"],
        MagnetizationUncertainty=uncertainty["magnetization"], LumenRadiusUncertainty=lumen_radius,
        ReleasePhaseUncertainty=int(uncertainty["release_phase"]), MaxGradients=[max_gradient or 0.0])


def run_scenarios(path_source, config=None, path_index=0, scanner_profile="Custom", only=None):
    """Runs every flow x tracking period of `config` (the study's defaults when None), or those of
    the set `only`, on line `path_index` on a scanner profile (Custom: the simulator's 40 mT/m,
    200 T/m/s), each with its dB/dt; returns {(flow, tp): {"trajectory", "series", "dbdt"}} of
    fetched outputs and the waveforms of the flows run. The proxies it makes are deleted again."""
    import mrnav
    from paraview import simple
    config = current(config)
    results, waveforms = {}, {}
    for flow in config.flows:
        periods = [tp for tp in config.tracking_periods if only is None or (flow, tp) in only]
        if not periods:
            continue
        flow_proxy = waveform(flow, config)
        waveforms[flow] = simple.servermanager.Fetch(flow_proxy)
        for tp in periods:
            run = navigate(path_source, flow_proxy, config, tp, path_index, ScannerProfile=scanner_profile)
            where = f"the navigation of line {path_index}, {flow} flow, Tp {tp:g} s"
            mrnav.update_or_raise(run, where)  # a refused input says so, not a traceback later
            dbdt = simple.DbDtCalculator(Input=simple.OutputPort(run, 3))
            mrnav.update_or_raise(dbdt, f"dB/dt of {where}")
            results[(flow, tp)] = {"trajectory": simple.servermanager.Fetch(run),
                                   "series": simple.servermanager.Fetch(run, idx=1),
                                   "dbdt": simple.servermanager.Fetch(dbdt)}
            simple.Delete(dbdt)
            simple.Delete(run)
        simple.Delete(flow_proxy)
    return results, waveforms


def show_solid(port, view, colour, opacity=1.0, line_width=1.0, lit=True):
    """Shows `port` in `view` in one colour (unlit: that exact colour, whatever the light)."""
    from paraview import simple
    display = simple.Show(port, view)
    simple.ColorBy(display, ("POINTS", None))
    display.DiffuseColor = display.AmbientColor = list(colour)
    display.Opacity = opacity
    display.LineWidth = line_width
    if not lit:
        display.Ambient, display.Diffuse = 1.0, 0.0
    return display


def show_study(view, surface, path, tube, runs):
    """The study's 3-D view: the vessel surface, the white path and corridor, the red actual
    paths and the sphere of the first run, framed on the paths. The vessel and corridor are faint
    and the paths unlit and wide, so that the navigation stands out: a changed trajectory changes
    the picture by more than an image comparison's tolerance (two pixels, 105 per colour)."""
    from paraview import simple
    if surface is not None:
        show_solid(surface, view, VESSEL, 0.15)
    show_solid(tube, view, WHITE, 0.1)
    show_solid(path, view, WHITE, 1.0, 2.0, lit=False)
    trajectories = [simple.OutputPort(run, 0) for run in runs]
    for trajectory in trajectories:
        show_solid(trajectory, view, RED, 1.0, 4.0, lit=False)
    if runs:
        show_solid(simple.OutputPort(runs[0], 2), view, SPHERE)
    boxes = [port.GetDataInformation().GetBounds() for port in [path] + trajectories]
    # Their bounding sphere, not a closest fit: the framing holds at any view size (a test's).
    view.ResetCamera(*[(max if i % 2 else min)(b[i] for b in boxes) for i in range(6)])


def build_gui_study(image=None, config=None):
    """What the MRNav toolbar's button builds on the active image (or `image`): segmentation,
    centerline, path, corridor, the animated flow's waveform and the navigation, shown in the
    active render view, with the navigation's time series in a line chart beside it. The Source
    and Seed Points are the filters' own: set them (or Target Points) and press Apply after.
    Returns the navigation proxy."""
    config = current(config)
    from paraview import simple
    image = image or simple.GetActiveSource()
    if image is None:
        raise ValueError("select an image (an angiogram) in the Pipeline Browser first.")
    vessel, centerline, path = path_from_image(image, config=config)
    tube = corridor(path, config, name="Corridor")
    flow = waveform(config.animated_flow, config, name=f"{config.animated_flow}Flow")
    run = navigate(path, flow, config, name="Navigation")
    for stage in (vessel, centerline, path, tube, flow, run):
        stage.UpdatePipeline()  # as if Apply had been pressed after each
    view = simple.GetActiveViewOrCreate("RenderView")
    simple.Hide(image, view)
    show_study(view, simple.OutputPort(vessel, 1), path, tube, [run])
    chart = simple.CreateView("XYChartView")
    simple.AssignViewToLayout(chart)
    series = simple.Show(simple.OutputPort(run, 1), chart)
    series.UseIndexForXAxis = 0
    series.XArrayName = "Time"
    simple.Render(chart)
    simple.SetActiveView(view)
    simple.Render(view)
    simple.SetActiveSource(run)
    return run
