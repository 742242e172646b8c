"""The arm's command language: one Step is one direct command, a program is a tuple of Steps.

Pure data (no SAPIEN), so the text-only robot and the dialogue manager share it with the
simulator's arm session (sim/arm.py).
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Callable


class Op(str, Enum):
    GRASP = "grasp"                  # pick up `item` and hold it
    GIVE = "give"                    # hand what is held to `to`
    PUT_DOWN = "put_down"            # on the table at `at`, or where it was picked up
    GO_HOME = "go_home"
    OPEN_GRIPPER = "open_gripper"
    CLOSE_GRIPPER = "close_gripper"
    SAVE_POSITION = "save_position"  # remember the arm's configuration as a waypoint
    MOVE_TO = "move_to"              # go to saved waypoint number `waypoint` (1-based)


@dataclass(frozen=True)
class Step:
    op: Op
    item: str | None = None
    to: str | None = None
    at: tuple[float, float] | None = None   # a spot on the table (x, y), metres, robot frame
    waypoint: int | None = None

    def describe(self) -> str:
        """What the step does, as a verb phrase: "grasp the cup", "go to position 2"."""
        if self.op is Op.GRASP:
            return f"grasp the {self.item}"
        if self.op is Op.GIVE:
            return f"give it to {self.to}"
        if self.op is Op.PUT_DOWN:
            return (f"put it down at ({self.at[0]:.2f}, {self.at[1]:.2f})" if self.at
                    else "put it down where it was")
        if self.op is Op.MOVE_TO:
            return f"go to position {self.waypoint}"
        return self.op.value.replace("_", " ")


def run_program(program: tuple[Step, ...], run: Callable[[Step], tuple[bool, str]],
                halted: Callable[[], bool] = lambda: False) -> tuple[bool, str]:
    """Run the steps in order with `run` (-> success, detail); stop at the first that fails, or
    when `halted()` says so. Returns (success, what happened)."""
    for number, step in enumerate(program, 1):
        if halted():
            return False, f"stopped before step {number} of {len(program)}"
        success, detail = run(step)
        if not success:
            return False, f"step {number} of {len(program)} ({step.describe()}) failed: {detail}"
    return True, f"{len(program)} step{'s' if len(program) != 1 else ''}"
