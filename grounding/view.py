"""The table as the agent sees it: the perceived objects and where the people stand.

agent/dialogue/world_view.py builds it from the simulator's perception or from the seeded layout
the simulator would build. A described gesture ("point at the apple", "point at x, y on the
table", with some noise) becomes a pointing ray here.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from grounding.gesture import Pointing, point_towards
from grounding.perception import DetectedObject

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

    @property
    def people(self) -> dict[str, tuple[float, float]]:
        """Where each person stands on the table plane."""
        return {name: at[:2] for name, at in self.shoulders}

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
