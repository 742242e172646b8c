""""Grasp A to B": perceive, plan (mplib 0.2.1), grasp with friction, carry, release on B's palm.

    from sim.handover import HandoverSimulator, run_handover
    sim = HandoverSimulator(["banana", "cup", "book"])     # build once, keep alive
    result = sim.handover("banana", "Furong")              # -> HandoverResult
    sim.reset()                                            # restore the layout

The task: a TableScene (sim/scene.py) and the Panda's skills on it (sim/skills.py), composed
by `handover` (pick_up, then place on the user's palm) and judged by the object's gap to the palm.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from grounding.perception import DetectedObject
from sim.scene import TIMESTEP, TableScene
from sim.skills import HandoverFailed, PandaSkills

SUCCESS_RADIUS = 0.08            # object within this of the palm's surface
ATTEMPTS = 3                     # a failed handover is tried again while the object is on the table
# what went wrong, by what the failure's message says (anything else is planning)
FAILURES = (("perception", ("perception did not find", "is not on the table")),
            ("no reachable grasp", ("unreachable: no grasp",)),
            ("slipped", ("slip during", "grasp missed")),
            ("dropped", ("object fell",)),
            ("off the palm", ("released",)))
KINDS = tuple(kind for kind, _ in FAILURES) + ("planning",)


def failure_kind(reason: str) -> str:
    """The category of a failure: perception, no reachable grasp, planning, slipped, dropped or
    off the palm ("" for no failure)."""
    if not reason:
        return ""
    return next((kind for kind, says in FAILURES if any(s in reason for s in says)), "planning")


class UnknownName(KeyError):
    """An item or user the catalog / scene does not know."""

    def __str__(self) -> str:  # KeyError quotes its message; keep it plain
        return str(self.args[0]) if self.args else ""


@dataclass(frozen=True)
class HandoverResult:
    item: str
    to: str
    success: bool
    distance_m: float
    sim_s: float
    wall_s: float
    cpu_s: float                          # this process's CPU time (all its threads)
    perception: str                       # "camera" | "ground-truth"
    reason: str = ""
    grasp: str = ""                       # "top" | "side" | ""
    snapshots: tuple[str, ...] = field(default_factory=tuple)
    attempts: int = 1

    @property
    def failure(self) -> str:
        return failure_kind(self.reason)

    def as_dict(self) -> dict:
        """`reason` is the failure's category (None on success), `detail` what happened."""
        return {"item": self.item, "to": self.to, "success": self.success,
                "reason": self.failure or None, "detail": self.reason,
                "attempts": self.attempts, "distance_m": round(self.distance_m, 4),
                "sim_s": round(self.sim_s, 3), "wall_s": round(self.wall_s, 3),
                "cpu_s": round(self.cpu_s, 3),
                "perception": self.perception}


class HandoverSimulator:
    """A live table scene plus the robot's skills; hand over objects turn after turn."""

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
        self.skills = PandaSkills(self.table)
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
        return self.skills.perceive()

    def handover(self, item: str, to: str, render_dir: Path | None = None) -> HandoverResult:
        """Grasp `item` and hand it to user `to`. Never raises for physical failures."""
        t0, cpu0 = time.perf_counter(), time.process_time()
        steps0 = self.table.steps
        if item not in self.table.catalog.names:
            raise UnknownName(f"unknown item: {item!r}")
        if to not in self.users:
            raise UnknownName(f"unknown user: {to!r} (users: {', '.join(self.users)})")
        snaps: list[str] = []
        if render_dir is not None and self.table.camera is not None:
            snaps.append(str(self.table.camera.save_png(Path(render_dir) / f"before_{item.replace(' ', '_')}_to_{to}.png")))
        for attempt in range(ATTEMPTS):
            reason, grasp_kind = self._attempt(item, to, attempt)
            # another grasp and another plan, while the object still lies on the table
            if not reason or not self._retry(reason, item):
                break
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
                              wall_s=time.perf_counter() - t0,
                              cpu_s=time.process_time() - cpu0, perception=self.perception,
                              reason=reason, grasp=grasp_kind, snapshots=tuple(snaps),
                              attempts=attempt + 1)

    def _attempt(self, item: str, to: str, attempt: int) -> tuple[str, str]:
        """One try at the whole handover: (why it failed or "", the grasp's kind)."""
        self.skills.begin(attempt)
        try:
            held = self.skills.pick_up(item, skip=attempt)
        except HandoverFailed as exc:
            self.skills.recover()
            self.table.step(60)
            return str(exc), ""
        try:
            self.skills.place(held, self.skills.palm_candidates(held, to), f"{to}'s palm")
        except HandoverFailed as exc:
            self.skills.recover()
            self.table.step(120)
            return str(exc), held.grasp.kind
        self.table.step(120)   # let it come to rest
        return "", held.grasp.kind

    def _retry(self, reason: str, item: str) -> bool:
        """Worth another try: the object is not in a person's hand or on the floor, it is back
        on the table at rest."""
        if failure_kind(reason) in ("perception", "dropped", "off the palm"):
            return False
        pose = self.table.object_pose(item)
        return -0.01 < pose.p[2] < 0.15 and abs(pose.p[0]) < 1.0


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
