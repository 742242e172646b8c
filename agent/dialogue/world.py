"""The world the agent keeps (issue 14): what is on the table, what is in the hand and what each
person has received, replaced (never mutated) as hand-overs and commands happen."""
from __future__ import annotations

from dataclasses import dataclass, replace


@dataclass(frozen=True)
class Delivery:
    item: str
    to: str


@dataclass(frozen=True)
class World:
    scene: tuple[str, ...]                 # what the session started with, in its order
    table: tuple[str, ...]                 # what is on the table now, in the scene's order
    held: str | None = None
    deliveries: tuple[Delivery, ...] = ()  # who has what now, in the order it was handed over

    @classmethod
    def of(cls, scene: tuple[str, ...]) -> "World":
        return cls(tuple(scene), tuple(scene))

    @property
    def last(self) -> Delivery | None:
        return self.deliveries[-1] if self.deliveries else None

    def received(self, person: str) -> tuple[str, ...]:
        return tuple(d.item for d in self.deliveries if d.to == person)

    def holder(self, item: str) -> str | None:
        """Who has the item now, if it was handed over."""
        return next((d.to for d in reversed(self.deliveries) if d.item == item), None)

    def _on_table(self, items: set[str]) -> tuple[str, ...]:
        return tuple(name for name in self.scene if name in items)

    def delivering(self, item: str, to: str) -> "World":
        """The item is with `to` now: from the table, the hand, or another person."""
        kept = tuple(d for d in self.deliveries if d.item != item)
        return replace(self, table=tuple(n for n in self.table if n != item),
                       held=None if self.held == item else self.held, deliveries=kept + (Delivery(item, to),))

    def undoing(self) -> "World":
        """The last hand-over taken back: the object is on the table again."""
        last = self.last
        if last is None:
            return self
        return replace(self, table=self._on_table(set(self.table) | {last.item}), deliveries=self.deliveries[:-1])

    def grasping(self, item: str) -> "World":
        return replace(self, table=tuple(n for n in self.table if n != item), held=item,
                       deliveries=tuple(d for d in self.deliveries if d.item != item))

    def putting_down(self) -> "World":
        if self.held is None:
            return self
        return replace(self, table=self._on_table(set(self.table) | {self.held}), held=None)
