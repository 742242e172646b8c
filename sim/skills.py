"""The Panda's skills on one TableScene: perceive, plan (mplib 0.2.1), move, grip, pick up, place.

Primitive skills (move_to_pose, move_to_qpos, open/close gripper, go_home) and two halves of a
handover, pick_up (-> Held) and place (onto a palm or the table); sim/handover.py composes them
into the handover task and sim/arm.py runs the direct commands on them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mplib
import numpy as np
import sapien

from grounding.perception import DetectedObject
from sim.grasping import (Grasp, finger_opening, grasp_candidates, palm_placements,
                          table_placements)
from sim.perceive import perceive
from sim.scene import HOME_QPOS, TIMESTEP, TableScene

FINGER_OPEN = 0.04
STEP_BUDGET = 9000               # per handover (36 s of simulated time)
PRE_GRASP = 0.10                 # approach distance
LIFT = 0.10
VEL_LIMIT, ACC_LIMIT = 2.1, 7.0  # rad/s, rad/s^2 for time parameterisation
HELD_PAD = 0.008                 # planner padding around a carried object
HELD_TOUCH_LINKS = ("panda_hand", "panda_leftfinger", "panda_rightfinger", "panda_hand_tcp")
DIRECT_STEP = 0.04               # rad: the straight path is checked for collisions this finely
DIRECT_TRIES = 3                 # goal configurations tried straight before RRT
NEAR = 0.6                       # rad: a straight motion's joints move at most this far
VIA_RISE = 0.15                  # a detour lifts the hand this far above where it is
ASIDE_NEAR = 0.15                # a neighbour this close may be moved aside to free a grasp
ASIDE_GAP = 0.03                 # ... to a spot with this much free room around it


class HandoverFailed(Exception):
    pass


def trapezoid(length: float, step: float) -> tuple[np.ndarray, np.ndarray]:
    """Distance along a path of `length` (in the largest joint's radians) and its rate, every
    `step` seconds, on a trapezoidal profile within VEL_LIMIT and ACC_LIMIT."""
    ramp = min(VEL_LIMIT / ACC_LIMIT, math.sqrt(length / ACC_LIMIT))
    top = ACC_LIMIT * ramp
    total = 2 * ramp + max(0.0, (length - ACC_LIMIT * ramp * ramp) / top)
    t = np.minimum(np.arange(1, int(np.ceil(total / step)) + 1) * step, total)
    s = np.where(t < ramp, 0.5 * ACC_LIMIT * t ** 2,
                 np.where(t > total - ramp, length - 0.5 * ACC_LIMIT * (total - t) ** 2,
                          0.5 * ACC_LIMIT * ramp ** 2 + top * (t - ramp)))
    ds = np.where(t < ramp, ACC_LIMIT * t, np.where(t > total - ramp, ACC_LIMIT * (total - t), top))
    return s, ds


class _Planner(mplib.Planner):
    """mplib's planner with its screw paths timed on the trapezoid of the straight motions:
    TOPP-RA took 10-15 ms a screw motion, about a tenth of a handover's wall time."""

    def TOPP(self, path, step=0.1, verbose=False):
        path = np.asarray(path, dtype=float)
        arc = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(path, axis=0)).max(axis=1))])
        if arc[-1] < 1e-9:
            return np.zeros(1), path[:1], np.zeros_like(path[:1]), np.zeros_like(path[:1]), 0.0
        s, ds = trapezoid(float(arc[-1]), step)
        pos = np.stack([np.interp(s, arc, path[:, j]) for j in range(path.shape[1])], axis=1)
        seg = np.clip(np.searchsorted(arc, s, side="right") - 1, 0, len(arc) - 2)
        slope = np.diff(path, axis=0) / np.maximum(np.diff(arc), 1e-12)[:, None]
        vel = slope[seg] * ds[:, None]
        times = np.arange(1, len(s) + 1) * step
        return times, pos, vel, np.zeros_like(vel), float(times[-1])


@dataclass(frozen=True)
class Held:
    """An object in the hand, as pick_up left it."""
    item: str
    grasp: "Grasp"
    grip_rel: sapien.Pose      # the object's true pose relative to the TCP on closing (slip check)
    rel: sapien.Pose           # the perceived box relative to the TCP (planning, placing)
    extents: tuple[float, float, float]
    origin: sapien.Pose        # where it was picked up (perceived centre and yaw)


def _mp(pose: sapien.Pose) -> mplib.Pose:
    return mplib.Pose(p=np.asarray(pose.p, dtype=float), q=np.asarray(pose.q, dtype=float))


def _box_object(name: str, half: np.ndarray, pose: sapien.Pose):
    from mplib.collision_detection import fcl
    geom = fcl.Box(*(2.0 * np.asarray(half, dtype=float)))
    return fcl.FCLObject(name, _mp(pose), [fcl.CollisionObject(geom)], [mplib.Pose()])


class PandaSkills:
    """The arm, its gripper and its planner's world (static scene + perceived objects)."""

    def __init__(self, table: TableScene):
        self.table = table
        self.planner = _Planner(
            urdf=str(self.table.urdf), srdf=str(self.table.srdf), move_group="panda_hand_tcp",
            joint_vel_limits=np.full(7, VEL_LIMIT), joint_acc_limits=np.full(7, ACC_LIMIT))
        for name, half, pose in self.table.static_boxes:
            pad = 0.0 if (name == "table" or "_palm" in name) else 0.01
            self.planner.planning_world.add_object(_box_object(name, half + pad, pose))
        self.planner.acm.set_entry("panda_link0", "table", True)
        # fingertips work close to the table top; PhysX handles the real contact
        for link in ("panda_leftfinger", "panda_rightfinger"):
            self.planner.acm.set_entry(link, "table", True)
        self._object_names: list[str] = []
        self._budget_left = STEP_BUDGET

    def perceive(self) -> list[DetectedObject]:
        return perceive(self.table)

    def _sync_planning_world(self, detections: list[DetectedObject], exclude: str = "") -> None:
        world = self.planner.planning_world
        for name in self._object_names:
            world.remove_object(name)
        self._object_names = []
        self._target_obstacle(None)
        for det in detections:
            if det.name == exclude:
                continue
            name = f"obj:{det.name}"
            world.add_object(self._det_box(name, det))
            self.planner.acm.set_entry("table", name, True)
            self._object_names.append(name)

    @staticmethod
    def _det_box(name: str, det: DetectedObject, pad: float = 0.006):
        pose = sapien.Pose(det.centroid, [math.cos(det.yaw / 2), 0, 0, math.sin(det.yaw / 2)])
        return _box_object(name, np.array(det.extents) / 2 + pad, pose)

    def _target_obstacle(self, det: DetectedObject | None) -> None:
        """Show the target to the planner (moving to the pre-grasp) or hide it (grasping)."""
        world = self.planner.planning_world
        if "target" in world.get_object_names():
            world.remove_object("target")
        if det is not None:
            world.add_object(self._det_box("target", det, pad=0.01))
            self.planner.acm.set_entry("table", "target", True)

    # ---- primitive skills -----------------------------------------------------------
    def _spend(self, n: int) -> None:
        self._budget_left -= n
        if self._budget_left < 0:
            raise HandoverFailed("step budget exceeded")

    def _follow(self, plan: dict) -> None:
        pos, vel = plan["position"], plan["velocity"]
        self._spend(len(pos))
        arm = self.table.arm_joints
        robot = self.table.robot
        for i in range(len(pos)):
            for j, joint in enumerate(arm):
                joint.set_drive_target(float(pos[i][j]))
                joint.set_drive_velocity_target(float(vel[i][j]))
            self.table.scene.step()
        self.table._steps += len(pos)
        for j, joint in enumerate(arm):
            joint.set_drive_velocity_target(0.0)
        target = np.asarray(pos[-1])
        for k in range(150):   # settle on the last waypoint (bounded)
            self.table.scene.step()
            self.table._steps += 1
            if np.abs(robot.get_qpos()[:7] - target).max() < 2e-3:
                break
        self._spend(k + 1)

    def move_to_pose(self, pose: sapien.Pose, screw: bool = False, planning_time: float = 1.0,
                     goals: list[np.ndarray] | None = None) -> None:
        """Move the TCP to a world pose (straight screw motion, or a collision-free path to one
        of `goals`, the configurations there if known)."""
        qpos = self.table.qpos()
        if screw:
            plan = self.planner.plan_screw(_mp(pose), qpos, time_step=TIMESTEP)
            # a joint limit or a graze on the way: straight in joint space instead, never an
            # RRT detour (the target, or an object in the hand, is not in the planner's world)
            if plan["status"] != "Success":
                plan = self._near(pose, qpos)
            if plan is None:
                raise HandoverFailed("planning failed: straight motion (screw plan failed)")
        else:
            if goals is None:
                status, goals = self.planner.IK(_mp(pose), qpos, n_init_qpos=12)
                if status != "Success":
                    raise HandoverFailed(f"unreachable: {status}")
            plan = self._plan(goals, qpos, planning_time)
        if len(plan["position"]):
            self._follow(plan)

    def move_to_qpos(self, qpos: np.ndarray, planning_time: float = 1.0) -> None:
        now = self.table.qpos()
        goal = now.copy()
        goal[:7] = np.asarray(qpos, dtype=float)[:7]
        plan = self._plan([goal], now, planning_time)
        if len(plan["position"]):
            self._follow(plan)

    def _plan(self, goals: list[np.ndarray], qpos: np.ndarray, planning_time: float) -> dict:
        """A path to the nearest goal configuration: straight in joint space when that is free,
        else straight through a configuration with the hand higher up over the goal (a few ms
        each), else RRT (OMPL; a third of a second or more in a full scene)."""
        nearest = sorted(goals, key=lambda g: np.abs(g[:7] - qpos[:7]).max())[:DIRECT_TRIES]
        for goal in nearest:
            if self._free_line(qpos, goal):
                return self._timed([qpos, goal])
        high = max(float(self.table.tcp_pose().p[2]), 0.0) + VIA_RISE
        for goal in nearest:
            via = self._above(goal, high)
            if via is None:
                continue
            if self._free_line(qpos, via) and self._free_line(via, goal):
                return self._timed([qpos, via, goal])
        # up from here first, then over to above the goal (a carry from a low lift otherwise
        # swept the held object through the neighbours and needed RRT, 0.3-1 s)
        rise = self._above(qpos, high)
        if rise is not None and self._free_line(qpos, rise):
            for goal in nearest:
                via = self._above(goal, high)
                if via is not None and self._free_line(rise, via) and self._free_line(via, goal):
                    return self._timed([qpos, rise, via, goal])
        plan = self.planner.plan_qpos(goals, qpos, time_step=TIMESTEP, planning_time=planning_time)
        if plan["status"] != "Success":
            raise HandoverFailed(f"planning failed: {plan['status']}")
        return plan

    def _near(self, pose: sapien.Pose, qpos: np.ndarray) -> dict | None:
        """A straight joint-space path to a configuration at the pose close to this one."""
        status, goals = self.planner.IK(_mp(pose), qpos, n_init_qpos=12)
        if status != "Success":
            return None
        for goal in sorted(goals, key=lambda g: np.abs(g[:7] - qpos[:7]).max())[:DIRECT_TRIES]:
            if np.abs(goal[:7] - qpos[:7]).max() < NEAR and self._free_line(qpos, goal):
                return self._timed([qpos, goal])
        return None

    def _above(self, goal: np.ndarray, z: float) -> np.ndarray | None:
        """A configuration near goal with the hand, as oriented there, at height z above it."""
        model = self.planner.pinocchio_model
        full = np.asarray(goal, dtype=float).copy()
        model.compute_forward_kinematics(full)
        pose = model.get_link_pose(self.planner.move_group_link_id)
        p = np.asarray(pose.p, dtype=float).copy()
        p[2] = max(p[2], z)
        status, found = self.planner.IK(mplib.Pose(p=p, q=pose.q), full, n_init_qpos=1)
        if status != "Success":
            return None
        via = np.asarray(found[0], dtype=float).copy()
        via[7:] = full[7:]
        return via

    def _free_line(self, qpos: np.ndarray, goal: np.ndarray) -> bool:
        """The straight joint-space path from qpos to goal is collision-free (checked every
        DIRECT_STEP)."""
        start, end = np.asarray(qpos[:7], dtype=float), np.asarray(goal[:7], dtype=float)
        n = max(2, int(np.ceil(np.abs(end - start).max() / DIRECT_STEP)) + 1)
        state = np.asarray(qpos, dtype=float).copy()
        check = self.planner.planning_world.check_collision
        for t in np.linspace(0.0, 1.0, n)[1:]:
            state[:7] = start + t * (end - start)
            if self.planner.check_for_collision(check, state):
                return False
        return True

    @staticmethod
    def _timed(corners: list[np.ndarray]) -> dict:
        """Time the straight joint-space path through these configurations: each stretch on a
        trapezoidal velocity profile within the joint limits, sampled every TIMESTEP."""
        corners = [np.asarray(c[:7], dtype=float) for c in corners]
        pos, vel = [], []
        for a, b in zip(corners[:-1], corners[1:]):
            span = float(np.abs(b - a).max())
            if span < 1e-6:
                continue
            s, ds = trapezoid(span, TIMESTEP)
            pos.append(a + (s / span)[:, None] * (b - a))
            vel.append((ds / span)[:, None] * (b - a))
        if not pos:
            return {"status": "Success", "position": np.zeros((0, 7)), "velocity": np.zeros((0, 7))}
        return {"status": "Success", "position": np.vstack(pos), "velocity": np.vstack(vel)}

    def set_gripper(self, width_each: float, steps: int = 90) -> float:
        """Drive both fingers to width_each (0..0.04 m); returns the final finger opening."""
        start = float(np.asarray(self.table.finger_joints[0].drive_target).reshape(-1)[0])
        ramp = max(steps // 2, 1)
        self._spend(steps)
        for k in range(steps):   # ramp the target: no slap when releasing
            target = start + (float(width_each) - start) * min(1.0, (k + 1) / ramp)
            for joint in self.table.finger_joints:
                joint.set_drive_target(target)
                joint.set_drive_velocity_target(0.0)
            self.table.step(1)
        return float(self.table.qpos()[7:9].sum())

    def open_gripper(self) -> float:
        return self.set_gripper(FINGER_OPEN, steps=60)

    def close_gripper(self) -> float:
        return self.set_gripper(0.0, steps=100)

    def at(self, qpos: np.ndarray) -> bool:
        return bool(np.abs(self.table.qpos()[:7] - np.asarray(qpos)[:7]).max() < 0.01)

    def go_home(self) -> None:
        if not self.at(HOME_QPOS):
            self.move_to_qpos(HOME_QPOS)

    def carry_to_qpos(self, qpos: np.ndarray, held: Held | None) -> None:
        """Move the arm to qpos; with an object in the hand the planner keeps it clear too."""
        if held is not None:
            self._attach_held(np.array(held.extents) + 2 * HELD_PAD, held.rel)
        try:
            self.move_to_qpos(qpos)
            if held is not None:
                self._check_held(held.item, held.grip_rel, "the move")
        finally:
            self._detach_all()

    def still_holds(self, held: Held) -> bool:
        """The object is still between the fingers where it was gripped."""
        try:
            self._check_held(held.item, held.grip_rel, "")
        except HandoverFailed:
            return False
        return True

    # ---- pick up and place ----------------------------------------------------------
    def _ik(self, pose: sapien.Pose, fingers: float | None = None) -> list[np.ndarray] | None:
        """Collision-free arm configurations at the pose (the fingers opened to `fingers` each,
        else as they are), or None."""
        qpos = self.table.qpos()
        if fingers is not None:
            qpos[7:9] = fingers
        status, goals = self.planner.IK(_mp(pose), qpos, n_init_qpos=12)
        return goals if status == "Success" else None

    def _ik_ok(self, pose: sapien.Pose, fingers: float | None = None) -> bool:
        return self._ik(pose, fingers) is not None

    def _relative(self, name: str) -> sapien.Pose:
        return self.table.tcp_pose().inv() * self.table.object_pose(name)

    def _check_held(self, name: str, grip_rel: sapien.Pose, stage: str) -> None:
        pose = self.table.object_pose(name)
        if pose.p[2] < -0.05:
            raise HandoverFailed(f"object fell off the table during {stage}")
        drift = np.linalg.norm((self._relative(name).p - grip_rel.p))
        if drift > 0.03:
            raise HandoverFailed(f"slip during {stage} ({drift * 100:.1f} cm)")

    def _pick(self, det: DetectedObject, others: list[DetectedObject], skip: int = 0) -> Grasp:
        """Move the open hand into the first reachable grasp after `skip` reachable ones (those
        skipped come last, so a retry changes the grasp when there is another)."""
        tried: list[str] = []
        skipped: list[tuple[Grasp, list[np.ndarray]]] = []
        for grasp in grasp_candidates(det, others):
            opening = finger_opening(grasp.width)
            self._target_obstacle(None)
            if not self._ik_ok(grasp.pose, opening):
                tried.append(f"{grasp.kind}: no IK")
                continue
            self._target_obstacle(det)     # the path to the pre-grasp must not sweep the target
            pre = self._ik(self._pre_grasp(grasp), opening)
            if pre is None:
                tried.append(f"{grasp.kind}: no IK")
                continue
            pre = self._straight_in(grasp, pre, opening)
            if pre is None:
                tried.append(f"{grasp.kind}: no straight approach")
                continue
            if len(skipped) < skip:
                skipped.append((grasp, pre))
                continue
            if self._enter(grasp, pre, det, tried):
                return grasp
        for grasp, pre in skipped:
            if self._enter(grasp, pre, det, tried):
                return grasp
        self._target_obstacle(None)
        if tried and all("no IK" in t for t in tried):
            raise HandoverFailed(f"unreachable: no grasp pose for {det.name} is reachable")
        raise HandoverFailed("planning failed: " + "; ".join(tried[-2:]))

    def _straight_in(self, grasp: Grasp, pre: list[np.ndarray], fingers: float) -> list[np.ndarray] | None:
        """A pre-grasp configuration (as a list) from which the hand can move straight into the
        grasp and then lift (with a margin), the target hidden from the planner as it is then."""
        self._target_obstacle(None)
        # the nearest to home first: IK's random restarts also find arms reaching round
        for goal in sorted(pre, key=lambda g: np.abs(g[:7] - HOME_QPOS[:7]).max())[:DIRECT_TRIES]:
            start = np.asarray(goal, dtype=float).copy()
            start[7:9] = fingers
            into = self.planner.plan_screw(_mp(grasp.pose), start, time_step=TIMESTEP)
            if into["status"] != "Success":
                continue
            # and from there straight up with the object (near a joint limit it cannot)
            there = start.copy()
            there[:7] = into["position"][-1]
            there[7:9] = grasp.width / 2   # closed on the object
            up = sapien.Pose(grasp.pose.p + [0, 0, LIFT + 0.02], grasp.pose.q)
            if self.planner.plan_screw(_mp(up), there, time_step=TIMESTEP)["status"] == "Success":
                return [goal]
        return None

    @staticmethod
    def _pre_grasp(grasp: Grasp) -> sapien.Pose:
        return sapien.Pose(grasp.pose.p - grasp.approach * PRE_GRASP
                           + (0, 0, 0.03 if grasp.kind == "side" else 0.0), grasp.pose.q)

    def _enter(self, grasp: Grasp, pre: list[np.ndarray], det: DetectedObject,
               tried: list[str]) -> bool:
        """Open the fingers, go to the pre-grasp (one of the configurations `pre`) and straight
        in; False (and back off) if blocked."""
        try:
            self.set_gripper(finger_opening(grasp.width), steps=60)
            self._target_obstacle(det)
            self.move_to_pose(self._pre_grasp(grasp), goals=pre)
            self._target_obstacle(None)
            self.move_to_pose(grasp.pose, screw=True)
            off = np.linalg.norm(self.table.tcp_pose().p - grasp.pose.p)
            if off > 0.015:   # stopped on the object or a neighbour
                raise HandoverFailed(f"approach blocked ({off * 100:.1f} cm short)")
        except HandoverFailed as exc:
            if "step budget" in str(exc):
                raise
            tried.append(f"{grasp.kind}: {exc}")
            self._target_obstacle(None)
            self._back_off()
            return False
        self._target_obstacle(None)
        return True

    def _back_off(self) -> None:
        """After a failed approach: rise a little and go home (best effort)."""
        try:
            up = self.table.tcp_pose()
            self.move_to_pose(sapien.Pose(up.p + [0, 0, 0.08], up.q), screw=True)
        except HandoverFailed:
            pass
        try:
            self.go_home()
        except HandoverFailed:
            pass

    def begin(self, attempt: int = 0) -> None:
        """Before each handover (each try of one) or direct command: a fresh step budget, a
        planner seeded by the layout and the try."""
        mplib.set_global_seed(int(self.table.seed) * 1009 + 17 + 7919 * attempt)
        self._budget_left = STEP_BUDGET

    def pick_up(self, item: str, skip: int = 0, clear_way: bool = True) -> Held:
        """Perceive, grasp `item` (after `skip` feasible grasps; one retry with the next grasp;
        if no grasp is free and `clear_way`, after moving the nearest neighbour aside) and lift
        it; raises HandoverFailed."""
        if item not in self.table.item_names:
            raise HandoverFailed(f"{item} is not on the table")
        dets = self.perceive()
        target = next((d for d in dets if d.name == item), None)
        if target is None:
            raise HandoverFailed(f"perception did not find the {item}")
        for attempt in range(2):
            self._sync_planning_world(dets, exclude=item)
            try:
                grasp = self._pick(target, [d for d in dets if d.name != item], skip=skip + attempt)
            except HandoverFailed as exc:
                if not clear_way or "step budget" in str(exc):
                    raise
                clear_way = False
                self._move_aside(target, dets, exc)
                dets = self.perceive()
                target = next((d for d in dets if d.name == item), None)
                if target is None:
                    raise HandoverFailed(f"perception did not find the {item}") from exc
                self._sync_planning_world(dets, exclude=item)
                grasp = self._pick(target, [d for d in dets if d.name != item], skip=skip + attempt)
            opening = self.close_gripper()
            if opening >= 0.25 * grasp.width:
                break
            missed = f"grasp missed the {item} (fingers closed to {opening * 1000:.0f} mm)"
            if attempt == 1:
                raise HandoverFailed(missed)
            # retry once: back off, look again (the object may have moved), next grasp
            self.open_gripper()
            self._back_off()
            dets = self.perceive()
            target = next((d for d in dets if d.name == item), None)
            if target is None or target.centroid[2] < -0.05:
                raise HandoverFailed(missed)
        grip_rel = self._relative(item)
        lift = self.table.tcp_pose()
        try:
            self.move_to_pose(sapien.Pose(lift.p + [0, 0, LIFT], lift.q), screw=True)
        except HandoverFailed:   # half as high is enough to carry it away
            self.move_to_pose(sapien.Pose(lift.p + [0, 0, LIFT / 2], lift.q), screw=True)
        self._check_held(item, grip_rel, "lift")
        obj_pose = sapien.Pose(target.centroid, [math.cos(target.yaw / 2), 0, 0, math.sin(target.yaw / 2)])
        return Held(item, grasp, grip_rel, lift.inv() * obj_pose, target.extents, obj_pose)

    def _move_aside(self, target: DetectedObject, dets: list[DetectedObject],
                    why: HandoverFailed) -> None:
        """No grasp on the target is free: put its nearest neighbour down on a free spot of the
        table (raises `why` when there is no neighbour close enough or no spot for it)."""
        others = [d for d in dets if d.name != target.name]
        if not others:
            raise why
        blocker = min(others, key=lambda d: math.dist(d.centroid[:2], target.centroid[:2]))
        if math.dist(blocker.centroid[:2], target.centroid[:2]) > ASIDE_NEAR:
            raise why
        spot = self._free_spot(blocker, target, others)
        if spot is None:
            raise why
        held = self.pick_up(blocker.name, clear_way=False)
        self.place(held, self.table_candidates(held, spot), "a free spot on the table")
        self.table.step(30)

    def _free_spot(self, obj: DetectedObject, target: DetectedObject,
                   others: list[DetectedObject]) -> tuple[float, float] | None:
        """The free spot within the rows' reach nearest to obj, as far from every other perceived
        box as a grasp there needs (its footprint's and theirs' half diagonals + 3 cm), and away
        from the target and the palms."""
        r, a = np.meshgrid(np.arange(0.32, 0.72, 0.02), np.radians(np.arange(-70.0, 70.1, 2.5)))
        spots = np.stack([(r * np.cos(a)).ravel(), (r * np.sin(a)).ravel()], axis=1)
        size = math.hypot(*obj.extents[:2]) / 2 + ASIDE_GAP
        ok = np.ones(len(spots), dtype=bool)
        for det in others + [target]:
            if det.name != obj.name:
                keep = size + math.hypot(*det.extents[:2]) / 2
                keep += PRE_GRASP if det.name == target.name else 0.0   # the hand goes there next
                ok &= np.linalg.norm(spots - np.array(det.centroid[:2]), axis=1) > keep
        for user in self.table.users:
            ok &= np.linalg.norm(spots - np.array(user.palm[:2]), axis=1) > 0.15 + size
        if not ok.any():
            return None
        spots = spots[ok]
        best = spots[np.argmin(np.linalg.norm(spots - np.array(obj.centroid[:2]), axis=1))]
        return float(best[0]), float(best[1])

    def place(self, held: Held, candidates: list[tuple[sapien.Pose, np.ndarray]], where: str) -> None:
        """Carry the held object to the first reachable (TCP pose, approach) candidate, release it,
        retreat and go home; raises HandoverFailed (the object still in the hand unless it slipped)."""
        item, rel = held.item, held.rel
        l, w, h = held.extents
        # the carry plans around a padded box; the final descent onto the palm uses a
        # slightly smaller one (it has to come within millimetres of the plate and rims)
        small = [max(l - 0.01, 0.01), max(w - 0.01, 0.01), max(h - 0.01, 0.01)]
        big = [l + 2 * HELD_PAD, w + 2 * HELD_PAD, h + 2 * HELD_PAD]
        self._attach_held(big, rel)
        placed = False
        errors = []
        for place, approach in candidates:
            pre = sapien.Pose(place.p + [0, 0, 0.08], place.q)
            self._attach_held(small, rel)
            ok = self._ik_ok(place)
            self._attach_held(big, rel)
            if not (ok and self._ik_ok(pre)):
                errors.append("no IK")
                continue
            try:
                self.move_to_pose(pre, planning_time=1.5)
                self._check_held(item, held.grip_rel, "carry")
                self._attach_held(small, rel)
                self.move_to_pose(place, screw=True)
            except HandoverFailed as exc:
                if "slip" in str(exc) or "fell" in str(exc):
                    raise
                errors.append(str(exc))
                continue
            placed = True
            break
        if not placed:
            self._detach_all()
            kind = "unreachable" if all(e == "no IK" for e in errors) else "planning failed"
            raise HandoverFailed(f"{kind}: cannot bring the {item} to {where} "
                                 f"({'; '.join(errors[-2:])})")
        # release gently: open just clear of the object, let it settle, then open fully
        self.set_gripper(min(FINGER_OPEN, held.grasp.width / 2 + 0.012), steps=150)
        self.table.step(60)
        self._spend(60)
        self._detach_all()
        self.open_gripper()
        tcp = self.table.tcp_pose()
        released = tcp * rel                  # where the robot believes it released the object
        back = approach
        try:
            self.move_to_pose(sapien.Pose(tcp.p - back * 0.10, tcp.q), screw=True)
        except HandoverFailed:
            pass
        # the delivered object is now an obstacle on the way home
        name = f"obj:{item}"
        self.planner.planning_world.add_object(_box_object(name, np.array([l, w, h]) / 2 + 0.01, released))
        self._object_names.append(name)
        if back[2] > -0.5:   # retreated sideways: also rise before going home
            try:
                tcp = self.table.tcp_pose()
                self.move_to_pose(sapien.Pose(tcp.p + [0, 0, 0.08], tcp.q), screw=True)
            except HandoverFailed:
                pass
        try:
            self.go_home()
        except HandoverFailed:   # delivered all the same; the next motion starts from here
            pass

    def recover(self) -> None:
        """After a failure: let go of anything attached, open, rise and go home (best effort)."""
        self._detach_all()
        try:
            self.open_gripper()
            self._back_off()
        except HandoverFailed:
            pass

    def palm_candidates(self, held: Held, to: str) -> list[tuple[sapien.Pose, np.ndarray]]:
        return palm_placements(held.grasp, self.table.user(to), held.extents, self.table.tcp_pose(),
                               held.rel)

    def table_candidates(self, held: Held, xy: tuple[float, float]) -> list[tuple[sapien.Pose, np.ndarray]]:
        return table_placements(held.extents[2], xy, self._relative(held.item),
                                self.table.object_pose(held.item))

    def _attach_held(self, size, rel: sapien.Pose) -> None:
        """Attach the held object's box to the TCP; it may touch the hand and the fingers.

        (mplib's auto touch_links only allows the links that collide at attach time, so a
        box turned against the finger axis, e.g. a round object closed on at any yaw, made
        every IK at the palm fail with a finger-box "collision".)
        """
        from mplib.collision_detection import fcl
        self.planner.planning_world.attach_object(
            "held", fcl.Box(np.asarray(size, dtype=float)), self.planner.robot.get_name(),
            self.planner.move_group_link_id, _mp(rel), list(HELD_TOUCH_LINKS))

    def _detach_all(self) -> None:
        world = self.planner.planning_world
        for name in list(world.get_object_names()):
            if world.is_object_attached(name):
                world.detach_object(name, True)
