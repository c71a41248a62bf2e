# SPDX-License-Identifier: BSD-3-Clause
"""mpiexec -n 2 pvbatch: the image filters on a distributed image. The Medical Image Reader gives
each process its slab of the bundled phantom angiogram; the Vessel Segmentation, spread over the
processes, outputs each process's piece of the label, which together equal the one-process label
voxel for voxel, and their surfaces have the one-process surface's triangle count; the
Centerline Extraction gathers the label's bounding box on process 0 and gives the one-process
lines (Temporary/phantom-serial.npz, written by Python.ImageToCorridorPhantom)."""

import numpy as np

import mrnav
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402

mt.require_ranks(simple, 2)
serial = np.load(mt.shared_file("phantom-serial.npz"))
tree = mt.read_vtp(mrnav.sample_path("phantom-centerline.vtp"))
points, lines = mt.points(tree), mt.line_ids(tree)

reader = simple.MedicalImageReader(FileName=mrnav.sample_path("phantom-mra.mha"))
segmentation = simple.VesselSegmentation(Input=reader)
extraction = simple.CenterlineExtraction(Input=segmentation, UseSourcePoint=1, SourcePoint=list(points[lines[0][0]]),
                                         TargetPoints=[c for line in lines for c in points[line[-1]]])
reader.UpdatePipeline()
whole = reader.GetDataInformation().GetExtent()
dims = [whole[2 * c + 1] - whole[2 * c] + 1 for c in range(3)]
label = np.full(dims[::-1], 255, dtype=np.uint8)  # z, y, x; 255: not written by any piece
extents = []
for rank in range(2):
    piece = simple.servermanager.Fetch(segmentation, rank)
    e = piece.GetExtent()
    extents.append(e)
    values = mt.point_array(piece, "Label").reshape(e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    label[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1] = values
print(f"pieces {extents} of the whole extent {whole}", flush=True)
mt.check(all(e[1] >= e[0] for e in extents) and extents[0] != extents[1] and
         all(e != tuple(whole) for e in extents), "each process holds its own piece, not the whole image")
mt.check(not (label == 255).any(), "the pieces cover the image")
mt.check(np.array_equal(label.ravel(), serial["label"]), "the two-process label equals one process's, voxel for voxel")
cells = simple.servermanager.Fetch(segmentation, idx=1).GetNumberOfCells()
mt.check(cells == int(serial["surface_cells"]), f"the pieces' surfaces have the one-process surface's {cells} triangles")
centerline = mt.points(simple.servermanager.Fetch(extraction))
mt.check(centerline.shape == serial["centerline"].shape and np.array_equal(centerline, serial["centerline"]),
         "the centerline equals one process's")
mt.finish()
