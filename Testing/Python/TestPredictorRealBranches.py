# SPDX-License-Identifier: BSD-3-Clause
"""The bundled Navigation Predictor on real vessels it never saw: the blocks that training left
out (mrnav_real_vessels: the odd 30 mm blocks along the centerlines of a real TOF-MRA vessel label,
Lausanne cohort sub-000, and of VMTK's aorta.mha, both through MRNav's pipeline), the TOF-MRA's cut
into 10 mm windows (where the lumen keeps 0.25 mm beside a 0.2 mm sphere) and the aorta's whole,
each navigated by the simulator under 12 conditions inside the training ranges (steady and normal
flow at three mean flows, Tp 0.1 and 0.2 s; gravity off, 0.1 mm of noise) and predicted by the
filter, one window at a time (mrnav_real_vessels.navigate); a window the filter refuses must be
refused for a path feature outside the training (the conditions are inside), and is left out (the
study simulates it). Reports the area under the ROC curve of the clean-arrival probability and the
median relative error of the time to target against the simulations: the AUC against a floor below
what is measured (docs/results.md: Navigation Predictor), so that a model that has lost what it
learned fails here, the time against the aim. Each vessel's figures are printed apart before the
pooled ones that are checked."""
import numpy as np

import mrnav_real_vessels
import mrnav_testing as mt

# Each vessel apart first: the pooled median leans on the aorta's long runs, predicted within a
# few per cent, and so hides how far off the cerebral windows' short ones are.
chosen = mrnav_real_vessels.blocks(held_out=True)
per_vessel = {vessel: mrnav_real_vessels.navigate(chosen, vessels=(vessel,))[:4]
              for vessel in mrnav_real_vessels.CONDITIONS}
for vessel, runs in per_vessel.items():
    print(f"--- the {vessel} alone")
    mrnav_real_vessels.summary(*runs)
print("--- both")
auc, relative = mrnav_real_vessels.summary(*(np.concatenate(parts) for parts in zip(*per_vessel.values())))
mt.check(auc >= 0.7, f"AUC {auc:.3f} >= 0.7 on the real windows")
# The aim is 0.10. It was missed while the planned time, the time model's base, left out
# the release's wait: these windows' runs last 0.03-0.6 s, in pulsatile flow most of it that wait,
# and models retrained on the same simulations gave 0.084-0.128 (docs/results.md: The card), a
# scatter wider than the aim's margin. With the wait counted (2026-12-25): 0.074, the TOF-MRA
# alone 0.100 (0.167 before), the aorta 0.012; the aim is held.
TIME_ERROR_AIM = 0.10
mt.check(relative <= TIME_ERROR_AIM, f"median relative error of the time {relative:.3f} <= {TIME_ERROR_AIM}")
mt.finish()
