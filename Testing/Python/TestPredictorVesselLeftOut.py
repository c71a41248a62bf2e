# SPDX-License-Identifier: BSD-3-Clause
"""The Navigation Predictor validated on a real vessel it never saw: for each real vessel
(mrnav_real_vessels: the Lausanne TOF-MRA label, sub-000, and VMTK's aorta.mha), a model trained
with the bundled model's recipe (scripts/train-predictor.sh: seeds 1-500, 4 draws, the seven
families and the real training blocks; train_predictor.py's hyper-parameters and fixed rounds)
but with none of that vessel's runs (train_predictor.py --leave-out), then tested on all of the
vessel, its even blocks and its odd ones, under Validation.PredictorRealBranches's windows and
conditions (mrnav_real_vessels.navigate). The validation report beside the training (printed) is
on the validation seeds 1001-1030 and the other vessel's held-out blocks, never the vessel left
out. Printed beside each: the bundled model on that vessel's held-out blocks.

    pvpython TestPredictorVesselLeftOut.py MRNavTrainingSet MPIEXEC

The checks are floors below what was measured (docs/results.md: Navigation Predictor), not the aims.
"""
import atexit
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import mrnav_real_vessels  # puts Testing/Predictor on the path
import mrnav_testing as mt
import train_predictor

generator, mpiexec = sys.argv[1:3]
work = tempfile.mkdtemp(prefix="mrnav-vessel-left-out-")
atexit.register(shutil.rmtree, work, True)  # 17,000 runs' tables and two models
lines = {}
for part, held_out in (("training", False), ("validation", True)):
    lines[part] = os.path.join(work, f"real-{part}.csv")
    mrnav_real_vessels.write_lines(lines[part], held_out)
tables = {part: os.path.join(work, part + ".csv") for part in lines}
# The bundled model's sets (scripts/train-predictor.sh), over two processes as there.
for part, seeds in (("training", ("1", "500")), ("validation", ("1001", "1030"))):
    subprocess.run([mpiexec, "-n", "2", generator, tables[part], *seeds, "4", "--lines", lines[part]], check=True,
                   env=mt.child_mpi_environment())

# Measured when this test was added (AUC, median relative time error, on the runs of the windows
# the model predicts): the TOF-MRA left out 0.946 and 0.280 on 4 of its 13 windows (48 runs; the
# other 9 refused, their curvature beyond any the training saw without it), the aorta left out
# 1.000 and 0.026 on 5 of its 6 (60 runs). The bundled model on the held-out blocks: the TOF-MRA
# 0.987 and 0.138 (96 runs), the aorta 0.013 (24 runs, all clean: no AUC). The floors sit 0.05
# under the AUC and the ceilings a quarter over the time error: regression guards, not aims. The
# aims are missed on the TOF-MRA left out: the 10 % on the time, and the 0.95 AUC held on
# a family left out (Python.PredictorModel). Since the automatic ends keep a tapering vessel's thin
# end (2026-12-24), the aorta's line is 4 mm longer and its windows moved: the aorta left out has
# every one of its 48 predicted runs clean, so no AUC; its check is then that the model says so.
FLOORS = {"TOF-MRA": (0.89, 0.35), "aorta": (0.95, 0.04)}
PREDICTED_RUNS = 36  # three windows under the 12 conditions: fewer and the figures say little
measured = {}
for vessel, (auc_floor, time_ceiling) in FLOORS.items():
    model = os.path.join(work, "without-" + vessel)
    train_predictor.main(["--training", tables["training"], "--validation", tables["validation"], "--out", model,
                          "--leave-out", vessel, lines["training"] + ".vessels", lines["validation"] + ".vessels",
                          "--no-figure"])
    with open(os.path.join(model, "card.json")) as f:
        trained = json.load(f)["training"]["runs"]
    print(f"--- {vessel} left out ({trained} runs trained on), on all of it")
    clean, *runs, refused = mrnav_real_vessels.navigate(
        mrnav_real_vessels.blocks(held_out=None), vessels=(vessel,), model_directory=model)
    auc, relative = mrnav_real_vessels.summary(clean, *runs)
    print(f"--- the bundled model on the {vessel}'s held-out blocks")
    bundled = mrnav_real_vessels.summary(*mrnav_real_vessels.navigate(
        mrnav_real_vessels.blocks(held_out=True), vessels=(vessel,))[:4])
    measured[vessel] = (trained, len(clean), len(refused), auc, relative) + bundled
    mt.check(len(clean) >= PREDICTED_RUNS, f"{vessel} left out: {len(clean)} runs predicted >= {PREDICTED_RUNS}")
    # The runs all arrive cleanly, or none does: no ranking to score, so the model must give them
    # their class on the far side of the study's default probability level (0.9, or 0.1 for none).
    if np.isnan(auc):
        everyone = bool(clean[0])
        mean = float(np.mean(runs[0]))
        mt.check(mean >= 0.9 if everyone else mean <= 0.1,
                 f"{vessel} left out: {'every' if everyone else 'no'} run arrives cleanly (no AUC), and the mean "
                 f"probability {mean:.3f} says so ({'>= 0.9' if everyone else '<= 0.1'})")
    else:
        mt.check(auc >= auc_floor, f"{vessel} left out: AUC {auc:.3f} >= {auc_floor} (a floor)")
    mt.check(relative <= time_ceiling,
             f"{vessel} left out: median relative error of the time {relative:.3f} <= {time_ceiling} (a ceiling)")
print("| vessel left out | runs trained on | runs predicted | windows refused | AUC | time error "
      "| bundled on its held-out blocks: AUC | time error |")
for vessel, (trained, predicted, refused, *figures) in measured.items():
    print(f"| {vessel} | {trained} | {predicted} | {refused} | " + " | ".join(f"{x:.3f}" for x in figures) + " |")
mt.finish()
