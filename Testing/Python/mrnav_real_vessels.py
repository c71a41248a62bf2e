"""The real vessels the Navigation Predictor learns from and is validated on: the centerline of a
real TOF-MRA vessel label (Lausanne cohort, sub-000) and that of VMTK's aorta.mha, both through
MRNav's own pipeline (Vessel Segmentation, which takes the label as it is, Centerline
Extraction, CenterlinePCHIP every 0.1 mm), cut along their length into blocks of BLOCK_MM. The even blocks (the first, the
third, ...) are the training family "real"; the odd blocks are held out for validation, so that
no point of a validation window was ever trained on.

    pvpython mrnav_real_vessels.py [--held-out] LINES.csv

writes the training blocks (or the held-out ones) as MRNavTrainingSet's --lines file.
"""
import sys

import mrnav
import mrnav_testing as mt

BLOCK_MM = 30.0
STEP_MM = 0.1


def _centerlines():
    """Each real vessel's name and its resampled centerline (a vtkPolyData with its radius and
    curvature arrays)."""
    mrnav.load_plugin()
    from paraview import simple
    label = simple.MedicalImageReader(FileName=mt.require_data("lausanne-tof-mra", "sub-000_segmentation.nii.gz"))
    image = simple.MedicalImageReader(FileName=mt.require_data("vmtk-aorta", "aorta.mha"))
    found = []
    # The study's chain for both: the Vessel Segmentation takes the label as it is, with its wall.
    for name, source in (("TOF-MRA", simple.VesselSegmentation(Input=label)),
                         ("aorta", simple.VesselSegmentation(Input=image))):
        path = simple.CenterlinePCHIPResample(Input=simple.CenterlineExtraction(Input=source), StepLength=STEP_MM)
        found.append((name, simple.servermanager.Fetch(path)))
    return found


def blocks(held_out):
    """The held-out (odd) or training (even) blocks of every real vessel: (vessel, points,
    radius, curvature), in mm and 1/mm."""
    steps = int(round(BLOCK_MM / STEP_MM))
    found = []
    for name, path in _centerlines():
        points, radius = mt.points(path), mt.point_array(path, "MaximumInscribedSphereRadius")
        curvature = mt.point_array(path, "Curvature")
        for ids in mt.line_ids(path):
            for number, start in enumerate(range(0, len(ids) - steps + 1, steps)):
                if number % 2 == int(held_out):
                    block = ids[start:start + steps]
                    found.append((name, points[block], radius[block], curvature[block]))
    return found


def write_lines(path, held_out):
    """The training (or held-out) blocks as MRNavTrainingSet's --lines file."""
    chosen = blocks(held_out)
    with open(path, "w") as f:
        f.write("line,x,y,z,radius,curvature\n")
        for line, (_, points, radius, curvature) in enumerate(chosen):
            for p, r, k in zip(points, radius, curvature):
                f.write(f"{line},{p[0]!r},{p[1]!r},{p[2]!r},{r!r},{k!r}\n")
    names = [name for name, *_ in chosen]
    print(f"{len(chosen)} {'held-out' if held_out else 'training'} blocks of {BLOCK_MM:g} mm written to {path}: "
          + ", ".join(f"{names.count(n)} of the {n}" for n in sorted(set(names))))


if __name__ == "__main__":
    arguments = sys.argv[1:]
    held_out = "--held-out" in arguments
    if held_out:
        arguments.remove("--held-out")
    if len(arguments) != 1:
        sys.exit(__doc__)
    write_lines(arguments[0], held_out)
