# SPDX-License-Identifier: BSD-3-Clause
"""The study's pictures beside study.json: the path's curvature, what each line would take, the
reachability atlas (a tree coloured by a value along it, plot_tree), the screening's predictions
against the simulations, and the 3-D state (study.pvsm, view.png)."""
import os

from mrnav import pipeline
from mrnav.screening import RANGE, simulated_and_predicted


def plot_curvature(path, lines):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot

    figure, (top, bottom) = pyplot.subplots(2, 1, sharex=True, figsize=(8, 6))
    for index, line in enumerate(lines):
        top.plot(line["abscissa"], line["curvature"], label=f"line {index}")
        bottom.plot(line["abscissa"], line["radius"], label=f"line {index}")
    top.set_ylabel("curvature (1/mm)")
    bottom.set_ylabel("lumen radius (mm)")
    bottom.set_xlabel("abscissa along the path (mm)")
    top.set_title("Centerline geometry (PCHIP path)")
    top.legend()
    for axes in (top, bottom):
        axes.grid(True, alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    pyplot.close(figure)


def plot_screening(folder, screened):
    """screening.png: each simulated scenario's predicted clean-arrival probability against its
    simulated outcome, and the predicted time to target (with its range) against the simulated."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot
    compared = simulated_and_predicted(screened)
    figure, (left, right) = pyplot.subplots(1, 2, figsize=(10, 4.5))
    for k, r in enumerate(compared):
        colour = "tab:green" if r["SimulatedClean"] else "tab:red"
        left.plot(r["CleanArrivalProbability"], int(r["SimulatedClean"]) + 0.04 * (k % 5 - 2), "o", color=colour)
        if r["TimeToTarget"]:
            low, high = r[RANGE]
            right.errorbar(r["TimeToTarget"], r["PredictedTimeToTarget"], fmt="o", color=colour,
                           yerr=[[r["PredictedTimeToTarget"] - low], [high - r["PredictedTimeToTarget"]]])
    left.set_xlim(-0.05, 1.05)
    left.set_ylim(-0.5, 1.5)
    left.set_yticks([0, 1], ["not clean", "clean"])
    left.set_xlabel("predicted probability of a clean arrival")
    left.set_ylabel("simulated")
    left.set_title(f"{len(compared)} simulated of {len(screened)} screened")
    times = [t for r in compared if r["TimeToTarget"] for t in (r["TimeToTarget"], r["PredictedTimeToTarget"])]
    if times:
        span = [0.8 * min(times), 1.25 * max(times)]
        right.plot(span, span, "k:", lw=1)
    right.set_xlabel("simulated time to target (s)")
    right.set_ylabel("predicted time to target (s)")
    right.set_title("green: clean arrival, red: not")
    figure.tight_layout()
    figure.savefig(os.path.join(folder, "screening.png"), dpi=80)
    pyplot.close(figure)


def plot_requirements(folder, index, line, profiles):
    """required-gradient.png: the per-axis gradient the line needs along its length, beside each
    profile's limit and the simulator's confirmed requirement (and, in the title, the flow cut it
    confirmed on each profile where the line is not navigable as it is)."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot
    first = profiles[0]
    along = line["along"][first]
    figure, axes = pyplot.subplots(figsize=(9, 4.5))
    axes.semilogy(along["Abscissa"], along["PointRequiredMaxGradient"], color="black",
                  label="the limit each point needs (Navigability Map)")
    for profile, colour in zip(profiles, ("tab:blue", "tab:red", "tab:green")):
        limit = line["navigability"][profile]["MaxGradient"]
        axes.axhline(limit, color=colour, linestyle="--", label=f"{profile} limit {limit:.0f} mT/m")
    confirmation = line["requirements"]["confirmation"]
    confirmed, level = confirmation["required_max_gradient_mT_per_m"], confirmation["probability_level"]
    title = f"line {index}: the gradient it takes, against each scanner"
    if confirmed:
        axes.axhline(confirmed, color="tab:orange", linestyle=":",
                     label=f"simulator: clean with probability >= {level:g} from {confirmed:.0f} mT/m")
    elif confirmation["runs"]:
        strongest = max(r["max_gradient_mT_per_m"] for r in confirmation["runs"])
        title += f"\n(simulator: no limit up to {strongest:.0f} mT/m is clean with probability >= {level:g})"
    cuts = [f"{profile}: {_flow_cut_text(cut)}" for profile, cut in
            line["requirements"].get("flow_fraction_confirmation", {}).items()]
    if cuts:
        title += "\nthe flow cut that makes it clean at that level (simulator): " + "; ".join(cuts)
    axes.set_xlabel("abscissa along the path (mm)")
    axes.set_ylabel("gradient per axis (mT/m)")
    axes.set_title(title, fontsize=9)
    axes.legend(loc="best", fontsize=8)
    figure.tight_layout()
    os.makedirs(folder, exist_ok=True)
    figure.savefig(os.path.join(folder, "required-gradient.png"), dpi=80)
    pyplot.close(figure)


def _flow_cut_text(cut):
    """A flow-cut confirmation in a few words: the share of the flow left, or none found."""
    found = cut["required_flow_fraction"]
    if found is None:
        return f"none down to {100 * min(r['flow_fraction'] for r in cut['runs']):.0f} %"
    return "none needed" if found == 1.0 else f"to {100 * found:.0f} %"


def plot_tree(file, lines, values, label, title, marks=(), log=False):
    """A tree of lines (n x 3 points each, mm) seen along the axis in which it is thinnest, each
    segment coloured by `values` (one per point, per line; one not finite is drawn as the largest,
    one not positive on the log scale as the least), with `marks` [(point, text)] at points of it."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import colors, pyplot
    from matplotlib.collections import LineCollection
    import numpy as np
    every = np.concatenate(lines)
    shown = np.sort(np.argsort(np.ptp(every, axis=0))[1:])  # the two widest axes
    known = np.concatenate(values).astype(float)
    known = known[np.isfinite(known) & ((known > 0) if log else True)]
    low, high = (known.min(), max(known.max(), known.min() * 1.01 + 1e-12)) if known.size else (1.0, 10.0)
    scale = colors.LogNorm(low, high) if log else colors.Normalize(low, high)
    extent = np.ptp(every[:, shown], axis=0)
    wide = float(np.clip(extent[0] / max(extent[1], 1e-9), 0.4, 2.5))  # the figure takes the tree's shape
    figure, axes = pyplot.subplots(figsize=(2.5 + 6.0 * wide, 7.5))
    for points, value in zip(lines, values):
        xy = points[:, shown]
        value = np.asarray(value, dtype=float)[:-1]
        value = np.where(np.isfinite(value), np.maximum(value, low) if log else value, high)
        segments = LineCollection(np.stack([xy[:-1], xy[1:]], axis=1), cmap="viridis", norm=scale, linewidths=2.5)
        segments.set_array(value)
        axes.add_collection(segments)
    for point, text in marks:
        x, y = np.asarray(point)[shown]
        axes.annotate(text, (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
        axes.plot([x], [y], "o", color="black", markersize=3)
    axes.autoscale()
    axes.set_aspect("equal")
    names = "xyz"
    axes.set_xlabel(f"{names[shown[0]]} (mm)")
    axes.set_ylabel(f"{names[shown[1]]} (mm)")
    axes.set_title(title, fontsize=9)
    figure.colorbar(pyplot.cm.ScalarMappable(norm=scale, cmap="viridis"), ax=axes, label=label)
    figure.tight_layout()
    figure.savefig(file, dpi=80)
    pyplot.close(figure)


def plot_atlas(folder, lines, atlas, profile, too_narrow=0):
    """atlas.png: every line of the tree seen along the axis in which it is thinnest, coloured by the
    per-axis gradient each point needs on `profile` (the Navigability Map's), each outlet numbered
    by its rank in the atlas with what it takes and the predictor's least clean-arrival probability;
    the title counts the outlets left out as narrower than the sphere."""
    marks = []
    for rank, outlet in enumerate(atlas, start=1):
        chance = outlet["least_clean_arrival_probability"]
        marks.append((outlet["outlet_mm"], f"{rank}: {outlet['required_max_gradient_mT_per_m']:.0f} mT/m"
                      + (f", p {chance:.2f}" if chance is not None else "")))
    plot_tree(os.path.join(folder, "atlas.png"), [line["points"] for line in lines],
              [line["along"][profile]["PointRequiredMaxGradient"] for line in lines],
              "gradient per axis the point needs (mT/m)",
              f"Reachability from the start: the gradient each point needs ({profile}); outlets by what they take"
              + (f"\n({too_narrow} more outlets lie beyond a lumen narrower than the sphere)" if too_narrow else ""),
              marks, log=True)


def show_state(folder, path, surface, options, line_count):
    """The 3-D view and the state: vessel surface, white path and corridor, red actual paths, and
    the sphere of line 0 (Normal flow if asked, fastest tracking) animated over time; and a second
    view, the reachability atlas."""
    from paraview import simple
    view = simple.CreateView("RenderView")
    view.ViewSize = [1200, 800]
    view.OrientationAxesVisibility = 1
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    simple.SetActiveView(view)
    config = options.config
    corridor = pipeline.corridor(path, config, name="Corridor")
    flow = config.animated_flow
    waveform = pipeline.waveform(flow, config, name=f"{flow}Flow")
    runs = [pipeline.navigate(path, waveform, config, index=index, name=f"Navigation{index}")
            for index in range(line_count)]
    pipeline.show_study(view, surface, path, corridor, runs)
    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = scene.EndTime
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(folder, "view.png"), view, ImageResolution=[1200, 800])
    # The reachability atlas as a view of its own: every line by the gradient each point needs
    # (the first profile's Navigability Maps, a log scale from the easiest to the hardest point).
    atlas = simple.CreateView("RenderView")
    for index in range(line_count):
        display = simple.Show(simple.FindSource(f"Navigability{index}-{options.scanner_profiles[0]}"), atlas)
        simple.ColorBy(display, ("POINTS", "PointRequiredMaxGradient"))
        display.RescaleTransferFunctionToDataRange(index > 0, False)
        display.LineWidth = 4.0
        display.SetScalarBarVisibility(atlas, True)
    simple.GetColorTransferFunction("PointRequiredMaxGradient").UseLogScale = 1
    simple.Render(atlas)  # the representations' bounds, for the camera
    atlas.ResetCamera(False)
    simple.Render(atlas)
    simple.SetActiveView(view)
    simple.SaveState(os.path.join(folder, "study.pvsm"))

