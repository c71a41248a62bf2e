# SPDX-License-Identifier: BSD-3-Clause
"""`pvpython -m mrnav.figures`: the seed's figures for the three flows and Tp 0.1 / 0.2 s are
non-empty pictures, and the CSV tables behind them and the safety summary hold the numbers the
filters give for the same scenario, recomputed here."""
import csv
import os
import shutil
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import mrnav
import mrnav_testing as mt



def rows(path):
    with open(path) as stream:
        return list(csv.DictReader(stream))


folder = os.path.join(tempfile.mkdtemp(prefix="mrnav-figures-"), "out")
run = mt.pvpython("-m", "mrnav.figures", "--output", folder)
mt.check(run.returncode == 0, f"mrnav.figures exits 0: {run.stderr[-1500:]}")
for flow in ("steady", "normal", "tachycardia"):
    for name in ("navigation", "dbdt"):
        picture = os.path.join(folder, f"{flow}-{name}.png")
        size, spread = mt.picture(picture)
        mt.check(os.path.getsize(picture) > 10000 and size[0] >= 700 and spread > 100, f"{picture} is a real picture")
    for table in ("flow", "gradients", "dbdt"):
        mt.check(len(rows(os.path.join(folder, f"{flow}-{table}.csv"))) > 10, f"{flow}-{table}.csv has rows")

# The Normal flow, Tp 0.2 s, recomputed with the filters.
mrnav.load_plugin()
from paraview import simple  # noqa: E402
path = simple.CenterlinePCHIP(Input=simple.XMLPolyDataReader(FileName=[mrnav.sample_path("seed-path.vtp")]))
flow = simple.BloodFlowWaveform(Preset="Normal", MeanFlowRate=1.0, Duration=120)
sim = simple.MRbotNavigationSimulator(Path=path, Flow=flow, TrackingPeriod=0.2, Gravity=[0, 0, 0])
dbdt = simple.servermanager.Fetch(simple.DbDtCalculator(Input=simple.OutputPort(sim, 3)))
series = simple.servermanager.Fetch(sim, idx=1)
trajectory = simple.servermanager.Fetch(sim)

written = [r for r in rows(os.path.join(folder, "normal-dbdt.csv")) if float(r["TrackingPeriod_s"]) == 0.2]
expected = vtk_to_numpy(dbdt.GetColumnByName("DbDt"))
mt.check(len(written) == len(expected), "one dB/dt row per interval of the waveform")
got = np.array([[float(r[f"DbDt{a}_T_per_s"]) for a in "XYZ"] for r in written])
mt.check(got.shape == expected.shape and np.allclose(got, expected, rtol=1e-10, atol=1e-9), "dB/dt CSV = filter output")
written = [r for r in rows(os.path.join(folder, "normal-gradients.csv")) if float(r["TrackingPeriod_s"]) == 0.2]
gradient = vtk_to_numpy(series.GetColumnByName("Gradient"))
mt.check(np.allclose([float(r["Gx_mT_per_m"]) for r in written], gradient[:, 0], rtol=1e-10, atol=1e-9),
      "gradient CSV = simulator series")

summary = {(r["Flow"], float(r["TrackingPeriod"])): r for r in rows(os.path.join(folder, "safety-summary.csv"))}
mt.check(len(summary) == 6, "six scenarios in the safety summary")
row = summary[("Normal", 0.2)]
mt.check(abs(float(row["PeakDbDt"]) - mt.field(dbdt, "PeakDbDt")) < 1e-9, "summary peak dB/dt")
mt.check(abs(float(row["TimeToTarget"]) - mt.field(trajectory, "TimeToTarget")) < 1e-9, "summary time to target")
mt.check(int(row["WallContacts"]) == mt.field(trajectory, "WallContacts"), "summary wall contacts")
mt.check(row["CompliantNormal"] == ("yes" if mt.field(dbdt, "CompliantNormal") else "no"), "summary compliance")

with open(os.path.join(folder, "report.html")) as stream:
    report = stream.read()
mt.check(report.count("<tr>") == 7 and "normal-dbdt.png" in report, "the report shows the summary and the figures")

shutil.rmtree(os.path.dirname(folder), ignore_errors=True)
mt.finish()
