# SPDX-License-Identifier: BSD-3-Clause
"""Ensemble Study on one process: the seed vessel under the default grid (3 flows x Tp 0.1 / 0.2 s)
times 2 noise seeds and 2 maximum gradients (24 runs). Five rows across the three flows and
both periods equal what the MRbot Navigation Simulator and the DbDt Calculator give for that scenario alone;
the grid is in its documented order; the Random mode draws distinct rows of the grid,
reproducibly; an empty axis, a heart rate out of range, the Flow input asked for but absent, and
a negative tracking period each give one error, before any run, and an empty table; one thread
gives the table every core gives; the Uncertainty mode's Summary counts its runs' classes with
the Wilson interval around the share (the study's, mrnav.verdict.wilson, to 1e-12), its draws within their ranges and common to the
combinations, a lumen narrowed past the sphere ends DoesNotFit, and a negative range is one
error. Writes
Temporary/ensemble-1.csv for the two-process test."""
import mrnav
import mrnav_ensemble as ensemble_setup
import mrnav_testing as mt
from mrnav import verdict

mrnav.load_plugin()
from paraview import simple  # noqa: E402

path, ensemble, table = ensemble_setup.run(simple)
rows = ensemble_setup.rows(table)
mt.check(len(rows) == 24, f"24 runs ({len(rows)})")
column = {name: [r[i] for r in rows] for i, name in enumerate(ensemble_setup.COLUMNS)}
expected_order = [(f, tp, seed, g) for f in ("Steady", "Normal", "Tachycardia") for tp in (0.1, 0.2)
                  for seed in (1, 2) for g in (40.0, 60.0)]
got_order = [(eval(f), float(tp), int(s), float(g)) for f, tp, s, g in
             zip(column["Flow"], column["TrackingPeriod"], column["NoiseSeed"], column["MaxGradient"])]
mt.check(got_order == expected_order, "the grid runs flow slowest, maximum gradient fastest")

# Each row against the simulator run alone with the same settings.
checked = 0
for i in (0, 5, 11, 18, 23):
    flow, tp, seed, gradient = expected_order[i]
    waveform = simple.BloodFlowWaveform(Preset=flow, MeanFlowRate=1.0, Duration=120)
    alone = simple.MRbotNavigationSimulator(Path=path, Flow=waveform, TrackingPeriod=tp, NoiseSeed=seed,
                                            TrackingNoise=0.2, MaxGradient=[gradient] * 3, Gravity=[0, 0, 0],
                                            SafetyMode="Normal", OutputEvery=1000)
    trajectory = simple.servermanager.Fetch(alone)
    dbdt = simple.servermanager.Fetch(simple.DbDtCalculator(Input=simple.OutputPort(alone, 3)))
    pairs = [("TimeToTarget", mt.field(trajectory, "TimeToTarget")), ("RMSError", mt.field(trajectory, "RMSError")),
             ("WallContacts", mt.field(trajectory, "WallContacts")),
             ("PeakGradient", mt.field(trajectory, "PeakGradient")), ("PeakDbDt", mt.field(dbdt, "PeakDbDt")),
             ("WorstMarginNormal", mt.field(dbdt, "WorstMarginNormal"))]
    for name, value in pairs:
        ours = float(column[name][i])
        mt.check(abs(ours - value) <= 1e-9 * max(1.0, abs(value)), f"row {i} {name}: {ours} vs the simulator's {value}")
    checked += 1
print(f"{checked} rows equal the simulator and the DbDt Calculator run alone; "
      f"{sum(int(r) for r in column['Reached'])} of 24 reach the target")
mt.check(mt.field(table, "Processes") == 1 and mt.field(table, "Runs") == 24, "field data Runs and Processes")

random = simple.servermanager.Fetch(simple.EnsembleStudy(Path=path, SamplingMode="Random", NumberOfSamples=5,
                                                         RandomSeed=3, **ensemble_setup.SETTINGS))
again = simple.servermanager.Fetch(simple.EnsembleStudy(Path=path, SamplingMode="Random", NumberOfSamples=5,
                                                        RandomSeed=3, **ensemble_setup.SETTINGS))
drawn = ensemble_setup.rows(random)
index = [ensemble_setup.COLUMNS.index(n) for n in ("Flow", "TrackingPeriod", "NoiseSeed", "MaxGradient")]
keys = [tuple(r[k] for k in index) for r in drawn]
full = {tuple(r[k] for k in index): r[ensemble_setup.COLUMNS.index("TimeToTarget"):] for r in rows}
mt.check(len(drawn) == 5 and len(set(keys)) == 5, "Random: five distinct scenarios")
mt.check(all(full[k] == r[ensemble_setup.COLUMNS.index("TimeToTarget"):] for k, r in zip(keys, drawn)),
         "Random: each drawn row equals the grid's")
mt.check(ensemble_setup.rows(again) == drawn, "Random: the same seed draws the same scenarios")

for settings, fragment in ((dict(TrackingPeriods=[]), "TrackingPeriods is empty"),
                           (dict(HeartRates=[300]), "HeartRate must lie within 20-250 bpm"),
                           (dict(Flows=[3]), "no flow table is connected"),
                           (dict(TrackingPeriods=[-0.1]), "TrackingPeriod")):
    table_bad, errors = mrnav.update(simple.EnsembleStudy(Path=path, **settings))
    mt.check(table_bad.GetNumberOfRows() == 0 and len(errors) == 1 and fragment in errors[0],
             f"{settings}: one error with '{fragment}' and an empty table ({errors})")
# The runs spread over threads (the default: every core) give the table one thread gives.
single = simple.servermanager.Fetch(simple.EnsembleStudy(Path=path, NumberOfThreads=1, **ensemble_setup.SETTINGS))
mt.check(ensemble_setup.rows(single) == rows, "one thread gives the same table as every core")

# The Uncertainty mode: each combination NumberOfSamples times; Summary counts the runs' classes,
# with the Wilson interval around the share; a lumen narrowed past the sphere is not navigated.
uncertain = simple.EnsembleStudy(Path=path, Flows=[0, 1], TrackingPeriods=[0.1], SamplingMode="Uncertainty",
                                 NumberOfSamples=6, LumenRadiusUncertainty=0.3, Gravity=[0, 0, 0], TrackingNoise=0.2)
runs_table = simple.servermanager.Fetch(uncertain)
summary = simple.servermanager.Fetch(uncertain, idx=1)
value = lambda t, name, i: t.GetColumnByName(name).GetValue(i)
mt.check(runs_table.GetNumberOfRows() == 12 and summary.GetNumberOfRows() == 2, "2 combinations x 6 draws, 2 summary rows")
for k in range(2):
    mine = [i for i in range(12) if value(runs_table, "Nominal", i) == k]
    clean = sum(value(runs_table, "Reached", i) == 1 and value(runs_table, "WallContacts", i) == 0 for i in mine)
    p, low, high = (value(summary, n, k) for n in ("CleanProbability", "CleanIntervalLow", "CleanIntervalHigh"))
    mt.check(len(mine) == 6 and value(summary, "Runs", k) == 6 and value(summary, "Clean", k) == clean and
             abs(p - clean / 6) < 1e-12 and low <= p <= high and
             max(abs(a - b) for a, b in zip(verdict.wilson(clean, 6), (low, high))) < 1e-12 and
             value(summary, "Clean", k) + value(summary, "WallContact", k) + value(summary, "NotReached", k) == 6,
             f"combination {k}: Summary counts its six runs ({clean} clean, interval {low:.3f}-{high:.3f})")
offsets = [value(runs_table, "LumenRadiusOffset", i) for i in range(12)]
flows = [value(runs_table, "MeanFlowRate", i) for i in range(12)]
mt.check(all(abs(o) <= 0.3 for o in offsets) and all(0.85 <= f <= 1.15 for f in flows) and
         offsets[:6] == offsets[6:], "the draws within their ranges, the same for both combinations")
narrow = simple.servermanager.Fetch(simple.EnsembleStudy(Path=path, Flows=[0], TrackingPeriods=[0.1],
                                                         SamplingMode="Uncertainty", NumberOfSamples=8,
                                                         LumenRadiusUncertainty=50, Gravity=[0, 0, 0]))
reasons = [value(narrow, "EndReason", i) for i in range(8)]
mt.check("DoesNotFit" in reasons and all(value(narrow, "Reached", i) == 0 for i, r in enumerate(reasons)
                                         if r == "DoesNotFit"),
         f"a lumen narrowed past the sphere ends DoesNotFit, not clean ({reasons})")
bad, errors = mrnav.update(simple.EnsembleStudy(Path=path, SamplingMode="Uncertainty", MeanFlowUncertainty=0.99,
                                                HeartRateUncertainty=-0.1))
mt.check(bad.GetNumberOfRows() == 0 and len(errors) == 1 and "HeartRateUncertainty" in errors[0],
         f"a negative range: one error and an empty table ({errors})")
ensemble_setup.write(table, "ensemble-1.csv")
mt.finish()
