# SPDX-License-Identifier: BSD-3-Clause
"""The three seed flows (steady, normal and fast heart rate, mean 1 ml/s) on the bundled seed
vessel, gravity off, Tp 0.1 and 0.2 s: with SafetyMode Normal the DbDt Calculator finds no violation of
IEC 60601-2-33 normal mode on the simulator's exact gradient waveform, and the navigation still
reaches the target; without it the pulsatile runs exceed normal mode (their 200 T/m/s ramps)."""
import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402




path = simple.CenterlinePCHIP(Input=simple.XMLPolyDataReader(FileName=[mrnav.sample_path("seed-path.vtp")]))
for preset in ("Steady", "Normal", "Tachycardia"):
    flow = simple.BloodFlowWaveform(Preset=preset, MeanFlowRate=1.0, Duration=60)
    for mode, tp in (("None", 0.1), ("Normal", 0.1), ("Normal", 0.2)):
        run = simple.MRbotNavigationSimulator(Path=path, Flow=flow, Gravity=[0, 0, 0], SafetyMode=mode,
                                              TrackingPeriod=tp)
        safety = simple.servermanager.Fetch(simple.DbDtCalculator(Input=simple.OutputPort(run, 3)))
        trajectory = simple.servermanager.Fetch(run)
        compliant, margin = mt.field(safety, "CompliantNormal"), mt.field(safety, "WorstMarginNormal")
        print(f"{preset:12s} Tp {tp} s, SafetyMode {mode:6s}: {mt.field(trajectory, 'EndReason')}, peak dB/dt "
              f"{mt.field(safety, 'PeakDbDt'):.1f} T/s, worst normal-mode margin {margin:.2f} T/s")
        if mode == "Normal":
            mt.check(compliant == 1 and margin >= 0, f"{preset}: no normal-mode violation with SafetyMode Normal")
            mt.check(mt.field(trajectory, "Reached") == 1, f"{preset}: still reaches the target")
            # a ramp per axis at (nearly) every 0.1 s gradient update of a ~20 s navigation
            updates = mt.field(trajectory, "TimeToTarget") / 0.1
            mt.check(mt.field(safety, "Ramps") > updates, f"{preset}: the waveform has its ramps")
        elif preset != "Steady":
            mt.check(compliant == 0, f"{preset}: without it the 200 T/m/s ramps exceed normal mode")

mt.finish()
