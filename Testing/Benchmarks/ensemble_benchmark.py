# SPDX-License-Identifier: BSD-3-Clause
"""Ensemble Study throughput (run by run_benchmarks.py under `mpiexec -n N pvbatch`): the seed
vessel, 3 flows x Tp 0.1 / 0.2 s x 8 noise seeds (0.2 mm tracking noise) = 48 navigations with
dB/dt. Prints "name value" lines: runs, processes, seconds (the filter's update, best of 2)."""
import time

import mrnav

mrnav.load_plugin()
from paraview import simple  # noqa: E402

path = simple.CenterlinePCHIP(Input=simple.XMLPolyDataReader(FileName=[mrnav.sample_path("seed-path.vtp")]))
path.UpdatePipeline()
best = float("inf")
for repeat in range(2):
    ensemble = simple.EnsembleStudy(Path=path, NoiseSeeds=list(range(1, 9)), TrackingNoise=0.2, Gravity=[0, 0, 0],
                                    RandomSeed=repeat)  # a new proxy each time: no cached result
    start = time.perf_counter()
    ensemble.UpdatePipeline()
    best = min(best, time.perf_counter() - start)
    rows = ensemble.GetDataInformation().GetNumberOfRows()
print(f"runs {rows}")
print(f"processes {simple.servermanager.ActiveConnection.GetNumberOfDataPartitions()}")
print(f"seconds {best:.6f}")
