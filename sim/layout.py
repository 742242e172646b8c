"""Where things are on the table: its extent, the seeded item layout, the users and their shoulders.

Pure numpy (no SAPIEN): the text-only agent lays out and describes the same table as the
simulator (sim/scene.py), which builds its bodies from these.

World frame = robot base frame: the Panda's base sits at the origin on the table top (z = 0),
x points across the table, +y to the robot's left.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from grounding.catalog import Item

TABLE_X = (-0.25, 0.85)          # table top extent in x (m)
TABLE_Y = (-0.75, 0.75)          # table top extent in y (m)
SECTOR_R = (0.34, 0.64)          # item layout: radius from the base ...
SECTOR_ANGLE = math.radians(52)  # ... and +- this angle from the x axis
LAYOUT_CLEARANCE = 0.016         # each footprint inflated by this on every side
PALM_TOP_Z = 0.20                # palm surface height above the table
PALM_RADIUS = 0.52               # palm centre distance from the robot base
SHOULDER_Z = 0.57     # above the table top: a 1.6 m person at a 75 cm table
SHOULDER_SIDE = 0.17  # the right shoulder, from the middle of the body


@dataclass(frozen=True)
class User:
    """A person at the table and the palm where objects are delivered."""
    name: str
    angle: float                      # around the robot base, radians (0 = +x)
    palm: tuple[float, float, float]  # centre of the palm's top surface


@dataclass(frozen=True)
class Placement:
    name: str
    xy: tuple[float, float]
    yaw: float


@dataclass(frozen=True)
class ObjectTruth:
    """Simulator ground truth of one item, in the world (= robot base) frame."""
    name: str
    entity_id: int
    centroid: tuple[float, float, float]
    extents: tuple[float, float, float]   # catalog size (l, w, h)
    yaw: float
    rgb: tuple[float, float, float]
    colour: str
    shape: str


def user_layout(names: tuple[str, ...] | list[str]) -> tuple[User, ...]:
    """Spread users over the left side, the far end and the right side of the table."""
    n = len(names)
    if n == 0:
        raise ValueError("at least one user is needed")
    angles = [math.pi / 2] if n == 1 else list(np.linspace(math.pi / 2, -math.pi / 2, n))
    users = []
    for name, angle in zip(names, angles):
        radius = PALM_RADIUS if abs(angle) > math.radians(60) else 0.70
        users.append(User(name, float(angle), (radius * math.cos(angle), radius * math.sin(angle),
                                               PALM_TOP_Z)))
    return tuple(users)


def body_xy(user: User) -> tuple[float, float]:
    """Where a user's body stands: just past the table edge, facing the robot."""
    c, s = math.cos(user.angle), math.sin(user.angle)
    bx, by = (PALM_RADIUS + 0.40) * c, (PALM_RADIUS + 0.40) * s
    scale = 1.0  # keep the body outside the table top
    while TABLE_X[0] < bx * scale < TABLE_X[1] and TABLE_Y[0] < by * scale < TABLE_Y[1]:
        scale += 0.05
    return bx * scale + 0.12 * c, by * scale + 0.12 * s


def shoulder(user: User) -> tuple[float, float, float]:
    """The user's right shoulder (the user faces the robot base)."""
    bx, by = body_xy(user)
    right = (-math.sin(user.angle), math.cos(user.angle))
    return bx + SHOULDER_SIDE * right[0], by + SHOULDER_SIDE * right[1], SHOULDER_Z


def footprint(item: Item) -> tuple[float, float]:
    """Horizontal (length, width) of an item's proxy."""
    length, width, _ = item.size
    return float(length), float(width)


def rest_height(item: Item) -> float:
    """Height of the proxy's centre above the surface it rests on."""
    return float(item.size[2]) / 2.0


def _corners(xy, yaw, half):
    c, s = math.cos(yaw), math.sin(yaw)
    ax = np.array([c, s]) * half[0]
    ay = np.array([-s, c]) * half[1]
    p = np.asarray(xy)
    return np.array([p + ax + ay, p + ax - ay, p - ax - ay, p - ax + ay])


def _overlap(a, b) -> bool:
    """Separating-axis test for two convex quads (4x2 corner arrays)."""
    for quad in (a, b):
        for i in range(4):
            edge = quad[(i + 1) % 4] - quad[i]
            axis = np.array([-edge[1], edge[0]])
            pa, pb = a @ axis, b @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True


def sample_layout(items: list[Item], seed: int, users: tuple[User, ...] = ()) -> list[Placement]:
    """Seeded, non-overlapping placement of items inside the reachable sector."""
    order = sorted(range(len(items)), key=lambda i: -np.prod(footprint(items[i])))
    for attempt in range(50):
        rng = np.random.default_rng([seed, attempt])
        placed: dict[int, tuple[Placement, np.ndarray]] = {}
        ok = True
        for idx in order:
            item = items[idx]
            length, width = footprint(item)
            half = (length / 2 + LAYOUT_CLEARANCE, width / 2 + LAYOUT_CLEARANCE)
            for _ in range(400):
                r = math.sqrt(rng.uniform(SECTOR_R[0] ** 2, SECTOR_R[1] ** 2))
                a = rng.uniform(-SECTOR_ANGLE, SECTOR_ANGLE)
                xy = (r * math.cos(a), r * math.sin(a))
                yaw = float(rng.uniform(-math.pi / 2, math.pi / 2))
                quad = _corners(xy, yaw, half)
                # stay inside the sector's radial band (all corners)
                radii = np.linalg.norm(quad, axis=1)
                if radii.min() < SECTOR_R[0] - 0.03 or radii.max() > SECTOR_R[1] + 0.05:
                    continue
                if any(np.hypot(*(np.asarray(xy) - u.palm[:2])) < 0.15 + half[0] for u in users):
                    continue
                if any(_overlap(quad, other) for _, other in placed.values()):
                    continue
                placed[idx] = (Placement(item.name, (float(xy[0]), float(xy[1])), yaw), quad)
                break
            else:
                ok = False
                break
        if ok:
            return [placed[i][0] for i in range(len(items))]
    raise RuntimeError(f"could not lay out {len(items)} items without overlap (seed {seed})")
