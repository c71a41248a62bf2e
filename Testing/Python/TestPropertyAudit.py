# SPDX-License-Identifier: BSD-3-Clause
"""The proxies follow ParaView's property conventions (plain Python, the XML read as XML):
every array-name property offers the input's arrays (ArrayListDomain); every number has a range,
an enumeration or a boolean (positions excepted: any point of the image's frame, set with the
3-D handle); the expert properties, and only they, are advanced (EXPERT below is the one list);
no proxy carries a property it ignores (an inherited one that its own list replaces); and every
property's command is a method of MRNav's VTK classes."""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
NUMBER = ("IntVectorProperty", "DoubleVectorProperty")
DOMAINS = ("DoubleRangeDomain", "IntRangeDomain", "EnumerationDomain", "BooleanDomain")
POSITIONS = {"SourcePoint", "SeedPoint", "TargetPoints"}
# The properties a user needs only to change the model or the numerics (docs/guide.md: the panels' conventions).
EXPERT = {
    "VesselSegmentation": "Alpha Beta Gamma NumberOfSigmaSteps ScaleVesselness EdgeFraction MaximumGrowth "
                          "FillHoles SurfaceSmoothingIterations",
    "VirtualFixtureTube": "NumberOfSides SampleDimensions",
    "BloodFlowWaveform": "SampleInterval",
    "SyntheticAngiogram": "Seed",
    "SphereModel": "BloodDensity BloodViscosity CarreauViscosity DragModel SeedDragCoefficient WallEffect "
                   "FlowProfile K0 R0 RGC",
    "NavigationProperties": "SafetyDistance GradientUpdatePeriod PropulsionDutyCycle TrackingLatency ReleasePhase "
                       "PredictionHorizon Kr Kp Ki Kd TimeStep StallTime",
    "MRbotNavigationSimulator": "NoiseSeed OutputEvery",
    "EnsembleStudy": "NoiseSeeds RandomSeed NumberOfThreads FirstSample",
    "CenterlinePCHIP": "SplineTolerance SmoothingIterations SmoothingFactor",
    "CenterlineExtraction": "CostPower",
    "CenterlineBranches": "SharedTolerance",
    "NavigabilityMap": "LumenRadiusOffset",
    "DbDtCalculator": "GradientXArrayName GradientYArrayName GradientZArrayName",
}
# What a proxy's own scenario lists replace: the single values must not be inherited.
REPLACED = {"EnsembleStudy": {"TrackingPeriod", "NoiseSeed", "OutputEvery"}}

proxies = {}
for path in sorted(glob.glob(os.path.join(SOURCE, "Proxies", "*.xml"))):
    for proxy in ET.parse(path).getroot().iter("SourceProxy"):
        proxies[proxy.get("name")] = proxy
methods = set()
for header in glob.glob(os.path.join(SOURCE, "Filters", "**", "vtk*.h"), recursive=True) + \
        glob.glob(os.path.join(SOURCE, "Readers", "vtk*.h")):
    text = open(header).read()
    methods |= set(re.findall(r"\b(\w+)\s*\(", text))
    methods |= {"Set" + m for m in re.findall(r"vtkSet\w*Macro\((\w+)", text)}
    methods |= {"Set" + m for m in re.findall(r"vtkSetStdStringFromCharMacro\((\w+)", text)}
methods |= {"SetInputConnection", "AddInputConnection"}


def own(proxy):
    return [p for p in proxy if p.tag.endswith("Property")]


def chain(name):
    proxy = proxies[name]
    base = proxy.get("base_proxyname")
    return own(proxy) + (chain(base) if base else [])


failures, counted = [], {"array": 0, "number": 0, "advanced": 0, "command": 0}
for name, proxy in proxies.items():
    advanced = set()
    for prop in own(proxy):
        pname, tag = prop.get("name"), prop.tag
        domains = {child.tag for child in prop}
        shown = prop.get("information_only") != "1" and prop.get("panel_visibility") != "never"
        if tag == "StringVectorProperty" and pname.endswith("ArrayName"):
            counted["array"] += 1
            if "ArrayListDomain" not in domains:
                failures.append(f"{name}.{pname}: an array name without an ArrayListDomain")
        if tag in NUMBER and shown and pname not in POSITIONS:
            counted["number"] += 1
            if not domains & set(DOMAINS):
                failures.append(f"{name}.{pname}: a number without a range, enumeration or boolean")
        if prop.get("panel_visibility") == "advanced":
            advanced.add(pname)
        command = prop.get("command")
        if command:
            counted["command"] += 1
            if command not in methods:
                failures.append(f"{name}.{pname}: its command {command} is no method of MRNav's classes")
    expert = set(EXPERT.get(name, "").split())
    counted["advanced"] += len(advanced)
    for missing in sorted(expert - advanced):
        failures.append(f"{name}.{missing}: an expert property that is not advanced")
    for extra in sorted(advanced - expert):
        failures.append(f"{name}.{extra}: advanced but not in EXPERT (add it there, or show it)")
    inherited = {p.get("name") for p in chain(name)}
    for inert in sorted(REPLACED.get(name, set()) & inherited):
        failures.append(f"{name}.{inert}: inherited but replaced by the proxy's own list (it would do nothing)")

print(f"{len(proxies)} proxies: {counted['array']} array names, {counted['number']} numbers, "
      f"{counted['advanced']} advanced, {counted['command']} commands")
for failure in failures:
    print("FAIL " + failure)
if counted["array"] < 8 or counted["number"] < 60:
    failures.append("too few properties found; the parsing has broken")
sys.exit(1 if failures else 0)
