# SPDX-License-Identifier: BSD-3-Clause
"""Every numeric property of every MRNav filter, source and reader (the proxies of Proxies/*.xml,
read as XML, with the properties they inherit), one at a time on an otherwise default and small
pipeline: set to its domain's bounds, just beyond them, NaN, +inf and -inf (integers: the bounds
and one beyond; enumerations and booleans: their lowest and highest value and one beyond; the
positions, which have no domain: NaN and the infinities). Each update must end in one error (the
filter's sentence) with empty outputs, or in outputs whose every number (points, point, cell,
field and row data) is finite (but the Navigability Map's RequiredMaxGradient, +inf when no
gradient suffices); a crash or a hang ends the test, and the case it was on is printed before it
runs. The refusals whose sentence does not name the property are listed.

Also: a flow table holding values beyond what the physics can hold (1e308, -1e308, 1.7e308 ml/s),
fed straight into the simulator as a table, and the same table through the Flow Waveform Reader:
one error naming the sample and the bound, an empty output."""
import glob
import math
import os
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkDataArray  # noqa: E402

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DATA = os.path.join(SOURCE, "Data")
NUMBER = ("IntVectorProperty", "DoubleVectorProperty")
POSITIONS = {"SourcePoint", "SeedPoint", "TargetPoints"}
# The Navigability Map's answer when no gradient moves the sphere (no magnetisation, or a flow no
# gradient overcomes): +inf by its documentation (docs/guide.md: the Navigability Map), never NaN or -inf.
NO_GRADIENT_SUFFICES = {"RequiredMaxGradient", "PointRequiredMaxGradient"}
work = tempfile.mkdtemp(prefix="mrnav-sweep-")

proxies = {}
for path in sorted(glob.glob(os.path.join(SOURCE, "Proxies", "*.xml"))):
    for proxy in ET.parse(path).getroot().iter("SourceProxy"):
        proxies[proxy.get("name")] = proxy


def numeric_properties(name):
    """The proxy's own numeric properties and its bases', as XML elements."""
    proxy = proxies[name]
    own = [p for p in proxy if p.tag in NUMBER and p.get("information_only") != "1"]
    base = proxy.get("base_proxyname")
    return own + (numeric_properties(base) if base else [])


def first(text):
    return float(text.split()[0])


def cases(prop):
    """The values to try: (label, value)."""
    integer = prop.tag == "IntVectorProperty"
    domains = {child.tag: child for child in prop}
    nonfinite = [] if integer else [("NaN", math.nan), ("+inf", math.inf), ("-inf", -math.inf)]
    if "EnumerationDomain" in domains or "BooleanDomain" in domains:
        values = ([int(e.get("value")) for e in domains["EnumerationDomain"].iter("Entry")]
                  if "EnumerationDomain" in domains else [0, 1])
        low, high = min(values), max(values)
        return [("lowest", low), ("highest", high), ("below", low - 1), ("above", high + 1)]
    out = []
    domain = domains.get("DoubleRangeDomain", domains.get("IntRangeDomain"))
    if domain is not None:
        for side, sign in (("min", -1), ("max", 1)):
            if domain.get(side) is not None:
                bound = first(domain.get(side))
                step = 1 if integer else 1e-3 * max(1.0, abs(bound))
                beyond = bound + sign * step
                out += [(side, int(bound) if integer else bound),
                        ("below min" if sign < 0 else "above max", int(beyond) if integer else beyond)]
    return out + nonfinite


def arrays(data):
    """Every numeric array of a dataset's outputs: (where, numpy array)."""
    found = []
    if hasattr(data, "GetPoints") and data.GetPoints() is not None:
        found.append(("points", vtk_to_numpy(data.GetPoints().GetData())))
    groups = [("field", data.GetFieldData())]
    for where, getter in (("point", "GetPointData"), ("cell", "GetCellData"), ("row", "GetRowData")):
        if hasattr(data, getter):
            groups.append((where, getattr(data, getter)()))
    for where, group in groups:
        for k in range(group.GetNumberOfArrays()):
            array = group.GetAbstractArray(k)
            if isinstance(array, vtkDataArray) and array.GetNumberOfTuples():
                found.append((f"{where} {array.GetName()}", vtk_to_numpy(array)))
    return found


def size(data):
    """How much an output holds: points, cells and rows (0: empty)."""
    total = 0
    for getter in ("GetNumberOfPoints", "GetNumberOfCells", "GetNumberOfRows"):
        if hasattr(data, getter):
            total += getattr(data, getter)()
    return total


def outputs(proxy):
    algorithm = proxy.GetClientSideObject()
    return [algorithm.GetOutputDataObject(port) for port in range(algorithm.GetNumberOfOutputPorts())]


def first_nonfinite(proxy):
    for port, data in enumerate(outputs(proxy)):
        for where, values in arrays(data):
            if where.split()[-1] in NO_GRADIENT_SUFFICES:
                values = np.where(values == math.inf, 0.0, values)
            if values.dtype.kind == "f" and not np.isfinite(values).all():
                return f"port {port} {where}: {values[~np.isfinite(values)][:3]}"
    return None


counts = {"cases": 0, "errors": 0, "finite": 0}
unnamed = []  # refusals whose sentence does not name the property set (printed, not failed)
slowest = (0.0, "")


def check_case(proxy, what, name=None):
    """One update: one error (naming the property `name`) and empty outputs, or finite outputs."""
    global slowest
    print(what, flush=True)  # the case a crash or hang was on
    counts["cases"] += 1
    start = time.perf_counter()
    data, errors = mrnav.update(proxy)
    seconds = time.perf_counter() - start
    slowest = max(slowest, (seconds, what))  # said, not checked: a hang meets the CTest TIMEOUT
    if errors:
        counts["errors"] += 1
        sizes = [size(d) for d in outputs(proxy)]
        mt.check(len(errors) == 1 and not any(sizes),
                 f"{what}: one error and empty outputs ({errors}, output sizes {sizes})")
        if name is not None and name not in errors[0]:
            unnamed.append(f"{what}: {errors[0]}")
    else:
        counts["finite"] += 1
        bad = first_nonfinite(proxy)
        mt.check(bad is None, f"{what}: no error, so the outputs must be finite ({bad})")
    return errors


def sweep(name, proxy):
    """Each numeric property of proxy `name` through its cases, back to its value after each."""
    sm = proxy.SMProxy
    start = time.perf_counter()
    before = counts["cases"]
    errors = check_case(proxy, f"{name}: defaults")
    mt.check(not errors and any(size(d) for d in outputs(proxy)),
             f"{name}: the sweep's small pipeline runs at its defaults, with an output ({errors})")
    for prop in numeric_properties(name):
        pname = prop.get("name")
        smp = sm.GetProperty(pname)
        if smp is None:
            continue
        kept = [smp.GetElement(i) for i in range(smp.GetNumberOfElements())]
        tries = cases(prop) if pname not in POSITIONS else [
            ("NaN", math.nan), ("+inf", math.inf), ("-inf", -math.inf)]
        for label, value in tries:
            width = max(len(kept), int(prop.get("number_of_elements", "1")) or 3, 1)
            smp.SetNumberOfElements(width)
            for i in range(width):
                smp.SetElement(i, value)
            sm.UpdateVTKObjects()
            check_case(proxy, f"{name}.{pname} = {label} ({value})", pname)
        smp.SetNumberOfElements(len(kept))
        for i, v in enumerate(kept):
            smp.SetElement(i, v)
        sm.UpdateVTKObjects()
    print(f"{name}: {counts['cases'] - before} cases in {time.perf_counter() - start:.1f} s", flush=True)


def table_file(name, rows):
    path = os.path.join(work, name)
    with open(path, "w") as stream:
        stream.write("".join(f"{t!r} {q!r}\n" for t, q in rows))
    return path


# The small pipeline: the first half of the seed's rigid tube (a 2.5 mm lumen; its whole 135 mm is
# longer than the Navigation Predictor's training), the phantom's two-branch centerline, a small
# synthetic angiogram and its segmentation; navigations of at most 2 s.
half = mt.read_vtp(os.path.join(DATA, "seed-path.vtp"))
points = half.GetNumberOfPoints() // 2
half.GetLines().Initialize()
half.GetLines().InsertNextCell(points)
for k in range(points):
    half.GetLines().InsertCellPoint(k)
seed = simple.XMLPolyDataReader(FileName=[mt.write_vtp(half, work)])
phantom = simple.XMLPolyDataReader(FileName=[os.path.join(DATA, "phantom-centerline.vtp")])
path = simple.CenterlinePCHIP(Input=seed, StepLength=0.5)
short = dict(MaxTime=2.0, Gravity=[0, 0, 0])
angiogram = simple.SyntheticAngiogram(Dimensions=[40, 30, 20], Spacing=1.0, Noise=20)
segmentation = simple.VesselSegmentation(Input=angiogram)
flow_table = table_file("flow.txt", [(0.0, 1.0), (0.5, 2.0), (1.0, 1.0)])
simulator = simple.MRbotNavigationSimulator(Path=path, OutputEvery=1000, **short)

builders = {
    "BloodFlowWaveform": lambda: simple.BloodFlowWaveform(Duration=1.0),
    "FlowWaveformReader": lambda: simple.FlowWaveformReader(FileName=flow_table),
    "SyntheticAngiogram": lambda: simple.SyntheticAngiogram(Dimensions=[24, 18, 12], Spacing=1.5),
    "MedicalImageReader": lambda: simple.MedicalImageReader(FileName=os.path.join(DATA, "phantom-mra.mha")),
    "VesselSegmentation": lambda: simple.VesselSegmentation(Input=angiogram),
    "CenterlineExtraction": lambda: simple.CenterlineExtraction(Input=segmentation),
    "CenterlinePCHIP": lambda: simple.CenterlinePCHIP(Input=phantom, StepLength=0.5),
    "CenterlineBranches": lambda: simple.CenterlineBranches(Input=phantom),
    "VirtualFixtureTube": lambda: simple.VirtualFixtureTube(Input=path, NumberOfSides=8),
    "MRbotNavigationSimulator": lambda: simple.MRbotNavigationSimulator(Path=path, OutputEvery=1000, **short),
    "NavigabilityMap": lambda: simple.NavigabilityMap(Path=path, Gravity=[0, 0, 0]),
    "NavigationPredictor": lambda: simple.NavigationPredictor(Path=path, Gravity=[0, 0, 0]),
    "EnsembleStudy": lambda: simple.EnsembleStudy(Path=path, Flows=[0], TrackingPeriods=[0.1], **short),
    "DbDtCalculator": lambda: simple.DbDtCalculator(Input=simple.OutputPort(simulator, 3)),
}
internal = {name for name, p in proxies.items()
            if p.get("class") and name not in builders and p.find("Deprecated") is None}
mt.check(internal <= {"NavigationProperties", "SphereModel"},
         f"every proxy with a class of its own is swept ({sorted(internal)} are not)")
only = sys.argv[1:]  # a proxy name or two, when run by hand
for name, build in builders.items():
    if not only or name in only:
        proxy = build()
        sweep(name, proxy)
        simple.Delete(proxy)

# A table beyond the physics, fed straight into the simulator (no reader to refuse it first).
beyond = [(0.0, 1e308), (0.5, -1e308), (1.0, 1.7e308)]
csv = os.path.join(work, "beyond.csv")
with open(csv, "w") as stream:
    stream.write("Time,FlowRate\n" + "".join(f"{t!r},{q!r}\n" for t, q in beyond))
table = simple.CSVReader(FileName=[csv])
fed = simple.MRbotNavigationSimulator(Path=path, Flow=table, OutputEvery=1000, **short)
data, errors = mrnav.update(fed)
mt.check(len(errors) == 1 and "sample 0 is 1e+308 ml/s, beyond the bound of 1e+06 ml/s" in errors[0] and
         not any(size(d) for d in outputs(fed)),
         f"a table of 1e308 ml/s into the simulator: one error naming the sample and the bound, no output ({errors})")
reader = simple.FlowWaveformReader(FileName=table_file("beyond.txt", beyond))
data, errors = mrnav.update(reader)
mt.check(len(errors) == 1 and "line 1: the flow is 1e+308 ml/s, beyond the bound of 1e+06 ml/s" in errors[0] and
         data.GetNumberOfRows() == 0,
         f"the same table through the Flow Waveform Reader: one error naming the line and the bound ({errors})")

print(f"{len(unnamed)} refusals do not name the property set:", *unnamed, sep="\n  ")
print(f"{counts['cases']} cases: {counts['errors']} refused with one error, {counts['finite']} finite; "
      f"slowest {slowest[0]:.2f} s ({slowest[1]})")
mt.finish()
