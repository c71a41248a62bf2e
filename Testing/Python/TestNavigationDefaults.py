# SPDX-License-Identifier: BSD-3-Clause
"""The navigation defaults agree across the layers: each property of NavigationProperties.xml,
SphereModel.xml and MRbotNavigationSimulator.xml (what the GUI and pvpython start from) against
the same field of the core's NavigationOptions (what C++ callers start from), in the core's SI
units. Plain Python: the files are read as text."""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "..")
# The core keeps SI units where the properties show the customary ones.
SCALE = {"BloodViscosity": 1e-3, "K0": 1e3, "RGC": 1e-3, "SafetyMargin": 1e-3, "V0": 1e-3, "MaxGradient": 1e-3}
# Enumerations the two layers spell differently (an index in the XML, a name or a sign in C++).
NOT_COMPARED = {"FlowDirection"}


def xml_defaults():
    found = {}
    for name in ("NavigationProperties.xml", "SphereModel.xml", "MRbotNavigationSimulator.xml"):
        text = open(os.path.join(SOURCE, "Proxies", name)).read()
        for m in re.finditer(r'<(?:Int|Double)VectorProperty name="(\w+)"[^>]*?default_values="([^"]*)"', text):
            found[m.group(1)] = [float(v) for v in m.group(2).split()]
    return found


def core_defaults():
    text = open(os.path.join(SOURCE, "Filters", "Core", "Navigation", "NavigationModel.h")).read()
    body = text[text.index("struct NavigationOptions"):]
    body = body[:body.index("};")]
    found = {}
    for declaration in re.finditer(r"^\s*(?:double|int|bool|unsigned)\s+([^;]+);", body, re.M):
        for part in declaration.group(1).split(","):
            name, _, value = part.partition("=")
            value = value.strip().rstrip("f")
            if value in ("true", "false"):
                value = "1" if value == "true" else "0"
            try:
                found[name.strip()] = [float(value)]
            except ValueError:
                pass
    for m in re.finditer(r"Vector3\s+(\w+)\s*=\s*Vector3(?:::Constant\(([^)]*)\)|::Zero\(\)|\(([^)]*)\));", body):
        name, constant, components = m.groups()
        found[name] = [float(constant)] * 3 if constant else (
            [float(c) for c in components.split(",")] if components else [0.0] * 3)
    return found


xml, core = xml_defaults(), core_defaults()
shared = sorted((set(xml) & set(core)) - NOT_COMPARED)
failures = []
for name in shared:
    expected = [v * SCALE.get(name, 1.0) for v in xml[name]]
    if len(expected) != len(core[name]) or any(abs(a - b) > 1e-12 * max(1.0, abs(b)) for a, b in zip(expected, core[name])):
        failures.append(f"{name}: the XML's {xml[name]} (x {SCALE.get(name, 1.0)}) but the core's {core[name]}")
print(f"{len(shared)} defaults compared: {', '.join(shared)}")
for failure in failures:
    print("FAIL " + failure)
if len(shared) < 20:
    failures.append(f"only {len(shared)} defaults found in both; the parsing has broken")
sys.exit(1 if failures else 0)
