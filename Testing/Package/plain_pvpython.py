"""A user's pvpython script on the installed package: no plugin loaded by hand, no path set.
The MRNav filters are there at start-up; a small synthetic vessel is segmented and its centerline
resampled, and the numbers are checked."""
from paraview.simple import *

angiogram = SyntheticAngiogram()
segmentation = VesselSegmentation(Input=angiogram)
centerline = CenterlineExtraction(Input=segmentation)
path = CenterlinePCHIPResample(Input=centerline, StepLength=0.5)
path.UpdatePipeline()
info = path.GetDataInformation()
points = info.GetNumberOfPoints()
bounds = info.GetBounds()
length = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
print(f"path: {points} points, extent {length:.1f} mm")
assert points > 20, f"the resampled path has {points} points"
assert length > 10.0, f"the path spans {length:.1f} mm"
print("plain pvpython script: MRNav filters ran")
