"""Who carries out "Grasp A to B": the SAPIEN simulation, or nobody (text only)."""
from __future__ import annotations

from typing import Protocol

from agent.decision import Outcome


class Robot(Protocol):
    def hand_over(self, item: str, to: str) -> Outcome: ...


class TextOnly:
    """--no-sim: the decision is the result; nothing moves."""

    def hand_over(self, item: str, to: str) -> Outcome:
        return Outcome(success=True, detail="text only: no simulation")
