"""Who carries out "Grasp A to B" and the direct commands: the SAPIEN simulation, or nobody.

Both keep what is in the hand and the saved positions, so that "put it down" holding nothing
is refused the same way with the simulation on and off.
"""
from __future__ import annotations

from typing import Protocol

from agent.dialogue.decision import Outcome
from sim.program import Op, Step, run_program


class Robot(Protocol):
    @property
    def held(self) -> str | None: ...          # what is in the hand

    @property
    def saved_positions(self) -> int: ...      # how many positions "save this position" saved

    def hand_over(self, item: str, to: str) -> Outcome: ...

    def run(self, step: Step) -> Outcome: ...

    def execute(self, program: tuple[Step, ...]) -> Outcome: ...

    def stop(self) -> bool: ...                # True if it stopped something that was running


class TextOnly:
    """--no-sim: the decision is the result; nothing moves, but the hand and the saved
    positions are tracked as if every command succeeded."""

    detail = "text only: no simulation"

    def __init__(self) -> None:
        self.held: str | None = None
        self.saved_positions = 0

    def hand_over(self, item: str, to: str) -> Outcome:
        self.held = None
        return Outcome(success=True, detail=self.detail)

    def run(self, step: Step) -> Outcome:
        if step.op in {Op.GIVE, Op.PUT_DOWN} and self.held is None:
            return Outcome(False, "I am not holding anything")
        if step.op is Op.GRASP and self.held is not None:
            return Outcome(False, f"I am already holding the {self.held}")
        if step.op is Op.MOVE_TO and not 1 <= (step.waypoint or 0) <= self.saved_positions:
            return Outcome(False, f"there is no saved position {step.waypoint}")
        if step.op is Op.GRASP:
            self.held = step.item
        elif step.op in {Op.GIVE, Op.PUT_DOWN, Op.OPEN_GRIPPER}:
            self.held = None
        elif step.op is Op.SAVE_POSITION:
            self.saved_positions += 1
        return Outcome(True, self.detail)

    def execute(self, program: tuple[Step, ...]) -> Outcome:
        def run(step: Step) -> tuple[bool, str]:
            outcome = self.run(step)
            return outcome.success, outcome.detail
        success, detail = run_program(program, run)
        return Outcome(success, f"{detail}, {self.detail}" if success else detail)

    def stop(self) -> bool:
        return False
