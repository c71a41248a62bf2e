# SPDX-License-Identifier: BSD-3-Clause
"""Writes MRNav's bundled synthetic data into Data/ (run with pvpython): phantom-centerline.vtp,
phantom-mra.mha (an angiogram of that tree) and seed-path.vtp.

A vessel tree in mm, as VMTK writes centerlines: two polylines from one inlet that share their
trunk and split at a bifurcation, unevenly spaced (0.15 to 1.5 mm, as centerlines extracted
from images are), with the point array MaximumInscribedSphereRadius tapering from 3 mm to
1.2-1.5 mm and a 40% stenosis on the first branch. The trunk bends in 3-D; each branch leaves
along the trunk's tangent, turns smoothly and rises out of plane (curvature up to about 0.1 1/mm).
"""
import os
import zlib

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def uneven_abscissa(length, rng):
    steps = rng.uniform(0.15, 1.5, int(length / 0.15) + 10)
    s = np.r_[0.0, np.cumsum(steps)]
    return np.r_[s[s < length], length]


def trunk(s):
    return np.c_[8 * np.sin(s / 25.0), s, 6 * (1 - np.cos(s / 30.0))]


def branch(s, start, tangent, turn, curl, lift):
    # Leaves the bifurcation along the trunk's tangent, turns smoothly by `turn` radians in the
    # plane of the trunk's bend, and rises out of it by lift * (1 - cos(s / curl)) mm.
    fine = np.linspace(0.0, s[-1], 20 * len(s))
    heading = turn * (1.0 - np.exp(-fine / 12.0))
    d = tangent / np.linalg.norm(tangent)
    side = np.cross(d, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    directions = np.outer(np.cos(heading), d) + np.outer(np.sin(heading), side)
    path = start + np.vstack([np.zeros(3), np.cumsum(0.5 * (directions[1:] + directions[:-1])
                                                      * np.diff(fine)[:, None], axis=0)])
    path[:, 2] += lift * (1.0 - np.cos(fine / curl))
    return np.c_[[np.interp(s, fine, path[:, c]) for c in range(3)]].T


def main():
    rng = np.random.default_rng(2026)
    trunk_s = uneven_abscissa(70.0, rng)
    trunk_points = trunk(trunk_s)
    fork = trunk(np.array([70.0]))[0]
    tangent = trunk(np.array([70.5]))[0] - fork
    lines, radii = [], []
    for k, (turn, curl, lift, end_radius) in enumerate([(0.6, 9.0, 4.0, 1.5), (-0.7, 14.0, -5.0, 1.2)]):
        s = uneven_abscissa(55.0, rng)[1:]
        points = np.vstack([trunk_points, branch(s, fork, tangent, turn, curl, lift)])
        total = np.r_[trunk_s, 70.0 + s]
        radius = 3.0 - (3.0 - end_radius) * np.clip((total - 40.0) / 85.0, 0, 1)
        if k == 0:
            radius *= 1 - 0.4 * np.exp(-((total - 95.0) / 3.0) ** 2)
        lines.append(points)
        radii.append(radius)
    return lines, radii


def mra_phantom(path, lines, radii, spacing=0.5, margin=6.0):
    """A time-of-flight-like angiogram of the tree: the lumen (every point closer to the
    centerline than its local radius) bright, with a one-voxel partial-volume ramp at the wall, a
    Gaussian point spread of half a voxel and Rician noise (magnitude of complex Gaussian noise,
    SNR 20 in the lumen), as 16-bit MetaImage (zlib) on a 0.5 mm grid covering the tree."""
    dense, dense_radius = [], []
    for points, radius in zip(lines, radii):
        s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))]
        fine = np.arange(0.0, s[-1], 0.05)
        dense.append(np.c_[[np.interp(fine, s, points[:, c]) for c in range(3)]].T)
        dense_radius.append(np.interp(fine, s, radius))
    dense, dense_radius = np.vstack(dense), np.concatenate(dense_radius)
    low = np.floor((dense.min(axis=0) - margin) / spacing) * spacing
    shape = np.ceil((dense.max(axis=0) + margin - low) / spacing).astype(int) + 1  # x, y, z
    grid = np.stack(np.meshgrid(*[low[c] + spacing * np.arange(shape[c]) for c in range(3)], indexing="ij"), -1)
    distance, nearest = cKDTree(dense).query(grid.reshape(-1, 3))
    lumen = np.clip(0.5 + (dense_radius[nearest] - distance) / spacing, 0.0, 1.0).reshape(shape)
    rng = np.random.default_rng(7)
    signal = 100.0 + 900.0 * ndimage.gaussian_filter(lumen, 0.5)
    noise = 50.0
    magnitude = np.hypot(signal + rng.normal(0.0, noise, shape), rng.normal(0.0, noise, shape))
    voxels = np.clip(np.rint(magnitude), 0, 32767).astype("<i2").transpose(2, 1, 0)  # x fastest
    payload = zlib.compress(voxels.tobytes(), 9)
    header = "\n".join([
        "ObjectType = Image", "NDims = 3", "BinaryData = True", "BinaryDataByteOrderMSB = False",
        "CompressedData = True", f"CompressedDataSize = {len(payload)}",
        "TransformMatrix = 1 0 0 0 1 0 0 0 1", "Offset = " + " ".join(f"{v:g}" for v in low),
        "CenterOfRotation = 0 0 0", "AnatomicalOrientation = LPS",
        f"ElementSpacing = {spacing:g} {spacing:g} {spacing:g}",
        "DimSize = " + " ".join(str(n) for n in shape), "ElementType = MET_SHORT", "ElementDataFile = LOCAL", ""])
    with open(path, "wb") as f:
        f.write(header.encode("ascii") + payload)
    print(f"wrote {path}: {shape[0]} x {shape[1]} x {shape[2]} voxels, {len(payload) / 1e6:.1f} MB")


def seed_path(path):
    """The seed scenario's vessel: a rigid cylindrical tube (as the seed models vessels) of
    lumen radius 2.5 mm along a 3-D curve of about 130 mm, sampled every 0.5 mm."""
    s = np.arange(0.0, 120.0 + 1e-9, 0.5)
    points = np.c_[s, 6.0 * (1 - np.cos(s / 20.0)), 10.0 * np.sin(s / 15.0)]
    write_polyline(path, [points], [np.full(len(s), 2.5)])


def write_polyline(path, lines, radii):
    data = vtkPolyData()
    coordinates = vtkPoints()
    coordinates.SetDataTypeToDouble()
    cells = vtkCellArray()
    for points in lines:
        cells.InsertNextCell(len(points))
        for p in points:
            cells.InsertCellPoint(coordinates.InsertNextPoint(*p))
    data.SetPoints(coordinates)
    data.SetLines(cells)
    radius = numpy_to_vtk(np.concatenate(radii), deep=True)
    radius.SetName("MaximumInscribedSphereRadius")
    data.GetPointData().AddArray(radius)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.SetDataModeToAscii()
    writer.Write()
    print(f"wrote {path}: {len(lines)} line(s), {data.GetNumberOfPoints()} points")


if __name__ == "__main__":
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
    tree, tree_radii = main()
    write_polyline(os.path.join(data, "phantom-centerline.vtp"), tree, tree_radii)
    mra_phantom(os.path.join(data, "phantom-mra.mha"), tree, tree_radii)
    seed_path(os.path.join(data, "seed-path.vtp"))
