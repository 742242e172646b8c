"""Where the hand goes: grasp poses for a perceived box, and the poses that set a held object
down on a palm or on the table. Pose geometry only; sim/skills.py plans and moves to them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sapien

from grounding.perception import DetectedObject
from sim.layout import User, upright
from sim.scene import PALM_RIM, PALM_RIM_T, PALM_SIZE

PUT_DOWN_GAP = 0.006             # a put-down object is released this far above the table
OPEN_MARGIN = 0.01               # each finger opens this much wider than the object's half width
CLEAR_ENOUGH = 0.012             # a grasp whose hand stays this far from every neighbour is free
# the hand's parts around the TCP (TCP frame: z = approach, y = closing axis), as boxes
# (lo, hi); the fingers' y starts at their opening (panda_v2.urdf: tip, mount, hand)
_FINGER = (np.array([-0.011, 0.0, -0.045]), np.array([0.011, 0.026, 0.009]))
_HAND = (np.array([-0.03, -0.105, -0.11]), np.array([0.03, 0.105, -0.045]))
# what the closing pads sweep, the fingers' y opening added on both sides (the pads' 2 cm
# next to the tips)
_PADS = (np.array([-0.011, 0.0, -0.02]), np.array([0.011, 0.0, 0.009]))
THIN = 0.3                       # a grasp holding less than this share of its kind's best is thin
MAX_SPAN = 0.075                 # the widest object the fingers (8 cm apart) close round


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
    return "side" if upright(extents) else "top"


def finger_opening(width: float) -> float:
    """How far each finger opens for an object this wide: just clear of it, so the fingers fit
    between close neighbours."""
    return min(0.04, width / 2 + OPEN_MARGIN)


def _grid(lo: np.ndarray, hi: np.ndarray, n: int = 3) -> np.ndarray:
    axes = [np.linspace(a, b, n) for a, b in zip(lo, hi)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def clearance(grasp: Grasp, others: list[DetectedObject]) -> float:
    """The smallest gap between the open hand at this grasp and a neighbour's perceived box."""
    if not others:
        return float("inf")
    q = np.array([0.0, finger_opening(grasp.width), 0.0])
    lo, hi = _FINGER
    mirror = np.array([1.0, -1.0, 1.0])   # the other finger
    pts = [_grid(lo + q, hi + q), _grid(mirror * (hi + q), mirror * (lo + q)), _grid(*_HAND)]
    m = grasp.pose.to_transformation_matrix()
    world = np.vstack(pts) @ m[:3, :3].T + m[:3, 3]
    best = float("inf")
    for det in others:
        c, s = math.cos(det.yaw), math.sin(det.yaw)
        rel = world - np.array(det.centroid)
        local = np.stack([rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c, rel[:, 2]], 1)
        out = np.maximum(np.abs(local) - np.array(det.extents) / 2, 0.0)
        best = min(best, float(np.sqrt((out ** 2).sum(axis=1)).min()))
    return best


def held_points(grasp: Grasp, det: DetectedObject) -> int:
    """How many of the object's perceived surface points lie between the finger pads at this
    grasp: a leaning or hollow shape can be empty at its box's centre."""
    if not det.surface:
        return 0
    m = grasp.pose.to_transformation_matrix()
    local = (np.asarray(det.surface) - m[:3, 3]) @ m[:3, :3]
    reach = np.array([0.0, finger_opening(grasp.width), 0.0])
    lo, hi = _PADS
    return int(np.all((local >= lo - reach) & (local <= hi + reach), axis=1).sum())


def span(grasp: Grasp, det: DetectedObject) -> float:
    """The perceived box's extent along this grasp's closing axis (a round object's diameter):
    a side grasp across a box turned against it can be wider than the fingers open."""
    l, w, _ = det.extents
    if abs(l - w) < 0.01:
        return l
    closing = grasp.pose.to_transformation_matrix()[:3, 1]
    turn = math.atan2(closing[1], closing[0]) - det.yaw
    return l * abs(math.cos(turn)) + w * abs(math.sin(turn))


def grasp_candidates(det: DetectedObject, others: list[DetectedObject] = ()) -> list[Grasp]:
    """Grasps for a perceived box, best first: those that fit the object's shape (`span`,
    `held_points`) before those that do not; then the rule's kind first, the other kind after; in
    each, the grasps that keep the hand clear of every neighbour (`others`) before those that do
    not, these by how close they come."""
    l, w, h = det.extents
    cx, cy, cz = det.centroid
    bottom = cz - h / 2
    kinds = [choose_grasp_kind(det.extents)]
    kinds.append("top" if kinds[0] == "side" else "side")
    out = []
    for kind in kinds:
        if kind == "top":
            if w > MAX_SPAN:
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
            if h < 0.05 or max(l, w) > MAX_SPAN:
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
    gaps = [clearance(g, list(others)) for g in out]
    held = [held_points(g, det) for g in out]
    best = {kind: max((n for g, n in zip(out, held) if g.kind == kind), default=0) for kind in kinds}
    # grasps too wide for the fingers or closing on (almost) nothing go after those round the
    # object's solid parts, whatever their kind
    bad = [span(g, det) > MAX_SPAN or (n < max(3, THIN * best[g.kind]) and best[g.kind] >= 3)
           for g, n in zip(out, held)]
    order = sorted(range(len(out)), key=lambda i: (bad[i], out[i].kind != kinds[0],
                                                   gaps[i] < CLEAR_ENOUGH,
                                                   -gaps[i] if gaps[i] < CLEAR_ENOUGH else 0.0))
    return [out[i] for i in order]


def palm_placements(grasp: Grasp, user: User, extents, tcp: sapien.Pose,
                    rel: sapien.Pose | None = None) -> list[tuple[sapien.Pose, np.ndarray]]:
    """(TCP pose, approach direction) that set the held object down on the palm, best first;
    `tcp` is where the hand is now (its wrist roll is kept).

    Objects are put down as they were picked up, except tall thin ones from a side
    grasp (width/height < 0.3: they would topple): those are laid down across the
    palm, the hand pointing down.
    """
    px, py, pz = user.palm
    inner = PALM_SIZE[0] - 2 * PALM_RIM_T - 0.012
    l, w, h = extents
    down = np.array([0.0, 0.0, -1.0])
    cur = tcp.to_transformation_matrix()[:3, 1]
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


def table_placements(height: float, xy: tuple[float, float], in_hand: sapien.Pose,
                     pose: sapien.Pose) -> list[tuple[sapien.Pose, np.ndarray]]:
    """(TCP pose, approach) that stand a held object of this height upright on the table at xy,
    its yaw as now (`pose`) first, then turned about the vertical. The hand turns to undo the
    few degrees the object has pivoted between the fingers (`in_hand`: its pose relative to the
    TCP, as the fingers feel it): a tall cylinder set down 2 degrees off vertical topples."""
    centre = np.array([xy[0], xy[1], height / 2 + PUT_DOWN_GAP])
    in_rot = in_hand.to_transformation_matrix()[:3, :3]
    now = pose.to_transformation_matrix()[:3, :3]
    yaw = math.atan2(now[1, 0], now[0, 0])
    out = []
    for turn in (0.0, math.pi, math.pi / 2, -math.pi / 2):
        c, s = math.cos(yaw + turn), math.sin(yaw + turn)
        upright = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        rot = upright @ in_rot.T
        tcp = centre - rot @ np.array(in_hand.p, dtype=float)
        out.append((sapien.Pose(tcp, _rot_to_quat(rot)), rot[:, 2]))
    return out
