""""Grasp A to B": perceive, plan (mplib 0.2.1), grasp with friction, carry, release on B's palm.

    from sim.handover import HandoverSimulator, run_handover
    sim = HandoverSimulator(["banana", "cup", "book"])     # build once, keep alive
    result = sim.handover("banana", "Furong")              # -> HandoverResult
    sim.reset()                                            # restore the layout

The simulator is structured as primitive skills (move_to_pose, move_to_qpos, open/close
gripper, go_home) and two halves of a handover, pick_up (-> Held) and place (onto a palm or the
table), composed by `handover`; sim/arm.py runs the direct commands on the same parts.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import mplib
import numpy as np
import sapien

from grounding.perception import DetectedObject
from sim.perceive import perceive
from sim.scene import HOME_QPOS, PALM_RIM, PALM_RIM_T, PALM_SIZE, TIMESTEP, TableScene

SUCCESS_RADIUS = 0.08            # object within this of the palm's surface
FINGER_OPEN = 0.04
STEP_BUDGET = 9000               # per handover (36 s of simulated time)
PRE_GRASP = 0.10                 # approach distance
LIFT = 0.10
VEL_LIMIT, ACC_LIMIT = 1.6, 2.5  # rad/s, rad/s^2 for time parameterisation
HELD_PAD = 0.008                 # planner padding around a carried object
PUT_DOWN_GAP = 0.006             # a put-down object is released this far above the table
HELD_TOUCH_LINKS = ("panda_hand", "panda_leftfinger", "panda_rightfinger", "panda_hand_tcp")


class UnknownName(KeyError):
    """An item or user the catalog / scene does not know."""

    def __str__(self) -> str:  # KeyError quotes its message; keep it plain
        return str(self.args[0]) if self.args else ""


class HandoverFailed(Exception):
    pass


@dataclass(frozen=True)
class HandoverResult:
    item: str
    to: str
    success: bool
    distance_m: float
    sim_s: float
    wall_s: float
    perception: str                       # "camera" | "ground-truth"
    reason: str = ""
    grasp: str = ""                       # "top" | "side" | ""
    snapshots: tuple[str, ...] = field(default_factory=tuple)

    def as_dict(self) -> dict:
        return {"item": self.item, "to": self.to, "success": self.success,
                "distance_m": round(self.distance_m, 4), "sim_s": round(self.sim_s, 3),
                "wall_s": round(self.wall_s, 3), "perception": self.perception}


@dataclass(frozen=True)
class Held:
    """An object in the hand, as pick_up left it."""
    item: str
    grasp: "Grasp"
    grip_rel: sapien.Pose      # the object's true pose relative to the TCP on closing (slip check)
    rel: sapien.Pose           # the perceived box relative to the TCP (planning, placing)
    extents: tuple[float, float, float]
    origin: sapien.Pose        # where it was picked up (perceived centre and yaw)


@dataclass(frozen=True)
class Grasp:
    kind: str                  # "top" | "side"
    pose: sapien.Pose          # TCP pose at the grasp
    approach: np.ndarray       # unit vector, direction the TCP moves into the grasp
    width: float               # object width across the fingers
    tcp_height: float          # TCP height above the object's bottom


def _rot_to_quat(m: np.ndarray) -> np.ndarray:
    return sapien.Pose(np.vstack([np.hstack([m, np.zeros((3, 1))]), [0, 0, 0, 1]])).q


def _tcp_rotation(kind: str, direction: float, roll: int = 1) -> np.ndarray:
    """TCP frame: z = approach, y = finger closing axis. direction = yaw of y (top) or of z (side)."""
    if kind == "top":
        y = np.array([math.cos(direction), math.sin(direction), 0.0])
        z = np.array([0.0, 0.0, -1.0])
    else:
        z = np.array([math.cos(direction), math.sin(direction), 0.0])
        y = roll * np.array([-z[1], z[0], 0.0])
    x = np.cross(y, z)
    return np.stack([x, y, z], axis=1)


def choose_grasp_kind(extents: tuple[float, float, float]) -> str:
    """Kulecki 3.7: top grasp unless the box's height is clearly its largest dimension."""
    l, w, h = extents
    return "side" if (h > 1.15 * max(l, w) and h > 0.07) else "top"


def grasp_candidates(det: DetectedObject, table_z: float = 0.0) -> list[Grasp]:
    """Grasps for a perceived box, best first (rule choice first, the other kind after)."""
    l, w, h = det.extents
    cx, cy, cz = det.centroid
    bottom = cz - h / 2
    kinds = [choose_grasp_kind(det.extents)]
    kinds.append("top" if kinds[0] == "side" else "side")
    out = []
    for kind in kinds:
        if kind == "top":
            if w > 0.075:
                continue
            # the hand's palm sits ~4.5 cm above the TCP: do not go deeper than that
            z = max(min(h / 2, h - 0.012), h - 0.035, 0.010)
            across = det.yaw + math.pi / 2
            dirs = [across, across + math.pi]
            if abs(l - w) < 0.01:   # round: several equivalent closing directions
                radial = math.atan2(cy, cx)
                dirs = [radial + math.pi / 2, radial - math.pi / 2, radial, radial + math.pi]
            # off-centre grasps along the length when a neighbour blocks the hand (the
            # pads stay >= 2 cm inside the ends), then a shallower grasp (hand higher up)
            if l > 0.11:
                shifts = [0.0, 0.035, -0.035, 0.06, -0.06]
            elif l > 0.075:
                s_max = l / 2 - 0.02
                shifts = [0.0, 0.5 * s_max, -0.5 * s_max, s_max, -s_max]
            else:
                shifts = [0.0]
            depths = [z] + ([h - 0.012] if h - 0.012 > z + 0.008 else [])
            axis = np.array([math.cos(det.yaw), math.sin(det.yaw), 0.0])
            for depth in depths:
                for shift in shifts:
                    for d in dirs:
                        rot = _tcp_rotation("top", d)
                        p = np.array([cx, cy, bottom + depth]) + axis * shift
                        out.append(Grasp("top", sapien.Pose(p, _rot_to_quat(rot)),
                                         np.array([0.0, 0.0, -1.0]), w, depth))
        else:
            if h < 0.05 or max(l, w) > 0.075:
                continue
            z = min(max(0.55 * h, 0.05), h - 0.02)
            radial = math.atan2(cy, cx)
            for off in (0.0, -0.5, 0.5, -1.0, 1.0):
                for roll in (1, -1):
                    d = radial + off
                    rot = _tcp_rotation("side", d, roll)
                    a = np.array([math.cos(d), math.sin(d), 0.0])
                    out.append(Grasp("side", sapien.Pose([cx, cy, bottom + z], _rot_to_quat(rot)),
                                     a, max(l, w), z))
    return out


def _mp(pose: sapien.Pose) -> mplib.Pose:
    return mplib.Pose(p=np.asarray(pose.p, dtype=float), q=np.asarray(pose.q, dtype=float))


def _box_object(name: str, half: np.ndarray, pose: sapien.Pose):
    from mplib.collision_detection import fcl
    geom = fcl.Box(*(2.0 * np.asarray(half, dtype=float)))
    return fcl.FCLObject(name, _mp(pose), [fcl.CollisionObject(geom)], [mplib.Pose()])


class HandoverSimulator:
    """A live table scene plus a planner; hand over objects turn after turn."""

    def __init__(self, items: list[str] | None = None, users=("host", "Furong"), seed: int = 0,
                 render: bool | None = None, quiet: bool = False):
        from grounding.catalog import load_catalog
        catalog = load_catalog()
        items = list(items) if items is not None else list(catalog.names[:12])
        unknown = catalog.unknown(items)
        if unknown:
            raise UnknownName(f"unknown item(s): {', '.join(unknown)}")
        self.table = TableScene(items, users=users, seed=seed, render=render, quiet=quiet)
        self.perception = "camera" if self.table.camera is not None else "ground-truth"
        self.planner = mplib.Planner(
            urdf=str(self.table.urdf), srdf=str(self.table.srdf), move_group="panda_hand_tcp",
            joint_vel_limits=np.full(7, VEL_LIMIT), joint_acc_limits=np.full(7, ACC_LIMIT))
        for name, half, pose in self.table.static_boxes:
            pad = 0.0 if (name == "table" or "_palm" in name) else 0.01
            self.planner.planning_world.add_object(_box_object(name, half + pad, pose))
        self.planner.acm.set_entry("panda_link0", "table", True)
        # fingertips work close to the table top; PhysX handles the real contact
        for link in ("panda_leftfinger", "panda_rightfinger"):
            self.planner.acm.set_entry(link, "table", True)
        self.debug: list[str] = []
        self._object_names: list[str] = []
        self._budget_left = STEP_BUDGET
        self.last_detections: list[DetectedObject] = []
        if self.table.camera is not None:
            self.table.camera.capture()   # compile shaders now, not in the first handover

    # ---- world model ----------------------------------------------------------------
    @property
    def users(self) -> tuple[str, ...]:
        return tuple(u.name for u in self.table.users)

    @property
    def items(self) -> tuple[str, ...]:
        return tuple(self.table.item_names)

    def reset(self, seed: int | None = None, items: list[str] | None = None) -> None:
        self.table.reset(seed=seed, items=items)

    def perceive(self) -> list[DetectedObject]:
        self.last_detections = perceive(self.table)
        return self.last_detections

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

    def move_to_pose(self, pose: sapien.Pose, screw: bool = False, planning_time: float = 1.0) -> None:
        """Move the TCP to a world pose (straight screw motion or collision-free RRT)."""
        qpos = self.table.qpos()
        if screw:
            plan = self.planner.plan_screw(_mp(pose), qpos, time_step=TIMESTEP)
            if plan["status"] != "Success":   # fall back to a (short) collision-free RRT path
                plan = self.planner.plan_pose(_mp(pose), qpos, time_step=TIMESTEP,
                                              planning_time=planning_time)
            if plan["status"] != "Success":
                raise HandoverFailed(f"planning failed: straight motion ({plan['status']})")
        else:
            plan = self.planner.plan_pose(_mp(pose), qpos, time_step=TIMESTEP,
                                          planning_time=planning_time)
            if plan["status"] != "Success":
                status = plan["status"]
                kind = "unreachable" if status.startswith("IK") else "planning failed"
                raise HandoverFailed(f"{kind}: {status}")
        if len(plan["position"]):
            self._follow(plan)

    def move_to_qpos(self, qpos: np.ndarray, planning_time: float = 1.0) -> None:
        plan = self.planner.plan_qpos([np.asarray(qpos, dtype=float)], self.table.qpos(),
                                      time_step=TIMESTEP, planning_time=planning_time)
        if plan["status"] != "Success":
            raise HandoverFailed(f"planning failed: {plan['status']}")
        if len(plan["position"]):
            self._follow(plan)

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

    # ---- composite: the handover ----------------------------------------------------
    def _ik_ok(self, pose: sapien.Pose) -> bool:
        status, _ = self.planner.IK(_mp(pose), self.table.qpos(), n_init_qpos=12)
        return status == "Success"

    def _relative(self, name: str) -> sapien.Pose:
        return self.table.tcp_pose().inv() * self.table.object_pose(name)

    def _check_held(self, name: str, grip_rel: sapien.Pose, stage: str) -> None:
        pose = self.table.object_pose(name)
        if pose.p[2] < -0.05:
            raise HandoverFailed(f"object fell off the table during {stage}")
        drift = np.linalg.norm((self._relative(name).p - grip_rel.p))
        if drift > 0.03:
            raise HandoverFailed(f"slip during {stage} ({drift * 100:.1f} cm)")

    def _pick(self, det: DetectedObject, skip: int = 0) -> Grasp:
        """Move the open hand into the first reachable grasp (after `skip` feasible ones)."""
        tried = []
        for grasp in grasp_candidates(det):
            pre = sapien.Pose(grasp.pose.p - grasp.approach * PRE_GRASP
                              + (0, 0, 0.03 if grasp.kind == "side" else 0.0), grasp.pose.q)
            self._target_obstacle(None)
            if not self._ik_ok(grasp.pose):
                tried.append(f"{grasp.kind}: no IK")
                continue
            self._target_obstacle(det)     # the path to the pre-grasp must not sweep the target
            if not self._ik_ok(pre):
                tried.append(f"{grasp.kind}: no IK")
                continue
            if skip > 0:
                skip -= 1
                continue
            try:
                self.open_gripper()
                self.move_to_pose(pre)
                self._target_obstacle(None)
                self.move_to_pose(grasp.pose, screw=True)
                off = np.linalg.norm(self.table.tcp_pose().p - grasp.pose.p)
                if off > 0.015:   # stopped on the object or a neighbour
                    raise HandoverFailed(f"approach blocked ({off * 100:.1f} cm short)")
            except HandoverFailed as exc:
                tried.append(f"{grasp.kind}: {exc}")
                self._target_obstacle(None)
                self._back_off()
                continue
            self._target_obstacle(None)
            return grasp
        self._target_obstacle(None)
        self.debug = tried
        if tried and all("no IK" in t for t in tried):
            raise HandoverFailed(f"unreachable: no grasp pose for {det.name} is reachable")
        raise HandoverFailed("planning failed: " + "; ".join(tried[-2:]))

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

    def _place_candidates(self, grasp: Grasp, user, extents, rel: sapien.Pose | None = None) -> list[tuple[sapien.Pose, np.ndarray]]:
        """(TCP pose, approach direction) that set the held object down on the palm, best first.

        Objects are put down as they were picked up, except tall thin ones from a side
        grasp (width/height < 0.3: they would topple): those are laid down across the
        palm, the hand pointing down.
        """
        px, py, pz = user.palm
        inner = PALM_SIZE[0] - 2 * PALM_RIM_T - 0.012
        l, w, h = extents
        down = np.array([0.0, 0.0, -1.0])
        cur = self.table.tcp_pose().to_transformation_matrix()[:3, 1]
        cur_yaw = math.atan2(cur[1], cur[0])
        out = []
        if grasp.kind == "side" and max(l, w) / h < 0.3:
            r = max(l, w) / 2
            bottom = pz + (0.003 if h < inner else PALM_RIM + 0.004)
            for lift in (0.0, 0.012):
                for k in range(4):
                    d = user.angle + k * math.pi / 2
                    u = np.array([math.cos(d), math.sin(d), 0.0])     # object axis (TCP x)
                    y = np.cross(down, u)
                    rot = np.stack([u, y, down], axis=1)
                    if rel is not None:     # object centre = TCP + rot @ rel.p (either wrist roll)
                        shift = rot @ np.array(rel.p, dtype=float)
                    else:
                        shift = u * (grasp.tcp_height - h / 2)
                    p = np.array([px, py, bottom + r + lift]) - shift
                    p[2] = bottom + r + lift - shift[2]
                    out.append((sapien.Pose(p, _rot_to_quat(rot)), down))
            return out
        fits = max(l, w) < inner
        bottom = pz + (0.003 if fits else PALM_RIM + 0.006)
        z = max(bottom + grasp.tcp_height, pz + 0.022)   # fingertips stay off the plate
        if grasp.kind == "top":
            dirs = [user.angle + k * math.pi / 2 for k in range(4)]
            dirs.sort(key=lambda d: abs(math.remainder(d - cur_yaw, 2 * math.pi)))
            off = np.zeros(3) if rel is None else np.array(rel.p, dtype=float)
            for d in dirs:
                rot = _tcp_rotation("top", d)
                shift = rot @ off          # object centre relative to the TCP, in the world
                out.append((sapien.Pose([px - shift[0], py - shift[1], z], _rot_to_quat(rot)), down))
        else:
            radial = math.atan2(py, px)
            for off in (0.0, -0.4, 0.4, -0.8, 0.8):
                d = radial + off
                z_axis = np.array([math.cos(d), math.sin(d), 0.0])
                for roll in (1, -1):
                    rot = _tcp_rotation("side", d, roll)
                    if rot[:, 1] @ cur < -0.5:   # keep the wrist roll it already has
                        continue
                    out.append((sapien.Pose([px, py, z], _rot_to_quat(rot)), z_axis))
        return out

    def begin(self) -> None:
        """Before each handover or direct command: a fresh step budget, a seeded planner."""
        mplib.set_global_seed(int(self.table.seed) * 1009 + 17)
        self._budget_left = STEP_BUDGET

    def pick_up(self, item: str) -> Held:
        """Perceive, grasp `item` (one retry with the next grasp) and lift it; raises HandoverFailed."""
        if item not in self.table.item_names:
            raise HandoverFailed(f"{item} is not on the table")
        dets = self.perceive()
        target = next((d for d in dets if d.name == item), None)
        if target is None:
            raise HandoverFailed(f"perception did not find the {item}")
        for attempt in range(2):
            self._sync_planning_world(dets, exclude=item)
            grasp = self._pick(target, skip=attempt)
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
        self.move_to_pose(sapien.Pose(lift.p + [0, 0, LIFT], lift.q), screw=True)
        self._check_held(item, grip_rel, "lift")
        obj_pose = sapien.Pose(target.centroid, [math.cos(target.yaw / 2), 0, 0, math.sin(target.yaw / 2)])
        return Held(item, grasp, grip_rel, lift.inv() * obj_pose, target.extents, obj_pose)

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
        self.go_home()

    def recover(self) -> None:
        """After a failure: let go of anything attached, open, rise and go home (best effort)."""
        self._detach_all()
        try:
            self.open_gripper()
            self._back_off()
        except HandoverFailed:
            pass

    def palm_candidates(self, held: Held, to: str) -> list[tuple[sapien.Pose, np.ndarray]]:
        return self._place_candidates(held.grasp, self.table.user(to), held.extents, held.rel)

    def table_candidates(self, held: Held, xy: tuple[float, float]) -> list[tuple[sapien.Pose, np.ndarray]]:
        """(TCP pose, approach) that stand the held object upright on the table at xy, its yaw
        as now first, then turned about the vertical. The hand turns to undo the few degrees
        the object has pivoted between the fingers (its in-hand pose, as the fingers feel it):
        a tall cylinder set down 2 degrees off vertical topples."""
        centre = np.array([xy[0], xy[1], held.extents[2] / 2 + PUT_DOWN_GAP])
        in_hand = self._relative(held.item)
        in_rot = in_hand.to_transformation_matrix()[:3, :3]
        now = self.table.object_pose(held.item).to_transformation_matrix()[:3, :3]
        yaw = math.atan2(now[1, 0], now[0, 0])
        out = []
        for turn in (0.0, math.pi, math.pi / 2, -math.pi / 2):
            c, s = math.cos(yaw + turn), math.sin(yaw + turn)
            upright = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
            rot = upright @ in_rot.T
            tcp = centre - rot @ np.array(in_hand.p, dtype=float)
            out.append((sapien.Pose(tcp, _rot_to_quat(rot)), rot[:, 2]))
        return out

    def handover(self, item: str, to: str, render_dir: Path | None = None) -> HandoverResult:
        """Grasp `item` and hand it to user `to`. Never raises for physical failures."""
        t0 = time.perf_counter()
        steps0 = self.table.steps
        if item not in self.table.catalog.names:
            raise UnknownName(f"unknown item: {item!r}")
        if to not in self.users:
            raise UnknownName(f"unknown user: {to!r} (users: {', '.join(self.users)})")
        self.begin()
        snaps: list[str] = []
        if render_dir is not None and self.table.camera is not None:
            snaps.append(str(self.table.camera.save_png(Path(render_dir) / f"before_{item.replace(' ', '_')}_to_{to}.png")))
        reason, grasp_kind = "", ""
        try:
            held = self.pick_up(item)
            grasp_kind = held.grasp.kind
            self.place(held, self.palm_candidates(held, to), f"{to}'s palm")
        except HandoverFailed as exc:
            reason = str(exc)
            self.recover()
        # let things come to rest, bounded
        self.table.step(120)
        distance = self.table.distance_to_palm(item, to) if item in self.table.item_names else float("inf")
        obj = self.table.object_pose(item) if item in self.table.item_names else None
        if not reason:
            if obj is not None and obj.p[2] < -0.05:
                reason = "object fell off the table"
            elif distance > SUCCESS_RADIUS:
                reason = f"released {distance * 100:.1f} cm from {to}'s palm"
        success = not reason and distance <= SUCCESS_RADIUS
        if render_dir is not None and self.table.camera is not None:
            snaps.append(str(self.table.camera.save_png(Path(render_dir) / f"after_{item.replace(' ', '_')}_to_{to}.png")))
        return HandoverResult(item=item, to=to, success=success,
                              distance_m=float(distance) if math.isfinite(distance) else -1.0,
                              sim_s=(self.table.steps - steps0) * TIMESTEP,
                              wall_s=time.perf_counter() - t0, perception=self.perception,
                              reason=reason, grasp=grasp_kind, snapshots=tuple(snaps))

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


def run_handover(item: str, to: str, scene_items: list[str] | None = None,
                 users=("host", "Furong"), seed: int = 0, render_dir: Path | None = None,
                 render: bool | None = None) -> HandoverResult:
    """One-shot: build a scene (the item plus scene_items), hand the item to `to`."""
    from grounding.catalog import load_catalog
    catalog = load_catalog()
    if item not in catalog.names:
        raise UnknownName(f"unknown item: {item!r}")
    if to not in users:
        raise UnknownName(f"unknown user: {to!r} (users: {', '.join(users)})")
    items = list(scene_items) if scene_items is not None else default_scene(item, seed)
    if item not in items:
        items = [item] + items
    sim = HandoverSimulator(items, users=users, seed=seed, render=render,
                            quiet=render is False)
    return sim.handover(item, to, render_dir=render_dir)


def default_scene(item: str, seed: int, n: int = 6) -> list[str]:
    """The item plus n-1 other catalog items, chosen by seed."""
    from grounding.catalog import load_catalog
    names = [x for x in load_catalog().names if x != item]
    rng = np.random.default_rng(seed + 7919)
    return [item] + list(rng.choice(names, n - 1, replace=False))
