# SPDX-License-Identifier: BSD-3-Clause
"""The Medical Image Reader on corrupt NIfTI headers and compressed MetaImage data. ITK hands a NIfTI header's orientation to
vnl, which aborts the whole process on a non-finite sform (File > Open would kill ParaView) and
loops for ever in its SVD on an absurd one: each such header is refused first, in one error that
names the field, with an empty output, and no hang. A sound header (plain and gzipped) reads; one with NaN or infinite voxels reads with a warning
that counts them (ITK sets them to 0)."""
import gzip
import os
import resource
import struct
import sys
import tempfile

import numpy as np

import mrnav
import mrnav_testing as mt


work = tempfile.mkdtemp(prefix="mrnav-nifti-")
SHAPE, SPACING, ORIGIN = (6, 5, 4), (0.5, 0.6, 0.7), (-10.0, 20.0, 5.0)


def nifti(name, gz=False, **fields):
    """A float32 NIfTI-1 image of SHAPE; `fields` override header fields (by NIfTI's names)."""
    f = dict(dim=[3, *SHAPE, 1, 1, 1, 1], pixdim=[1.0, *SPACING, 0, 0, 0, 0], qform_code=1, sform_code=1,
             quatern=[0.0, 0.0, 0.0], qoffset=list(ORIGIN),
             srow_x=[SPACING[0], 0, 0, ORIGIN[0]], srow_y=[0, SPACING[1], 0, ORIGIN[1]],
             srow_z=[0, 0, SPACING[2], ORIGIN[2]])
    f.update(fields)
    header = bytearray(348)
    struct.pack_into("<i", header, 0, f.get("sizeof_hdr", 348))
    struct.pack_into("<8h", header, 40, *f["dim"])
    struct.pack_into("<hh", header, 70, 16, 32)  # float32
    struct.pack_into("<8f", header, 76, *f["pixdim"])
    struct.pack_into("<fff", header, 108, 352.0, 1.0, 0.0)  # vox_offset, scl_slope, scl_inter
    struct.pack_into("<hh", header, 252, f["qform_code"], f["sform_code"])
    struct.pack_into("<3f", header, 256, *f["quatern"])
    struct.pack_into("<3f", header, 268, *f["qoffset"])
    for k, row in enumerate(("srow_x", "srow_y", "srow_z")):
        struct.pack_into("<4f", header, 280 + 16 * k, *f[row])
    header[344:348] = b"n+1\0"
    voxels = np.arange(np.prod(SHAPE), dtype="<f4")
    for index, value in f.get("voxels", {}).items():
        voxels[index] = value
    data = voxels.tobytes()
    content = bytes(header) + b"\0" * 4 + data
    path = os.path.join(work, name + (".nii.gz" if gz else ".nii"))
    with (gzip.open(path, "wb") if gz else open(path, "wb")) as stream:
        stream.write(content[:f["truncate"]] if "truncate" in f else content)
    return path


SCRIPT = ("import sys; sys.path[:0] = {path!r}; import mrnav; mrnav.load_plugin(); from paraview import simple; "
          "r = simple.MedicalImageReader(FileName={name!r}); r.UpdatePipeline(); "
          "print('POINTS', r.GetDataInformation().GetNumberOfPoints())")


def read(path):
    """Reads in a process of its own (an abort would end only it): the run and its errors. The
    timeout guards against a hang (vnl's endless SVD): a read takes 2 to 3 s."""
    run = mt.pvpython("-c", SCRIPT.format(path=sys.path[:3], name=path), timeout=60)
    errors = [line for line in run.stderr.splitlines() if "MedicalImageReader:" in line]
    return run, errors


for gz in (False, True):
    run, errors = read(nifti("sound", gz=gz))
    mt.check(run.returncode == 0 and not errors and f"POINTS {np.prod(SHAPE)}" in run.stdout,
             f"a sound NIfTI{' (gzipped)' if gz else ''} reads ({run.returncode}, {run.stdout[-200:]}, {run.stderr[-300:]})")

# NaN and infinite voxels: ITK's NIfTI reader sets them to 0, so the reader says how many there were.
for gz in (False, True):
    run, errors = read(nifti("nan-voxels", gz=gz, voxels={7: float("nan"), 9: float("inf")}))
    mt.check(run.returncode == 0 and f"POINTS {np.prod(SHAPE)}" in run.stdout and len(errors) == 1 and
             "holds 2 NaN or infinite voxels" in errors[0],
             f"NaN and infinite voxels{' (gzipped)' if gz else ''} are read and said ({errors}, {run.stderr[-300:]})")

nan = float("nan")
cases = [("NaN in the sform", dict(srow_x=[nan, 0, 0, 0]), "srow_x[0]"),
         ("an absurd sform offset", dict(srow_y=[0, 0.6, 0, -1.7e38]), "srow_y[3]"),
         ("an infinite sform entry", dict(srow_z=[0, 0, float("inf"), 0]), "srow_z[2]"),
         ("a singular sform", dict(srow_z=[0, 0, 0, 0]), "singular"),
         ("NaN in the sform, gzipped", dict(srow_x=[nan, 0, 0, 0], gz=True), "srow_x[0]"),
         ("a NaN voxel size", dict(pixdim=[1, nan, 0.6, 0.7, 0, 0, 0, 0]), "pixdim[1]"),
         ("a zero voxel size", dict(pixdim=[1, 0.5, 0, 0.7, 0, 0, 0, 0]), "pixdim[2]"),
         ("a quaternion that is no rotation", dict(sform_code=0, quatern=[2.0, 0, 0]), "quaternion"),
         ("an absurd qform offset", dict(sform_code=0, qoffset=[0, 3e38, 0]), "qoffset_y"),
         ("no dimensions", dict(dim=[0, 6, 5, 4, 1, 1, 1, 1]), "dim[0]"),
         ("a wrong header size", dict(sizeof_hdr=123), "sizeof_hdr"),
         ("a file shorter than a header", dict(truncate=100), "too short")]
for what, fields, fragment in cases:
    gz = fields.pop("gz", False)
    run, errors = read(nifti(what.replace(" ", "-").replace(",", ""), gz=gz, **fields))
    mt.check(run.returncode == 0 and len(errors) == 1 and fragment in errors[0] and "POINTS 0" in run.stdout,
             f"{what}: one error naming '{fragment}', an empty output, no crash (exit {run.returncode}, {errors})")

# Compressed MetaImages whose data does not inflate to the declared size: MetaIO said so only on
# its console and returned an image of zeros or garbage.
import zlib  # noqa: E402


def metaimage(name, block, size=None):
    path = os.path.join(work, name + ".mha")
    with open(path, "wb") as stream:
        stream.write((f"ObjectType = Image\nNDims = 3\nDimSize = {' '.join(map(str, SHAPE))}\nElementType = MET_FLOAT\n"
                      f"CompressedData = True\nCompressedDataSize = {len(block) if size is None else size}\n"
                      "ElementDataFile = LOCAL\n").encode() + block)
    return path


voxels = np.arange(np.prod(SHAPE), dtype="<f4").tobytes()
run, errors = read(metaimage("sound", zlib.compress(voxels)))
mt.check(run.returncode == 0 and not errors and f"POINTS {np.prod(SHAPE)}" in run.stdout,
         f"a sound compressed MetaImage reads ({run.returncode}, {run.stderr[-300:]})")
for what, path, fragment in (("junk instead of zlib data", metaimage("junk", bytes(range(256)) * 3), "not zlib data"),
                             ("a cut zlib stream", metaimage("cut", zlib.compress(voxels)[:-40]), "inflates to"),
                             ("fewer voxels than declared", metaimage("few", zlib.compress(voxels[:-16])), "inflates to")):
    run, errors = read(path)
    mt.check(run.returncode == 0 and len(errors) == 1 and fragment in errors[0] and "POINTS 0" in run.stdout,
             f"{what}: one error naming '{fragment}', an empty output (exit {run.returncode}, {errors})")

# The checks that come before ITK for every format, and after it on the frame ITK read: these
# are refused or warned about without any abort, so they share one process (markers on stderr
# tell which message came from which file).
BATCH = ("import sys; sys.path[:0] = {path!r}; import mrnav; mrnav.load_plugin(); from paraview import simple\n"
         "for name in {names!r}:\n"
         "    sys.stderr.write('FILE ' + name + '\\n'); sys.stderr.flush()\n"
         "    r = simple.MedicalImageReader(FileName=name); r.UpdatePipeline(); i = r.GetDataInformation()\n"
         "    sys.stderr.write('POINTS %d BOUNDS %s\\n' % (i.GetNumberOfPoints(), i.GetBounds())); sys.stderr.flush()\n"
         "    simple.Delete(r)\n")


def read_many(paths, env=None):
    """{path: (points, bounds, messages)} from one process that reads each file in turn."""
    run = mt.pvpython("-c", BATCH.format(path=sys.path[:3], names=paths), timeout=120, env=env)
    mt.check(run.returncode == 0, f"the batch of {len(paths)} files ends normally ({run.returncode}, {run.stderr[-500:]})")
    results, current = {}, None
    for line in run.stderr.splitlines():
        if line.startswith("FILE "):
            current = line[5:]
            results[current] = [None, None, []]
        elif current and line.startswith("POINTS "):
            points, bounds = line[7:].split(" BOUNDS ")
            results[current][:2] = int(points), bounds
        elif current and "MedicalImageReader:" in line:
            results[current][2].append(line)
    return results


def nrrd(name, fields, data=True):
    lines = ["NRRD0004", "type: float", "dimension: 3", "sizes: 6 5 4", "encoding: raw", "endian: little"] + fields
    path = os.path.join(work, name + ".nrrd")
    with open(path, "wb") as stream:
        stream.write(("\n".join(lines) + "\n\n").encode() + (np.arange(120, dtype="<f4").tobytes() if data else b""))
    return path


def plain_metaimage(name, **fields):
    f = dict(NDims="3", DimSize="6 5 4", ElementSpacing="0.5 0.6 0.7", Offset="-10 20 5",
             TransformMatrix="1 0 0 0 1 0 0 0 1", ElementType="MET_FLOAT")
    f.update(fields)
    path = os.path.join(work, name + ".mha")
    header = "ObjectType = Image\n" + "".join(f"{k} = {v}\n" for k, v in f.items()) + "ElementDataFile = LOCAL\n"
    with open(path, "wb") as stream:
        stream.write(header.encode() + np.arange(120, dtype="<f4").tobytes())
    return path


space = "space: left-posterior-superior"  # before the space directions and origin, as NRRD wants
frame = "space directions: (0.5,0,0) (0,0.6,0) (0,0,0.7)"
refused = [  # (what, path, the fragment its one error must hold)
    ("an unknown sform_code", nifti("sform-code", sform_code=9), "sform_code"),
    ("a negative qform_code", nifti("qform-code", qform_code=-2), "qform_code"),
    ("a NRRD space direction with NaN", nrrd("nan-direction", [space, "space directions: (nan,0,0) (0,0.6,0) (0,0,0.7)",
                                                               "space origin: (0,0,0)"]), "space directions"),
    ("a NRRD zero space direction", nrrd("zero-direction", [space, "space directions: (0.5,0,0) (0,0,0) (0,0,0.7)"]),
     "zero vector"),
    ("singular NRRD space directions", nrrd("singular-directions",
                                            [space, "space directions: (0.5,0,0) (1,0,0) (0,0,0.7)"]), "singular"),
    ("an infinite NRRD space origin", nrrd("inf-origin", [space, frame, "space origin: (0,inf,0)"]), "space origin"),
    ("NRRD sizes that miss an axis", nrrd("short-sizes", ["sizes: 6 5"]), "sizes"),
    ("a zero NRRD spacing", nrrd("zero-spacing", ["spacings: 0.5 0 0.7"]), "voxel size of 0"),
    ("a MetaImage NaN spacing", plain_metaimage("nan-spacing", ElementSpacing="0.5 nan 0.7"), "ElementSpacing"),
    ("a MetaImage NaN direction", plain_metaimage("nan-direction", TransformMatrix="1 0 0 0 nan 0 0 0 1"),
     "TransformMatrix"),
    ("a singular MetaImage direction", plain_metaimage("singular-direction", TransformMatrix="1 0 0 1 0 0 0 0 1"),
     "singular"),
    ("a sheared MetaImage direction", plain_metaimage("sheared-direction", TransformMatrix="1 0 0 0 1 0 0 0.5 1"),
     "not a rotation"),
    ("a negative MetaImage size", plain_metaimage("negative-size", DimSize="6 -5 4"), "DimSize"),
    ("an absurd MetaImage offset", plain_metaimage("absurd-offset", Offset="0 1e38 0"), "Offset"),
    ("a MetaImage header that never ends", os.path.join(work, "endless.mha"), "does not end"),
    ("a LOCAL MetaImage with no data and no last newline", os.path.join(work, "no-data.mha"), "is truncated"),
]
with open(refused[-1][1], "wb") as stream:
    stream.write(b"ObjectType = Image\nNDims = 3\nDimSize = 6 5 4\nElementType = MET_FLOAT\nElementDataFile = LOCAL")
with open(refused[-2][1], "wb") as stream:
    stream.write(b"ObjectType = Image\nNDims = 3\n" + b"Comment = " + b"x" * 100000 + b"\n")
warned = [  # (what, path, the fragment its one warning must hold)
    ("a qform and sform that disagree", nifti("disagree", qoffset=[0.0, 0.0, 0.0]), "the sform is used"),
    ("neither qform nor sform", nifti("no-form", qform_code=0, sform_code=0), "neither a qform nor an sform"),
]
sound = [nifti("sound-batch"), nrrd("sound", [space, frame, "space origin: (-10,20,5)"]),
         plain_metaimage("sound")]
results = read_many([p for _, p, _ in refused + warned] + sound)
for what, path, fragment in refused:
    points, _, messages = results.get(path, (None, None, []))
    mt.check(points == 0 and len(messages) == 1 and fragment in messages[0],
             f"{what}: one error naming '{fragment}' and an empty output ({points}, {messages})")
for what, path, fragment in warned:
    points, _, messages = results.get(path, (None, None, []))
    mt.check(points == 120 and len(messages) == 1 and fragment in messages[0],
             f"{what}: read, with one warning saying '{fragment}' ({points}, {messages})")
for path in sound:
    points, bounds, messages = results.get(path, (None, None, []))
    mt.check(points == 120 and not messages, f"a sound {os.path.splitext(path)[1]} reads silently ({points}, {messages})")
mt.check(results[warned[0][1]][1] == results[sound[0]][1],
         f"where qform and sform disagree, the image lies where its sform says, as ITK reads it "
         f"({results[warned[0][1]][1]} vs {results[sound[0]][1]})")

# A memory budget for what an image takes once read: an 800^3 float MetaImage (a few hundred
# bytes of zlib data would inflate to 2 GB, and reading it took 4.3 GB) is refused before any
# inflating when the budget (MRNAV_MEMORY_BUDGET_GB) is 1 GB; a small image still reads.
huge = os.path.join(work, "huge.mha")
with open(huge, "wb") as stream:
    block = zlib.compress(b"\0" * 1000)
    stream.write(("ObjectType = Image\nNDims = 3\nDimSize = 800 800 800\nElementType = MET_FLOAT\n"
                  f"CompressedData = True\nCompressedDataSize = {len(block)}\nElementDataFile = LOCAL\n").encode()
                 + block)
results = read_many([huge, sound[2]], env=dict(os.environ, MRNAV_MEMORY_BUDGET_GB="1"))
points, _, messages = results.get(huge, (None, None, []))
mt.check(points == 0 and len(messages) == 1 and "memory budget of 1 GB" in messages[0] and
         "MRNAV_MEMORY_BUDGET_GB" in messages[0],
         f"an 800^3 image beyond a 1 GB budget is refused, naming the budget and its variable ({points}, {messages})")
# Refused before inflating: no process of this test (the largest child's peak, which getrusage
# keeps) grew past the budget, as inflating the 2 GB of voxels would (a pvpython takes 0.4 GB).
peak_gb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 2 ** 20
mt.check(peak_gb < 1.0, f"the reading process kept within the 1 GB budget (peak {peak_gb:.2f} GB)")
mt.check(results.get(sound[2], [None])[0] == 120, "a small image reads within the same budget")

import shutil  # noqa: E402
shutil.rmtree(work, ignore_errors=True)
mt.finish()
