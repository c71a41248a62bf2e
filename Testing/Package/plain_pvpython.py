# SPDX-License-Identifier: BSD-3-Clause
"""A user's pvpython script on the installed package: no plugin loaded by hand, no path set.
The MRNav filters are there at start-up; a small synthetic vessel is segmented and its centerline
resampled, and the numbers are checked; the Navigation Predictor uses the installed model."""
from paraview.simple import *

angiogram = SyntheticAngiogram()
segmentation = VesselSegmentation(Input=angiogram)
centerline = CenterlineExtraction(Input=segmentation)
path = CenterlinePCHIP(Input=centerline, StepLength=0.5)
path.UpdatePipeline()
info = path.GetDataInformation()
points = info.GetNumberOfPoints()
bounds = info.GetBounds()
length = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
print(f"path: {points} points, extent {length:.1f} mm")
assert points > 20, f"the resampled path has {points} points"
assert length > 10.0, f"the path spans {length:.1f} mm"
# The Navigation Predictor finds its bundled model beside the installed plugin.
predictor = NavigationPredictor(Path=path, Gravity=[0, 0, 0], MeanFlowRate=0.5)
predicted = servermanager.Fetch(predictor)
probability = predicted.GetCellData().GetArray("CleanArrivalProbability")
assert probability is not None and 0.0 <= probability.GetValue(0) <= 1.0, "the predictor gives a probability"
model = predicted.GetFieldData().GetAbstractArray("ModelDirectory").GetValue(0)
assert "/plugins/MRNav/NavigationPredictor" in model, f"the installed model is used ({model})"
print(f"predictor: clean arrival {probability.GetValue(0):.2f} with the model in {model}")
print("plain pvpython script: MRNav filters ran")
