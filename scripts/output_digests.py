# SPDX-License-Identifier: BSD-3-Clause
"""Digests of every MRNav filter's output on fixed inputs (run with pvpython): per output port,
a hash of every point, cell, field and row array and of the points and lines. A refactoring that
changes no behaviour gives the same file on the builds before and after it:

    pvpython scripts/output_digests.py before.json     # on the build before the change
    pvpython scripts/output_digests.py after.json      # on the build after it
    diff before.json after.json

The inputs are the bundled phantom angiogram and seed path, six seeded synthetic angiograms
(voxels of 0.3-0.8 mm, noise 20-120, radii x0.6-1.6), and, from MRNAV_DATA_DIR (default
../shared/data beside the checkout), the VMTK aorta image, the Lausanne TOF-MRA label and a
carotid inflow waveform; every
filter runs with its defaults but for the few settings named below.
"""
import hashlib
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "pvpython"))
import mrnav  # noqa: E402

mrnav.load_plugin()
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402


def sha(data):
    return hashlib.sha1(data).hexdigest()[:16]


def digest(data):
    """Every array of one output, hashed (a string array by its values joined)."""
    out = {}
    for kind in ("PointData", "CellData", "FieldData", "RowData"):
        attributes = getattr(data, "Get" + kind)() if hasattr(data, "Get" + kind) else None
        for i in range(attributes.GetNumberOfArrays() if attributes else 0):
            a = attributes.GetAbstractArray(i)
            values = vtk_to_numpy(a).tobytes() if a.IsA("vtkDataArray") else \
                "\x1f".join(a.GetValue(j) for j in range(a.GetNumberOfValues())).encode()
            out[f"{kind}/{a.GetName()}"] = sha(values)
    if hasattr(data, "GetPoints") and data.GetPoints() is not None:
        out["Points"] = sha(vtk_to_numpy(data.GetPoints().GetData()).tobytes())
    if hasattr(data, "GetLines") and data.GetLines() is not None:
        out["Lines"] = sha(vtk_to_numpy(data.GetLines().GetConnectivityArray()).tobytes())
    return out


def main(target):
    data_dir = os.environ.get("MRNAV_DATA_DIR") or os.path.join(mrnav.SOURCE_ROOT, "..", "shared", "data")
    digests = {}

    def record(name, proxy, ports=1):
        for port in range(ports):
            digests[f"{name}:{port}"] = digest(servermanager.Fetch(simple.OutputPort(proxy, port)))

    images = {"phantom": mrnav.sample_path("phantom-mra.mha"),
              "aorta": os.path.join(data_dir, "vmtk-aorta", "aorta.mha"),
              "tof": os.path.join(data_dir, "lausanne-tof-mra", "sub-000_segmentation.nii.gz")}
    centerlines = {}
    for name, image in images.items():
        if not os.path.isfile(image):
            print(f"{image} is missing: its digests are left out")
            continue
        reader = simple.MedicalImageReader(FileName=image)
        vessel = simple.VesselSegmentation(Input=reader)
        centerlines[name] = simple.CenterlineExtraction(Input=vessel)
        record(f"{name} MedicalImageReader", reader)
        record(f"{name} VesselSegmentation", vessel, 2)
        record(f"{name} CenterlineExtraction", centerlines[name])
    # A seeded family of synthetic angiograms: other voxel sizes, noise levels and vessel radii,
    # each through the same chain.
    for seed, spacing, noise, scale in ((5001, 0.4, 20.0, 1.0), (5002, 0.6, 60.0, 0.7), (5003, 0.35, 90.0, 1.3),
                                        (5004, 0.8, 40.0, 1.6), (5005, 0.5, 120.0, 0.9), (5006, 0.3, 50.0, 0.6)):
        angiogram = simple.SyntheticAngiogram(Seed=seed, Spacing=spacing, Noise=noise, RadiusScale=scale)
        vessel = simple.VesselSegmentation(Input=angiogram)
        centerlines[f"synthetic {seed}"] = simple.CenterlineExtraction(Input=vessel)
        record(f"synthetic {seed} VesselSegmentation", vessel, 2)
        record(f"synthetic {seed} CenterlineExtraction", centerlines[f"synthetic {seed}"])
    path = None
    for name, centerline in centerlines.items():
        resampled = simple.CenterlinePCHIP(Input=centerline, StepLength=0.5)
        record(f"{name} CenterlinePCHIP", resampled)
        record(f"{name} CenterlineBranches", simple.CenterlineBranches(Input=resampled), 2)
        path = path or resampled
    record("VirtualFixtureTube", simple.VirtualFixtureTube(Input=path, SampleFunction=1,
                                                           SampleDimensions=[20, 20, 20]), 3)
    seed = simple.CenterlinePCHIP(Input=simple.XMLPolyDataReader(FileName=[mrnav.sample_path("seed-path.vtp")]),
                                  StepLength=0.1)
    flow = simple.BloodFlowWaveform(Preset="Normal", MeanFlowRate=1.0, Duration=60)
    record("BloodFlowWaveform", flow)
    simulator = simple.MRbotNavigationSimulator(Path=seed, Flow=flow, TrackingPeriod=0.2, Gravity=[0, 0, 0])
    record("MRbotNavigationSimulator", simulator, 4)
    record("DbDtCalculator", simple.DbDtCalculator(Input=simple.OutputPort(simulator, 3)))
    record("NavigabilityMap", simple.NavigabilityMap(Path=seed, Flow=flow))
    record("NavigationPredictor", simple.NavigationPredictor(Path=path, Gravity=[0, 0, 0], MeanFlowRate=0.5))
    record("EnsembleStudy", simple.EnsembleStudy(Path=seed, Flows=[0, 1], TrackingPeriods=[0.2],
                                                 SamplingMode="Uncertainty", NumberOfSamples=6,
                                                 Gravity=[0, 0, 0]), 2)
    record("SyntheticAngiogram", simple.SyntheticAngiogram())
    waveform = os.path.join(data_dir, "waveforms", "boileau2015_cca_inlet.dat")
    if os.path.isfile(waveform):
        record("FlowWaveformReader", simple.FlowWaveformReader(FileName=waveform))
    with open(target, "w") as stream:
        json.dump(digests, stream, indent=1, sort_keys=True)
    print(f"{target}: {len(digests)} outputs, {sum(len(d) for d in digests.values())} digests")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
