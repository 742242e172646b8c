"""Direct commands on the simulated Panda (kulecki 3.2): an arm session over one HandoverSimulator.

    arm = ArmSession(HandoverSimulator(["cup", "book"]))
    arm.run(Step(Op.GRASP, item="cup"))          # -> ArmResult(True, "top grasp, 0.9 s", "cup")
    arm.run(Step(Op.PUT_DOWN, at=(0.45, 0.10)))  # or at=None: back where it was picked up
    arm.execute((Step(Op.GRASP, item="cup"), Step(Op.GIVE, to="Furong")))

The session remembers what is in the hand (held by friction between the fingers only: the
simulator never fixes it to the hand), where that object was picked up, and the saved
waypoints. An object handed to a person is taken by them and put back where it was picked
up, so the table is ready for the next command, as after a requested handover.
"""
from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sim.handover import SUCCESS_RADIUS, HandoverSimulator, UnknownName
from sim.layout import TABLE_X, TABLE_Y, _corners, _overlap
from sim.program import Op, Step, run_program
from sim.scene import HOME_QPOS
from sim.skills import HandoverFailed, Held

FINGERS_OPEN = 0.075       # finger opening (m, both) at or above which the gripper counts as open
PLACED_WITHIN = 0.03       # a put-down object rests within this of the spot (m)
TABLE_MARGIN = 0.04        # a spot this close to the table's edge is off the table
SPOT_CLEARANCE = 0.01      # free space around the object at a pointed spot


@dataclass(frozen=True)
class ArmResult:
    success: bool
    detail: str                # how it went ("top grasp, 0.9 s") or, on failure, why not
    held: str | None           # what is in the hand afterwards
    snapshot: str | None = None


def describe_handover(result) -> str:
    """One line for a HandoverResult: "delivered 3 cm from Furong's palm in 1.1 s" or the reason."""
    if not result.success:
        return result.reason or f"the {result.item} did not reach {result.to}'s palm"
    cm = result.distance_m * 100
    where = f"onto {result.to}'s palm" if cm < 0.5 else f"{cm:.0f} cm from {result.to}'s palm"
    return f"delivered {where} in {result.wall_s:.1f} s"


def _yaw(pose) -> float:
    rot = pose.to_transformation_matrix()[:3, :3]
    return math.atan2(rot[1, 0], rot[0, 0])


class ArmSession:
    """Direct commands on one simulator; `run` never raises for a physical failure."""

    def __init__(self, sim: HandoverSimulator):
        self.sim = sim
        self.skills = sim.skills
        self.held: Held | None = None
        self.waypoints: list[np.ndarray] = []
        self.halt = threading.Event()     # set from another thread: a running program stops
        self.running = False

    @property
    def holding(self) -> str | None:
        return self.held.item if self.held else None

    def _result(self, success: bool, detail: str, snapshot: str | None = None) -> ArmResult:
        return ArmResult(success, detail, self.holding, snapshot)

    # -- one step ---------------------------------------------------------------------------
    def run(self, step: Step) -> ArmResult:
        started = time.perf_counter()
        self.skills.begin()
        try:
            result = self._run(step)
        except UnknownName as exc:
            return self._result(False, str(exc))
        seconds = time.perf_counter() - started
        if result.success and seconds >= 0.1:  # the arm moved
            took = f"{seconds:.1f} s"
            result = ArmResult(True, f"{result.detail}, {took}" if result.detail else took,
                               result.held, result.snapshot)
        return result

    def _run(self, step: Step) -> ArmResult:
        if step.op is Op.GRASP:
            return self._grasp(step.item)
        if step.op is Op.GIVE:
            return self._give(step.to)
        if step.op is Op.PUT_DOWN:
            return self._put_down(step.at)
        if step.op is Op.GO_HOME:
            return self._move(HOME_QPOS, "already at home")
        if step.op is Op.MOVE_TO:
            if step.waypoint is None or not 1 <= step.waypoint <= len(self.waypoints):
                return self._result(False, f"there is no saved position {step.waypoint}")
            return self._move(self.waypoints[step.waypoint - 1], "already there")
        if step.op is Op.OPEN_GRIPPER:
            return self._open()
        if step.op is Op.CLOSE_GRIPPER:
            return self._close()
        return self._save()

    def _grasp(self, item: str) -> ArmResult:
        if self.held is not None:
            return self._result(False, f"I am already holding the {self.held.item}")
        if item not in self.sim.table.catalog.names:
            raise UnknownName(f"unknown item: {item!r}")
        if item not in self.sim.table.item_names:
            return self._result(False, f"the {item} is not on the table")
        try:
            self.skills.go_home()          # the head camera needs the arm out of its view
            self.held = self.skills.pick_up(item)
        except HandoverFailed as exc:
            self.skills.recover()
            return self._result(False, str(exc))
        return self._result(True, f"{self.held.grasp.kind} grasp")

    def _give(self, to: str) -> ArmResult:
        if self.held is None:
            return self._result(False, "I am not holding anything")
        if to not in self.sim.users:
            raise UnknownName(f"unknown user: {to!r} (users: {', '.join(self.sim.users)})")
        held = self.held
        try:
            self.skills.place(held, self.skills.palm_candidates(held, to), f"{to}'s palm")
        except HandoverFailed as exc:
            return self._failed_carry(exc)
        self.held = None
        self.sim.table.step(120)
        gap = self.sim.table.distance_to_palm(held.item, to)
        self._take_back(held)
        if gap > SUCCESS_RADIUS:
            return self._result(False, f"released {gap * 100:.1f} cm from {to}'s palm")
        where = f"onto {to}'s palm" if gap < 0.005 else f"{gap * 100:.0f} cm from {to}'s palm"
        return self._result(True, f"delivered {where}")

    def _put_down(self, at: tuple[float, float] | None) -> ArmResult:
        if self.held is None:
            return self._result(False, "I am not holding anything")
        held = self.held
        xy = (float(held.origin.p[0]), float(held.origin.p[1])) if at is None else (float(at[0]), float(at[1]))
        blocked = self._spot_problem(held, xy, 0.0 if at is None else SPOT_CLEARANCE)
        if blocked:
            return self._result(False, blocked)
        where = "where it was" if at is None else f"the spot ({xy[0]:.2f}, {xy[1]:.2f})"
        try:
            self.skills.place(held, self.skills.table_candidates(held, xy), where)
        except HandoverFailed as exc:
            return self._failed_carry(exc)
        self.held = None
        self.sim.table.step(60)
        pose = self.sim.table.object_pose(held.item)
        off = math.hypot(pose.p[0] - xy[0], pose.p[1] - xy[1])
        if pose.p[2] < -0.05 or off > PLACED_WITHIN:
            self._pick_up_fallen(held)
            return self._result(False, f"it came to rest {off * 100:.0f} cm from the spot")
        return self._result(True, f"{off * 100:.1f} cm from the spot")

    def _spot_problem(self, held: Held, xy: tuple[float, float], pad: float) -> str:
        """Why the held object cannot stand at xy (with `pad` free around it), or ""."""
        margin = TABLE_MARGIN + max(held.extents[:2]) / 2
        if not (TABLE_X[0] + margin <= xy[0] <= TABLE_X[1] - margin
                and TABLE_Y[0] + margin <= xy[1] <= TABLE_Y[1] - margin):
            return f"({xy[0]:.2f}, {xy[1]:.2f}) is not on the table"
        mine = _corners(xy, _yaw(held.origin), (held.extents[0] / 2 + pad, held.extents[1] / 2 + pad))
        for det in self.skills.perceive():
            if det.name == held.item or det.centroid[2] > 0.5:
                continue
            theirs = _corners(det.centroid[:2], det.yaw, (det.extents[0] / 2, det.extents[1] / 2))
            if _overlap(mine, theirs):
                return f"the {det.name or 'something'} is in the way there"
        return ""

    def _failed_carry(self, exc: HandoverFailed) -> ArmResult:
        """A give or put-down that did not happen: still holding it, or it slipped."""
        held = self.held
        if self.skills.still_holds(held):
            return self._result(False, f"{exc}; I am still holding the {held.item}")
        self.held = None
        self.skills.recover()
        self._pick_up_fallen(held)
        return self._result(False, str(exc))

    def _move(self, qpos: np.ndarray, there: str) -> ArmResult:
        if self.skills.at(qpos):
            return self._result(True, there)
        try:
            self.skills.carry_to_qpos(qpos, self.held)
        except HandoverFailed as exc:
            if self.held is not None and not self.skills.still_holds(self.held):
                self.held = None
            return self._result(False, str(exc))
        return self._result(True, "")

    def _open(self) -> ArmResult:
        if self.held is None and self._opening() >= FINGERS_OPEN:
            return self._result(True, "it was already open")
        held, self.held = self.held, None
        self.skills.open_gripper()
        if held is None:
            return self._result(True, "")
        self.sim.table.step(150)           # the object drops
        pose = self.sim.table.object_pose(held.item)
        self._pick_up_fallen(held)
        where = "onto the table" if pose.p[2] > -0.05 else "off the table (put back where it was)"
        return self._result(True, f"the {held.item} dropped {where}")

    def _close(self) -> ArmResult:
        if self.held is not None:
            return self._result(True, f"it is already closed on the {self.held.item}")
        if self._opening() < 0.005:
            return self._result(True, "it was already closed")
        self.skills.close_gripper()
        return self._result(True, "")

    def _save(self) -> ArmResult:
        self.waypoints.append(self.sim.table.qpos().copy())
        x, y, z = (float(v) for v in self.sim.table.tcp_pose().p)
        return self._result(True, f"position {len(self.waypoints)}: hand at ({x:.2f}, {y:.2f}, {z:.2f}) m")

    def _opening(self) -> float:
        return float(self.sim.table.qpos()[7:9].sum())

    # -- bookkeeping the simulated people do ------------------------------------------------
    def _take_back(self, held: Held) -> None:
        """The person takes what was handed over and puts it back where it was picked up."""
        p = held.origin.p
        self.sim.table.place_item(held.item, float(p[0]), float(p[1]), _yaw(held.origin))
        self.sim.table.step(30)

    def _pick_up_fallen(self, held: Held) -> None:
        """Something that fell off the table is picked up and put back where it was."""
        if self.sim.table.object_pose(held.item).p[2] < -0.05:
            self._take_back(held)

    # -- composites -------------------------------------------------------------------------
    def hand_over(self, item: str, to: str, render_dir: Path | None = None) -> ArmResult:
        """"Grasp A to B" from a request: put down whatever else is in the hand first."""
        if self.holding == item:
            return self.run(Step(Op.GIVE, to=to))
        if self.held is not None:
            put = self.run(Step(Op.PUT_DOWN))
            if not put.success:
                return put
        table = self.sim.table
        origin = table.object_pose(item) if item in table.item_names else None
        result = self.sim.handover(item, to, render_dir=render_dir)
        if origin is not None:  # taken by the person, back on the table for the next request
            table.place_item(item, float(origin.p[0]), float(origin.p[1]), _yaw(origin))
            table.step(30)
        return self._result(result.success, describe_handover(result),
                            result.snapshots[-1] if result.snapshots else None)

    def execute(self, program: tuple[Step, ...]) -> ArmResult:
        """Run the steps in order; stop at the first that fails, or when `halt` is set."""
        def run(step: Step) -> tuple[bool, str]:
            result = self.run(step)
            return result.success, result.detail
        self.halt.clear()
        self.running = True
        try:
            success, detail = run_program(program, run, self.halt.is_set)
        finally:
            self.running = False
        return self._result(success, detail)


def bench(scenes: int, size: int = 6) -> dict:
    """Every item of `scenes` seeded scenes: grasp, put back where it was, grasp, give to a user
    (alternating). Counts successes and neighbours knocked more than 1 cm out of place."""
    import statistics

    from rich.progress import Progress

    from grounding.catalog import load_catalog
    from sim.quiet import stdout_to_stderr

    names = list(load_catalog().names)
    counts = {op: [0, 0] for op in (Op.GRASP, Op.PUT_DOWN, Op.GIVE)}
    seconds, knocked = [], 0
    with Progress(transient=True) as progress:
        task = progress.add_task("grasp / put down / give", total=scenes * size)
        for seed in range(scenes):
            items = [str(x) for x in np.random.default_rng(seed).choice(names, size, replace=False)]
            with stdout_to_stderr():
                sim = HandoverSimulator(items, seed=seed, render=False, quiet=True)
            arm = ArmSession(sim)
            for k, item in enumerate(items):
                others = [n for n in items if n != item]
                before = {n: np.array(sim.table.object_pose(n).p) for n in others}
                plan = (Step(Op.GRASP, item=item), Step(Op.PUT_DOWN), Step(Op.GRASP, item=item),
                        Step(Op.GIVE, to=sim.users[k % len(sim.users)]))
                for step in plan:
                    started = time.perf_counter()
                    with stdout_to_stderr():
                        result = arm.run(step)
                    seconds.append(time.perf_counter() - started)
                    counts[step.op][0] += result.success
                    counts[step.op][1] += 1
                    if not result.success:
                        break
                knocked += sum(int(np.linalg.norm(sim.table.object_pose(n).p - before[n]) > 0.01) for n in others)
                if arm.held is not None or not result.success:  # start the next item afresh
                    sim.reset()
                    arm = ArmSession(sim)
                progress.advance(task)
    return {"scenes": scenes, "items": scenes * size,
            **{op.value: f"{ok}/{n}" for op, (ok, n) in counts.items()},
            "neighbours_knocked": knocked, "command_s_median": round(statistics.median(seconds), 2)}


if __name__ == "__main__":
    import argparse
    import json

    parser = argparse.ArgumentParser(description="Direct commands in simulation: success counts.")
    parser.add_argument("--scenes", type=int, default=10, help="seeded 6-item scenes (default 10)")
    print(json.dumps(bench(parser.parse_args().scenes)))
