# SPDX-License-Identifier: BSD-3-Clause
"""mpiexec -n 2 pvbatch: CenterlinePCHIP on lines spread over two processes gives the same
answer as on one process.

Pipeline A reads a two-piece .pvtp (one line per piece, so each rank holds one line);
pipeline B reads the same lines from one .vtp, which pvbatch gives wholly to rank 0 (rank 1
gets an empty piece, which the filter must accept silently). Both are gathered to the root
and must be identical, and ProcessIdScalars must show that A really ran on both ranks.
"""
import os
import tempfile

import numpy as np

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

mt.require_ranks(simple, 2)

t = np.linspace(0.0, 6.0, 40) ** 1.3
lines = [np.c_[4 * np.cos(t), 4 * np.sin(t), 1.5 * t], np.c_[t * 3, np.sin(t) * 2, np.zeros_like(t)]]
radii = [1.0 + 0.1 * t, 2.0 - 0.1 * t]
folder = tempfile.mkdtemp(prefix="mrnav-mpi-")
single = mt.write_vtp(mt.polylines(lines, {"Radius": radii}), folder)
pieces = []
for i, (line, radius) in enumerate(zip(lines, radii)):
    os.makedirs(os.path.join(folder, f"p{i}"))
    pieces.append(os.path.relpath(mt.write_vtp(mt.polylines([line], {"Radius": [radius]}),
                                               os.path.join(folder, f"p{i}")), folder))
with open(os.path.join(folder, "lines.pvtp"), "w") as pvtp:
    pvtp.write('<VTKFile type="PPolyData" version="0.1" byte_order="LittleEndian">\n'
               '<PPolyData GhostLevel="0">\n<PPointData Scalars="Radius">'
               '<PDataArray type="Float64" Name="Radius"/></PPointData>\n'
               '<PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>\n'
               + "".join(f'<Piece Source="{p}"/>\n' for p in pieces) + "</PPolyData>\n</VTKFile>\n")

settings = dict(StepLength=0.05, RadiusArrayName="Radius")
distributed = simple.CenterlinePCHIP(
    Input=simple.XMLPartitionedPolydataReader(FileName=[os.path.join(folder, "lines.pvtp")]), **settings)
serial = simple.CenterlinePCHIP(Input=simple.XMLPolyDataReader(FileName=[single]), **settings)

owners = vtk_to_numpy(simple.servermanager.Fetch(simple.ProcessIdScalars(Input=distributed))
                      .GetPointData().GetArray("ProcessId"))
failures = []
if set(np.unique(owners)) != {0, 1}:
    failures.append(f"the distributed lines were not on both ranks: {np.unique(owners)}")

a, b = simple.servermanager.Fetch(distributed), simple.servermanager.Fetch(serial)
if a.GetNumberOfPoints() != b.GetNumberOfPoints() or a.GetNumberOfPoints() < 100:
    failures.append(f"{a.GetNumberOfPoints()} points on 2 ranks, {b.GetNumberOfPoints()} on 1")
else:
    if not np.array_equal(mt.points(a), mt.points(b)):
        failures.append("points differ")
    for name in ("Abscissa", "Radius", "Curvature", "Torsion", "FrenetTangent", "FrenetNormal", "FrenetBinormal"):
        if not np.array_equal(mt.point_array(a, name), mt.point_array(b, name)):
            failures.append(f"{name} differs")
    for name in ("Length", "Tortuosity"):
        if not np.array_equal(mt.cell_array(a, name), mt.cell_array(b, name)):
            failures.append(f"{name} differs")
for f in failures:
    print("FAILED:", f)
if failures:
    raise SystemExit(f"{len(failures)} check(s) failed")
print(f"identical on 2 ranks and on one: {a.GetNumberOfPoints()} points")
