# SPDX-License-Identifier: BSD-3-Clause
"""Fuzzes the study file (JSON) as `mrnav.study` reads it: 10^5 seeded mutations of the bundled
study (values swapped for other types, NaN, infinities, huge or negative numbers, wrong lengths,
keys removed or added, and bytes flipped in the text) go through load_study_file and
check_inputs. Each must either be accepted with finite, well-typed options or be refused with one
StudyError; any other exception fails, with the input that caused it. A stated share must be
accepted (MIN_ACCEPTED), so that a loader that refuses everything fails too."""
import copy
import json
import math
import os
import random
import sys
import tempfile

from fuzz_seed import fuzz_seed
from mrnav import options as study

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 100000
# 5.2 to 5.6 % of the mutations were accepted (seeds 1 to 5, 2·10^4 runs each); the floor is about
# half of that, far below the spread between seeds and far above a loader that refuses everything.
MIN_ACCEPTED = 0.025
SEED_FILE = os.path.join(os.path.dirname(__file__), "..", "..", "Data", "phantom-study.json")
ODD = [None, True, 0, -1, 1e308, -1e308, float("nan"), float("inf"), "", "x" * 300, "Steady", "Clinical", [], {},
       [1.0], [1.0, 2.0, 3.0], [[1.0, 2.0, 3.0]], [["a", 2, 3]], 2 ** 70, 0.5, "../../etc/passwd", "phantom-mra.mha"]


def mutate(value, rng):
    """A copy of `value` with one random change somewhere inside it."""
    if isinstance(value, dict) and value and rng.random() < 0.8:
        key = rng.choice(sorted(value))
        choice = rng.random()
        if choice < 0.15:
            del value[key]
        elif choice < 0.3:
            value[rng.choice(sorted(study.STUDY_KEYS) + ["unknown"])] = rng.choice(ODD)
        else:
            value[key] = mutate(value[key], rng)
        return value
    if isinstance(value, list) and value and rng.random() < 0.8:
        choice, index = rng.random(), rng.randrange(len(value))
        if choice < 0.2:
            value.pop(index)
        elif choice < 0.35:
            value.append(copy.deepcopy(rng.choice(value)))
        else:
            value[index] = mutate(value[index], rng)
        return value
    return copy.deepcopy(rng.choice(ODD))


def finite(value):
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(finite(v) for v in value)
    return True


def main():
    with open(SEED_FILE) as stream:
        seed = json.load(stream)
    rng = random.Random(fuzz_seed("study file"))
    work = tempfile.mkdtemp(prefix="mrnav-fuzz-study-")
    path = os.path.join(work, "study.json")
    os.symlink(os.path.abspath(os.path.join(os.path.dirname(SEED_FILE), "phantom-mra.mha")),
               os.path.join(work, "phantom-mra.mha"))
    base = study.parse_arguments(["--study", SEED_FILE])
    empty = {name: None for name in vars(base) if name not in ("output", "force")}
    accepted = refused = 0
    for run in range(RUNS):
        document = mutate(copy.deepcopy(seed), rng)
        for _ in range(rng.randrange(3)):
            document = mutate(document, rng)
        text = json.dumps(document, allow_nan=True)
        if rng.random() < 0.2:  # bytes flipped in the text
            raw = bytearray(text.encode())
            for _ in range(rng.randrange(1, 4)):
                raw[rng.randrange(len(raw))] = rng.randrange(256)
            text = raw.decode("utf-8", "replace")
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(text)
        options = copy.copy(base)
        for name, value in empty.items():
            setattr(options, name, value)
        options.study = path
        try:
            study.load_study_file(options)
            study.fill_defaults(options)  # as the command line does for what the file leaves out
            study.check_inputs(options)
        except study.StudyError:
            refused += 1
            continue
        except Exception as error:  # noqa: BLE001 - what this test is for
            print(f"FAIL run {run}: {type(error).__name__}: {error}\ninput: {text[:2000]}")
            return 1
        if not all(finite(v) for v in vars(options).values()):
            print(f"FAIL run {run}: accepted options that are not finite: {vars(options)}\ninput: {text[:2000]}")
            return 1
        accepted += 1
    if accepted < MIN_ACCEPTED * RUNS:
        print(f"FAIL only {accepted} of {RUNS} mutated study files accepted ({accepted / RUNS:.1%}, the floor is "
              f"{MIN_ACCEPTED:.1%}): the loader refuses files it should accept")
        return 1
    print(f"ok   {RUNS} mutated study files: {accepted} ({accepted / RUNS:.1%}) accepted with finite options, {refused} refused "
          "with one StudyError, no other exception")
    return 0


sys.exit(main())
