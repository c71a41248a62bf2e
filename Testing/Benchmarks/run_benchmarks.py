# SPDX-License-Identifier: BSD-3-Clause
"""MRNav benchmarks: C++ and a peer measured in the same run, reported as ratios.

    python3 Testing/Benchmarks/run_benchmarks.py BUILD_DIR

CenterlinePCHIP: a 400-point centerline resampled to 10^6 points; SciPy's vectorised
PchipInterpolator (construction and evaluation) on the same job is the baseline (best of 7).
MRbotNavigationSimulator: integration steps per second of a 100 s navigation at 1e-4 s steps,
open loop, SeedPID and Predictive, against a straightforward NumPy loop of the same open-loop model
(numpy_navigation.py). Controller suite: 648 seeded cases per controller (BenchmarkControllers),
the share that arrives cleanly, with controllers.png. Navigation Predictor: paths per second of the
bundled model (with and without its contributions, and with the features) against the simulator's
paths per second in the same run (BenchmarkPredictor). DbDtCalculator: seconds for 10^7 samples. Imaging: Vessel Segmentation
(defaults) plus Centerline Extraction on synthetic angiograms of 256^3 (one thread and two, the
same-run comparison) and 512 x 512 x 200 voxels: seconds and peak memory against the aim of one
minute and 3 GB; the segmentation spread over 1 and 2 MPI processes (speed-up and memory per
process). Times on shared machines are
noisy; the ratios are what to read.
"""
import glob
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np
from scipy.interpolate import PchipInterpolator


SUMMARY = []  # (benchmark, figure, value, aim, compared with)


def summarise(benchmark, figure, value, aim, comparison):
    SUMMARY.append((benchmark, figure, value, aim, comparison))


def scipy_points_per_second(samples, repeats=7):
    s = np.cumsum(0.2 + 0.8 * np.abs(np.sin(1.7 * np.arange(400))))
    xyz = np.c_[10 * np.cos(s / 13), 10 * np.sin(s / 13), 0.5 * s + np.sin(s)]
    knots = np.r_[0, np.cumsum(np.linalg.norm(np.diff(xyz, axis=0), axis=1))]
    grid = np.linspace(0, knots[-1], samples)
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        PchipInterpolator(knots, xyz)(grid)
        best = min(best, time.perf_counter() - start)
    return samples / best


def scipy_smoothing_spline_points_per_second(n=1000000, repeats=3):
    """SciPy's cubic smoothing spline (make_smoothing_spline, SciPy >= 1.10) on x, y, z of the same
    kind of noisy helix, at one given lambda: the peer of the spline fit (which also searches
    its lambda, a dozen solves)."""
    import numpy as np
    from scipy.interpolate import make_smoothing_spline
    random = np.random.default_rng(1)
    s = 0.5 * np.arange(n)
    t = s / 8.94
    xyz = np.stack([8 * np.cos(t), 8 * np.sin(t), 4 * t], axis=1) + random.uniform(-0.085, 0.085, (n, 3))
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for c in range(3):
            make_smoothing_spline(s, xyz[:, c], lam=1.0)
        best = min(best, time.perf_counter() - start)
    return n / best


def run(build, name, *arguments):
    program = os.path.join(build, "bin", name)
    lines = subprocess.run([program, *map(str, arguments)], check=True, capture_output=True,
                           text=True).stdout.split("\n")
    return dict((k, float(v)) for k, v in (line.split() for line in lines if line.strip()))


def navigation(build):
    import numpy_navigation

    results = run(build, "BenchmarkNavigation")
    numpy_rate, numpy_velocity = numpy_navigation.steps_per_second()
    print("MRbotNavigationSimulator: 100 s at 1e-4 s steps, one core (best of 3); NumPy loop in the same run")
    for mode in ("open_loop", "seed_pid", "predictive"):
        rate = results[f"{mode}_steps_per_second"]
        print(f"  {mode:10s} {rate / 1e6:6.2f} M steps/s, real-time factor {results[mode + '_real_time_factor']:.0f}, "
              f"{int(results[mode + '_recorded_samples'])} samples kept, {rate / numpy_rate:.0f}x NumPy")
    seed, predictive = results["seed_pid_steps_per_second"], results["predictive_steps_per_second"]
    summarise("MRbot Navigation Simulator", "steps per second (Predictive, the default; one core)",
              f"{predictive / 1e6:.1f} M", "10 M", f"{predictive / seed:.2f}x SeedPID in the same run, "
              f"{predictive / numpy_rate:.0f}x a NumPy loop of the same model")
    print(f"  numpy      {numpy_rate / 1e6:6.3f} M steps/s (open loop, same model; its velocity after 2 s "
          f"{numpy_velocity[0]:.9f} m/s)")
    print(f"  C++ open-loop velocity after 100 s {results['open_loop_final_velocity']:.9f} m/s (terminal: both agree)")


def controllers(build):
    """The controller benchmark suite: the share of clean runs per controller and tracking period,
    the table of every geometry, and controllers.png."""
    csv_path = os.path.join(build, "controller-suite.csv")
    program = os.path.join(build, "bin", "BenchmarkControllers")
    output = subprocess.run([program, csv_path], check=True, capture_output=True, text=True).stdout
    results = dict((k, float(v)) for k, v in (line.split() for line in output.splitlines()
                                            if line.strip() and not line.startswith("#")))
    print("Controller benchmark suite (Testing/Support/ControllerSuite.h): clean = reached, no wall contact, "
          "no corridor violation")
    for line in output.splitlines():
        if line.startswith("# "):
            print("  " + line[2:])
    names = (("predictive", "Predictive"), ("seed_pid", "SeedPID"), ("feedforward", "Feedforward baseline"))
    periods = (50, 100, 200, 300)
    print(f"  {'controller':22s} {'all':>6s} " + " ".join(f"Tp {p / 1e3:.2f}" for p in periods) +
          "  steady curved Tp 0.2  RMS mm  time s  baseline-clean missed")
    for key, name in names:
        print(f"  {name:22s} {results[key + '_clean_share']:6.0%} " +
              " ".join(f"{results[f'{key}_clean_share_tp{p}']:7.0%}" for p in periods) +
              f"  {results[key + '_clean_share_steady_curved_tp200']:20.0%}  {results[key + '_rms_mm']:6.2f}"
              f"  {results[key + '_mean_time_s']:6.1f}  {int(results[key + '_baseline_clean_missed']):d}")
    summarise("Controller suite", "clean runs (Predictive, all 648 cases)", f"{results['predictive_clean_share']:.0%}",
              "baseline's and more", f"SeedPID {results['seed_pid_clean_share']:.0%}, feedforward "
              f"{results['feedforward_clean_share']:.0%}; baseline-clean cases missed "
              f"{int(results['predictive_baseline_clean_missed'])}")
    summarise("Controller suite", "clean, supine on the insert (216 cases)",
              f"{results['predictive_clean_share_supine_insert']:.0%}", "baseline's and more",
              f"SeedPID {results['seed_pid_clean_share_supine_insert']:.0%}, feedforward "
              f"{results['feedforward_clean_share_supine_insert']:.0%}; baseline-clean cases missed "
              f"{int(results['predictive_baseline_clean_missed_supine_insert'])}")
    summarise("Controller suite", "clean, steady flow, curved, Tp 0.2 s",
              f"{results['predictive_clean_share_steady_curved_tp200']:.0%}", "90 %",
              f"SeedPID {results['seed_pid_clean_share_steady_curved_tp200']:.0%}, feedforward "
              f"{results['feedforward_clean_share_steady_curved_tp200']:.0%}")
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot
    figure, axes = pyplot.subplots(figsize=(7, 4))
    for (key, name), colour in zip(names, ("tab:green", "tab:red", "tab:gray")):
        axes.plot([p / 1e3 for p in periods], [100 * results[f"{key}_clean_share_tp{p}"] for p in periods], "o-",
                  color=colour, label=name)
    axes.set_xlabel("tracking period Tp (s)")
    axes.set_ylabel("clean runs (%)")
    axes.set_ylim(0, 100)
    axes.set_title("Controller suite: 6 geometries x 3 seeds x 3 flows x 3 noise levels per Tp")
    axes.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(build, "controllers.png"), dpi=90)
    print(f"  every run: {csv_path}; figure: {os.path.join(build, 'controllers.png')}")


def dbdt(build):
    results = run(build, "BenchmarkDbDt")
    n = int(results["dbdt_samples"])
    print(f"DbDtCalculator: {n} samples (best of 3): core {results['dbdt_core_seconds']:.3f} s "
          f"({n / results['dbdt_core_seconds'] / 1e6:.0f} M samples/s), filter with its output table "
          f"{results['dbdt_filter_seconds']:.3f} s")
    summarise("DbDt Calculator", "10^7 samples, filter with its table", f"{results['dbdt_filter_seconds']:.2f} s",
              "-", f"core alone {results['dbdt_core_seconds']:.2f} s")


def imaging(build):
    print("Imaging: Vessel Segmentation + Centerline Extraction (synthetic tree, 0.4 mm voxels); "
          "aim for 512 x 512 x 200: under 60 s and 3 GB")
    print(f"  {'volume':14s} {'threads':>7s} {'segment s':>9s} {'centerline s':>12s} {'total s':>8s} "
          f"{'peak MB':>8s} {'MB/Mvoxel':>9s}")
    totals = {}
    for size, threads in (((256, 256, 256), 1), ((256, 256, 256), 2), ((512, 512, 200), 2)):
        r = run(build, "BenchmarkImaging", *size, threads)
        total = r["segmentation_seconds"] + r["centerline_seconds"]
        totals[(size, threads)] = total
        peak = r["peak_megabytes"]
        print(f"  {'x'.join(map(str, size)):14s} {threads:7d} {r['segmentation_seconds']:9.1f} "
              f"{r['centerline_seconds']:12.1f} {total:8.1f} {r['peak_megabytes']:8.0f} "
              f"{r['peak_megabytes'] / (r['voxels'] / 1e6):9.1f}")
    one, two = totals[((256, 256, 256), 1)], totals[((256, 256, 256), 2)]
    print(f"  two threads on 256^3: {one / two:.2f}x one thread (parallel efficiency {one / two / 2:.0%})")
    summarise("Segmentation + centerline", "512 x 512 x 200, two threads", f"{totals[((512, 512, 200), 2)]:.0f} s, "
              f"{peak / 1024:.2f} GB", "60 s, 3 GB", f"256^3: two threads {one / two:.2f}x one")
    # A large vessel at the aorta case's size: the automatic scales and every outlet from the inlet,
    # against six scales set by hand (1 mm to the trunk's 15 mm) in the same run.
    r = run(build, "BenchmarkImaging", 222, 338, 380, 2, 0.5, 3.75)
    total = r["segmentation_seconds"] + r["centerline_seconds"]
    print(f"  222x338x380, 0.5 mm, radii 5.6-15 mm: automatic scales {r['automatic_sigma_minimum']:.2f}-"
          f"{r['automatic_sigma_maximum']:.2f} mm in {r['automatic_sigma_steps']:.0f} steps, segmentation "
          f"{r['segmentation_seconds']:.1f} s, every outlet {r['centerline_seconds']:.1f} s "
          f"({r['centerline_lines']:.0f} lines), peak {r['peak_megabytes']:.0f} MB; six scales by hand "
          f"{r['fixed_scales_segmentation_seconds']:.1f} s")
    summarise("Aorta-size image, automatic scales + every outlet", "222 x 338 x 380, two threads",
              f"{total:.0f} s, {r['segmentation_peak_megabytes'] / 1024:.2f} GB", "60 s, 2 GB",
              f"six scales by hand {r['fixed_scales_segmentation_seconds'] / r['segmentation_seconds']:.2f}x "
              "the automatic segmentation's time")
    r = run(build, "BenchmarkVesselness", 160, 160, 100)
    print(f"  vesselness of 160 x 160 x 100, three scales: ITK's filter {r['itk_seconds']:.2f} s, MRNav's "
          f"{r['mrnav_seconds']:.2f} s ({r['speedup']:.2f}x), largest difference {r['relative_difference']:.1e} "
          "of ITK's maximum")
    summarise("Vesselness", "160 x 160 x 100, three scales", f"{r['mrnav_seconds']:.2f} s", "-",
              f"ITK's filter {r['speedup']:.2f}x slower, same values to {r['relative_difference']:.0e}")


def spread_segmentation(build):
    """The Vessel Segmentation spread over 1 and 2 pvbatch processes, one ITK thread each, on a
    256 x 256 x 160 Synthetic Angiogram (Testing/MPI/segment_spread.py): seconds, and the peak
    memory of the largest process (read by a helper that waits for mpiexec), whole and above what
    process 0 held before the segmentation (ParaView, Python and the angiogram); then the same in
    a plain MPI program (BenchmarkSpreadSegmentation), without ParaView's cost per process."""
    script = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "MPI", "segment_spread.py")
    environment = dict(mpi_environment(build), ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS="1")
    helper = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True, capture_output=True); "
              "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    runs = {}
    for processes in (1, 2):
        out = os.path.join(build, f"segment_spread_{processes}.json")
        peak = subprocess.run([sys.executable, "-c", helper, shutil.which("mpiexec"), "-n", str(processes),
                               shutil.which("pvbatch"), "--force-offscreen-rendering", script, out, "256x256x160"],
                              check=True, capture_output=True, text=True, env=environment).stdout
        with open(out) as f:
            runs[processes] = dict(json.load(f), peak=int(peak) / 1024)
    one, two = runs[1], runs[2]
    speedup = one["seconds"] / two["seconds"]
    whole = two["peak"] / one["peak"]
    own = (two["peak"] - two["megabytes_before"]) / (one["peak"] - one["megabytes_before"])
    print("Vessel Segmentation spread over MPI processes, one thread each, 256 x 256 x 160 synthetic angiogram")
    print(f"  {'processes':>9s} {'seconds':>8s} {'peak MB':>8s} {'before MB':>9s}")
    for n, r in runs.items():
        print(f"  {n:9d} {r['seconds']:8.2f} {r['peak']:8.0f} {r['megabytes_before']:9.0f}")
    print(f"  2 processes: {speedup:.2f}x faster; peak memory per process {whole:.2f}x one process's "
          f"({own:.2f}x of what the segmentation itself adds)")
    summarise("Spread segmentation", "2 pvbatch processes, 256 x 256 x 160", f"{speedup:.2f}x faster", "1.6x",
              f"memory per process {whole:.2f}x (aim 0.65x), the segmentation's own {own:.2f}x")
    # The same without ParaView's cost per process: the filter in a plain MPI program.
    plain = {}
    for processes in (1, 2):
        output = subprocess.run([shutil.which("mpiexec"), "-n", str(processes),
                                 os.path.join(build, "bin", "BenchmarkSpreadSegmentation"), "256", "256", "160"],
                                check=True, capture_output=True, text=True, env=environment).stdout
        plain[processes] = dict((k, float(v)) for k, v in (line.split() for line in output.splitlines()
                                                            if len(line.split()) == 2))
    for n, r in plain.items():
        print(f"  plain MPI program, {n} process(es): {r['seconds']:.2f} s, peak {r['peak_megabytes']:.0f} MB "
              f"({r['before_megabytes']:.0f} MB before the segmentation)")
    ratio = plain[2]["peak_megabytes"] / plain[1]["peak_megabytes"]
    plain_speedup = plain[1]["seconds"] / plain[2]["seconds"]
    print(f"  plain MPI program: 2 processes {plain_speedup:.2f}x faster, peak memory per process {ratio:.2f}x")
    summarise("Spread segmentation", "2 processes of a plain MPI program", f"{plain_speedup:.2f}x faster", "1.6x",
              f"memory per process {ratio:.2f}x (aim 0.65x)")


def mpi_environment(build):
    """What pvbatch under a child mpiexec needs: the checkout's mrnav, the built plugin, root allowed."""
    source = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return dict({k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))},
                OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                PYTHONPATH=os.path.join(source, "pvpython"),
                MRNAV_PLUGIN=glob.glob(os.path.join(build, "lib", "**", "plugins", "MRNav", "MRNav.so"),
                                       recursive=True)[0])


def ensemble(build):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ensemble_benchmark.py")
    environment = mpi_environment(build)
    rates = {}
    for processes in (1, 2):
        output = subprocess.run([shutil.which("mpiexec"), "-n", str(processes), shutil.which("pvbatch"), script],
                                check=True, capture_output=True, text=True, env=environment).stdout
        r = dict((k, float(v)) for k, v in (line.split() for line in output.splitlines()
                                            if len(line.split()) == 2 and line.split()[0] in ("runs", "seconds")))
        rates[processes] = r["runs"] / r["seconds"]
    efficiency = rates[2] / rates[1] / 2
    print(f"Ensemble Study: 48 navigations with dB/dt (best of 2): {rates[1]:.1f} runs/s on 1 process, "
          f"{rates[2]:.1f} on 2, parallel efficiency {efficiency:.0%}")
    summarise("Ensemble Study", "runs per second, 2 MPI processes", f"{rates[2]:.1f}", "-",
              f"1 process {rates[1]:.1f}: efficiency {efficiency:.0%}")


def predictor(build):
    """The Navigation Predictor against the simulation it stands in for, in the same run."""
    model = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "NavigationPredictor")
    results = run(build, "BenchmarkPredictor", model)
    simulated = results["simulation_paths_per_second"]
    print("NavigationPredictor: paths per second, one core (the suite's 24 paths, 0.6 ml/s steady)")
    for name in ("model", "model_with_contributions", "features_and_model", "simulation"):
        rate = results[name + "_paths_per_second"]
        print(f"  {name:26s} {rate:10.0f} paths/s, {rate / simulated:7.0f}x the simulation")
    summarise("Navigation Predictor", "paths per second (the model, a batch of 10^4)",
              f"{results['model_paths_per_second']:.2g}", "1e5",
              f"{results['model_paths_per_second'] / simulated:.0f}x the simulation ({simulated:.0f}/s); with the "
              f"features {results['features_and_model_paths_per_second']:.0f}/s, with the contributions "
              f"{results['model_with_contributions_paths_per_second']:.0f}/s")


def print_summary():
    print("\nSummary: every figure against its aim")
    widths = [max(len(str(row[i])) for row in SUMMARY + [("benchmark", "figure", "value", "aim", "compared with")])
              for i in range(5)]
    for row in [("benchmark", "figure", "value", "aim", "compared with")] + SUMMARY:
        print("  " + "  ".join(str(v).ljust(w) for v, w in zip(row, widths)))


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    results = run(build, "BenchmarkCenterlinePCHIP")
    samples = int(results.pop("samples"))
    baseline = scipy_points_per_second(samples)
    print(f"CenterlinePCHIP: 400 points -> {samples} points (million points per second, best of 7)")
    print(f"  {'case':28s} {'Mpts/s':>8s} {'vs SciPy':>9s}")
    print(f"  {'scipy_pchip_positions':28s} {baseline / 1e6:8.1f} {1.0:9.2f}")
    for name, rate in results.items():
        print(f"  {name:28s} {rate / 1e6:8.1f} {rate / baseline:9.2f}")
    full, floor = results["filter_all_arrays"], results["fresh_output_memory"]
    spline, peer = results.pop("spline_fit_points"), scipy_smoothing_spline_points_per_second()
    print(f"  smoothing spline fit of 10^6 noisy points: {spline / 1e6:.2f} Mpts/s; SciPy's make_smoothing_spline "
          f"(x, y, z at one fixed lambda) {peer / 1e6:.2f} Mpts/s")
    summarise("Centerline PCHIP", "spline fit, 10^6 noisy points", f"{spline / 1e6:.2f} Mpts/s", "1 Mpts/s",
              f"SciPy make_smoothing_spline, one lambda: {spline / peer:.1f}x")
    summarise("Centerline PCHIP", "filter, all arrays, 10^6 points", f"{full / 1e6:.0f} Mpts/s", "20 Mpts/s",
              f"core positions {results['core_positions'] / baseline:.1f}x SciPy; "
              f"memory floor {floor / 1e6:.0f} Mpts/s")
    navigation(build)
    controllers(build)
    predictor(build)
    dbdt(build)
    imaging(build)
    spread_segmentation(build)
    ensemble(build)
    print_summary()


if __name__ == "__main__":
    main()
