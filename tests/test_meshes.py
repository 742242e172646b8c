"""sim/meshes.py without the simulator: a wheel's own convex parts, fitted as its mesh is, and
the resting pose of a body that does not stand on its base."""
from __future__ import annotations

import math

import numpy as np
import pytest

from sim.meshes import (LICENCE_FILES, METAWORLD, REST_MARGIN, SOURCES, Y_UP, _hull_centroid, fit,
                        fit_transform, meshes_dir, obj_text, read_obj_parts, read_source,
                        resting_turn, source_for)
from sim.mjcf import STL_TRIANGLE, assemble, read_stl


def _box(low, high) -> tuple[np.ndarray, np.ndarray]:
    """A box's 8 corners and 12 outward triangles."""
    (x0, y0, z0), (x1, y1, z1) = low, high
    v = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)], dtype=float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return v, np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], dtype=np.int64)


def _turn_x(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def test_the_objects_of_an_obj_file_come_back_as_parts(tmp_path):
    a = _box((0, 0, 0), (1, 1, 1))
    b = _box((2, 0, 0), (3, 2, 0.5))
    path = tmp_path / "parts.obj"
    path.write_text(obj_text([a, b]))
    parts = read_obj_parts(path)
    assert len(parts) == 2
    for (v, f), (pv, pf) in zip((a, b), parts):
        assert np.allclose(pv, v) and np.array_equal(pf, f)
    # a file without object lines is one part
    single = tmp_path / "one.obj"
    single.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n")
    assert [len(v) for v, _ in read_obj_parts(single)] == [4]


def test_collision_parts_are_fitted_with_the_mesh():
    """The transform fitted to the visual mesh moves its collision parts with it: a part on the
    mesh's corner stays on the fitted mesh's corner."""
    mesh, _ = _box((0, 0, 0), (3, 1, 2))
    mesh = mesh[:, [0, 2, 1]] * [1.0, 1.0, -1.0] + [5.0, 1.0, -2.0]      # y-up, off-centre
    matrix, offset = fit_transform(mesh, (0.12, 0.04, 0.06), Y_UP)
    fitted = mesh @ matrix.T + offset
    assert np.allclose(fitted, fit(mesh, (0.12, 0.04, 0.06), y_up=True))
    assert np.allclose(np.ptp(fitted, axis=0), [0.12, 0.04, 0.06])
    part = mesh[:4]                                                       # one end face
    moved = part @ matrix.T + offset
    assert np.allclose(np.abs(moved[:, 0]), 0.06)


def test_hull_centroid_of_a_box():
    v, _ = _box((1, 2, 3), (3, 3, 7))
    centre, volume = _hull_centroid(v)
    assert np.allclose(centre, [2, 2.5, 5]) and math.isclose(volume, 8.0)


def test_a_tilted_box_is_set_down_on_its_nearest_face():
    """A box turned 30 degrees about x rests on the face that was 30 degrees from down."""
    v, _ = _box((-1, -0.5, -0.3), (1, 0.5, 0.3))
    tilted = v @ _turn_x(math.radians(30)).T
    turn = resting_turn(tilted, [tilted])
    rested = tilted @ turn.T
    assert np.allclose(turn @ turn.T, np.eye(3), atol=1e-9)
    assert np.sum(np.isclose(rested[:, 2], rested[:, 2].min(), atol=1e-5)) == 4
    # the rotation undid the tilt, not the 60 degrees to the next face
    assert math.isclose(math.degrees(math.acos((np.trace(turn) - 1) / 2)), 30.0, abs_tol=1e-3)


def test_a_top_heavy_body_on_a_small_foot_is_laid_where_it_is_stable():
    """A block standing on a foot under one end: its centre of mass is beyond the foot, so it
    does not stay on its base; the chosen face has the centre of mass well inside it."""
    foot = _box((0, 0, 0), (0.2, 1, 0.2))
    block = _box((0, 0, 0.2), (2, 1, 1))
    parts = [foot[0], block[0]]
    every = np.vstack(parts)
    turn = resting_turn(every, parts)
    assert not np.allclose(turn, np.eye(3))
    rested = [p @ turn.T for p in parts]
    weighted = [_hull_centroid(p) for p in rested]
    com = sum(c * w for c, w in weighted) / sum(w for _, w in weighted)
    low = np.vstack(rested)
    base = low[np.isclose(low[:, 2], low[:, 2].min(), atol=1e-5)]
    margin = REST_MARGIN * float(np.ptp(every, axis=0).max())
    assert base[:, 0].min() + margin <= com[0] <= base[:, 0].max() - margin
    assert base[:, 1].min() + margin <= com[1] <= base[:, 1].max() - margin


def test_a_body_stable_on_its_base_is_not_turned():
    v, _ = _box((0, 0, 0), (2, 1, 0.5))
    assert np.allclose(resting_turn(v, [v]), np.eye(3))


def test_every_source_is_one_catalog_item_with_a_licence():
    from grounding.catalog import load_catalog
    names = load_catalog().names
    assert all(s.item in names and s.licence for s in SOURCES)
    assert len({s.item for s in SOURCES}) == len(SOURCES)


def _stl(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    """A binary STL file of the triangles."""
    triangles = np.zeros(len(faces), STL_TRIANGLE)
    triangles["corners"] = vertices[faces]
    return b"\0" * 80 + np.uint32(len(faces)).tobytes() + triangles.tobytes()


def test_a_binary_stl_file_is_read_with_its_corners_shared():
    v, f = _box((0, 0, 0), (2, 1, 0.5))
    vertices, faces = read_stl(_stl(v, f))
    assert len(vertices) == 8 and len(faces) == 12
    assert np.allclose(vertices[faces], v[f])
    with pytest.raises(ValueError):
        read_stl(b"solid box\nfacet normal 0 0 1\n")


ASSETS = b"""<mujocoinclude><compiler angle="radian"/><asset>
<mesh file="../parts/slab.stl" name="base"/><mesh file="../parts/slab.stl" name="lid" scale="1 1 0.5"/>
</asset></mujocoinclude>"""
BODIES = b"""<mujocoinclude><body><geom mesh="base" pos="0 0 0.1"/><geom type="box" size="1 1 1"/>
<body pos="0 1 0.25"><joint type="hinge" axis="1 0 0"/><geom mesh="lid" euler="1.5707963 0 0" pos="0 0 1"/>
</body></body></mujocoinclude>"""


def test_an_mjcf_assembly_shuts_its_hinged_lid_onto_the_base():
    """A 2 x 2 x 0.2 slab as base, and as a lid standing up from a hinge on the base's back edge
    (half as thick): turned 90 degrees about the hinge, the lid lies on the base."""
    slab = _stl(*_box((-1, -1, -0.1), (1, 1, 0.1)))
    files = {"model/parts/slab.stl": slab}
    parts = assemble(BODIES, ASSETS, "model/objects", lambda path: files[path], 0.0)
    assert len(parts) == 2                                   # the box geom is no mesh
    (base, _), (lid, _) = parts
    assert np.allclose(base.min(axis=0), [-1, -1, 0]) and np.allclose(base.max(axis=0), [1, 1, 0.2])
    assert np.allclose(lid.min(axis=0), [-1, 0.95, 0.25]) and np.allclose(lid.max(axis=0), [1, 1.05, 2.25])
    shut = assemble(BODIES, ASSETS, "model/objects", lambda path: files[path], math.pi / 2)[1][0]
    assert np.allclose(shut.min(axis=0), [-1, -1, 0.2]) and np.allclose(shut.max(axis=0), [1, 1, 0.3])


METAWORLD_ROOT = meshes_dir() / "packages" / "metaworld"


@pytest.mark.skipif(not (METAWORLD_ROOT / source_for("laptop").path).is_file(),
                    reason="metaworld's laptop not fetched (run `make setup`)")
def test_metaworlds_laptop_is_assembled_closed():
    """The five parts with the lid shut: 40 x 31 x 5.1 cm (open, the lid stands 30 cm up)."""
    vertices, faces = read_source(source_for("laptop"), METAWORLD_ROOT)
    assert faces.max() < len(vertices)
    assert np.allclose(np.ptp(vertices, axis=0), [0.4, 0.308, 0.051], atol=0.002)
    licence = (METAWORLD_ROOT / LICENCE_FILES[METAWORLD]).read_text()
    assert licence.startswith("MIT License")
