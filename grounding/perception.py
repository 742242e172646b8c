"""Point cloud -> table-top objects (Kulecki et al. 3.6): RANSAC table plane, Euclidean
clustering of the points above it, a PCA-oriented bounding box per cluster, an HSV colour
name from the image, and a class label from the segmentation id (a detector stand-in).

Pure numpy + OpenCV; no simulator import. Everything is in the robot base frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Mapping

import cv2
import numpy as np

COLOUR_NAMES = ("red", "orange", "yellow", "green", "cyan", "blue", "purple", "pink",
                "brown", "black", "white", "grey")


@dataclass(frozen=True)
class DetectedObject:
    name: str                                # class label ("" when unknown)
    centroid: tuple[float, float, float]     # box centre, metres
    extents: tuple[float, float, float]      # (length, width, height); length >= width
    yaw: float                               # direction of the length axis, (-pi/2, pi/2]
    colour: str                              # colour name from HSV
    rgb: tuple[float, float, float]          # median colour, 0..1
    n_points: int
    source: str = "camera"                   # "camera" | "ground-truth"
    # the cluster's points thinned to one per 5 mm voxel, for aiming grasps at the solid
    # parts of a non-box shape; empty from ground truth
    surface: tuple[tuple[float, float, float], ...] = ()


@dataclass(frozen=True)
class Plane:
    normal: tuple[float, float, float]       # unit, pointing up
    offset: float                            # normal . p + offset = 0 on the plane
    n_inliers: int

    def height(self, points: np.ndarray) -> np.ndarray:
        return points @ np.asarray(self.normal) + self.offset


def colour_name(rgb: Iterable[float]) -> str:
    """Name an RGB colour (0..1) by OpenCV HSV thresholds."""
    px = np.clip(np.asarray(list(rgb), dtype=np.float32).reshape(1, 1, 3), 0, 1)
    h, s, v = cv2.cvtColor(px, cv2.COLOR_RGB2HSV)[0, 0]   # h in degrees, s, v in 0..1
    if v < 0.22:
        return "black"
    if s < 0.16:
        return "white" if v > 0.78 else "grey"
    if s < 0.28 and v > 0.75:
        # pale colours: pinkish, beige, light cyan
        if h < 20 or h >= 300:
            return "pink"
        if h < 70:
            return "white" if s < 0.2 else "yellow"
    if h < 14 or h >= 345:
        return "pink" if (s < 0.5 and v > 0.8) else "red"
    if h < 42:
        # orange hues: dark or desaturated ones are brown
        if v < 0.7 or s < 0.55:
            return "brown"
        return "orange"
    if h < 70:
        return "yellow" if v > 0.55 else "brown"
    if h < 165:
        return "green"
    if h < 200:
        return "cyan"
    if h < 255:
        return "blue"
    if h < 290:
        return "purple"
    return "pink"


def ransac_plane(points: np.ndarray, threshold: float = 0.003, iterations: int = 150,
                 seed: int = 0, max_points: int = 6000) -> Plane:
    """Fit the dominant plane (the table) by RANSAC, refined by least squares on inliers."""
    if len(points) < 3:
        raise ValueError("need at least 3 points for a plane")
    rng = np.random.default_rng(seed)
    sample = points if len(points) <= max_points else points[
        rng.choice(len(points), max_points, replace=False)]
    best_n, best_d, best_count = None, 0.0, -1
    for _ in range(iterations):
        a, b, c = sample[rng.choice(len(sample), 3, replace=False)]
        n = np.cross(b - a, c - a)
        norm = np.linalg.norm(n)
        if norm < 1e-9:
            continue
        n /= norm
        d = -float(n @ a)
        count = int((np.abs(sample @ n + d) < threshold).sum())
        if count > best_count:
            best_n, best_d, best_count = n, d, count
    inliers = points[np.abs(points @ best_n + best_d) < threshold]
    centre = inliers.mean(axis=0)
    _, _, vt = np.linalg.svd(inliers - centre, full_matrices=False)
    n = vt[2]
    if n[2] < 0:
        n = -n
    return Plane(tuple(float(v) for v in n), -float(n @ centre), int(len(inliers)))


def euclidean_clusters(points: np.ndarray, tolerance: float = 0.008,
                       min_points: int = 25) -> list[np.ndarray]:
    """Connected components of points closer than ~tolerance (voxel-grid neighbourhoods).

    Returns index arrays into points, largest first.
    """
    if len(points) == 0:
        return []
    keys = np.floor(points / tolerance).astype(np.int64)
    keys -= keys.min(axis=0)
    dims = keys.max(axis=0) + 3
    flat = (keys[:, 0] + 1) * dims[1] * dims[2] + (keys[:, 1] + 1) * dims[2] + (keys[:, 2] + 1)
    voxels, inverse = np.unique(flat, return_inverse=True)
    label = np.arange(len(voxels))
    offsets = [dx * dims[1] * dims[2] + dy * dims[2] + dz
               for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
               if (dx, dy, dz) > (0, 0, 0)]
    pairs_a, pairs_b = [], []
    for off in offsets:
        nb = voxels + off
        pos = np.searchsorted(voxels, nb)
        pos = np.minimum(pos, len(voxels) - 1)
        hit = voxels[pos] == nb
        pairs_a.append(np.nonzero(hit)[0])
        pairs_b.append(pos[hit])
    a = np.concatenate(pairs_a)
    b = np.concatenate(pairs_b)
    # min-label propagation with pointer jumping until stable
    while True:
        la, lb = label[a], label[b]
        m = np.minimum(la, lb)
        new = label.copy()
        np.minimum.at(new, a, m)
        np.minimum.at(new, b, m)
        new = new[new]
        new = new[new]
        if np.array_equal(new, label):
            break
        label = new
    point_label = label[inverse]
    clusters = []
    for lab in np.unique(point_label):
        idx = np.nonzero(point_label == lab)[0]
        if len(idx) >= min_points:
            clusters.append(idx)
    clusters.sort(key=len, reverse=True)
    return clusters


def _min_area_axis(uv: np.ndarray, major: np.ndarray) -> np.ndarray:
    """Length axis of the smallest-area rectangle around uv when it beats PCA's clearly.

    A camera sees a box's top and one or two sides, which tilts the PCA axes (6 deg on a
    cake); the minimum-area rectangle of the convex hull gets the box's own axes.
    """
    if len(uv) < 8:
        return major
    hull = cv2.convexHull(uv.astype(np.float32)).reshape(-1, 2).astype(float)

    def extents(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        a = np.stack([np.cos(theta), np.sin(theta)])
        b = np.stack([-np.sin(theta), np.cos(theta)])
        pa, pb = hull @ a, hull @ b
        return pa.max(0) - pa.min(0), pb.max(0) - pb.min(0)

    base = math.atan2(major[1], major[0])
    theta = base + np.radians(np.arange(-45.0, 45.0, 0.5))
    ea, eb = extents(theta)
    k = int(np.argmin(ea * eb))
    fine = theta[k] + np.radians(np.arange(-0.5, 0.5, 0.05))
    fa, fb = extents(fine)
    j = int(np.argmin(fa * fb))
    pa0, pb0 = extents(np.array([base]))
    if fa[j] * fb[j] > 0.97 * pa0[0] * pb0[0]:
        return major
    t = fine[j] if fa[j] >= fb[j] else fine[j] + math.pi / 2
    return np.array([math.cos(t), math.sin(t)])


def thinned(points: np.ndarray, voxel: float = 0.005) -> tuple[tuple[float, float, float], ...]:
    """One point per occupied voxel (the first): the shape's surface, a few hundred points."""
    keys = np.floor(points / voxel).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return tuple(tuple(float(v) for v in p) for p in points[np.sort(first)])


def oriented_box(points: np.ndarray, plane: Plane) -> tuple[np.ndarray, tuple, float]:
    """PCA box of an object resting on the plane: (centre, (l, w, h), yaw).

    The horizontal axes come from PCA of the points projected on the plane; the box runs
    from the plane to the highest point (the hidden underside is on the table).
    """
    n = np.asarray(plane.normal)
    heights = plane.height(points)
    ref = np.array([1.0, 0.0, 0.0])
    u = ref - (ref @ n) * n
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    uv = np.stack([points @ u, points @ v], axis=1)
    mean = uv.mean(axis=0)
    cov = np.cov((uv - mean).T) if len(uv) > 2 else np.eye(2)
    evals, evecs = np.linalg.eigh(cov)
    major = evecs[:, np.argmax(evals)]
    major = _min_area_axis(uv, major)
    minor = np.array([-major[1], major[0]])
    pa, pb = uv @ major, uv @ minor
    lo_a, hi_a = pa.min(), pa.max()
    lo_b, hi_b = pb.min(), pb.max()
    length, width = hi_a - lo_a, hi_b - lo_b
    height = float(max(heights.max(), 0.0))
    c_uv = major * (lo_a + hi_a) / 2 + minor * (lo_b + hi_b) / 2
    on_plane = c_uv[0] * u + c_uv[1] * v
    # move onto the plane along n, then up half the height
    on_plane = on_plane - (on_plane @ n + plane.offset) * n
    centre = on_plane + n * height / 2
    axis_world = major[0] * u + major[1] * v
    yaw = math.atan2(axis_world[1], axis_world[0])
    if yaw > math.pi / 2:
        yaw -= math.pi
    elif yaw <= -math.pi / 2:
        yaw += math.pi
    return centre, (float(length), float(width), height), float(yaw)


def segment_objects(points: np.ndarray, rgb: np.ndarray, seg: np.ndarray,
                    labels: Mapping[int, str], exclude_ids: Iterable[int] = (),
                    bounds: tuple[tuple[float, float], tuple[float, float]] | None = None,
                    min_height: float = 0.004, tolerance: float = 0.008,
                    min_points: int = 25, seed: int = 0) -> list[DetectedObject]:
    """Objects on the table from a (N,3) cloud with (N,3) uint8 colours and (N,) seg ids.

    labels maps segmentation ids to class names; clusters with no labelled id (people's
    hands, unknown things) are dropped. exclude_ids (the robot's own links) are removed
    first, as a robot self-filter does. bounds = ((xmin, xmax), (ymin, ymax)) crops to
    the table.
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    rgb = np.asarray(rgb).reshape(-1, 3)
    seg = np.asarray(seg).reshape(-1)
    keep = np.isfinite(points).all(axis=1)
    exclude = np.fromiter(exclude_ids, dtype=np.int64)
    if len(exclude):
        keep &= ~np.isin(seg, exclude)
    if bounds is not None:
        (x0, x1), (y0, y1) = bounds
        keep &= (points[:, 0] > x0) & (points[:, 0] < x1) & (points[:, 1] > y0) & (points[:, 1] < y1)
    points, rgb, seg = points[keep], rgb[keep], seg[keep]
    if len(points) < 100:
        return []
    plane = ransac_plane(points, seed=seed)
    h = plane.height(points)
    above = (h > min_height) & (h < 0.6)
    pts, cols, ids = points[above], rgb[above], seg[above]
    # clusters -> instances: a cluster's label is its segmentation id; a cluster holding
    # several labelled ids is split, and parts of one instance cut apart by an occluder
    # (same id) are merged again
    parts: dict[int, list[np.ndarray]] = {}
    for idx in euclidean_clusters(pts, tolerance=tolerance, min_points=min_points):
        cid = ids[idx]
        known = np.array([labels.get(int(i), "") != "" for i in cid])
        if known.sum() < min_points // 2:
            continue
        uniq, counts = np.unique(cid[known], return_counts=True)
        for sid, count in zip(uniq, counts):
            if len(uniq) > 1 and count < max(min_points // 2, 0.15 * known.sum()):
                continue
            parts.setdefault(int(sid), []).append(idx[known][cid[known] == sid])
    out: list[DetectedObject] = []
    for sid, chunks in parts.items():
        sub = np.concatenate(chunks)
        if len(sub) < min_points:
            continue
        centre, extents, yaw = oriented_box(pts[sub], plane)
        med = np.median(cols[sub].astype(np.float32), axis=0) / 255.0
        out.append(DetectedObject(
            name=labels[sid], centroid=tuple(float(v) for v in centre), extents=extents,
            yaw=yaw, colour=colour_name(med), rgb=tuple(float(v) for v in med),
            n_points=int(len(sub)), source="camera", surface=thinned(pts[sub])))
    out.sort(key=lambda d: -d.n_points)
    return out


def from_ground_truth(truths) -> list[DetectedObject]:
    """The same list from simulator truth (objects with name, centroid, extents, yaw, rgb)."""
    out = []
    for t in truths:
        l, w, h = t.extents
        yaw = t.yaw
        if w > l:
            l, w, yaw = w, l, yaw + math.pi / 2
        yaw = math.atan2(math.sin(yaw), math.cos(yaw))
        if yaw > math.pi / 2:
            yaw -= math.pi
        elif yaw <= -math.pi / 2:
            yaw += math.pi
        out.append(DetectedObject(name=t.name, centroid=tuple(t.centroid), extents=(l, w, h),
                                  yaw=float(yaw), colour=colour_name(t.rgb),
                                  rgb=tuple(t.rgb), n_points=0, source="ground-truth"))
    return out


def compare(detected: list[DetectedObject], truths) -> dict:
    """Centroid and box-size errors of detections against ground truth, matched by name."""
    by_name = {d.name: d for d in detected}
    cerr, serr, found = [], [], 0
    for t in truths:
        d = by_name.get(t.name)
        if d is None:
            continue
        found += 1
        cerr.append(float(np.linalg.norm(np.subtract(d.centroid, t.centroid))))
        gl, gw = sorted(t.extents[:2], reverse=True)
        serr.append(float(np.abs(np.subtract(d.extents, (gl, gw, t.extents[2]))).max()))
    return {
        "objects": len(truths), "found": found,
        "centroid_err_mean_m": float(np.mean(cerr)) if cerr else None,
        "centroid_err_max_m": float(np.max(cerr)) if cerr else None,
        "size_err_mean_m": float(np.mean(serr)) if serr else None,
        "size_err_max_m": float(np.max(serr)) if serr else None,
    }
