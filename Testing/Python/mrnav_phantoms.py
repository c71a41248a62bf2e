# SPDX-License-Identifier: BSD-3-Clause
"""Seeded angiograms of known geometry for validating the image-to-path chain on images the
filters were never tuned on: a helix (constant curvature and torsion) and a planar bend (an arc
between two straight runs), any lumen radius, in an oblique grid of anisotropic voxels, with a
one-voxel partial-volume wall, a half-voxel blur and Rician noise on a dark background, written as
NRRD (its `space directions` carry the rotation and the spacing unambiguously).

    case = make_case("helix", voxel=(0.5, 0.5, 0.6), noise=50, seed=3)
    case.write(path)            # the image
    case.start, case.target     # points on the axis 10 mm in from each end (mm, LPS)
    case.distance_to_axis(p)    # mm, for points p (n x 3)
    case.curvature_at(p), case.torsion_at(p), case.abscissa_at(p)
"""
import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

BACKGROUND, LUMEN = 100.0, 1000.0


def _rotation(degrees):
    """Rotation by the given angles (degrees) about x, then y, then z."""
    ax, ay, az = np.radians(degrees)
    rx = np.array([[1, 0, 0], [0, np.cos(ax), -np.sin(ax)], [0, np.sin(ax), np.cos(ax)]])
    ry = np.array([[np.cos(ay), 0, np.sin(ay)], [0, 1, 0], [-np.sin(ay), 0, np.cos(ay)]])
    rz = np.array([[np.cos(az), -np.sin(az), 0], [np.sin(az), np.cos(az), 0], [0, 0, 1]])
    return rz @ ry @ rx


class Case:
    def __init__(self, kind, axis, curvature, torsion, radius, voxel, rotation, noise, seed):
        self.kind, self.radius, self.voxel, self.noise = kind, radius, np.asarray(voxel, float), noise
        self.axis = axis  # dense samples of the true axis, 0.01 mm apart
        self.curvature, self.torsion = curvature, torsion  # per axis sample
        steps = np.linalg.norm(np.diff(axis, axis=0), axis=1)
        self.abscissa = np.concatenate([[0.0], np.cumsum(steps)])
        self.length = self.abscissa[-1]
        self.tree = cKDTree(axis)
        self.start = axis[np.searchsorted(self.abscissa, 10.0)]
        self.target = axis[np.searchsorted(self.abscissa, self.length - 10.0)]
        self.direction = _rotation(rotation)
        self.seed = seed

    def _nearest(self, points):
        return self.tree.query(np.asarray(points, float))

    def distance_to_axis(self, points):
        return self._nearest(points)[0]

    def abscissa_at(self, points):
        return self.abscissa[self._nearest(points)[1]]

    def curvature_at(self, points):
        return self.curvature[self._nearest(points)[1]]

    def torsion_at(self, points):
        return self.torsion[self._nearest(points)[1]]

    def image(self):
        """(intensities z-y-x, origin, spacing, direction) of the angiogram."""
        margin = self.radius + 4.0
        local = self.axis @ self.direction  # the axis in the grid's own frame
        low, high = local.min(axis=0) - margin, local.max(axis=0) + margin
        sizes = np.ceil((high - low) / self.voxel).astype(int) + 1
        origin = self.direction @ low
        k, j, i = np.meshgrid(*(np.arange(n) for n in sizes[::-1]), indexing="ij")
        grid = np.stack([i, j, k], axis=-1).reshape(-1, 3) * self.voxel
        world = origin + grid @ self.direction.T
        distance = self.tree.query(world, distance_upper_bound=margin + 1.0)[0].reshape(k.shape)
        step = np.cbrt(np.prod(self.voxel))
        lumen = np.clip(0.5 - (distance - self.radius) / step, 0.0, 1.0)  # partial volume at the wall
        lumen = ndimage.gaussian_filter(lumen, sigma=0.5)  # half a voxel of blur, each axis
        signal = BACKGROUND + (LUMEN - BACKGROUND) * lumen
        random = np.random.default_rng(self.seed)
        if self.noise > 0:  # Rician: the magnitude of a complex signal with Gaussian noise
            signal = np.hypot(signal + random.normal(0, self.noise, signal.shape),
                              random.normal(0, self.noise, signal.shape))
        return signal.astype(np.float32), origin, self.voxel, self.direction

    def write(self, path):
        write_nrrd(path, *self.image())


def write_nrrd(path, values, origin, spacing, direction):
    """An image (values z-y-x, float32 or uint8) as NRRD: its `space directions` carry the rotation
    and the spacing unambiguously."""
    columns = [direction[:, c] * spacing[c] for c in range(3)]
    kind = "float" if values.dtype == np.float32 else "uchar"
    header = ["NRRD0004", f"type: {kind}", "dimension: 3", "space: left-posterior-superior",
              f"sizes: {values.shape[2]} {values.shape[1]} {values.shape[0]}",
              "space directions: " + " ".join("(" + ",".join(f"{v:.12g}" for v in col) + ")" for col in columns),
              "kinds: domain domain domain", "endian: little", "encoding: raw",
              "space origin: (" + ",".join(f"{v:.12g}" for v in origin) + ")"]
    with open(path, "wb") as stream:
        stream.write(("\n".join(header) + "\n\n").encode())
        stream.write(values.astype("<f4" if kind == "float" else "u1").tobytes())


def make_case(kind, voxel=(0.5, 0.5, 0.5), noise=50.0, radius=2.0, rotation=(20.0, 30.0, 10.0), seed=1):
    """A helix of radius 8 mm and pitch 2 pi 4 mm (curvature 0.1, torsion 0.05 1/mm) over 1.5
    turns, or a bend: 15 mm straight, a 120 degree arc of radius 15 mm, 15 mm straight."""
    if kind == "helix":
        a, b = 8.0, 4.0
        c = np.hypot(a, b)
        s = np.arange(0.0, 1.5 * 2 * np.pi * c, 0.01)
        t = s / c
        axis = np.stack([a * np.cos(t), a * np.sin(t), b * t], axis=1)
        curvature = np.full(len(s), a / c ** 2)
        torsion = np.full(len(s), b / c ** 2)
    elif kind == "bend":
        bend, arc = 15.0, np.radians(120.0)
        lead = np.arange(0.0, 15.0, 0.01)
        angles = np.arange(0.0, arc, 0.01 / bend)
        first = np.stack([lead - 15.0, np.zeros_like(lead), np.zeros_like(lead)], axis=1)
        middle = np.stack([bend * np.sin(angles), bend * (1 - np.cos(angles)), np.zeros_like(angles)], axis=1)
        end = middle[-1] + np.outer(np.arange(0.01, 15.0, 0.01), [np.cos(arc), np.sin(arc), 0.0])
        axis = np.concatenate([first, middle, end])
        curvature = np.concatenate([np.zeros(len(lead)), np.full(len(angles), 1.0 / bend),
                                    np.zeros(len(end))])
        torsion = np.zeros(len(axis))
    else:
        raise ValueError(f"unknown kind {kind!r}: helix or bend")
    return Case(kind, axis, curvature, torsion, radius, voxel, rotation, noise, seed)
