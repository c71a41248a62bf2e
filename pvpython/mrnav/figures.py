# SPDX-License-Identifier: BSD-3-Clause
"""The seed paper's figures and the safety summary: `pvpython -m mrnav.figures [--output DIR]`.

For the three flows (steady, normal and fast heart rate, mean 1 ml/s) and the tracking periods
Tp = 0.1 s (blue) and 0.2 s (red), as in the seed's Figures 2-7, on a path (by default the
bundled seed vessel, resampled by CenterlinePCHIP): per flow, `<flow>-navigation.png` with
(a) the path's curvature, (b) the blood flow, (c-e) the gradients Gx, Gy, Gz, and
`<flow>-dbdt.png` with dB/dt per axis at the seed's 0.5 m; the CSV tables behind them
(`curvature.csv`, `<flow>-flow.csv`, `<flow>-gradients.csv`, `<flow>-dbdt.csv`); and
`safety-summary.csv`, one row per scenario, with `report.html` showing the table and the figures.
"""
import argparse
import csv
import os
import sys

import mrnav
from mrnav import pipeline

COLOURS = {0.1: "tab:blue", 0.2: "tab:red"}
# One row per scenario, named as the Ensemble Study's columns (and the simulator's and the DbDt
# Calculator's field data) it shares, with the figures' safety mode and first-level answers besides.
SUMMARY_COLUMNS = ["Flow", "TrackingPeriod", "SafetyMode", "Reached", "EndReason", "TimeToTarget", "RMSError",
                   "MaxError", "WallContacts", "CorridorViolations", "PeakGradient", "PeakSlewRate", "PeakDbDt",
                   "PeakDbDtAtPatient", "WorstMarginNormal", "WorstMarginFirstLevel", "CompliantNormal",
                   "CompliantFirstLevel"]
TRAJECTORY_FIELDS = ("Reached", "EndReason", "TimeToTarget", "RMSError", "MaxError", "WallContacts",
                     "CorridorViolations", "PeakGradient", "PeakSlewRate")


def _column(table, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(table.GetColumnByName(name)).astype(float)


def _field(data, name):
    return data.GetFieldData().GetAbstractArray(name).GetValue(0)


def write_csv(path, header, rows):
    """A CSV table: the header, then the rows, floats to 12 significant digits."""
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(header)
        for row in rows:
            writer.writerow([f"{v:.12g}" if isinstance(v, float) else v for v in row])


def write_figures(folder, path_data, results, waveforms, safety_mode="None", path_index=0):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot
    from vtkmodules.util.numpy_support import vtk_to_numpy

    os.makedirs(folder, exist_ok=True)
    cells = path_data.GetLines()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    ids = vtk_to_numpy(cells.GetConnectivityArray())[offsets[path_index]:offsets[path_index + 1]]
    abscissa = vtk_to_numpy(path_data.GetPointData().GetArray("Abscissa"))[ids]
    curvature = vtk_to_numpy(path_data.GetPointData().GetArray("Curvature"))[ids]
    flows = [flow for flow in pipeline.FLOWS if flow in waveforms]
    periods = sorted({tp for (_, tp) in results})
    write_csv(os.path.join(folder, "curvature.csv"), ["Abscissa_mm", "Curvature_per_mm"], zip(abscissa, curvature))
    summary = []
    for flow in flows:
        time, rate = _column(waveforms[flow], "Time"), _column(waveforms[flow], "FlowRate")
        write_csv(os.path.join(folder, f"{flow.lower()}-flow.csv"), ["Time_s", "FlowRate_ml_per_s"], zip(time, rate))
        figure, axes = pyplot.subplots(5, 1, figsize=(9, 12))
        axes[0].plot(abscissa, curvature, color="black")
        axes[0].set_xlabel("abscissa along the path (mm)")
        axes[0].set_ylabel("curvature (1/mm)")
        axes[0].set_title(f"(a) path curvature — {flow} flow")
        gradient_rows, dbdt_rows = [], []
        simulated = [tp for tp in periods if (flow, tp) in results]  # all of them unless the study screened
        end = max(_field(results[(flow, tp)]["trajectory"], "TimeToTarget") for tp in simulated)
        end = end if end > 0 else time[-1]
        shown = time <= end
        axes[1].plot(time[shown], rate[shown], color="black")
        axes[1].set_ylabel("flow (ml/s)")
        axes[1].set_title("(b) blood flow")
        dbdt_figure, dbdt_axes = pyplot.subplots(3, 1, figsize=(9, 8), sharex=True)
        for tp in simulated:
            series, dbdt = results[(flow, tp)]["series"], results[(flow, tp)]["dbdt"]
            t, g = _column(series, "Time"), _column(series, "Gradient")
            for i in range(len(t)):
                gradient_rows.append((tp, t[i], g[i, 0], g[i, 1], g[i, 2]))
            td, d = _column(dbdt, "Time"), _column(dbdt, "DbDt")
            for i in range(len(td)):
                dbdt_rows.append((tp, td[i], d[i, 0], d[i, 1], d[i, 2]))
            for axis, name in enumerate("xyz"):
                axes[2 + axis].plot(t, g[:, axis], color=COLOURS.get(tp), label=f"Tp = {tp * 1e3:.0f} ms")
                dbdt_axes[axis].plot(td, d[:, axis], color=COLOURS.get(tp), label=f"Tp = {tp * 1e3:.0f} ms",
                                     drawstyle="steps-post")
            summary.append(summary_row(flow, tp, safety_mode, results[(flow, tp)]))
        for axis, name in enumerate("xyz"):
            axes[2 + axis].set_ylabel(f"G{name} (mT/m)")
            axes[2 + axis].set_title(f"({'cde'[axis]}) gradient G{name}")
            axes[2 + axis].legend(loc="upper right")
            dbdt_axes[axis].set_ylabel(f"dB{name}/dt (T/s)")
            dbdt_axes[axis].set_title(f"({'abc'[axis]}) dB/dt, {name} axis, at 0.5 m")
            dbdt_axes[axis].legend(loc="upper right")
        axes[4].set_xlabel("time (s)")
        axes[1].set_xlabel("time (s)")
        dbdt_axes[2].set_xlabel("time (s)")
        for figure_, name in ((figure, "navigation"), (dbdt_figure, "dbdt")):
            figure_.tight_layout()
            figure_.savefig(os.path.join(folder, f"{flow.lower()}-{name}.png"), dpi=80)
            pyplot.close(figure_)
        write_csv(os.path.join(folder, f"{flow.lower()}-gradients.csv"),
               ["TrackingPeriod_s", "Time_s", "Gx_mT_per_m", "Gy_mT_per_m", "Gz_mT_per_m"], gradient_rows)
        write_csv(os.path.join(folder, f"{flow.lower()}-dbdt.csv"),
               ["TrackingPeriod_s", "Time_s", "DbDtX_T_per_s", "DbDtY_T_per_s", "DbDtZ_T_per_s"], dbdt_rows)
    write_csv(os.path.join(folder, "safety-summary.csv"), SUMMARY_COLUMNS, summary)
    write_report(os.path.join(folder, "report.html"), summary, flows, periods)
    return summary


def write_report(path, summary, flows, periods):
    """A page with the safety summary and the figures, for a person to read."""
    import html
    colours = "; ".join(f"Tp {tp * 1e3:.0f} ms: {COLOURS[tp][4:] if tp in COLOURS else 'see the legends'}"
                        for tp in periods)
    head = "".join(f"<th>{html.escape(c)}</th>" for c in SUMMARY_COLUMNS)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(f'{v:.4g}' if isinstance(v, float) else str(v))}</td>"
                                    for v in row) + "</tr>" for row in summary)
    pictures = "".join(f'<h2>{flow} flow</h2><img src="{flow.lower()}-navigation.png">'
                       f'<img src="{flow.lower()}-dbdt.png">' for flow in flows)
    with open(path, "w") as stream:
        stream.write("<!DOCTYPE html><html><head><meta charset='utf-8'><title>MRNav navigation and safety</title>"
                     "<style>table{border-collapse:collapse;font:12px sans-serif}td,th{border:1px solid #999;"
                     "padding:2px 4px}img{max-width:48%;vertical-align:top}</style></head><body>"
                     "<h1>Navigation and gradient safety</h1><p>dB/dt at 0.5 m (seed eq (14)) against IEC "
                     "60601-2-33: normal mode 0.8 x 20 T/s (1 + 0.36 ms / t), first level 1.0 x 20 T/s (1 + "
                     f"0.36 ms / t). {colours}.</p><table><tr>{head}</tr>{body}</table>"
                     f"{pictures}</body></html>\n")


def summary_row(flow, tp, safety_mode, result):
    """A scenario's row of SUMMARY_COLUMNS: counts as integers, compliance as yes or no."""
    row = [flow, tp, safety_mode]
    for name in SUMMARY_COLUMNS[3:]:
        value = _field(result["trajectory" if name in TRAJECTORY_FIELDS else "dbdt"], name)
        if name.startswith("Compliant"):
            value = "yes" if value else "no"
        elif name in ("Reached", "WallContacts", "CorridorViolations"):
            value = int(value)
        row.append(value)
    return row


def main(argv=None):
    parser = argparse.ArgumentParser(prog="pvpython -m mrnav.figures", description=__doc__.split("\n\n")[0])
    parser.add_argument("--centerline", default=mrnav.sample_path("seed-path.vtp"))
    parser.add_argument("--output", default="mrnav-figures")
    parser.add_argument("--safety-mode", choices=("None", "Normal", "FirstLevel"), default="None")
    options = parser.parse_args(sys.argv[1:] if argv is None else argv)
    if not os.path.isfile(options.centerline):
        print(f"mrnav.figures: {options.centerline} does not exist; pass --centerline FILE.vtp.", file=sys.stderr)
        return 2
    mrnav.load_plugin()
    from paraview import simple
    path = pipeline.resample(pipeline.read_centerline(options.centerline))
    try:
        seed = pipeline.seed_conditions().with_options(safety_mode=options.safety_mode)
        results, waveforms = pipeline.run_scenarios(path, seed)
    except mrnav.PipelineError as error:
        print(f"mrnav.figures: {error}", file=sys.stderr)
        return 2
    write_figures(options.output, simple.servermanager.Fetch(path), results, waveforms, options.safety_mode)
    print(f"Figures written to {os.path.abspath(options.output)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
