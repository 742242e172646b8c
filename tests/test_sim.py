"""The SAPIEN simulation: real physics, real planner, small scenes, no mocks."""
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sapien")
pytest.importorskip("mplib")

from sim.assets import AssetsMissing, panda_paths  # noqa: E402

try:
    panda_paths()
except AssetsMissing as exc:  # pragma: no cover - set-up problem, not a test failure
    pytest.skip(f"{exc}", allow_module_level=True)

from grounding.catalog import load_catalog  # noqa: E402
from grounding.perception import DetectedObject, compare  # noqa: E402
from sim.bench import full_scene, wilson  # noqa: E402
from sim.grasping import (CLEAR_ENOUGH, MAX_SPAN, choose_grasp_kind, clearance,  # noqa: E402
                          grasp_candidates, held_points, span)
from sim.handover import HandoverSimulator, UnknownName, failure_kind, run_handover  # noqa: E402
from sim.layout import SECTOR_R, _corners, _overlap, footprint, sample_layout, user_layout  # noqa: E402
from sim.meshes import DECOMPOSITION, SOURCES, decompose, fit, load_body, obj_text, read_obj  # noqa: E402
from sim.perceive import perceive  # noqa: E402
from sim.scene import HOME_QPOS, TableScene, render_available  # noqa: E402

ITEMS = ["banana", "book", "cup", "apple", "remote", "donut"]
PROJECT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def sim():
    return HandoverSimulator(ITEMS, seed=0, quiet=True)


def test_scene_builds_physics_only():
    scene = TableScene(["banana", "bottle", "sports ball"], users=("host", "Furong", "Ana"),
                       seed=3, render=False, quiet=True)
    assert scene.camera is None and not scene.render
    assert [u.name for u in scene.users] == ["host", "Furong", "Ana"]
    assert len({(round(u.palm[0], 2), round(u.palm[1], 2)) for u in scene.users}) == 3
    scene.step(250)                       # one second: nothing moves by itself
    for truth in scene.ground_truth():
        r = math.hypot(*truth.centroid[:2])
        assert SECTOR_R[0] - 0.05 < r < SECTOR_R[1] + 0.06
        assert abs(truth.centroid[2] - truth.extents[2] / 2) < 0.005


def test_layout_is_seeded_and_non_overlapping():
    a = TableScene(ITEMS, seed=5, render=False, quiet=True)
    first = [p.xy for p in a.layout]
    a.reset(seed=6)
    a.reset(seed=5)
    assert [p.xy for p in a.layout] == first
    pts = np.array(first)
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1) + np.eye(len(pts))
    assert d.min() > 0.03


def test_every_scenario_is_laid_out_fast_within_reach_and_apart():
    catalog = load_catalog()
    for users in (("host", "Furong"), ("host", "Furong", "Ana")):
        people = user_layout(users)
        for k, scenario in enumerate(catalog.scenarios()):
            items = [catalog.item(name) for name in catalog.scene_of(scenario)]
            seed = 1000 + k
            started = time.perf_counter()
            places = sample_layout(items, seed, people)
            assert time.perf_counter() - started < 0.05
            assert places == sample_layout(items, seed, people)
            quads = [_corners(p.xy, p.yaw, np.array(footprint(it)) / 2 + 0.004)
                     for p, it in zip(places, items)]
            for a in range(len(quads)):
                r = math.hypot(*places[a].xy)
                assert 0.3 < r < 0.76, (scenario, items[a].name, r)
                for u in people:
                    assert math.dist(places[a].xy, u.palm[:2]) > 0.15
                for b in range(a):
                    assert not _overlap(quads[a], quads[b]), (scenario, items[a].name, items[b].name)


def test_grasps_that_keep_clear_of_neighbours_come_first():
    book = DetectedObject("book", (0.45, 0.0, 0.015), (0.15, 0.055, 0.03), 0.0, "red", (1, 0, 0), 0)
    # a tall box beside the book's middle: centred grasps put a finger against it
    box = DetectedObject("box", (0.46, 0.075, 0.05), (0.03, 0.03, 0.1), 0.0, "red", (1, 0, 0), 0)
    alone = grasp_candidates(book)
    assert clearance(alone[0], [box]) < CLEAR_ENOUGH
    first = grasp_candidates(book, [box])[0]
    assert first.kind == "top" and clearance(first, [box]) >= CLEAR_ENOUGH


def test_side_grasps_across_a_turned_box_too_wide_for_the_fingers_come_last():
    # upright (side grasp first), 7.2 cm long, turned 17 degrees off the radial grasp's closing axis
    bear = DetectedObject("teddy bear", (0.45, 0.0, 0.045), (0.072, 0.042, 0.09), math.pi / 2 - 0.3,
                          "brown", (0.5, 0.3, 0.1), 0)
    grasps = grasp_candidates(bear)
    wide = [span(g, bear) > MAX_SPAN for g in grasps]
    assert span(grasps[0], bear) <= MAX_SPAN and any(wide)
    assert wide == sorted(wide)        # every grasp the fingers close round comes first


def test_grasps_aim_at_the_perceived_points():
    # a 10 cm box whose points stand only at its ends (two legs, nothing between at the grasp
    # height): the centred top grasp would close on nothing
    x, y, z = np.meshgrid(np.arange(-0.05, 0.0501, 0.005), np.arange(-0.02, 0.0201, 0.005),
                          np.arange(0.0, 0.0401, 0.005), indexing="ij")
    pts = np.stack([x.ravel() + 0.45, y.ravel(), z.ravel()], axis=1)
    legs = pts[np.abs(pts[:, 0] - 0.45) >= 0.025]
    box = ((0.45, 0.0, 0.02), (0.10, 0.04, 0.04), 0.0, "red", (1, 0, 0), len(legs))
    seen = DetectedObject("stool", *box, surface=tuple(map(tuple, legs)))
    centred = grasp_candidates(DetectedObject("stool", *box))[0]   # no points: the box's centre
    assert np.allclose(centred.pose.p[:2], (0.45, 0.0)) and held_points(centred, seen) == 0
    first = grasp_candidates(seen)[0]
    assert first.kind == "top" and abs(first.pose.p[0] - 0.45) > 0.02 and held_points(first, seen) > 10


def test_wilson_interval_and_failure_categories():
    low, high = wilson(990, 1000)
    assert low == pytest.approx(0.9817, abs=1e-4) and high == pytest.approx(0.9946, abs=1e-4)
    assert wilson(0, 0) == (0.0, 1.0)
    assert failure_kind("") == ""
    assert failure_kind("perception did not find the cup") == "perception"
    assert failure_kind("unreachable: no grasp pose for cat is reachable") == "no reachable grasp"
    assert failure_kind("slip during lift (2.1 cm)") == "slipped"
    assert failure_kind("object fell off the table") == "dropped"
    assert failure_kind("released 12.0 cm from host's palm") == "off the palm"
    assert failure_kind("planning failed: RRTConnect Failed.") == "planning"


def test_ground_truth_object_list():
    scene = TableScene(ITEMS, seed=1, render=False, quiet=True)
    objs = perceive(scene, use_camera=False)
    assert sorted(o.name for o in objs) == sorted(ITEMS)
    assert all(o.source == "ground-truth" for o in objs)
    banana = next(o for o in objs if o.name == "banana")
    assert banana.colour == "yellow" and banana.extents[0] == pytest.approx(0.16)


@pytest.mark.skipif(not render_available(), reason="no Vulkan rendering device (run .ci/install-render.sh)")
def test_camera_perception_matches_ground_truth(sim):
    names = ["banana", "book", "cup", "apple", "remote", "donut", "bottle", "cat", "tie",
             "sports ball", "scissors", "clock"]
    sim.reset(seed=2, items=names)
    objs = perceive(sim.table, use_camera=True)
    report = compare(objs, sim.table.ground_truth())
    assert report["found"] == 12
    assert report["centroid_err_max_m"] < 0.01
    assert report["size_err_max_m"] < 0.02
    assert all(o.source == "camera" for o in objs)
    sim.reset(seed=0, items=ITEMS)


def _prism(outline: list[tuple[float, float]], height: float) -> tuple[np.ndarray, np.ndarray]:
    """A closed prism over a convex-or-not outline (fan-triangulated caps from its first corner)."""
    n = len(outline)
    v = np.array([(x, y, z) for z in (0.0, height) for x, y in outline], dtype=float)
    faces = [(0, k + 1, k) for k in range(1, n - 1)] + [(n, n + k, n + k + 1) for k in range(1, n - 1)]
    for k in range(n):
        j = (k + 1) % n
        faces += [(k, j, n + j), (k, n + j, n + k)]
    return v, np.array(faces, dtype=np.int64)


def test_a_mesh_is_fitted_to_the_catalog_size():
    """A y-up, turned, off-centre mesh comes out z-up, its long side along x, centred, with the
    item's catalog extents."""
    v, _ = _prism([(0, 0), (0.3, 0), (0.3, 0.05), (0, 0.05)], 0.1)
    yaw = 0.7
    rot = np.array([[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]])
    v = v @ rot.T + [2.0, -1.0, 0.5]
    y_up = v[:, [0, 2, 1]] * [1.0, 1.0, -1.0]          # z-up -> y-up
    fitted = fit(y_up, (0.12, 0.04, 0.03), y_up=True)
    assert np.allclose(fitted.max(axis=0) - fitted.min(axis=0), [0.12, 0.04, 0.03], atol=1e-6)
    assert np.allclose((fitted.max(axis=0) + fitted.min(axis=0)) / 2, 0.0, atol=1e-9)
    # the long side of the prism went to x: its corners sit on the box's x faces
    assert np.isclose(np.abs(fitted[:, 0]).max(), 0.06) and np.sum(np.isclose(np.abs(fitted[:, 0]), 0.06)) == 8


def test_obj_files_keep_their_parts(tmp_path):
    """Written parts read back as one mesh, and SAPIEN loads each part as its own convex shape."""
    import sapien
    a, fa = _prism([(0, 0), (1, 0), (1, 1), (0, 1)], 1.0)
    b, fb = _prism([(3, 0), (4, 0), (3.5, 1)], 0.5)
    path = tmp_path / "two.obj"
    path.write_text(obj_text([(a, fa), (b, fb)]))
    v, f = read_obj(path)
    assert np.allclose(v, np.vstack([a, b])) and len(f) == len(fa) + len(fb)
    quads = tmp_path / "quad.obj"
    quads.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4 -2 -1\n")
    assert read_obj(quads)[1].tolist() == [[0, 1, 2], [0, 2, 3], [0, 2, 3]]
    shapes = sapien.physx.PhysxCollisionShapeConvexMesh.load_multiple(
        str(path), np.ones(3, dtype=np.float32), sapien.physx.PhysxMaterial(1, 1, 0))
    assert len(shapes) == 2


def test_a_concave_mesh_is_decomposed_into_small_convex_parts():
    pytest.importorskip("coacd")
    v, f = _prism([(0, 0), (0.1, 0), (0.1, 0.02), (0.02, 0.02), (0.02, 0.1), (0, 0.1)], 0.03)
    parts = decompose(v, f)
    assert parts is not None and len(parts) >= 2       # an L is not one convex piece
    assert all(len(pv) <= DECOMPOSITION["max_ch_vertex"] for pv, _ in parts)
    every = np.vstack([pv for pv, _ in parts])
    assert np.allclose(every.min(axis=0), v.min(axis=0), atol=3e-3)
    assert np.allclose(every.max(axis=0), v.max(axis=0), atol=3e-3)


MESH_ITEMS = [s.item for s in SOURCES]


@pytest.mark.skipif(any(load_body(load_catalog().item(n)) is None for n in MESH_ITEMS),
                    reason="mesh bodies not built (run `make setup`)")
def test_mesh_items_get_their_bodies_and_rest_upright():
    from sapien.physx import PhysxCollisionShapeConvexMesh, PhysxRigidDynamicComponent
    scene = TableScene(MESH_ITEMS + ["banana"], seed=4, render=False, quiet=True)
    scene.step(250)
    for name in MESH_ITEMS:
        body = scene.bodies[name]
        rigid = scene.actors[name].find_component_by_type(PhysxRigidDynamicComponent)
        shapes = rigid.get_collision_shapes()
        assert all(isinstance(s, PhysxCollisionShapeConvexMesh) for s in shapes)
        assert len(shapes) == body.parts
        size = np.array(scene.item(name).size)
        assert np.allclose(body.surface.max(axis=0) - body.surface.min(axis=0), size, atol=0.004)
        assert abs(scene.object_pose(name).p[2] - size[2] / 2) < 0.006, name   # not toppled
    assert "banana" not in scene.bodies


def test_an_absent_mesh_body_leaves_the_primitive(tmp_path, monkeypatch, capsys):
    from sapien.physx import PhysxCollisionShapeCylinder, PhysxRigidDynamicComponent
    (tmp_path / "panda").symlink_to(panda_paths()[0].parent)
    monkeypatch.setenv("HANDOVER_CACHE", str(tmp_path))
    scene = TableScene(["cup", "banana"], seed=1, render=False)
    assert "no mesh body for" in capsys.readouterr().err and not scene.bodies
    rigid = scene.actors["cup"].find_component_by_type(PhysxRigidDynamicComponent)
    assert isinstance(rigid.get_collision_shapes()[0], PhysxCollisionShapeCylinder)


def test_screw_paths_are_timed_within_the_joint_limits():
    """The planner's TOPP replacement: the path's end reached, every joint within its limits."""
    from sim.skills import ACC_LIMIT, TIMESTEP, VEL_LIMIT, _Planner
    path = np.array([np.linspace(0, 0.8, 30) ** 1.5, np.linspace(0, -0.3, 30)] + [np.zeros(30)] * 5).T
    times, pos, vel, _, duration = _Planner.TOPP(None, path, TIMESTEP)
    assert np.allclose(pos[-1], path[-1]) and np.allclose(vel[-1], 0.0, atol=1e-6)
    assert np.abs(vel).max() <= VEL_LIMIT + 1e-6
    assert np.abs(np.diff(pos, axis=0)).max() <= VEL_LIMIT * TIMESTEP + 1e-6
    assert duration == pytest.approx(len(pos) * TIMESTEP)
    assert duration >= 2 * math.sqrt(path[-1, 0] / ACC_LIMIT) - TIMESTEP


def test_grasp_rule():
    assert choose_grasp_kind((0.16, 0.035, 0.035)) == "top"   # banana lying down
    assert choose_grasp_kind((0.03, 0.03, 0.18)) == "side"    # standing bottle


@pytest.mark.parametrize("item,to", [("banana", "Furong"), ("book", "host"),
                                     ("apple", "host"), ("remote", "Furong")])
def test_handover_succeeds(sim, item, to):
    sim.reset(seed=0)
    result = sim.handover(item, to)
    assert result.success, result.reason
    assert result.distance_m <= 0.08
    assert result.perception == ("camera" if sim.table.camera is not None else "ground-truth")
    assert 0 < result.sim_s < 40


def test_full_scene_handovers(sim):
    """A whole scenario (23 items, tight rows) on a tuning seed: an item of each row."""
    scene = list(full_scene(27))
    assert len(scene) == 23
    sim.reset(seed=27, items=scene)
    rows = {}
    for place in sim.table.layout:
        rows.setdefault(round(math.hypot(*place.xy), 2), place.name)
    assert len(rows) >= 3
    for k, item in enumerate(sorted(rows.values())):
        sim.reset(seed=27)
        result = sim.handover(item, ("host", "Furong")[k % 2])
        assert result.success, (item, result.reason)
    sim.reset(seed=0, items=ITEMS)


def test_a_neighbour_in_the_way_is_moved_aside(sim):
    """A handbag 1 cm beside the remote's whole length leaves no room for a finger: the robot
    puts the handbag down elsewhere, then hands the remote over."""
    sim.reset(seed=0, items=["remote", "handbag", "apple"])
    sim.table.place_item("remote", 0.45, 0.0)
    sim.table.place_item("handbag", 0.45, 0.055)
    sim.table.place_item("apple", 0.40, -0.30)
    sim.table.step(30)
    result = sim.handover("remote", "host")
    assert result.success, result.reason
    moved = np.linalg.norm(np.array(sim.table.object_pose("handbag").p[:2]) - [0.45, 0.055])
    assert moved > 0.05
    sim.reset(seed=0, items=ITEMS)


def test_a_move_rises_over_what_stands_between(sim):
    """A wall between two low hand poses blocks the straight path and the one through a point
    over the goal: the hand goes up from where it is, over and down, without RRT."""
    import sapien
    from sim.skills import _box_object
    sim.reset(seed=0, items=["apple"])
    sim.table.place_item("apple", 0.35, -0.45)
    skills = sim.skills
    skills._sync_planning_world([])
    world = skills.planner.planning_world
    world.add_object(_box_object("wall", np.array([0.15, 0.01, 0.09]), sapien.Pose([0.45, 0, 0.09])))
    skills.planner.acm.set_entry("table", "wall", True)
    try:
        down = sim.table.tcp_pose().q
        skills.begin(0)                      # IK's random restarts, seeded
        elbow_up = lambda found: min(found, key=lambda g: np.abs(g[:7] - HOME_QPOS[:7]).max())  # noqa: E731
        start = elbow_up(skills._ik(sapien.Pose([0.45, -0.2, 0.12], down)))
        goals = [elbow_up(skills._ik(sapien.Pose([0.45, 0.2, 0.12], down)))]
        sim.table.robot.set_qpos(start)
        sim.table.hold(start)
        sim.table.step(50)
        qpos = sim.table.qpos()
        assert not skills._free_line(qpos, goals[0])
        via = skills._above(goals[0], float(sim.table.tcp_pose().p[2]) + 0.15)
        assert not (skills._free_line(qpos, via) and skills._free_line(via, goals[0]))
        plan = skills._plan(goals, qpos, 1.0)
        assert set(plan) == {"status", "position", "velocity"}      # ours, not OMPL's
        state = qpos.copy()
        check = world.check_collision
        for row in plan["position"][::10]:
            state[:7] = row
            assert not skills.planner.check_for_collision(check, state)
    finally:
        world.remove_object("wall")
        sim.reset(seed=0, items=ITEMS)


def test_unreachable_item_fails_cleanly(sim):
    sim.reset(seed=0)
    sim.table.place_item("donut", 0.78, 0.62)     # far corner of the table, out of reach
    sim.table.step(20)
    result = sim.handover("donut", "host")
    assert not result.success
    assert result.reason.startswith(("unreachable", "planning failed"))
    assert result.failure in ("no reachable grasp", "planning") and result.attempts == 3
    # the simulator stays usable after a failure
    sim.reset(seed=0)
    assert sim.handover("banana", "host").success


def test_invalid_requests_raise_clear_errors(sim):
    with pytest.raises(UnknownName, match="unicorn"):
        sim.handover("unicorn", "host")
    with pytest.raises(UnknownName, match="Bob"):
        sim.handover("banana", "Bob")
    with pytest.raises(UnknownName):
        run_handover("unicorn", "host")
    result = sim.handover("bottle", "host")       # a catalog item not in this scene
    assert not result.success and "not on the table" in result.reason


def test_cli_json_line():
    harness = ("import argparse, sys; from agent.cli.sim_command import register; "
               "ap = argparse.ArgumentParser(); sub = ap.add_subparsers(dest='c', required=True); "
               "register(sub); a = ap.parse_args(); sys.exit(a.handler(a))")
    env = dict(os.environ, HANDOVER_NO_RENDER="1")
    out = subprocess.run([sys.executable, "-c", harness, "sim", "handover", "banana", "--to",
                          "Furong", "--json", "--items", "banana,cup"],
                         cwd=PROJECT, env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    assert len(lines) == 1
    data = json.loads(lines[0])
    assert set(data) == {"item", "to", "success", "reason", "detail", "attempts", "distance_m",
                         "sim_s", "wall_s", "cpu_s", "perception"}
    assert data["success"] is True and data["perception"] == "ground-truth"
    assert data["reason"] is None and data["detail"] == ""
    bad = subprocess.run([sys.executable, "-c", harness, "sim", "handover", "unicorn", "--to",
                          "host"], cwd=PROJECT, env=env, capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "unknown item" in bad.stderr and "Traceback" not in bad.stderr


def test_cli_bench_reports_the_interval():
    harness = ("import argparse, sys; from agent.cli.sim_command import register; "
               "ap = argparse.ArgumentParser(); sub = ap.add_subparsers(dest='c', required=True); "
               "register(sub); a = ap.parse_args(); sys.exit(a.handler(a))")
    env = dict(os.environ, HANDOVER_NO_RENDER="1")
    out = subprocess.run([sys.executable, "-c", harness, "sim", "bench", "--items", "apple",
                          "--trials", "1", "--no-perception"],
                         cwd=PROJECT, env=env, capture_output=True, text=True, timeout=180)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout.strip().splitlines()[-1])
    assert data["handovers"] == 2 and data["successes"] == 2
    assert data["wilson95"][0] < 1.0 == data["wilson95"][1]
    assert "95% Wilson interval" in out.stderr
    bad = subprocess.run([sys.executable, "-c", harness, "sim", "bench", "--seeds", "9-3"],
                         cwd=PROJECT, env=env, capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "--seeds" in bad.stderr
