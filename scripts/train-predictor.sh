#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Retrains the Navigation Predictor's bundled model (Data/NavigationPredictor) in one command:
# builds; cuts the real vessels (MRNAV_DATA_DIR's TOF-MRA label and aorta.mha, through MRNav's
# pipeline) into training and held-out blocks; simulates the training set (seeds 1-500, 4 draws
# of conditions per path, the seven families and the real training blocks) and the validation
# set (seeds 1001-1030, the real held-out blocks) over MPI processes (MRNAV_PROCESSES, default
# 2); and trains and validates the boosters. Deterministic: the same seeds and data give the
# same model, whatever the number of processes. Arguments go to train_predictor.py (e.g.
# --out DIR to write elsewhere, --seed N).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
mrnav_install
mrnav_build
mrnav_start_display
work=$(mktemp -d)
trap 'rm -rf "$work"; kill "$MRNAV_XVFB_PID" 2>/dev/null || true' EXIT
export PYTHONPATH="$MRNAV_SOURCE/pvpython:$MRNAV_SOURCE/Testing/Python${PYTHONPATH:+:$PYTHONPATH}"
pvpython "$MRNAV_SOURCE/Testing/Python/mrnav_real_vessels.py" "$work/real-training.csv"
pvpython "$MRNAV_SOURCE/Testing/Python/mrnav_real_vessels.py" --held-out "$work/real-held-out.csv"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
simulate() { mpiexec -n "${MRNAV_PROCESSES:-2}" "$MRNAV_BUILD/bin/MRNavTrainingSet" "$@"; }
simulate "$work/training.csv" 1 500 4 --lines "$work/real-training.csv"
simulate "$work/validation.csv" 1001 1030 4 --lines "$work/real-held-out.csv"
# Debian's Python, which python3-xgboost serves (not another python3 on the PATH).
/usr/bin/python3 "$MRNAV_SOURCE/Testing/Predictor/train_predictor.py" --training "$work/training.csv" \
  --validation "$work/validation.csv" --out "$MRNAV_SOURCE/Data/NavigationPredictor" "$@"
