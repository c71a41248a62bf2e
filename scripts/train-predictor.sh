#!/usr/bin/env bash
# Retrains the Navigation Predictor's bundled model (Data/NavigationPredictor) in one command:
# builds, simulates the training set (seeds 1-500, 4 draws of conditions per path, the seven
# families) and the validation set (seeds 1001-1030), and trains and validates the boosters.
# Deterministic: the same seeds give the same model. Arguments go to train_predictor.py
# (e.g. --out DIR to write elsewhere, --seed N).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
mrnav_install
mrnav_build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$MRNAV_BUILD/bin/MRNavTrainingSet" "$work/training.csv" 1 500 4
"$MRNAV_BUILD/bin/MRNavTrainingSet" "$work/validation.csv" 1001 1030 4
# Debian's Python, which python3-xgboost serves (not another python3 on the PATH).
/usr/bin/python3 "$MRNAV_SOURCE/Testing/Predictor/train_predictor.py" --training "$work/training.csv" \
  --validation "$work/validation.csv" --out "$MRNAV_SOURCE/Data/NavigationPredictor" "$@"
