# SPDX-License-Identifier: BSD-3-Clause
"""The study's confirmation of what a line would take, at the probability level, against the
levitation closed form: a straight tube 2 mm in radius across gravity, in blood all but still
(the study's Steady flow at a thousandth of its mean), where the sphere is held when the per-axis
gradient G reaches (rho_s - rho) g / (M m) for its draw's magnetisation scale m (within +-5 %).
40 draws of 40 clean (the level 0.9's lower bound) then need G at least G_lev / min(m), so the
bisection from the map's estimate (G_lev itself) must land within its 2 % above that, give or take
the simulator's 1 % at the threshold (Requirements.TheLevitationClosedForm...). The flow-cut
confirmation on the clinical scanner, whose 40 mT/m hold every draw, finds the full flow enough at
once; each setting tried is an ensemble judged by its own interval. Over a small family: six
ensemble seeds, spheres of 0.2-0.5 mm, gravity along either axis across the path; and from an
estimate four times too high, the search down by halves lands on the same closed form."""
import os
import tempfile

import mrnav
import mrnav_testing as mt
from mrnav import options as study_options
from mrnav import pipeline, stages
from mrnav.verdict import wilson
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

mrnav.load_plugin()
from paraview import simple  # noqa: E402

LEVITATION = (8120.0 - 1025.0) * 9.81 / 1.9496e6 * 1e3  # mT/m: permendur in blood (SpherePhysics.h)

work = tempfile.mkdtemp()
line = os.path.join(work, "straight.vtp")
data, points, cells, radius = vtkPolyData(), vtkPoints(), vtkCellArray(), vtkDoubleArray()
radius.SetName("Radius")
cells.InsertNextCell(41)
for i in range(41):
    cells.InsertCellPoint(points.InsertNextPoint(float(i), 0.0, 0.0))
    radius.InsertNextValue(2.0)
data.SetPoints(points)
data.SetLines(cells)
data.GetPointData().AddArray(radius)
writer = vtkXMLPolyDataWriter()
writer.SetFileName(line)
writer.SetInputData(data)
writer.Write()

# A family: other draws (ensemble seeds), spheres of 0.2-0.5 mm (the drag changes, the levitation
# gradient does not) and gravity across the path along either axis.
CASES = [(1, 0.3, "0,-9.81,0"), (2, 0.4, "0,0,-9.81"), (3, 0.5, "0,-9.81,0"), (4, 0.35, "0,0,9.81"),
         (5, 0.2, "0,-9.81,0"), (6, 0.25, "0,0,-9.81")]
print("| ensemble seed | sphere (mm) | gravity | weakest draw | closed form (mT/m) | confirmed (mT/m) | ratio |")
print("|---|---|---|---|---|---|---|")
for seed, sphere, gravity in CASES:
    case = f"seed {seed}, sphere {sphere} mm, gravity {gravity}"
    options = study_options.parse_arguments(["--centerline", line, "--flows", "Steady", "--tracking-periods", "0.1",
                                             "--flow-scale", "0.001", f"--gravity={gravity}",
                                             f"--sphere-radius={sphere}", f"--ensemble-seed={seed}"])
    study_options.check_inputs(options)
    options.voxel_mm = 0.0
    path = pipeline.resample(pipeline.read_centerline(line), options.config)
    mrnav.update_or_raise(path, "the straight tube")
    estimate = stages.navigability(path, 0, options, "Clinical", ("Steady", 0.1), 2.0)[0]["RequiredMaxGradient"]
    mt.check(abs(estimate / LEVITATION - 1.0) < 0.01, f"{case}: the map's estimate is the levitation gradient "
             f"({estimate:.2f} against {LEVITATION:.2f} mT/m)")

    # The draws' magnetisation scales: the same ensemble's first runs (common random numbers).
    proxy = pipeline.uncertainty_ensemble(path, 0, "Custom", options.config, ["Steady"], [0.1], options.uncertainty,
                                          0.0, max_gradient=LEVITATION)
    scales = vtk_to_numpy(simple.servermanager.Fetch(proxy).GetColumnByName("MagnetizationScale"))
    simple.Delete(proxy)
    mt.check(len(scales) == options.runs and 0.95 <= scales.min() < 1.0, f"{case}: {options.runs} draws within +-5 % "
             f"({scales.min():.4f}-{scales.max():.4f})")
    needed = LEVITATION / scales.min()

    scenario = stages.hardest_scenario(options)
    mt.check(scenario == ("Steady", 0.1), f"the hardest scenario of one flow and one Tp is that one ({scenario})")
    found = stages.confirm_requirement(path, 0, options, estimate, 443.0, scenario)
    runs, answer = found["runs"], found["required_max_gradient_mT_per_m"]
    print(f"| {seed} | {sphere} | {gravity} | {scales.min():.4f} | {needed:.2f} | {answer or 0:.2f} | "
          f"{(answer or 0) / needed:.4f} |")
    mt.check(answer is not None and 0.99 * needed <= answer <= 1.02 * 1.01 * needed,
             f"{case}: the confirmed requirement is the closed form's G_lev / min(m) within the bisection's 2 % "
             f"({answer} against {needed:.2f} mT/m)")
    mt.check(runs[0]["max_gradient_mT_per_m"] == estimate and not runs[0]["meets_level"] and runs[1]["meets_level"],
             f"{case}: tried at the map's estimate first (too weak for the weaker draws), then at the ceiling")
    mt.check(all((r["clean_interval"][0] >= options.probability_level) == r["meets_level"] and
                 r["runs"] == options.runs and abs(r["clean_interval"][0] - wilson(r["clean"], r["runs"])[0]) < 1e-9
                 for r in runs), f"{case}: each limit is an ensemble of the study's runs, judged by its Wilson interval")
    held = [r["clean"] for r in runs if r["max_gradient_mT_per_m"] < 0.99 * needed]
    mt.check(held and all(c < options.runs for c in held), f"{case}: below the closed form some draw falls ({held})")
    # From above: an estimate four times the levitation gradient (a map more cautious than the
    # simulator) is halved until a limit fails, then bisected to the same closed form.
    above = stages.confirm_requirement(path, 0, options, 4 * LEVITATION, 443.0, scenario)
    down = above["required_max_gradient_mT_per_m"]
    print(f"  from {4 * LEVITATION:.1f} mT/m down: {down} mT/m after {len(above['runs'])} limits")
    mt.check(down is not None and 0.99 * needed <= down <= 1.02 * 1.01 * needed and
             above["runs"][0]["meets_level"] and not above["runs"][2]["meets_level"],
             f"{case}: from above, halved to a failing limit and bisected to G_lev / min(m) within 2 % "
             f"({down} against {needed:.2f} mT/m, {[(r['max_gradient_mT_per_m'], r['clean']) for r in above['runs']]})")

    cut = stages.confirm_flow_fraction(path, 0, options, "Clinical", scenario)
    mt.check(cut["required_flow_fraction"] == 1.0 and len(cut["runs"]) == 1 and
             cut["runs"][0]["clean"] == options.runs,
             f"{case}: at 40 mT/m, above every draw's levitation, no cut of the flow is needed ({cut})")
mt.finish()
