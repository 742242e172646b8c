"""The agent's view of the table: the perceived objects and where the people stand.

With the simulator the objects come from its camera perception (its ground truth when it cannot
render); without it (--no-sim, eval, dialogue suites) from the same seeded layout the simulator
builds, so text-only chats, evaluation and pointing share one geometry. A described gesture
("point at the apple", "point at x, y on the table", with some noise) becomes a pointing ray here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from grounding.catalog import load_catalog
from grounding.gesture import Pointing, point_towards
from grounding.perception import DetectedObject, from_ground_truth

MAX_NOISE_DEG = 45.0
Vector = tuple[float, float, float]


@dataclass(frozen=True)
class GestureSpec:
    """A described pointing gesture: at an item, or at a spot (x, y) on the table, in metres."""
    point_at: str | None = None
    point_to: tuple[float, float] | None = None
    noise_deg: float = 0.0

    def describe(self) -> str:
        where = f"the {self.point_at}" if self.point_at else f"({self.point_to[0]:.2f}, {self.point_to[1]:.2f})"
        return f"pointing at {where}" + (f" ± {self.noise_deg:g}°" if self.noise_deg else "")


@dataclass(frozen=True)
class SceneView:
    objects: tuple[DetectedObject, ...]
    shoulders: tuple[tuple[str, Vector], ...]   # (user, the shoulder they point from)

    def find(self, name: str) -> DetectedObject | None:
        return next((o for o in self.objects if o.name == name), None)

    def shoulder(self, user: str) -> Vector:
        return next(s for name, s in self.shoulders if name == user)

    def point(self, user: str, spec: GestureSpec, rng: np.random.Generator) -> Pointing:
        """The user's pointing ray for a described gesture; ValueError if its item is not seen."""
        if spec.point_at is not None:
            seen = self.find(spec.point_at)
            if seen is None:
                raise ValueError(f"I can't see the {spec.point_at} on the table")
            target = seen.centroid
        else:
            target = (*spec.point_to, 0.0)
        return point_towards(self.shoulder(user), target, spec.noise_deg, rng)


def table_error(x: float, y: float) -> str | None:
    """Why (x, y) is not a spot on the table top, or None."""
    from sim.scene import TABLE_X, TABLE_Y

    if not (math.isfinite(x) and math.isfinite(y)):
        return "the spot must be two finite numbers"
    if not (TABLE_X[0] <= x <= TABLE_X[1] and TABLE_Y[0] <= y <= TABLE_Y[1]):
        return (f"({x:g}, {y:g}) is off the table (x {TABLE_X[0]:g}..{TABLE_X[1]:g}, "
                f"y {TABLE_Y[0]:g}..{TABLE_Y[1]:g} m)")
    return None


def _shoulders(users: tuple[str, ...]) -> tuple[tuple[str, Vector], ...]:
    from sim.pointing import shoulder
    from sim.scene import user_layout

    return tuple((u.name, shoulder(u)) for u in user_layout(users))


def perceived_view(objects, users: tuple[str, ...]) -> SceneView:
    """The view from the simulator's perception (a list of DetectedObject)."""
    return SceneView(tuple(objects), _shoulders(tuple(users)))


def layout_view(scene: tuple[str, ...], users: tuple[str, ...], seed: int = 0) -> SceneView:
    """The view of the layout the simulator would build for this scene and seed; RuntimeError
    when the sampler cannot place every object."""
    view = _layout_view(scene, users, seed)
    if isinstance(view, str):
        raise RuntimeError(view)
    return view


@lru_cache(maxsize=64)
def _layout_view(scene: tuple[str, ...], users: tuple[str, ...], seed: int) -> SceneView | str:
    """The view, or why there is none: a failed layout takes seconds, so it is remembered too."""
    from sim.scene import ObjectTruth, sample_layout, user_layout

    catalog = load_catalog()
    items = [catalog.item(name) for name in scene]
    try:
        places = sample_layout(items, seed, user_layout(users))
    except RuntimeError as exc:
        return str(exc)
    truths = [ObjectTruth(item.name, -1, (place.xy[0], place.xy[1], item.size[2] / 2), item.size,
                          place.yaw, item.rgb, item.colour, item.shape)
              for item, place in zip(items, places)]
    return SceneView(tuple(from_ground_truth(truths)), _shoulders(tuple(users)))
