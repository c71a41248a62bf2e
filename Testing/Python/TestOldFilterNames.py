# SPDX-License-Identifier: BSD-3-Clause
"""Every MRNav filter is called in pvpython by its one name, and an old name kept for a release
still works: CenterlinePCHIPResample (MRNav 0.1) makes the same filter as CenterlinePCHIP, with
the same output, and warns with the new name; the new name makes no warning. The old name runs in
a fresh pvpython so that the warning is read where a user sees it."""
import glob
import os
import re
import tempfile
import xml.etree.ElementTree as ET

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402

names, old = [], {}
for path in glob.glob(os.path.join(mrnav.SOURCE_ROOT, "Proxies", "*.xml")):
    for group in ET.parse(path).getroot().iter("ProxyGroup"):
        for proxy in group.iter("SourceProxy"):
            if group.get("name") in ("sources", "filters"):
                label = re.sub(r"\W", "", proxy.get("label") or proxy.get("name"))
                if proxy.find("Deprecated") is not None:
                    old[label] = proxy.get("base_proxyname")
                else:
                    names.append(label)
missing = [name for name in names if not callable(getattr(simple, name, None))]
mt.check(len(names) >= 14 and not missing, f"{len(names)} pvpython names, none missing ({missing})")
mt.check(old == {"CenterlinePCHIPResample": "CenterlinePCHIP"}, f"the old names: {old}")

SCRIPT = """
import mrnav
mrnav.load_plugin()
from paraview import simple, servermanager
line = simple.PolyLineSource(Points=[0, 0, 0, 5, 3, 0, 10, 4, 1, 15, 2, 2, 20, 0, 3])
for name in ("{new}", "{old}"):
    print("MADE", name, flush=True)
    data = servermanager.Fetch(getattr(simple, name)(Input=line, StepLength=0.5))
    curvature = data.GetPointData().GetArray("Curvature")
    print("OUTPUT", name, data.GetNumberOfPoints(),
          " ".join(f"{{curvature.GetValue(i):.12g}}" for i in range(data.GetNumberOfPoints())), flush=True)
"""
for old_name, new_name in old.items():
    script = os.path.join(tempfile.mkdtemp(prefix="mrnav-names-"), "old_name.py")
    with open(script, "w") as f:
        f.write(SCRIPT.format(new=new_name, old=old_name))
    run = mt.pvpython(script, timeout=120)
    outputs = dict(line.split(" ", 2)[1:] for line in run.stdout.splitlines() if line.startswith("OUTPUT"))
    mt.check(run.returncode == 0 and len(outputs) == 2, f"{old_name} and {new_name} ran (exit {run.returncode})")
    mt.check(len(set(outputs.values())) == 1, f"{old_name} gives {new_name}'s output (points and curvature)")
    # Each message lands on stderr after the MADE line of the call that made it.
    warned = [line for line in run.stderr.splitlines() if f"{old_name} is now {new_name}" in line]
    mt.check(len(warned) == 1, f"{old_name} warns once with the new name: {warned[:1]}")
    mt.check("WARN" not in run.stderr.replace(warned[0] if warned else "\0", ""),
             f"{new_name} makes no warning of its own ({run.stderr.strip()[:300]})")
mt.finish()
