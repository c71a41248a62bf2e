# SPDX-License-Identifier: BSD-3-Clause
"""The ensemble the serial and the MPI Ensemble Study tests share: the seed vessel, the default
grid (three flows x Tp 0.1 / 0.2 s) times two noise seeds with 0.2 mm tracking noise, and two
maximum gradients; written as CSV (every column, full precision) so that runs compare exactly."""
import csv

import mrnav
import mrnav_testing as mt

COLUMNS = ["Scenario", "Flow", "HeartRate", "TrackingPeriod", "NoiseSeed", "SphereRadius", "MaxGradient", "Reached",
           "EndReason", "TimeToTarget", "RMSError", "MaxError", "WallContacts", "CorridorViolations", "PeakGradient",
           "PeakSlewRate", "PeakDbDt", "WorstMarginNormal", "CompliantNormal"]
SETTINGS = dict(NoiseSeeds=[1, 2], TrackingNoise=0.2, MaxGradients=[40, 60], Gravity=[0, 0, 0], SafetyMode="Normal")


def run(simple):
    path = simple.CenterlinePCHIP(Input=simple.XMLPolyDataReader(FileName=[mrnav.sample_path("seed-path.vtp")]))
    ensemble = simple.EnsembleStudy(Path=path, **SETTINGS)
    return path, ensemble, simple.servermanager.Fetch(ensemble)


def rows(table):
    """The table as a list of rows of strings (repr of floats: exact)."""
    columns = [table.GetColumnByName(name) for name in COLUMNS]
    missing = [name for name, c in zip(COLUMNS, columns) if c is None]
    if missing:
        raise SystemExit(f"missing columns {missing}")
    return [[repr(c.GetValue(i)) for c in columns] for i in range(table.GetNumberOfRows())]


def write(table, name):
    with open(mt.shared_file(name), "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(COLUMNS)
        writer.writerows(rows(table))


def read(name):
    with open(mt.shared_file(name)) as stream:
        return list(csv.reader(stream))[1:]
