# SPDX-License-Identifier: BSD-3-Clause
"""Runs one libFuzzer target for a bounded number of executions: first every kept regression input
(Regressions/<target>/, the inputs that once crashed it), then a run from a corpus of real files
(the first 4 KiB of each, gzip inflated; MRNAV_DATA_DIR's when it is there, optional here) and
small synthetic ones, with a fresh random seed each time (printed; MRNAV_FUZZ_SEED replays it).
Fails on any crash, leak, hang (10 s an input) or allocation beyond 256 MB, and names the input to
keep as a regression."""
import argparse
import gzip
import os
import shutil
import subprocess
import sys
import tempfile

from fuzz_seed import fuzz_seed

SYNTHETIC = {
    ".nrrd": [b"NRRD0004\ntype: float\ndimension: 3\nsizes: 6 5 4\nspace: left-posterior-superior\n"
              b"space directions: (0.5,0,0) (0,0.6,0) (0,0,0.7)\nspace origin: (-10,20,5)\nencoding: raw\n"
              b"endian: little\n\n" + bytes(480),
              b"NRRD0005\n# a comment\ntype: short\ndimension: 3\nsizes: 2 2 2\nspacings: 1 1 nan\n"
              b"kinds: domain domain domain\nkey:=value\nencoding: gzip\n\n"],
    ".mha": [b"\x00\x10ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementSpacing = 0.5 0.5 0.5\n"
             b"Offset = 0 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_FLOAT\n"
             b"CompressedData = True\nCompressedDataSize = 16\nElementDataFile = LOCAL\n"
             b"x\x9cc`\x18\x05\xa3`\x14\x0c\x17\x00\x00\x01\x00\x00\x01"],
    ".dat": [b"0.0 1.0\n0.5 2.0\n1.0 1.0\n", b"# t q\n0,1e-6\n0.1;2e-6\n\n0.2 3e-6\n"],
}


def nifti_seed():
    import struct
    header = bytearray(352)
    struct.pack_into("<i", header, 0, 348)
    struct.pack_into("<8h", header, 40, 3, 6, 5, 4, 1, 1, 1, 1)
    struct.pack_into("<hh", header, 70, 16, 32)
    struct.pack_into("<8f", header, 76, -1.0, 0.5, 0.6, 0.7, 0, 0, 0, 0)
    struct.pack_into("<f", header, 108, 352.0)
    struct.pack_into("<hh", header, 252, 1, 1)
    struct.pack_into("<6f", header, 256, 0.0, 0.0, 0.0, -10.0, 20.0, 5.0)
    struct.pack_into("<12f", header, 280, 0.5, 0, 0, -10, 0, 0.6, 0, 20, 0, 0, 0.7, 5)
    header[344:348] = b"n+1\0"
    return bytes(header) + bytes(range(256)) * 2


def seeds(folders, extensions):
    """The first 4 KiB of every file with one of `extensions` under `folders`, inflated if gzipped."""
    found = []
    for folder in folders:
        for root, _, files in os.walk(folder):
            for name in sorted(files):
                if any(name.endswith(extension) for extension in extensions):
                    path = os.path.join(root, name)
                    with (gzip.open(path) if name.endswith(".gz") else open(path, "rb")) as stream:
                        head = stream.read(4096)
                    found.append(b"\x00\x10" + head if name.endswith((".mha", ".mhd")) else head)
    for extension in extensions:
        found += SYNTHETIC.get(extension, [])
    if any(extension.startswith((".nii", ".hdr")) for extension in extensions):
        found.append(nifti_seed())
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("fuzzer")
    parser.add_argument("--regressions", required=True)
    parser.add_argument("--seeds", action="append", default=[])
    parser.add_argument("--extensions", nargs="+", default=[])
    parser.add_argument("--runs", type=int, default=100000)
    options = parser.parse_args()
    data = os.environ.get("MRNAV_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))
    folders = options.seeds + ([data] if os.path.isdir(data) else [])
    name = os.path.basename(options.fuzzer)
    limits = ["-timeout=10", "-rss_limit_mb=2048", "-malloc_limit_mb=256"]

    kept = sorted(os.path.join(options.regressions, f) for f in os.listdir(options.regressions)) \
        if os.path.isdir(options.regressions) else []
    if kept:
        replay = subprocess.run([options.fuzzer, *limits, *kept], capture_output=True, text=True)
        if replay.returncode != 0:
            print(replay.stderr[-4000:])
            print(f"FAIL {name}: a kept regression input fails again")
            return 1
        print(f"ok   {name}: {len(kept)} kept regression inputs replayed")

    work = tempfile.mkdtemp(prefix=f"mrnav-{name}-")
    try:
        corpus = os.path.join(work, "corpus")
        os.mkdir(corpus)
        found = seeds(folders, options.extensions)
        for k, head in enumerate(found):
            with open(os.path.join(corpus, f"seed-{k}"), "wb") as stream:
                stream.write(head)
        seed = fuzz_seed(name)
        run = subprocess.run([options.fuzzer, *limits, f"-runs={options.runs}", "-max_len=4096", f"-seed={seed}",
                              f"-artifact_prefix={work}/", corpus], capture_output=True, text=True)
        done = [line for line in run.stderr.splitlines() if line.startswith("Done ")]
        if run.returncode != 0:
            print(run.stderr[-6000:])
            artifacts = [f for f in os.listdir(work) if f != "corpus"]
            for artifact in artifacts:
                shutil.copy(os.path.join(work, artifact), os.path.join(tempfile.gettempdir(), f"{name}-{artifact}"))
            print(f"FAIL {name} (seed {seed}): the input {', '.join(artifacts) or '(none written)'} (copied to "
                  f"{tempfile.gettempdir()}) breaks it; fix the code and keep the input in "
                  f"Testing/Fuzz/Regressions/{name}/")
            return 1
        print(f"ok   {name}: {len(found)} corpus inputs, seed {seed}, {done[-1] if done else 'finished'}")
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


sys.exit(main())
