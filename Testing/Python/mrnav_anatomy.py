# SPDX-License-Identifier: BSD-3-Clause
"""Seeded angiograms of real anatomy: real centerlines with their radii (VMTK's aorta lines, a
tree extracted from the TOF-MRA label) turned into images, as VMTK's centerline modeller does —
the inscribed spheres swept along each line into a lumen — at a scale of the whole anatomy
(positions and radii together, so a x0.2 aorta is a 1 mm artery with five times its curvature),
in a randomly oriented grid of isotropic or 1:2 voxels, as a grey angiogram (partial-volume wall,
half-voxel blur, a smooth bias field, Rician noise) or a binary label.

The truth is the generating line itself: each real line is first smoothed by a spline at
REFERENCE_TOLERANCE (mm, at scale 1: the real line's own scatter is not anatomy), and the image
is drawn from that smooth line, so its curvature is known in closed form at every point.

    lines = aorta_lines(data_dir)                 # [(points n x 3, radii n)], real
    case = make_anatomy(lines, scale=0.5, voxel=(0.4, 0.4, 0.8), grey=True, seed=1001)
    case.write(path)                              # NRRD with the oblique frame
    case.start, case.targets                      # on the axis, 1.5 radii in from each end
    case.truth(points) -> distance to the axis, curvature, radius, line index (per point)
    family(seed)                                  # the seeded draw of scale, voxel and contrast
    score(case, path)                             # the path's errors against the truth

    lines = tof_lines(data_dir)                   # the TOF-MRA label's extracted tree, ~70 lines
    scale, voxel, grey, tree = tree_family(seed, lines)   # a seeded connected sub-tree and its draw
    case = make_anatomy(tree, scale, voxel, grey, seed=seed)
    outlets(case, found_tree)                     # the tree found without targets against the outlets

Seeds 1-12 chose the Automatic smoothing's constants; seeds 1001 and up are for tests and the
figures in docs/results.md only. The sub-trees were tried on seeds 1-8; 2001 and up are reserved
(Testing/README.md).
"""
import os

import numpy as np
from scipy import interpolate, ndimage
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from mrnav_phantoms import BACKGROUND, LUMEN, write_nrrd

REFERENCE_TOLERANCE = 0.3  # mm RMS, at scale 1: the spline through each real line
SAMPLE = 0.05              # mm between samples of the true axis, at scale 1


def _smooth(points, radii, tolerance):
    """The line as a smoothing spline of the chord length (FITPACK, s = n tolerance^2), sampled
    every SAMPLE mm: (points, radii, curvature)."""
    keep = np.concatenate([[True], np.linalg.norm(np.diff(points, axis=0), axis=1) > 1e-6])
    points, radii = points[keep], radii[keep]
    u = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    tck, _ = interpolate.splprep(points.T, u=u, s=len(u) * tolerance ** 2, k=5)
    radius = interpolate.UnivariateSpline(u, radii, k=3, s=len(u) * (0.1 * np.median(radii)) ** 2)
    t = np.arange(0.0, u[-1], SAMPLE)
    d1 = np.array(interpolate.splev(t, tck, der=1)).T
    d2 = np.array(interpolate.splev(t, tck, der=2)).T
    curvature = np.linalg.norm(np.cross(d1, d2), axis=1) / np.linalg.norm(d1, axis=1) ** 3
    return np.array(interpolate.splev(t, tck)).T, np.maximum(radius(t), 0.2 * np.median(radii)), curvature


class Anatomy:
    def __init__(self, lines, scale, voxel, grey, rotation, seed, noise=60.0, bias=0.25):
        self.scale, self.voxel, self.grey, self.seed = scale, np.asarray(voxel, float), grey, seed
        self.noise, self.bias = noise, bias
        self.direction = rotation
        self.lines = []  # (points, radii, curvature, abscissa) per line, in mm at this scale
        for points, radii in lines:
            p, r, k = _smooth(np.asarray(points, float), np.asarray(radii, float), REFERENCE_TOLERANCE)
            p, r, k = p * scale, r * scale, k / scale
            s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])
            self.lines.append((p, r, k, s))
        self.trees = [cKDTree(line[0]) for line in self.lines]
        first = self.lines[0]
        self.start = first[0][np.searchsorted(first[3], 1.5 * first[1][0])]
        self.targets = [p[np.searchsorted(s, s[-1] - 1.5 * r[-1])] for p, r, _, s in self.lines]

    @property
    def radius_range(self):
        return min(line[1].min() for line in self.lines), max(line[1].max() for line in self.lines)

    def truth(self, points, line=None):
        """Per point (n x 3): distance (mm) to the nearest true axis (of `line`, else of any),
        the curvature (1/mm) and the radius there, and the line's index."""
        points = np.asarray(points, float)
        found = [tree.query(points) for tree in self.trees]
        distances = np.array([f[0] for f in found])
        which = np.full(len(points), line) if line is not None else distances.argmin(axis=0)
        nearest = np.array([found[w][1][i] for i, w in enumerate(which)], dtype=int)
        curvature = np.array([self.lines[w][2][j] for w, j in zip(which, nearest)])
        radius = np.array([self.lines[w][1][j] for w, j in zip(which, nearest)])
        return distances[which, np.arange(len(points))], curvature, radius, which

    def _distance_to_wall(self, origin, sizes):
        """min over the swept spheres of |x - c| - r on the grid (negative inside), from each
        sphere's own box of voxels; far voxels keep a large value."""
        inverse = self.direction.T
        distance = np.full(tuple(sizes[::-1]), 1e9, dtype=np.float32)
        for points, radii, _, abscissa in self.lines:
            step = max(SAMPLE * self.scale, 0.25 * min(self.voxel.min(), radii.min()))
            take = np.unique(np.searchsorted(abscissa, np.arange(0.0, abscissa[-1], step)))
            for c, r in zip(points[take], radii[take]):
                local = (c - origin) @ inverse.T  # the sphere's centre in the grid's frame (mm)
                reach = r + 2.0 * self.voxel.max()
                low = np.maximum(np.floor((local - reach) / self.voxel).astype(int), 0)
                high = np.minimum(np.ceil((local + reach) / self.voxel).astype(int) + 1, sizes)
                if np.any(high <= low):
                    continue
                axes = [np.arange(low[a], high[a]) * self.voxel[a] - local[a] for a in range(3)]
                dz, dy, dx = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij", sparse=True)
                here = np.sqrt(dx * dx + dy * dy + dz * dz) - r
                box = distance[low[2]:high[2], low[1]:high[1], low[0]:high[0]]
                np.minimum(box, here, out=box)
        return distance

    def grid(self):
        """(origin, sizes x-y-z): the oblique grid around the lumen, four voxels beyond its widest."""
        largest = max(line[1].max() for line in self.lines)
        margin = largest + 4.0 * self.voxel.max()
        local = np.concatenate([line[0] for line in self.lines]) @ self.direction
        low, high = local.min(axis=0) - margin, local.max(axis=0) + margin
        return self.direction @ low, np.ceil((high - low) / self.voxel).astype(int) + 1

    def image(self):
        """(values z-y-x, origin, spacing, direction): a grey angiogram (float) or a label (0/1)."""
        origin, sizes = self.grid()
        distance = self._distance_to_wall(origin, sizes)
        if not self.grey:
            return (distance < 0).astype(np.uint8), origin, self.voxel, self.direction
        step = np.cbrt(np.prod(self.voxel))
        lumen = np.clip(0.5 - distance / step, 0.0, 1.0)
        lumen = ndimage.gaussian_filter(lumen, sigma=0.5)
        random = np.random.default_rng(self.seed)
        # A smooth multiplicative bias across the field of view (a receive coil's), +-bias.
        k, j, i = np.meshgrid(*(np.linspace(-1, 1, n) for n in sizes[::-1]), indexing="ij", sparse=True)
        tilt = random.normal(size=3)
        tilt /= np.linalg.norm(tilt)
        gain = 1.0 + self.bias * (tilt[0] * i + tilt[1] * j + tilt[2] * k) / np.sqrt(3.0)
        signal = (BACKGROUND + (LUMEN - BACKGROUND) * lumen) * gain
        if self.noise > 0:
            signal = np.hypot(signal + random.normal(0, self.noise, signal.shape),
                              random.normal(0, self.noise, signal.shape))
        return signal.astype(np.float32), origin, self.voxel, self.direction

    def write(self, path):
        write_nrrd(path, *self.image())


def make_anatomy(lines, scale, voxel, grey=True, seed=1, noise=60.0, bias=0.25):
    """The anatomy of `lines` at `scale` in a grid of `voxel` (mm) turned by a random rotation
    drawn from `seed`."""
    rotation = Rotation.random(random_state=seed).as_matrix()
    return Anatomy(lines, scale, voxel, grey, rotation, seed, noise, bias)


def polydata_lines(data):
    """[(points, radii)] of a vtkPolyData's lines (MaximumInscribedSphereRadius)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    radii = vtk_to_numpy(data.GetPointData().GetArray("MaximumInscribedSphereRadius")).astype(float)
    lines = []
    for c in range(data.GetNumberOfCells()):
        ids = [data.GetCell(c).GetPointId(i) for i in range(data.GetCell(c).GetNumberOfPoints())]
        lines.append((points[ids], radii[ids]))
    return lines


def aorta_lines(data_dir):
    """VMTK's two aorta centerlines (RAS, as VMTK writes them), with their radii."""
    import os
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(data_dir, "vmtk-aorta", "aorta-centerline.vtp"))
    reader.Update()
    return polydata_lines(reader.GetOutput())


TOF_LABEL = ("lausanne-tof-mra", "sub-000_segmentation.nii.gz")
# The real trees are extracted from a fixed source (mm), so that the families and the predictor's
# blocks cut from them do not move with the extraction's automatic source: the ends it took before
# it started at the tree's inlet (the end farthest from the widest voxel), where the families'
# constants were chosen and the bundled predictor was trained.
TOF_SOURCE = (-2.2255, 76.4367, 30.0553)
AORTA_SOURCE = (-203.9059, -145.0195, 15.0009)
_tof_lines = {}


def tof_lines(data_dir):
    """The Lausanne TOF-MRA label's tree as MRNav extracts it (Medical Image Reader, Vessel
    Segmentation, Centerline Extraction without targets: every outlet from TOF_SOURCE, the lines
    sharing their trunks point for point), with its radii; extracted once per process."""
    path = os.path.join(data_dir, *TOF_LABEL)
    if path not in _tof_lines:
        import mrnav
        mrnav.load_plugin()
        from paraview import simple
        reader = simple.MedicalImageReader(FileName=path)
        vessel = simple.VesselSegmentation(Input=reader)
        extraction = simple.CenterlineExtraction(Input=vessel, UseSourcePoint=1, SourcePoint=list(TOF_SOURCE))
        _tof_lines[path] = polydata_lines(simple.servermanager.Fetch(extraction))
        for proxy in (extraction, vessel, reader):
            simple.Delete(proxy)
    return _tof_lines[path]


def family(seed):
    """The seeded draw: a scale of the anatomy log-uniform in 0.2-3 (VMTK's aorta: radii 0.8 to
    22 mm), voxels of 0.3-1.0 mm, isotropic or 1:2, kept to at least 1.2 voxels across the
    narrowest radius, and a grey angiogram or a binary label: (scale, voxel sizes, grey)."""
    random = np.random.default_rng(seed)
    scale = float(np.exp(random.uniform(np.log(0.2), np.log(3.0))))
    anisotropy = float(random.choice([1.0, 2.0]))
    voxel = float(random.uniform(0.3, 1.0))
    narrowest = 3.9 * scale  # the smoothed aorta lines' narrowest radius, mm at scale 1
    return scale, _fitted_voxel(voxel, anisotropy, narrowest), bool(random.integers(2))


def _fitted_voxel(voxel, anisotropy, narrowest):
    """The voxel sizes (x, y, z), made smaller (not below 0.3 mm, then isotropic) until the
    narrowest radius is 1.2 voxels across."""
    if voxel * anisotropy > narrowest / 1.2:
        voxel = max(0.3, narrowest / 1.2 / anisotropy)
        if voxel * anisotropy > narrowest / 1.2:
            anisotropy, voxel = 1.0, max(0.3, narrowest / 1.2)
    return (voxel, voxel, voxel * anisotropy)


# The TOF tree's sub-trees (mm at scale 1 unless said): a ball of 25-40 mm around a point of the
# tree; radii of at least 0.3 mm (a running median of seven points, the label's staircase aside);
# every branch at least five of its radii long, and the trunk to the first fork too, its tip out of
# the rest's lumen by its own radius; 2-6 outlets.
TREE_BALL = (25.0, 40.0)
TREE_MINIMUM_RADIUS = 0.3
TREE_BRANCH_RADII = 5.0
TREE_OUTLETS = (2, 6)
TREE_SCALE = (0.5, 3.0)   # log-uniform; below 0.5 too little of the tree is 1.2 voxels across
MAXIMUM_VOXELS = 3e7      # a draw whose grid is larger is drawn again


def _tree(lines):
    """The union of lines from one source that share their trunks point for point (as the
    Centerline Extraction writes them) as one rooted tree: per unique point its position, radius,
    the radius's running median (seven points along the first line through it) and its parent
    (-1 at the source)."""
    index, points, radii, median, parent = {}, [], [], [], []
    for p, r in lines:
        p, r = np.asarray(p, float), np.asarray(r, float)
        padded = np.pad(r, 3, mode="edge")
        running = np.median(np.lib.stride_tricks.sliding_window_view(padded, 7), axis=1)
        previous = -1
        for x, radius, m in zip(p, r, running):
            i = index.setdefault(tuple(x), len(points))
            if i == len(points):
                points.append(x), radii.append(radius), median.append(m), parent.append(previous)
            previous = i
    return np.array(points), np.array(radii), np.array(median), np.array(parent)


def sub_tree(lines, random, minimum_radius=TREE_MINIMUM_RADIUS):
    """A connected sub-tree of a tree of lines (each from one source to an outlet, sharing their
    trunks), drawn from `random`: the part inside a ball of radius drawn in TREE_BALL around a
    point drawn along the tree, where the radius is at least `minimum_radius`, re-rooted where the
    drawn point's line enters the ball; branches shorter than TREE_BRANCH_RADII of their radii
    cut off, and those whose tip stands out of the rest's lumen by less than its own radius (two
    lines through one vessel), and as many of the outlets left as a count drawn in 2-6:
    [(points, radii)] from the new root to each outlet, the longest first, or None when fewer than
    two outlets are left or the trunk to the first fork is shorter than a branch may be."""
    points, radii, median, parent = _tree(lines)
    thick = np.flatnonzero(median >= minimum_radius)
    centre = int(random.choice(thick))  # the points are about evenly spaced: a draw along the tree
    keep = (np.linalg.norm(points - points[centre], axis=1) <= random.uniform(*TREE_BALL)) & (median >= minimum_radius)
    top = centre
    while parent[top] >= 0 and keep[parent[top]]:
        top = parent[top]
    children = [[] for _ in points]
    for i, p in enumerate(parent):
        if p >= 0 and keep[i] and keep[p]:
            children[p].append(i)
    step = np.linalg.norm(points - points[np.maximum(parent, 0)], axis=1)

    def sub_tree_nodes():
        """Every node of the sub-tree, from `top` down."""
        nodes, stack = [], [top]
        while stack:
            node = stack.pop()
            stack += children[node]
            nodes.append(node)
        return nodes

    def branches(nodes):
        """(nodes from the fork's child to the leaf) for every leaf of `nodes`, and the trunk to the
        first fork."""
        found = []
        for leaf in (node for node in nodes if not children[node]):
            branch = [leaf]
            while branch[-1] != top and len(children[parent[branch[-1]]]) == 1:
                branch.append(parent[branch[-1]])
            found.append(branch)
        return found

    def buried(branch, nodes):
        """Whether the branch's tip stands out of the rest of the sub-tree's lumen (`nodes` less the
        branch) by less than its own radius: two lines side by side through one vessel, no outlet of
        the image."""
        rest = np.setdiff1d(nodes, branch)
        gap = np.linalg.norm(points[rest] - points[branch[0]], axis=1) - median[rest]
        return gap.min() < median[branch[0]]

    while True:
        nodes = sub_tree_nodes()
        found = branches(nodes)
        if len(found) < 2:
            return None
        short = [branch for branch in found
                 if step[branch].sum() < TREE_BRANCH_RADII * np.median(median[branch]) or buried(branch, nodes)]
        if not short:
            break
        for node in min(short, key=lambda branch: step[branch].sum()):
            keep[node] = False
        children = [[c for c in cs if keep[c]] for cs in children]
    trunk = [top]
    while len(children[trunk[-1]]) == 1:
        trunk.append(children[trunk[-1]][0])
    if step[trunk[1:]].sum() < TREE_BRANCH_RADII * np.median(median[trunk]):
        return None
    leaves = [nodes[0] for nodes in found]
    count = min(len(leaves), int(random.integers(TREE_OUTLETS[0], TREE_OUTLETS[1] + 1)))
    result = []
    for leaf in random.choice(leaves, size=count, replace=False):
        nodes = [leaf]
        while nodes[-1] != top:
            nodes.append(parent[nodes[-1]])
        nodes = nodes[::-1]
        result.append((points[nodes], radii[nodes]))
    return sorted(result, key=lambda line: -np.linalg.norm(np.diff(line[0], axis=0), axis=1).sum())


def tree_family(seed, lines):
    """The seeded draw of a sub-tree case: a scale log-uniform in TREE_SCALE, voxels of 0.3-1.0 mm
    isotropic or 1:2, grey or label (as family), the sub-tree (sub_tree) of radii at least
    max(0.3 mm, 1.2 x 0.3 mm / scale), so that the finest voxel fits 1.2 times across them, the
    voxel made smaller until 1.2 fit across its narrowest smoothed radius; a sub-tree whose
    narrowest smoothed radius is under 1.2 of the finest voxels, or a grid over MAXIMUM_VOXELS, is
    drawn again, all of it: (scale, voxel sizes, grey, sub-tree lines)."""
    random = np.random.default_rng(seed)
    for _ in range(1000):
        scale = float(np.exp(random.uniform(*np.log(TREE_SCALE))))
        anisotropy = float(random.choice([1.0, 2.0]))
        voxel = float(random.uniform(0.3, 1.0))
        grey = bool(random.integers(2))
        tree = sub_tree(lines, random, max(TREE_MINIMUM_RADIUS, 1.2 * 0.3 / scale))
        if tree is None:
            continue
        narrowest = make_anatomy(tree, scale, (voxel,) * 3, grey, seed=seed).radius_range[0]
        if narrowest < 1.2 * 0.3:  # the smoothed radius dips below the running median's floor
            continue
        sizes = _fitted_voxel(voxel, anisotropy, narrowest)
        if np.prod(make_anatomy(tree, scale, sizes, grey, seed=seed).grid()[1], dtype=float) <= MAXIMUM_VOXELS:
            return scale, sizes, grey, tree
    raise RuntimeError(f"seed {seed}: no sub-tree of these lines qualifies in 1000 draws")


def score(case, path):
    """The errors of a path (vtkPolyData of lines, Curvature and MaximumInscribedSphereRadius) whose
    line i follows true line i: mean distance to the axis (mm), median radius ratio, median
    curvature's relative error and the 95th percentile of the curvature's absolute error (1/mm).
    Two radii at each end are left out, and so is the fork, where the true lines have parted by a
    fifth to two radii: there the lumen of two swept tubes has an axis of its own, which neither
    generating line is."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    points = vtk_to_numpy(path.GetPoints().GetData())
    curvature = vtk_to_numpy(path.GetPointData().GetArray("Curvature"))
    radius = vtk_to_numpy(path.GetPointData().GetArray("MaximumInscribedSphereRadius"))
    distance, ratio, ours, truth = [], [], [], []
    for c in range(path.GetNumberOfCells()):
        cell = path.GetCell(c)
        ids = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
        d, k, r, _ = case.truth(points[ids], line=c)
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points[ids], axis=0), axis=1))])
        keep = (s > 2 * r) & (s < s[-1] - 2 * r)
        for other in range(len(case.lines)):
            if other != c:
                parted = case.truth(points[ids], line=other)[0]
                keep &= ~((parted > 0.2 * r) & (parted < 2 * r))
        distance += list(d[keep])
        ratio += list(radius[ids][keep] / r[keep])
        ours += list(curvature[ids][keep])
        truth += list(k[keep])
    ours, truth = np.array(ours), np.array(truth)
    return dict(axis=float(np.mean(distance)), radius=float(np.median(ratio)),
                curvature=float(np.median(ours) / np.median(truth) - 1.0),
                curvature_p95=float(np.percentile(np.abs(ours - truth), 95)))


def aims(r, voxel):
    """The real-anatomy issue's aims for a path's errors (score()) in voxels of `voxel` (mm): the
    axis within 0.5 mm and half a voxel, the median radius within 10 %, the median curvature within
    15 % and its 95th percentile error within 0.05 /mm; each met or not."""
    return dict(axis=r["axis"] <= 0.5 and r["axis"] <= 0.5 * sum(voxel) / 3.0,
                radius=abs(r["radius"] - 1.0) <= 0.1,
                curvature=abs(r["curvature"]) <= 0.15 and r["curvature_p95"] <= 0.05)


def check_reserved(table, reserved, arguments):
    """Seeds in `arguments` (the command line): their table only. Else `table(seeds)` (the counts
    of each aim met) for each reserved set, each aim held by its floor: {range: {aim: floor}}."""
    import mrnav_testing as mt
    if arguments:
        table([int(a) for a in arguments])
        return
    for seeds, floors in reserved.items():
        met, n = table(seeds), len(seeds)
        for aim, floor in floors.items():
            mt.check(met[aim] >= floor, f"seeds {seeds.start}-{seeds.stop - 1}: the {aim} aim met by at least {floor} "
                     f"of {n} ({'each' if floor == n else 'a floor'}; {met[aim]})")


def outlets(case, tree):
    """The tree found without targets (vtkPolyData of lines) against the case's outlets: per true
    line the nearest end of a found line in its end radii, the number found (an end within four of
    them: the automatic ends step in from the tips) and the number of found lines."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    points = vtk_to_numpy(tree.GetPoints().GetData())
    ends = np.array([points[tree.GetCell(c).GetPointId(tree.GetCell(c).GetNumberOfPoints() - 1)]
                     for c in range(tree.GetNumberOfCells())])
    reach = [np.linalg.norm(ends - target, axis=1).min() / line[1][-1]
             for target, line in zip(case.targets, case.lines)]
    return reach, sum(d <= 4.0 for d in reach), len(ends)


def through_the_chain(case, folder, name):
    """The case written to `folder` and through the study's chain with every default but the start
    and the targets (Vessel Segmentation, Centerline Extraction, Centerline PCHIP), and
    the tree the extraction finds from the start without targets: (path, errors, tree), the image
    file and the proxies removed again."""
    import mrnav
    from mrnav import pipeline
    from paraview import simple
    image = os.path.join(folder, f"{name}.nrrd")
    case.write(image)
    reader = simple.MedicalImageReader(FileName=image)
    vessel = pipeline.segment(reader, case.start)
    centerline = pipeline.extract_centerline(vessel, case.start, case.targets)
    resampled = pipeline.resample(centerline)
    path, errors = mrnav.update(resampled)
    extraction = pipeline.extract_centerline(vessel, case.start)
    tree = None if errors else simple.servermanager.Fetch(extraction)
    for proxy in (extraction, resampled, centerline, vessel, reader):
        simple.Delete(proxy)
    os.remove(image)
    return path, errors, tree
