"""grounding.perception on synthetic point clouds (pure numpy, no simulator)."""
import math

import numpy as np

from grounding.perception import (colour_name, euclidean_clusters, from_ground_truth,
                                  oriented_box, ransac_plane, segment_objects)


def _box_top_and_sides(centre, size, yaw, step=0.004):
    l, w, h = size
    xs = np.arange(-l / 2, l / 2 + 1e-9, step)
    ys = np.arange(-w / 2, w / 2 + 1e-9, step)
    zs = np.arange(0, h + 1e-9, step)
    top = np.array([[x, y, h] for x in xs for y in ys])
    side = np.array([[l / 2, y, z] for y in ys for z in zs])
    pts = np.vstack([top, side])
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    return pts @ rot.T + np.array([centre[0], centre[1], 0.0])


def _table(n=4000, seed=0):
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(0, 0.8, n), rng.uniform(-0.5, 0.5, n), np.zeros(n)])


def test_ransac_finds_the_table_plane():
    pts = np.vstack([_table(), _box_top_and_sides((0.4, 0.0), (0.1, 0.05, 0.06), 0.3)])
    plane = ransac_plane(pts)
    assert abs(plane.normal[2]) > 0.999 and abs(plane.offset) < 1e-3
    assert plane.n_inliers >= 4000


def test_clusters_and_oriented_boxes():
    a = _box_top_and_sides((0.3, 0.1), (0.12, 0.05, 0.03), 0.5)
    b = _box_top_and_sides((0.5, -0.2), (0.08, 0.04, 0.06), -1.0)
    clusters = euclidean_clusters(np.vstack([a, b]), tolerance=0.008)
    assert len(clusters) == 2
    plane = ransac_plane(_table())
    centre, (l, w, h), yaw = oriented_box(a, plane)
    assert np.linalg.norm(centre - [0.3, 0.1, 0.015]) < 0.005
    assert abs(l - 0.12) < 0.006 and abs(w - 0.05) < 0.006 and abs(h - 0.03) < 0.002
    assert abs(math.remainder(yaw - 0.5, math.pi)) < 0.05


def test_oriented_box_yaw_of_a_box_seen_from_one_corner():
    """Top plus two side faces tilt PCA's axes; the minimum-area rectangle does not."""
    l, w, h = 0.08, 0.05, 0.06
    plane = ransac_plane(_table())
    for yaw in (0.137, -0.9, 1.3):
        pts = _box_top_and_sides((0.45, 0.1), (l, w, h), yaw, step=0.002)
        ys = np.arange(-l / 2, l / 2 + 1e-9, 0.002)
        zs = np.arange(0, h + 1e-9, 0.002)
        side2 = np.array([[x, w / 2, z] for x in ys for z in zs])     # the long side face
        c, s = math.cos(yaw), math.sin(yaw)
        side2 = side2 @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]).T + [0.45, 0.1, 0.0]
        pts = np.vstack([pts, side2, side2[::2]])                    # uneven point density
        centre, (bl, bw, bh), byaw = oriented_box(pts, plane)
        assert abs(math.remainder(byaw - yaw, math.pi)) < math.radians(1.0)
        assert abs(bl - l) < 0.003 and abs(bw - w) < 0.003


def test_segment_objects_labels_from_segmentation_ids():
    a = _box_top_and_sides((0.3, 0.1), (0.12, 0.05, 0.03), 0.5)
    b = _box_top_and_sides((0.5, -0.2), (0.08, 0.04, 0.06), -1.0)
    hand = _box_top_and_sides((0.1, 0.4), (0.1, 0.1, 0.01), 0.0)
    table = _table()
    pts = np.vstack([table, a, b, hand])
    seg = np.concatenate([np.full(len(table), 1), np.full(len(a), 7), np.full(len(b), 8),
                          np.full(len(hand), 9)])
    rgb = np.zeros((len(pts), 3), np.uint8)
    rgb[len(table):len(table) + len(a)] = (230, 30, 30)
    rgb[len(table) + len(a):] = (30, 60, 220)
    objs = segment_objects(pts, rgb, seg, labels={7: "book", 8: "cup"})
    by = {o.name: o for o in objs}
    assert set(by) == {"book", "cup"}          # the unlabelled hand is dropped
    assert by["book"].colour == "red" and by["cup"].colour == "blue"
    assert all(o.source == "camera" for o in objs)
    # each keeps its own points, one per 5 mm voxel: fewer than it had, none off its box
    book = np.asarray(by["book"].surface)
    assert 0 < len(book) < len(a)
    keys = np.floor(book / 0.005).astype(int)
    assert len(np.unique(keys, axis=0)) == len(book)
    assert np.min(np.linalg.norm(book[:, None, :] - a[None, :, :], axis=2), axis=1).max() < 1e-9


def test_colour_names():
    assert colour_name((0.8, 0.1, 0.1)) == "red"
    assert colour_name((0.95, 0.55, 0.15)) == "orange"
    assert colour_name((0.98, 0.85, 0.2)) == "yellow"
    assert colour_name((0.2, 0.55, 0.25)) == "green"
    assert colour_name((0.2, 0.25, 0.7)) == "blue"
    assert colour_name((0.45, 0.15, 0.6)) == "purple"
    assert colour_name((0.5, 0.32, 0.16)) == "brown"
    assert colour_name((0.1, 0.1, 0.12)) == "black"
    assert colour_name((0.95, 0.95, 0.92)) == "white"
    assert colour_name((0.5, 0.5, 0.55)) == "grey"
    assert colour_name((0.95, 0.55, 0.7)) == "pink"


def test_from_ground_truth_normalises_long_axis():
    class T:
        name, centroid, extents, yaw, rgb = "x", (0.1, 0.2, 0.03), (0.04, 0.1, 0.06), 0.2, (1, 0, 0)
    (d,) = from_ground_truth([T()])
    assert d.extents[0] >= d.extents[1] and d.source == "ground-truth"
    assert -math.pi / 2 < d.yaw <= math.pi / 2
