# SPDX-License-Identifier: BSD-3-Clause
"""Small helpers shared by MRNav's pvpython tests: data I/O through numpy and the skip rule."""
import os
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import mrnav

SKIP = 125  # CTest's SKIP_RETURN_CODE for the validation tests


def skip(message):
    """Ends the test as skipped, saying why (scripts/test.sh counts these lines); a check that
    failed before still fails it."""
    if _failures:
        finish()
    print(f"SKIPPED: {message}", flush=True)
    sys.exit(SKIP)


def shared_file(name):
    """A file the tests of one run hand to each other (e.g. the serial result an MPI test compares
    with), in CTest's Temporary folder."""
    folder = os.path.join(os.getcwd(), "Temporary")
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, name)


def child_mpi_environment(environment=None):
    """`environment` (default this process's) for a child `mpiexec`: pvpython is an MPI singleton,
    and a child mpiexec must start afresh, without this process's MPI variables (running as root
    stays allowed)."""
    return {k: v for k, v in (os.environ if environment is None else environment).items()
            if not k.startswith(("OMPI_", "PMIX_", "OPAL_")) or k.startswith("OMPI_ALLOW_RUN_AS_ROOT")}


def pvpython(*arguments, timeout=300, cwd=None, env=None):
    """Runs pvpython with these arguments (e.g. "-m", "mrnav.study", ...) in cwd, output captured."""
    import shutil
    import subprocess
    return subprocess.run([shutil.which("pvpython"), *arguments], capture_output=True, text=True, timeout=timeout,
                          cwd=cwd, env=env)


GUI_RESULTS = ("Reached", "EndReason", "TimeToTarget", "RMSError", "MaxError", "WallContacts", "PeakGradient")


def gui_study_trace(work, environment, *arguments):
    """The ParaView GUI plays Testing/XML/StudyTrace.xml (Sources > Synthetic Angiogram, Apply,
    the MRNav toolbar's study button) under its trace (record_gui_trace.py); returns the GUI's
    run, the trace's path and the navigation's results (None when none was written)."""
    import json
    import shutil
    import subprocess
    here = os.path.dirname(os.path.abspath(__file__))
    trace_file = os.path.join(work, "study-trace.py")
    gui = subprocess.run([shutil.which("paraview"), "--dr", *arguments,
                          f"--script={os.path.join(here, 'record_gui_trace.py')}",
                          f"--test-script={os.path.join(here, '..', 'XML', 'StudyTrace.xml')}", "--exit"],
                         env=dict(environment, PYTHONPATH=os.path.dirname(os.path.dirname(mrnav.__file__)),
                                  MRNAV_TRACE_OUTPUT=trace_file),
                         capture_output=True, text=True, timeout=300, cwd=work)
    results = os.path.splitext(trace_file)[0] + ".json"
    return gui, trace_file, json.load(open(results)) if os.path.isfile(trace_file) and os.path.isfile(results) else None


def replay_trace(trace_file, environment, work):
    """The trace replayed unchanged in a fresh built-in pvpython; returns the run and the
    navigation's results (GUI_RESULTS, as strings) or None."""
    with open(trace_file) as stream:
        trace = stream.read()
    replayed = os.path.join(work, "replayed-trace.py")
    with open(replayed, "w") as stream:
        stream.write(trace + "\nfrom paraview import servermanager\n"
                     "data = servermanager.Fetch(FindSource('Navigation'))\n"
                     f"print('RESULT', *[str(data.GetFieldData().GetAbstractArray(n).GetValue(0))\n"
                     f"                  for n in {GUI_RESULTS!r}])\n")
    run = pvpython("--force-offscreen-rendering", replayed, env=environment, cwd=work)
    lines = [line.split()[1:] for line in run.stdout.splitlines() if line.startswith("RESULT")]
    return run, lines[0] if lines else None


def study(*arguments, **options):
    """`pvpython -m mrnav.study` without DISPLAY: the study starts an Xvfb of its own, so tests that
    run at once never share (and race for) one X server."""
    environment = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    return pvpython("-m", "mrnav.study", *arguments, env=environment, **options)


def picture(path):
    """(width, height) of a PNG file and the largest spread of a colour channel (0: blank or not
    a PNG)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    if not os.path.isfile(path) or not reader.CanReadFile(path):
        return (0, 0), 0
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    spread = max(scalars.GetRange(c)[1] - scalars.GetRange(c)[0] for c in range(3)) if scalars else 0
    return tuple(image.GetDimensions()[:2]), spread


def require_data(*relative):
    """The path of a file in the validation data folder (mrnav.data_dir()). Call it before any
    check: without the file the whole test is skipped, or fails under CI=true, where a skipped
    test would leave the run green with nothing validated."""
    folder = mrnav.data_dir()
    path = os.path.join(folder, *relative)
    if not os.path.exists(path):
        why = (f"validation data not found in {folder} (MRNAV_DATA_DIR, default ../shared/data beside the "
               f"checkout): {path} is absent")
        if os.environ.get("CI", "").lower() in ("true", "1", "yes"):
            raise SystemExit(f"FAILED: {why}; under CI=true missing data fails the test, not skips it")
        skip(why)
    return path


def polylines(lines, arrays=None):
    """vtkPolyData with one polyline per (n, 3) array; arrays: name -> list of per-line values."""
    data = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    cells = vtkCellArray()
    offset = 0
    for line in lines:
        cells.InsertNextCell(len(line))
        for i, p in enumerate(line):
            points.InsertNextPoint(*p)
            cells.InsertCellPoint(offset + i)
        offset += len(line)
    data.SetPoints(points)
    data.SetLines(cells)
    for name, values in (arrays or {}).items():
        array = numpy_to_vtk(np.ascontiguousarray(np.concatenate(values), dtype=float), deep=True)
        array.SetName(name)
        data.GetPointData().AddArray(array)
    return data


def write_vtp(data, directory=None):
    directory = directory or tempfile.mkdtemp(prefix="mrnav-test-")
    path = os.path.join(directory, "input.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    writer.Write()
    return path


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def line_ids(data):
    """Point ids of each line cell, as numpy arrays."""
    cells = data.GetLines()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    return [connectivity[offsets[i]:offsets[i + 1]] for i in range(len(offsets) - 1)]


def point_array(data, name):
    array = data.GetPointData().GetArray(name)
    assert array is not None, f"point array {name} missing"
    return vtk_to_numpy(array).astype(float)


def cell_array(data, name):
    array = data.GetCellData().GetArray(name)
    assert array is not None, f"cell array {name} missing"
    return vtk_to_numpy(array).astype(float)


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(float)


def curvature_torsion(d1, d2, d3):
    """Curvature |x' x x''| / |x'|^3 (seed eq (1)) and torsion (x' x x'').x''' / |x' x x''|^2."""
    cross = np.cross(d1, d2)
    norm = np.linalg.norm(cross, axis=1)
    return norm / np.linalg.norm(d1, axis=1) ** 3, np.einsum("ij,ij->i", cross, d3) / norm ** 2


_failures = []


def probe(image, positions, name):
    """The point array `name` of `image` interpolated trilinearly at (n, 3) positions."""
    from vtkmodules.vtkFiltersCore import vtkProbeFilter
    probe_filter = vtkProbeFilter()
    probe_filter.SetInputData(polylines([positions]))
    probe_filter.SetSourceData(image)
    probe_filter.Update()
    return point_array(probe_filter.GetOutput(), name)


def require_ranks(simple, ranks):
    """Stops unless the script runs on `ranks` MPI processes (mpiexec -n ranks pvbatch)."""
    got = simple.servermanager.ActiveConnection.GetNumberOfDataPartitions()
    if got != ranks:
        raise SystemExit(f"expected {ranks} MPI ranks, got {got}: run under mpiexec -n {ranks} pvbatch")


def check_verdict(study, returncode):
    """A study.json's verdict against its own lines and scenarios, recounted here per scanner
    profile and line: not navigable when the map rules the line out (its gradient short only where
    the simulator's confirmation does not arrive cleanly within the limit and not every scenario is
    simulated clean at the level) or a scenario's clean-arrival
    interval lies below one half (with --screen: or a scenario is predicted not clean and not
    simulated), navigable when every scenario's lower bound reaches the probability level, else
    uncertain; one reason per line the map rules out, per scenario below one half and per run
    outside the IEC mode, one undecided entry per scenario in between; each probability within its
    interval and its runs adding up; and the exit status that says it (0 when some profile is
    navigable and safe)."""
    lines, scenarios, verdict = study["lines"], study["scenarios"], study["verdict"]
    screened = (study.get("screening") or {}).get("scenarios", [])
    good = []
    for profile, answer in verdict["profiles"].items():
        mode, level = answer["iec_mode"], answer["probability_level"]
        runs = [r for r in scenarios if r["ScannerProfile"] == profile]
        check(all(r["clean"] + r["wall_contact"] + r["not_reached"] == r["runs"] and
                  r["clean_interval"][0] <= r["clean_probability"] <= r["clean_interval"][1] for r in runs),
              f"{profile}: each scenario's runs add up and its probability lies within its interval")
        reasons = undecided = 0
        per_line = []
        for index, line in enumerate(lines):
            m = line["navigability"][profile]
            mine = [r for r in runs if r["Line"] == index]
            # the gradient the map finds short does not rule the line out where the simulator's
            # confirmation arrives cleanly within the profile's limit, or every scenario was
            # simulated clean at the level
            found = line.get("requirements", {}).get("confirmation", {}).get("required_max_gradient_mT_per_m")
            unsimulated = any(r["ScannerProfile"] == profile and r["Line"] == index and not r["Simulated"]
                              for r in screened)
            all_clean = bool(mine) and not unsimulated and all(r["clean_interval"][0] >= level for r in mine)
            overruled = m["CanLevitate"] and ((found is not None and found <= m["MaxGradient"]) or all_clean)
            ruled_out = (not m["Fits"]) + (not m["CanLevitate"] or (not m["Navigable"] and not overruled))
            below = sum(r["clean_interval"][1] < 0.5 for r in mine)
            predicted = sum(1 for r in screened if r["ScannerProfile"] == profile and r["Line"] == index and
                            not r["Simulated"] and r["Screen"].startswith("predicted not clean"))
            between = sum(r["clean_interval"][1] >= 0.5 and r["clean_interval"][0] < level for r in mine)
            reasons += ruled_out + below + predicted
            undecided += between
            per_line.append(False if ruled_out or below or predicted else "uncertain" if between else True)
        unsafe = sum(1 for r in runs if r[f"Compliant{mode}"] != "yes")
        expected = False if False in per_line else True if all(a is True for a in per_line) else "uncertain"
        check(answer["lines_navigable"] == per_line and answer["navigable"] == expected and
              answer["safe"] == (unsafe == 0),
              f"{profile}: each line's and the profile's navigable from the map and the intervals ({per_line}); "
              f"safe iff every run keeps within IEC {mode} mode")
        check(len(answer["reasons"]) == reasons + unsafe and len(answer["undecided"]) == undecided,
              f"{profile}: one reason per failure, one undecided entry per scenario in between "
              f"({len(answer['reasons'])}, {len(answer['undecided'])})")
        if answer["navigable"] is True and answer["safe"]:
            good.append(profile)
    check(verdict["navigable_and_safe_on"] == good, f"navigable and safe on {good}")
    check(returncode == (0 if good else 1), "the exit status is the verdict")


def check(ok, what):
    """Records a failed check (and says which); finish() then fails the test."""
    if not ok:
        _failures.append(what)
        print("FAILED:", what)


def finish():
    if _failures:
        raise SystemExit(f"{len(_failures)} check(s) failed")
    print("all checks passed")


def field(data, name):
    """The first value of a field data array."""
    return data.GetFieldData().GetAbstractArray(name).GetValue(0)


def read_vti(path):
    """Reads a VTK XML image with one appended, base64, zlib-compressed point array (as VMTK's
    reference images are) without VTK's XML parser, which Debian 12's current expat breaks for
    appended data (VTK issue 19258). Returns dims, origin, spacing and the values."""
    import base64
    import re
    import zlib

    text = open(path, "rb").read().decode("latin-1")
    extent = [int(v) for v in re.search(r'WholeExtent="([^"]+)"', text).group(1).split()]
    origin = [float(v) for v in re.search(r'Origin="([^"]+)"', text).group(1).split()]
    spacing = [float(v) for v in re.search(r'Spacing="([^"]+)"', text).group(1).split()]
    kind = re.search(r'<DataArray type="(\w+)"', text).group(1)
    width = 8 if 'header_type="UInt64"' in text else 4
    data = text[text.index("<AppendedData"):]
    data = re.sub(r"\s", "", data[data.index("_") + 1:data.index("</AppendedData>")])
    integers = {4: "<u4", 8: "<u8"}[width]
    first = np.frombuffer(base64.b64decode(data[:4 * -(-3 * width // 3)])[:3 * width], integers)
    blocks = int(first[0])
    header_chars = 4 * -(-(3 + blocks) * width // 3)
    header = np.frombuffer(base64.b64decode(data[:header_chars])[:(3 + blocks) * width], integers)
    sizes = header[3:]
    payload = base64.b64decode(data[header_chars:header_chars + 4 * -(-int(sizes.sum()) // 3)])
    raw, offset = b"", 0
    for size in sizes:
        raw += zlib.decompress(payload[offset:offset + int(size)])
        offset += int(size)
    values = np.frombuffer(raw, {"Float64": "<f8", "Float32": "<f4"}[kind])
    dims = tuple(extent[2 * i + 1] - extent[2 * i] + 1 for i in range(3))
    return dims, origin, spacing, values
