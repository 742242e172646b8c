"""Where things are on the table: its extent, the seeded item layout, the users and their shoulders.

Pure numpy (no SAPIEN): the text-only agent lays out and describes the same table as the
simulator (sim/scene.py), which builds its bodies from these. Up to 10 items are scattered at
random over a comfortable sector; a whole scenario (up to 23) is laid out in rows around the
base, each item along its row, with free bands where the fingers go down (sim/README.md).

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
SCATTER_MAX_ITEMS = 10           # larger scenes are laid out in rows
SCATTER_ATTEMPTS = 50
ROW_FIRST = 0.38                 # radius of the inner row's centre line
ROW_LAST = 0.74                  # no row centre beyond this (the arm's reach at table height)
ROW_GAP = 0.04                   # free band between rows: the fingers go down here
HAND_REACH = 0.125               # the hand's half length across a grasp (+ padding): the next
                                 # row's centre line is this far out from a row of tall items
ROW_ANGLE = math.radians(70)     # rows span +- this from the x axis ...
ROW_Y = 0.50                     # ... and stay within this of y = 0 (the head camera's view)
END_GAP = 0.012                  # free arc at each end of an item lying in a row
TALL_GAP = 0.02                  # ... of a tall one (the hand over a short one reaches its ends)
UPRIGHT_GAP = 0.03               # ... of an upright one (a side grasp's fingers close along the row)
HAND_CLEARS = 0.045              # the hand's body over a grasp is never below 5.5 cm: items no
                                 # taller than this (+ the planner's padding) never block it
MAX_WIDTH = 0.06                 # widest item across its row (the catalog's, for the row pitch)
PALM_KEEP_OUT = 0.15             # items stay this far from a palm's centre (plus their half width)
YAW_JITTER = 0.04                # rad: rows are laid by hand, not by a machine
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


def upright(size) -> bool:
    """Taller than it is long or wide (Kulecki 3.7): grasped from the side, not from above."""
    l, w, h = (float(v) for v in size)
    return h > 1.15 * max(l, w) and h > 0.07


def sample_layout(items: list[Item], seed: int, users: tuple[User, ...] = ()) -> list[Placement]:
    """Seeded placement of items on the table, every one within the arm's reach.

    Small scenes are scattered at random over the comfortable sector; larger ones (a whole
    scenario, up to 23 items) in rows, which always fit (RuntimeError only when the rows run
    off the table)."""
    if len(items) <= SCATTER_MAX_ITEMS:
        placed = _scatter(items, seed, users)
        if placed is not None:
            return placed
    # with many users' palms in the way, rows after tall ones close up (the grasp planner
    # then keeps the hand off the tall items)
    for reach in (HAND_REACH, ROW_GAP + MAX_WIDTH / 2):
        placed = _rows(items, seed, users, reach)
        if placed is not None:
            return placed
    raise RuntimeError(f"could not lay out {len(items)} items on the table (seed {seed})")


def _scatter(items: list[Item], seed: int, users: tuple[User, ...]) -> list[Placement] | None:
    """Non-overlapping random placement inside the sector, or None when it does not fit."""
    order = sorted(range(len(items)), key=lambda i: -np.prod(footprint(items[i])))
    for attempt in range(SCATTER_ATTEMPTS):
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
    return None


def _rows(items: list[Item], seed: int, users: tuple[User, ...], reach: float) -> list[Placement] | None:
    """Items in arcs around the base, each lying along its arc, so the fingers close across it
    radially into the free band between two rows. Upright items (grasped from the side, the hand
    coming from the base) take the inner row, then the rest of the items taller than the hand
    clears; the others go to the first row with room, in a seeded order; each row's spare arc is
    shared out at random between its gaps. The row after one with tall items is `reach` further
    out. None when the rows run off the arm's reach."""
    rng = np.random.default_rng([seed, 7])
    tall = [i for i, it in enumerate(items) if float(it.size[2]) > HAND_CLEARS]
    tall.sort(key=lambda i: (not upright(items[i].size), -float(items[i].size[2])))
    low = [i for i in rng.permutation(len(items)) if i not in tall]
    rows: list[list[int]] = []
    radii: list[float] = []
    r = ROW_FIRST
    left = list(tall) + [int(i) for i in low]
    while left:
        if r > ROW_LAST:
            return None
        arcs = _free_arcs(r, users)
        row, rest = [], []
        for i in left:
            if _fits(row + [i], items, r, arcs) is not None:
                row.append(i)
            else:
                rest.append(i)
        rows.append(row)
        radii.append(r)
        left = rest
        width = max((float(items[i].size[1]) for i in row), default=0.0)
        # the hand over the next row reaches back this far: keep it off this row's tall items
        tall_row = any(float(items[i].size[2]) > HAND_CLEARS for i in row)
        r += width / 2 + (reach if tall_row else ROW_GAP + MAX_WIDTH / 2)
    out: dict[int, Placement] = {}
    for row, r in zip(rows, radii):
        arcs = _free_arcs(r, users)
        order = [row[k] for k in rng.permutation(len(row))]
        if _fits(order, items, r, arcs) is None:   # shuffled, it may not fit around a palm
            order = row
        for i, angle in zip(order, _fits(order, items, r, arcs, rng)):
            yaw = angle + math.pi / 2 + float(rng.uniform(-YAW_JITTER, YAW_JITTER))
            out[i] = Placement(items[i].name, (r * math.cos(angle), r * math.sin(angle)),
                               math.remainder(yaw, math.pi))
    return [out[i] for i in range(len(items))]


def _gap(item: Item) -> float:
    """Free arc at each end of an item: a side grasp's fingers close along the arc."""
    if upright(item.size):
        return UPRIGHT_GAP
    return TALL_GAP if float(item.size[2]) > HAND_CLEARS else END_GAP


def _free_arcs(r: float, users: tuple[User, ...]) -> list[tuple[float, float]]:
    """The angle intervals of the row at radius r that are in view and clear of every palm."""
    limit = min(ROW_ANGLE, math.asin(min(1.0, ROW_Y / r)))
    arcs = [(-limit, limit)]
    for u in users:
        d = math.hypot(*u.palm[:2])
        reach = PALM_KEEP_OUT + MAX_WIDTH / 2
        # angles where the row passes within `reach` of the palm (law of cosines); an item's
        # whole length lies within one arc
        c = (r * r + d * d - reach * reach) / (2 * r * d) if d > 0 else 2.0
        if c >= 1.0:
            continue
        half = math.acos(max(-1.0, c))
        lo, hi = u.angle - half, u.angle + half
        arcs = [piece for a, b in arcs
                for piece in ((a, min(b, lo)), (max(a, hi), b)) if piece[1] - piece[0] > 1e-6]
    return arcs


def _fits(order: list[int], items: list[Item], r: float, arcs, rng=None) -> list[float] | None:
    """Centre angles that lay `order` out along the row's arcs with their gaps (None if they do
    not fit); with rng, each arc's spare length is shared out at random between the gaps."""
    spans = [(float(items[i].size[0]) + 2 * _gap(items[i])) / r for i in order]
    # first fit along the arcs, in order
    slots: list[list[int]] = [[] for _ in arcs]
    k, used = 0, 0.0
    for n, span in enumerate(spans):
        while k < len(arcs) and used + span > arcs[k][1] - arcs[k][0]:
            k, used = k + 1, 0.0
        if k == len(arcs):
            return None
        slots[k].append(n)
        used += span
    angles = [0.0] * len(order)
    for (a, b), members in zip(arcs, slots):
        spare = (b - a) - sum(spans[n] for n in members)
        shares = (rng.dirichlet(np.ones(len(members) + 1)) * spare if rng is not None and members
                  else np.full(len(members) + 1, spare / (len(members) + 1)))
        at = a
        for m, n in enumerate(members):
            at += shares[m]
            angles[n] = at + spans[n] / 2
            at += spans[n]
    return angles
