# SPDX-License-Identifier: BSD-3-Clause
"""Bad input the GUI's domains forbid but scripts can still set, and inputs too large to answer
honestly: each filter enforces the domain itself, with one error that names the property and an
empty output, before any step of work (no progress reported first): negative or non-finite radii
and coordinates in the Virtual Fixture Tube, a tube beyond 1 GB, a negative or NaN MeanFlowRate in
the simulator and the Navigability Map, a Lumen Radius Offset that leaves the sphere no room or is
NaN, a negative CostPower in the Centerline Extraction, 10 000 sigma steps in the Vessel
Segmentation, an unknown ScannerProfile, a negative FlowFraction and a PredictionHorizon longer
than MaxTime in the navigation filters, a tracking or update period longer than MaxTime in the
simulator, a simulator error inside the figures, a Vessel Segmentation of an image with no contrast
or with NaN voxels (errors) or of noise only (a warning), and a Centerline Extraction fed the raw
angiogram, a label with no background or a label of one voxel; and ParaView's abort of a
navigation, a segmentation and an Ensemble Study."""
import os
import tempfile

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

work = tempfile.mkdtemp(prefix="mrnav-bad-input-")


def line_file(name, points, radii):
    data, pts, cells, radius = vtkPolyData(), vtkPoints(), vtkCellArray(), vtkDoubleArray()
    radius.SetName("Radius")
    cells.InsertNextCell(len(points))
    for p, r in zip(points, radii):
        cells.InsertCellPoint(pts.InsertNextPoint(p))
        radius.InsertNextValue(r)
    data.SetPoints(pts)
    data.SetLines(cells)
    data.GetPointData().AddArray(radius)
    path = os.path.join(work, name + ".vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.SetDataModeToAscii()
    writer.Write()
    return simple.XMLPolyDataReader(FileName=[path])


def work_steps(proxy):
    """The progress the filter reports strictly between 0 and 1, as a list that fills while it
    updates (its pipeline reports 0 and 1 around every update): a count of its steps of work,
    where a time would measure the machine."""
    steps = []

    def record(caller, event):
        if 0.0 < caller.GetProgress() < 1.0:
            steps.append(caller.GetProgress())
    proxy.GetClientSideObject().AddObserver(vtkCommand.ProgressEvent, record)
    return steps


def expect_error(what, proxy, fragment):
    steps = work_steps(proxy)
    data, errors = mrnav.update(proxy)
    points = data.GetNumberOfPoints() if hasattr(data, "GetNumberOfPoints") else data.GetNumberOfRows()
    mt.check(len(errors) == 1 and fragment in errors[0] and points == 0 and not steps,
             f"{what}: one error naming '{fragment}', an empty output, before any step of work "
             f"({errors}, {len(steps)} progress steps)")


straight = [(float(i), 0.0, 0.0) for i in range(20)]
expect_error("a negative radius in the Virtual Fixture Tube",
             simple.VirtualFixtureTube(Input=line_file("negative", straight, [2.0] * 10 + [-1.0] * 10)),
             "radii must be finite and >= 0")
expect_error("a NaN coordinate in the Virtual Fixture Tube",
             simple.VirtualFixtureTube(Input=line_file("nan", straight[:5] + [(float("nan"), 0, 0)] + straight[6:],
                                                       [2.0] * 20)), "NaN or infinite coordinate")
path = simple.CenterlinePCHIP(Input=line_file("good", straight, [2.0] * 20))
dense = simple.CenterlinePCHIP(Input=line_file("dense", straight, [2.0] * 20), StepLength=1e-5)
expect_error("a tube of 1.9e6 points x 24 sides", simple.VirtualFixtureTube(Input=dense), "would take more than 1 GB")
for value in (-1.0, float("nan")):
    expect_error(f"MeanFlowRate {value} in the simulator",
                 simple.MRbotNavigationSimulator(Path=path, MeanFlowRate=value), "MeanFlowRate must be a finite flow")
    expect_error(f"MeanFlowRate {value} in the Navigability Map",
                 simple.NavigabilityMap(Path=path, MeanFlowRate=value), "MeanFlowRate must be a finite flow")

# The lumen of radius 2 mm narrowed by 1.8 mm leaves the 0.3 mm sphere no room.
expect_error("a Lumen Radius Offset that leaves the sphere no room in the Navigability Map",
             simple.NavigabilityMap(Path=path, LumenRadiusOffset=-1.8), "leaves the sphere (radius 0.300000 mm) no room")
expect_error("a NaN Lumen Radius Offset in the Navigability Map",
             simple.NavigabilityMap(Path=path, LumenRadiusOffset=float("nan")), "LumenRadiusOffset must be a finite")
for name, make in (("simulator", simple.MRbotNavigationSimulator), ("Navigability Map", simple.NavigabilityMap)):
    expect_error(f"an unknown ScannerProfile in the {name}", make(Path=path, ScannerProfile=7),
                 "ScannerProfile must be Clinical (0), HighGradientInsert (1) or Custom (2)")
    expect_error(f"a negative FlowFraction in the {name}", make(Path=path, FlowFraction=-0.5),
                 "FlowFraction must lie in [0, 1]")
expect_error("a PredictionHorizon longer than MaxTime",
             simple.MRbotNavigationSimulator(Path=path, PredictionHorizon=2.0, MaxTime=1.0), "is longer than MaxTime")
# A period of 1e300 s would overflow its count of time steps; any period beyond MaxTime is refused.
for period in ("TrackingPeriod", "GradientUpdatePeriod"):
    expect_error(f"a {period} of 1e300 s in the simulator",
                 simple.MRbotNavigationSimulator(Path=path, **{period: 1e300}), "must not exceed MaxTime")

from mrnav import pipeline  # noqa: E402
try:
    pipeline.run_scenarios(path, pipeline.StudyConfig(flows=("Steady",), tracking_periods=(0.1,), sphere_radius=5.0))
    mt.check(False, "a sphere larger than the lumen in the figures' scenarios is refused")
except mrnav.PipelineError as error:
    mt.check("the navigation of line 0, Steady flow, Tp 0.1 s" in str(error) and "larger than the lumen" in str(error),
             f"the figures name the scenario and the simulator's reason, not a traceback ({error})")

angiogram = simple.SyntheticAngiogram(Dimensions=[48, 40, 40])
expect_error("10 000 sigma steps", simple.VesselSegmentation(Input=angiogram, AutomaticScales=0, NumberOfSigmaSteps=10000),
             "NumberOfSigmaSteps within 1-20")
expect_error("scales that cannot fit the image",
             simple.VesselSegmentation(Input=angiogram, AutomaticScales=0, SigmaMaximum=500.0),
             "SigmaMaximum (500 mm) cannot fit the image: a scale may be at most a quarter of its narrowest side")
expect_error("a negative CostPower",
             simple.CenterlineExtraction(Input=simple.VesselSegmentation(Input=angiogram), CostPower=-1.0),
             "CostPower is -1")
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402


def image_of(value, kind=vtkUnsignedCharArray, name="Label"):
    """A 12^3 image (0.5 mm voxels) whose voxel i holds value(i)."""
    image, array = vtkImageData(), kind()
    image.SetDimensions(12, 12, 12)
    image.SetSpacing(0.5, 0.5, 0.5)
    array.SetName(name)
    array.SetNumberOfTuples(12 ** 3)
    for i in range(12 ** 3):
        array.SetValue(i, value(i))
    image.GetPointData().SetScalars(array)
    producer = simple.PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    return producer


for what, value, fragment in (("an all-zero image", lambda i: 0.0, "no contrast (every voxel is 0)"),
                              ("a constant image", lambda i: 7.0, "no contrast (every voxel is 7)"),
                              ("an image with NaN voxels", lambda i: float("nan") if i % 97 == 0 else float(i % 5),
                               "holds 18 NaN or infinite voxels of 1728")):
    expect_error(f"{what} into the Vessel Segmentation",
                 simple.VesselSegmentation(Input=image_of(value, vtkFloatArray, "Intensity")), fragment)
# Images that hold no vessel give a plausible label all the same: the segmentation warns, with
# the contrast-to-noise ratio of what it found and the vesselness range; the bundled phantom and
# a synthetic angiogram at its default noise do not warn. (Smoothed noise on a small image holds
# blobs that do stand out, and is not warned about.)
import numpy as np  # noqa: E402

noise = np.random.default_rng(3)
# Two values make a label (a binary segmentation), whose warning is about its size, not its contrast.
for what, voxels, fragment in (("Gaussian noise", noise.normal(100.0, 30.0, 12 ** 3), "contrast-to-noise ratio of only"),
                               ("uniform noise", noise.uniform(0.0, 1000.0, 12 ** 3), "contrast-to-noise ratio of only"),
                               ("sparse bright dots", 1000.0 * (noise.random(12 ** 3) < 0.01), "taken as a label")):
    warnings = []
    data, errors = mrnav.update(simple.VesselSegmentation(Input=image_of(lambda i: voxels[i], vtkFloatArray,
                                                                         "Intensity")), warnings)
    mt.check(not errors and len(warnings) == 1 and fragment in warnings[0],
             f"{what} into the Vessel Segmentation: one warning that it holds no vessel ({errors}, {warnings})")
for what, image in (("the bundled phantom", simple.MedicalImageReader(FileName=mrnav.sample_path("phantom-mra.mha"))),
                    ("a synthetic angiogram", angiogram)):
    warnings = []
    data, errors = mrnav.update(simple.VesselSegmentation(Input=image), warnings)
    mt.check(not errors and not warnings and data.GetNumberOfPoints() > 0,
             f"{what} segments without a warning ({errors}, {warnings})")
expect_error("the raw angiogram into the Centerline Extraction", simple.CenterlineExtraction(Input=angiogram),
             "is not a label of 0 and 1")
expect_error("a label with no background", simple.CenterlineExtraction(Input=image_of(lambda i: 1)),
             "has no background voxel")
expect_error("a one-voxel label", simple.CenterlineExtraction(Input=image_of(lambda i: int(i == 942))),
             "holds 1 lumen voxels, too few")
# Found only after the front has run, so after some work: one error and an empty output.
data, errors = mrnav.update(
    simple.CenterlineExtraction(Input=simple.VesselSegmentation(Input=angiogram), MinimumBranchLength=1000.0))
mt.check(data.GetNumberOfPoints() == 0 and len(errors) == 1 and
         "no branch of the vessel tree reached from the source is at least MinimumBranchLength (1000 mm)" in errors[0],
         f"a tree with no branch as long as Minimum Branch Length: one error naming it, an empty output ({errors})")
expect_error("a negative Minimum Branch Radius",
             simple.CenterlineExtraction(Input=simple.VesselSegmentation(Input=angiogram), MinimumBranchRadius=-1.0),
             "each must be a finite length >= 0 mm")
# A point set while the switch that uses it is off would silently do nothing: each filter warns.
for what, proxy, fragment in (
        ("a minimum branch length with target points", simple.CenterlineExtraction(
            Input=simple.VesselSegmentation(Input=angiogram), MinimumBranchLength=9.0,
            TargetPoints=list(mt.points(mrnav.update(simple.CenterlineExtraction(
                Input=simple.VesselSegmentation(Input=angiogram)))[0])[-1])),
         "MinimumBranchLength and MinimumBranchRadius choose the outlets only without Target Points"),
        ("a Source Point without Use Source Point", simple.CenterlineExtraction(
            Input=simple.VesselSegmentation(Input=angiogram), SourcePoint=[1.0, 2.0, 3.0]),
         "SourcePoint (1.000000, 2.000000, 3.000000) is ignored while UseSourcePoint is 0"),
        ("a Seed Point without Use Seed Point", simple.VesselSegmentation(Input=angiogram, SeedPoint=[1.0, 2.0, 3.0]),
         "SeedPoint (1.000000, 2.000000, 3.000000) is ignored while UseSeedPoint is 0")):
    warnings = []
    data, errors = mrnav.update(proxy, warnings)
    mt.check(not errors and any(fragment in w for w in warnings) and data.GetNumberOfPoints() > 0,
             f"{what}: the filter runs and warns that the point is ignored ({errors}, {warnings})")

# ParaView's abort (vtkAlgorithm::AbortExecute, set here from a progress observer as a client
# would) ends long work at its next progress step, with an empty output and one message.
def aborted(what, proxy, fragment):
    def stop(caller, event):
        if caller.GetProgress() > 0.0:
            caller.SetAbortExecute(1)
    steps = work_steps(proxy)
    proxy.GetClientSideObject().AddObserver(vtkCommand.ProgressEvent, stop)
    warnings = []
    data, errors = mrnav.update(proxy, warnings)
    points = data.GetNumberOfPoints() if hasattr(data, "GetNumberOfPoints") else data.GetNumberOfRows()
    messages = errors + warnings
    mt.check(points == 0 and len(messages) == 1 and fragment in messages[0] and len(steps) == 1,
             f"{what}: aborted at its first progress step, an empty output, one message naming '{fragment}' "
             f"({messages}, {points} points, {len(steps)} progress steps)")


aborted("a 1000 s navigation", simple.MRbotNavigationSimulator(
    Path=path, ControllerMode="OpenLoop", ConstantGradient=[0, 0, 0], MeanFlowRate=0.0, Gravity=[0, 0, 0],
    MaxTime=1000.0, StallTime=1000.0), "aborted at 1 % of MaxTime")
aborted("a Vessel Segmentation", simple.VesselSegmentation(Input=simple.SyntheticAngiogram()), "aborted; the output is empty")
aborted("an Ensemble Study", simple.EnsembleStudy(Path=path), "aborted after")

import shutil  # noqa: E402
shutil.rmtree(work, ignore_errors=True)
mt.finish()
