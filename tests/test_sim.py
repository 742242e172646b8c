"""The SAPIEN simulation: real physics, real planner, small scenes, no mocks."""
import json
import math
import os
import subprocess
import sys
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

from grounding.perception import compare  # noqa: E402
from sim.grasping import choose_grasp_kind  # noqa: E402
from sim.handover import HandoverSimulator, UnknownName, run_handover  # noqa: E402
from sim.layout import SECTOR_R  # noqa: E402
from sim.perceive import perceive  # noqa: E402
from sim.scene import TableScene, render_available  # noqa: E402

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


def test_unreachable_item_fails_cleanly(sim):
    sim.reset(seed=0)
    sim.table.place_item("donut", 0.78, 0.62)     # far corner of the table, out of reach
    sim.table.step(20)
    result = sim.handover("donut", "host")
    assert not result.success
    assert result.reason.startswith(("unreachable", "planning failed"))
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
    assert set(data) == {"item", "to", "success", "distance_m", "sim_s", "wall_s", "perception"}
    assert data["success"] is True and data["perception"] == "ground-truth"
    bad = subprocess.run([sys.executable, "-c", harness, "sim", "handover", "unicorn", "--to",
                          "host"], cwd=PROJECT, env=env, capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "unknown item" in bad.stderr and "Traceback" not in bad.stderr
