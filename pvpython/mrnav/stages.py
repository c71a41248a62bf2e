# SPDX-License-Identifier: BSD-3-Clause
"""The study's stages on the path, each a ParaView pipeline stage with its checks: the path from the
image (or a centerline), its geometry per line and per branch, the Navigability Map per scanner
profile and the simulator's confirmation of what a line would take."""
import math
import os

import mrnav
from mrnav import pipeline
from mrnav.options import StudyError
from mrnav.pictures import plot_curvature


def progress(step, total, message):
    print(f"[{step}/{total}] {message}", flush=True)


def update(proxy, what):
    """Updates a pipeline stage; a VTK error of the filter becomes the study's one sentence."""
    try:
        return mrnav.update_or_raise(proxy, what)
    except mrnav.PipelineError as error:
        raise StudyError(str(error))


def check_point_in_image(image, extent, point, name):
    """Whether `point` (mm) lies in the image of whole extent `extent` (the image's frame read from
    `image`, which may be one server process's piece)."""
    ijk = [0.0, 0.0, 0.0]
    image.TransformPhysicalPointToContinuousIndex(point, ijk)
    dims = [extent[2 * c + 1] - extent[2 * c] + 1 for c in range(3)]
    if not all(extent[2 * c] - 0.5 <= ijk[c] <= extent[2 * c + 1] + 0.5 for c in range(3)):
        origin = image.GetOrigin()
        raise StudyError(f"the {name} ({', '.join(f'{v:g}' for v in point)}) mm lies outside the image "
                         f"(voxel {', '.join(f'{v:.0f}' for v in ijk)} of {dims[0]} x {dims[1]} x {dims[2]}, origin "
                         f"{', '.join(f'{v:g}' for v in origin)} mm); give it in the image's LPS frame.")


def plan_path(options, steps):
    """The stages up to the resampled path (made by mrnav.pipeline, then updated one by one with
    what each failure means); returns the path proxy, its data, the vessel surface (None from a
    centerline) and the name of the radius array."""
    from paraview import simple
    if options.centerline:
        progress(1, steps, f"reading {options.centerline}")
        centerline = pipeline.read_centerline(options.centerline, name="Centerline")
        path = pipeline.resample(centerline, options.config, name="Path")
        update(centerline, f"cannot read {options.centerline}")
        surface = None
        options.voxel_mm = 0.0  # a centerline's lumen has no voxel to be uncertain by
    else:
        progress(1, steps, f"reading {options.image}")
        reader = pipeline.read_image(options.image, name="Image")
        image = update(reader, f"cannot read the image {options.image}")
        options.voxel_mm = sum(image.GetSpacing()) / 3.0
        extent = reader.GetDataInformation().GetExtent()  # the whole image's, on every server process
        if options.start is not None:
            check_point_in_image(image, extent, options.start, "start point")
        for k, target in enumerate(options.target):
            check_point_in_image(image, extent, target, f"target {k + 1}")
        vessel, centerline, path = pipeline.path_from_image(reader, options.start, options.target, options.config)
        which = "the start point's vessel" if options.start is not None else "the largest vessel tree"
        progress(2, steps, f"segmenting {which}")
        field = update(vessel, f"the segmentation of {which}").GetFieldData()
        used = {n: field.GetArray(n).GetValue(0) for n in ("InputIsLabel", "SigmaMinimumUsed", "SigmaMaximumUsed",
                                                           "NumberOfSigmaStepsUsed") if field.GetArray(n)}
        options.segmentation_used = {"image_is_label": bool(used.get("InputIsLabel")),
                                     "scales_mm": [used.get("SigmaMinimumUsed"), used.get("SigmaMaximumUsed")],
                                     "scale_steps": int(used.get("NumberOfSigmaStepsUsed", 0))}
        surface = simple.OutputPort(vessel, 1)
        start = "the start" if options.start is not None else "the tree's inlet"
        progress(3, steps, f"extracting the centerline from {start} to {len(options.target)} target(s)"
                 if options.target else f"extracting the centerline from {start} to every outlet")
        lines = update(centerline, "no path through the vessel")
        options.start_from = "given" if options.start is not None else "inlet"
        if options.start is None and lines.GetNumberOfCells() > 0:  # the inlet the extraction chose: every line's start
            options.start = [round(c, 4) for c in lines.GetPoint(lines.GetCell(0).GetPointId(0))]
            print(f"      the start: the tree's inlet at {', '.join(f'{c:g}' for c in options.start)} mm", flush=True)
    progress(4, steps, f"resampling every {options.step_length} mm ({options.curvature_method} curvature)")
    path.MinimumLumenRadius = options.config.sphere_radius  # the lines it cannot pass: left out, listed
    data = update(path, "the path")
    if data.GetNumberOfPoints() == 0:
        raise StudyError("the centerline holds no usable line; check that it has polylines of two distinct points.")
    options.too_narrow = _left_out(data)
    if options.too_narrow:
        print(f"      the sphere (radius {options.config.sphere_radius:g} mm) does not fit on the way to "
              f"{len(options.too_narrow)} of {len(options.too_narrow) + data.GetNumberOfCells()} outlets: planned "
              "without them (study.json: too_narrow)", flush=True)
    # The radius the filter chose (mrnavRadiusArray.h) is the path's point scalars.
    scalars = data.GetPointData().GetScalars()
    return path, data, surface, scalars.GetName() if scalars is not None else "None"


def _left_out(data):
    """The lines Centerline PCHIP left out as narrower than the sphere somewhere (its LeftOut*
    field arrays): each one's end, narrowest radius and where it lies along the line (mm)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    field = data.GetFieldData()
    arrays = [field.GetArray(n) for n in ("LeftOutLineEnd", "LeftOutNarrowestRadius", "LeftOutNarrowestAbscissa")]
    if any(a is None for a in arrays):
        return []
    ends, radius, where = (vtk_to_numpy(a) for a in arrays)
    return [{"outlet_mm": [round(float(c), 4) for c in end], "min_radius_mm": round(float(r), 4),
             "at_mm": round(float(s), 2)} for end, r, s in zip(ends, radius, where)]


def write_geometry(folder, data, radius_name):
    """path.vtp, centerline-geometry.csv and curvature.png; returns per-line arrays."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    # Inline binary, not VTK's default appended data: Debian 12's expat security update (2.5.0-1+deb12u2,
    # reparse deferral) breaks ParaView 5.11's reading of appended XML files (VTK issue 19258).
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(folder, "path.vtp"))
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    if not writer.Write():
        raise StudyError(f"could not write {writer.GetFileName()}; check the free space of the output folder.")
    points = vtk_to_numpy(data.GetPoints().GetData())
    point_data = data.GetPointData()

    def column(name):
        array = point_data.GetArray(name) if name else None
        return vtk_to_numpy(array) if array is not None else None

    abscissa, curvature, torsion, radius = (column(n) for n in ("Abscissa", "Curvature", "Torsion", radius_name))
    share = column("FlowShare")  # the share of the inlet's flow (Centerline PCHIP's FlowSplit); none: all of it
    offsets = vtk_to_numpy(data.GetLines().GetOffsetsArray())
    connectivity = vtk_to_numpy(data.GetLines().GetConnectivityArray())
    length = vtk_to_numpy(data.GetCellData().GetArray("Length"))
    tortuosity = vtk_to_numpy(data.GetCellData().GetArray("Tortuosity"))
    lines, table = [], []
    for index in range(len(offsets) - 1):
        ids = connectivity[offsets[index]:offsets[index + 1]]
        line_radius = radius[ids] if radius is not None else [float("nan")] * len(ids)
        line_share = share[ids] if share is not None else [1.0] * len(ids)
        lines.append({"abscissa": abscissa[ids], "curvature": curvature[ids], "radius": line_radius,
                      "points": points[ids], "length_mm": float(length[index]),
                      "tortuosity": float(tortuosity[index]), "outlet_flow_share": float(line_share[-1])})
        for j, i in enumerate(ids):
            table.append((index, abscissa[i], *points[i], line_radius[j], curvature[i], torsion[i], line_share[j]))
    from mrnav.figures import write_csv
    write_csv(os.path.join(folder, "centerline-geometry.csv"), ["Line", "Abscissa_mm", "X_mm", "Y_mm", "Z_mm",
                                                               "Radius_mm", "Curvature_per_mm", "Torsion_per_mm",
                                                               "FlowShare"], table)
    plot_curvature(os.path.join(folder, "curvature.png"), lines)
    return lines


def branch_geometry(path, radius_name):
    """The path split at its bifurcations (Centerline Branches): per branch group, the lines
    through it, whether it is a bifurcation, its length and its curvature and radius."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy as np
    branches = pipeline.branches(path, radius_name, name="Branches")
    data = update(branches, "the branches of the path")
    cells = data.GetCellData()
    group, line, blanked, length = (vtk_to_numpy(cells.GetArray(n)) for n in ("GroupIds", "CenterlineIds", "Blanking",
                                                                           "Length"))
    curvature = vtk_to_numpy(data.GetPointData().GetArray("Curvature"))
    radius = data.GetPointData().GetArray(radius_name) if radius_name != "None" else None
    radius = vtk_to_numpy(radius) if radius is not None else None
    offsets = vtk_to_numpy(data.GetLines().GetOffsetsArray())
    result = []
    for g in np.unique(group):
        tracts = np.flatnonzero(group == g)
        first = tracts[line[tracts] == line[tracts].min()][0]  # the group along its first line
        ids = np.arange(offsets[first], offsets[first + 1])
        result.append({"group": int(g), "lines": sorted(int(v) for v in set(line[tracts])),
                       "bifurcation": bool(blanked[first]), "length_mm": float(length[first]),
                       "median_curvature_per_mm": float(np.median(curvature[ids])),
                       "max_curvature_per_mm": float(curvature[ids].max()),
                       "min_radius_mm": float(radius[ids].min()) if radius is not None else None})
    return result


def navigability(path, index, options, profile, scenario, min_radius):
    """The Navigability Map of a line (its narrowest lumen radius `min_radius`, mm, NaN without one) on a
    scanner profile in `scenario` (flow preset, Tp: the hardest asked for), at the narrowest lumen the
    procedure's uncertainty allows (its runs that narrow the lumen carry faster blood, and lose the
    most): its field data, whether the sphere fits there, and the required per-axis gradient along
    the line (for the figure). Where that lumen leaves the sphere no room, the map is of the lumen as
    given, and the line does not fit (FitsNarrowestLumen)."""
    from paraview import simple
    from mrnav.figures import _field
    from vtkmodules.util.numpy_support import vtk_to_numpy
    narrowed = -lumen_radius_uncertainty(options)
    fits_narrowest = not min_radius + narrowed <= options.config.sphere_radius + 1e-9  # mm; NaN: no radius to narrow
    narrowed = narrowed if fits_narrowest else 0.0
    proxy = pipeline.navigability(path, *scenario, index, profile, options.config,
                                  name=f"Navigability{index}-{profile}", lumen_radius_offset=narrowed)
    data = update(proxy, f"the navigability map of line {index}")
    result = {name: _field(data, name) for name in ("Navigable", "CanLevitate", "WorstMargin", "WorstAbscissa",
                                                    "NonNavigableLength", "SweptLength", "MaxGradient", "MaxSlewRate",
                                                    "RequiredMaxGradient", "LargestSphereRadius",
                                                    "RequiredFlowFraction")}
    fits = data.GetPointData().GetArray("CorridorRadius")
    result["FitsNarrowestLumen"] = int(fits_narrowest)
    result["narrowest_radius_mm"] = float(min_radius) if math.isfinite(min_radius) else None
    result["Fits"] = int((fits is None or fits.GetRange()[0] > 0) and fits_narrowest)
    result["flow"], result["tracking_period_s"] = scenario
    result["lumen_radius_offset_mm"], result["lumen_uncertainty_mm"] = narrowed, lumen_radius_uncertainty(options)
    along = {name: vtk_to_numpy(data.GetPointData().GetArray(name)).tolist()
             for name in ("Abscissa", "PointRequiredMaxGradient")}
    if profile != options.scanner_profiles[0]:
        waveform = proxy.Flow
        simple.Delete(proxy)  # the first profile's maps stay, for the state's atlas view
        simple.Delete(waveform)
    return result, along


def lumen_radius_uncertainty(options):
    """The lumen radius's uncertainty (mm, +-): so many of the image's mean voxel."""
    return options.uncertainty["lumen_radius_voxels"] * options.voxel_mm


def hardest_scenario(options):
    """The scenario the confirmations simulate: the flow with the highest peak among those asked
    for, at the longest Tp."""
    from paraview import simple
    from mrnav.figures import _column
    waveforms = {flow: pipeline.waveform(flow, options.config) for flow in options.flows}
    peaks = {flow: _column(simple.servermanager.Fetch(w), "FlowRate").max() for flow, w in waveforms.items()}
    for w in waveforms.values():
        simple.Delete(w)
    return max(peaks, key=peaks.get), max(options.tracking_periods)


def _level_test(path, index, options, scenario, profile, record):
    """A test of one setting at the study's probability level: called with the setting's record
    (what it is, e.g. {"flow_fraction": 0.5}) and the config and gradient limit it runs at, it runs
    options.runs draws of `scenario` over the procedure's uncertainty (the same draws every call),
    appends the record with the ensemble's counts to `record` and returns whether the clean-arrival
    interval's lower bound reaches the level."""
    from mrnav import verdict
    flow, tp = scenario

    def meets_level(setting, config, limit=None):
        drawn = verdict.ensemble(path, index, profile, config, [flow], [tp], options.uncertainty,
                                 lumen_radius_uncertainty(options), max_gradient=limit)[(flow, tp)]
        record.append(_judged(setting, drawn, options.probability_level))
        return record[-1]["meets_level"]
    return meets_level


def _judged(setting, counts, level):
    """A setting's record: its ensemble's counts and whether their interval's lower bound reaches
    the level."""
    return {**setting, "meets_level": counts["clean_interval"][0] >= level,
            **{key: counts[key] for key in ("runs", "clean", "clean_probability", "clean_interval")}}


def _bisect_log(meets, failing, passing, ratio):
    """The setting nearest `failing` that meets the level, to within `ratio`, by bisection on a log
    scale between a failing and a passing setting (on either side)."""
    while max(failing, passing) / min(failing, passing) > ratio:
        middle = math.sqrt(failing * passing)
        (failing, passing) = (failing, middle) if meets(middle) else (middle, passing)
    return passing


# mT/m: below this no search for a smaller limit goes on (a tenth of the levitation gradient of
# a permendur sphere in blood).
WEAKEST_LIMIT = 3.5


def confirm_requirement(path, index, options, estimate, ceiling, scenario):
    """The smallest per-axis gradient limit at which the simulator, in the hardest `scenario`, brings
    the sphere to the target without touching the wall at the study's probability level: the
    clean-arrival interval's lower bound of options.runs runs over the procedure's uncertainty
    (the same draws at every limit) at least options.probability_level. Tried first at the map's
    estimate (at `ceiling`, the strongest profile's limit, where the map asks more or nothing
    suffices for it); from a limit that meets the level, halved while the half does too (the map's
    force balance can ask more than the simulator needs), else from the estimate up to the
    ceiling; then bisected on a log scale to 2 %. None when even the ceiling falls short."""
    runs = []
    test = _level_test(path, index, options, scenario, "Custom", runs)

    def meets(limit):
        return test({"max_gradient_mT_per_m": limit}, options.config, limit)

    first = estimate if math.isfinite(estimate) and estimate <= ceiling else ceiling
    if meets(first):
        passing = first
        while passing / 2 >= WEAKEST_LIMIT and meets(passing / 2):
            passing /= 2
        return _requirement(scenario, options, runs,
                            _bisect_log(meets, passing / 2, passing, 1.02) if passing / 2 >= WEAKEST_LIMIT else passing)
    found = _bisect_log(meets, first, ceiling, 1.02) if first < ceiling and meets(ceiling) else None
    return _requirement(scenario, options, runs, found)


def _requirement(scenario, options, runs, found):
    return {"flow": scenario[0], "tracking_period_s": scenario[1], "probability_level": options.probability_level,
            "required_max_gradient_mT_per_m": found, "runs": runs}


# The flow fractions tried, from the full flow down by halves: less flow is not always easier (the
# sphere also drags against still blood, and waits for a slower plan), so the first that meets the
# level is looked for from the top, then refined towards the one above it.
FLOW_FRACTIONS = (1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125)


def confirm_flow_fraction(path, index, options, profile, scenario, full=None):
    """The largest fraction of the flow (what a balloon occlusion upstream would leave) at which
    the simulator, in `scenario` (flow, Tp) on `profile`, arrives cleanly at the study's
    probability level, as confirm_requirement judges it: the first of FLOW_FRACTIONS that meets
    the level, refined by bisection on a log scale to 10 % towards the fraction above it. None
    when none down to the last meets it. `full`: the scenario's record at the full flow when the
    verdict has run it (its draws are the same), so it is not run again."""
    runs = []
    test = _level_test(path, index, options, scenario, profile, runs)

    def meets(fraction):
        if fraction == 1.0 and full is not None:
            runs.append(_judged({"flow_fraction": 1.0}, full, options.probability_level))
            return runs[-1]["meets_level"]
        config = options.config.with_options(mean_flow_rate=options.config.mean_flow_rate * fraction)
        return test({"flow_fraction": fraction}, config)

    found = None
    for above, fraction in zip((None,) + FLOW_FRACTIONS, FLOW_FRACTIONS):
        if meets(fraction):
            found = fraction if above is None else _bisect_log(meets, above, fraction, 1.1)
            break
    return {"profile": profile, "flow": scenario[0], "tracking_period_s": scenario[1],
            "probability_level": options.probability_level, "required_flow_fraction": found, "runs": runs}


