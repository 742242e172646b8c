"""The agent's view of the table (grounding.view.SceneView), as the world gives it.

With the simulator the objects come from its camera perception (its ground truth when it cannot
render); without it (--no-sim, eval, dialogue suites) from the same seeded layout the simulator
builds, so text-only chats, evaluation and pointing share one geometry.
"""
from __future__ import annotations

import math
from functools import lru_cache

from grounding.catalog import load_catalog
from grounding.perception import from_ground_truth
from grounding.view import SceneView, Vector
from sim.layout import (
    TABLE_X,
    TABLE_Y,
    ObjectTruth,
    sample_layout,
    shoulder,
    user_layout,
)


def table_error(x: float, y: float) -> str | None:
    """Why (x, y) is not a spot on the table top, or None."""
    if not (math.isfinite(x) and math.isfinite(y)):
        return "the spot must be two finite numbers"
    if not (TABLE_X[0] <= x <= TABLE_X[1] and TABLE_Y[0] <= y <= TABLE_Y[1]):
        return (f"({x:g}, {y:g}) is off the table (x {TABLE_X[0]:g}..{TABLE_X[1]:g}, "
                f"y {TABLE_Y[0]:g}..{TABLE_Y[1]:g} m)")
    return None


def _shoulders(users: tuple[str, ...]) -> tuple[tuple[str, Vector], ...]:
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


def seen_layout(scene: tuple[str, ...], users: tuple[str, ...], seed: int = 0) -> SceneView | None:
    """The layout's view, or None when the sampler cannot place every object."""
    view = _layout_view(scene, users, seed)
    return None if isinstance(view, str) else view


@lru_cache(maxsize=64)
def _layout_view(scene: tuple[str, ...], users: tuple[str, ...], seed: int) -> SceneView | str:
    """The view, or why there is none: a failed layout takes seconds, so it is remembered too."""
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
