# SPDX-License-Identifier: BSD-3-Clause
"""One name per filter: for every source, reader and filter of Proxies/*.xml the XML name, the
class less its vtkMRNav prefix, the label without its spaces (the pvpython name) and the class's
header file agree; every MRNav class has that proxy; a base proxy of shared properties is not named
like a core class; an old name kept for a release is a deprecated proxy of the renamed filter.
Plain Python: the files are read as text."""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
USER_GROUPS = {"sources", "filters"}

headers = {os.path.basename(p)[len("vtkMRNav"):-2]: p for p in
           glob.glob(os.path.join(SOURCE, "Filters", "*", "vtkMRNav*.h")) +
           glob.glob(os.path.join(SOURCE, "Readers", "vtkMRNav*.h"))}
core_types = set()
for header in glob.glob(os.path.join(SOURCE, "Filters", "Core", "**", "*.h"), recursive=True):
    core_types |= set(re.findall(r"^\s*(?:class|struct)\s+(\w+)", open(header).read(), re.M))

failures, user, internal, old = [], {}, {}, {}
for path in sorted(glob.glob(os.path.join(SOURCE, "Proxies", "*.xml"))):
    for group in ET.parse(path).getroot().iter("ProxyGroup"):
        for proxy in group.iter("SourceProxy"):
            kind = old if proxy.find("Deprecated") is not None else user if group.get("name") in USER_GROUPS else internal
            kind[proxy.get("name")] = (proxy, os.path.relpath(path, SOURCE))


def python_name(proxy):
    return re.sub(r"\W", "", proxy.get("label") or proxy.get("name"))


for name, (proxy, path) in user.items():
    names = {"XML name": name, "class less vtkMRNav": proxy.get("class", "")[len("vtkMRNav"):],
             "label without spaces (pvpython)": python_name(proxy)}
    if len(set(names.values())) != 1:
        failures.append(f"{path}: the names differ: " + ", ".join(f"{k} {v}" for k, v in names.items()))
    if name not in headers:
        failures.append(f"{path}: no header vtkMRNav{name}.h under Filters/ or Readers/")
    if not path.endswith(f"/{name}.xml"):
        failures.append(f"{path}: the proxy {name} is not in Proxies/{name}.xml")
for name, path in headers.items():
    if name not in user and name not in internal:
        failures.append(f"{os.path.relpath(path, SOURCE)}: no proxy is named {name}")
for name, (proxy, path) in internal.items():
    if name in core_types:
        failures.append(f"{path}: the base proxy {name} is named like the core's class {name}")
    if proxy.get("class") != "vtkMRNav" + name and not name.endswith("Properties"):
        failures.append(f"{path}: the base proxy {name} is neither its class's name nor a set of shared Properties")
for name, (proxy, path) in old.items():
    deprecated, base = proxy.find("Deprecated"), proxy.get("base_proxyname")
    if base not in user or proxy.get("class") != user[base][0].get("class"):
        failures.append(f"{path}: the old name {name} does not make the filter it was renamed to ({base})")
    if python_name(proxy) != name or base not in (deprecated.text or "") or not deprecated.get("to_remove_in"):
        failures.append(f"{path}: the old name {name} must keep its pvpython name and say its new name and when it goes")

renamed = ", ".join(f"{name} -> {proxy.get('base_proxyname')}" for name, (proxy, _) in old.items())
print(f"{len(user)} filters, sources and readers; {len(internal)} base proxies; old names: {renamed or 'none'}")
for failure in failures:
    print("FAIL " + failure)
if len(user) < 14:
    failures.append(f"only {len(user)} proxies found; the parsing has broken")
sys.exit(1 if failures else 0)
