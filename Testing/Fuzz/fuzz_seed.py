# SPDX-License-Identifier: BSD-3-Clause
"""The seed of one fuzzing run: a fresh one each run, so that runs try different inputs, unless
MRNAV_FUZZ_SEED gives one to replay a failure. Printed either way."""
import os


def fuzz_seed(name):
    given = os.environ.get("MRNAV_FUZZ_SEED")
    # libFuzzer's -seed is an unsigned int and takes 0 for "pick one": keep to 1 .. 2^31 - 1.
    seed = int(given) if given else 1 + int.from_bytes(os.urandom(4), "little") % (2 ** 31 - 1)
    print(f"{name}: seed {seed} (replay with MRNAV_FUZZ_SEED={seed})", flush=True)
    return seed
