"""Direct robot commands (kulecki 3.2): what to do with "grasp the cup", "put it down",
"record a program", ... given what the arm holds and the program being recorded, and doing it.

    decide(u, context) -> Decision          (Action.ARM with a Step, RECORD, ..., or REFUSE)
    act(decision, robot, program) -> (Outcome, Program after the turn)

While a program is recorded, every arm command that succeeds (and every requested handover)
is also appended to it; "execute the program" ends the recording and replays it.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable

from agent.dialogue.decision import Action, Decision, Outcome, Refusal
from agent.dialogue.policy import Policy
from agent.dialogue.robot import Robot
from grounding.ranking import Ranking, named
from nlu import Command, Kind, Understanding
from sim.program import Op, Step

ARM_OPS = {Command.PUT_DOWN: Op.PUT_DOWN, Command.GO_HOME: Op.GO_HOME,
           Command.OPEN_GRIPPER: Op.OPEN_GRIPPER, Command.CLOSE_GRIPPER: Op.CLOSE_GRIPPER,
           Command.SAVE_POSITION: Op.SAVE_POSITION}
PROGRAM_ACTIONS = {Command.RECORD_PROGRAM: Action.RECORD, Command.EXECUTE_PROGRAM: Action.EXECUTE,
                   Command.CLEAR_PROGRAM: Action.CLEAR, Command.STOP: Action.STOP}
COMMAND_ACTIONS = frozenset({Action.ARM, Action.RECORD, Action.EXECUTE, Action.CLEAR, Action.STOP})


@dataclass(frozen=True)
class Program:
    steps: tuple[Step, ...] = ()
    recording: bool = False

    def adding(self, *steps: Step) -> "Program":
        return replace(self, steps=self.steps + steps) if self.recording else self


@dataclass(frozen=True)
class Context:
    """What a command is decided against."""
    scene: tuple[str, ...]
    speaker: str
    held: str | None
    program: Program
    offer_open: bool                       # a proposal or choice question waits for an answer
    rank: Callable[[Understanding], Ranking]
    policy: Policy
    spot: tuple[float, float] | None = None  # where the speaker points on the table, if anywhere


def is_command(u: Understanding, context: Context) -> bool:
    """Direct commands, and "give it to Furong" about what the hand holds. "Give the cup to
    Furong" without the cup in hand stays a request (proposed, then handed over), and so does a
    bare "give it to me" that answers an open offer."""
    if u.kind is Kind.COMMAND and u.command is not Command.GIVE:
        return True
    if u.kind is Kind.NO_INFO:  # "give it to Furong" reads like "(no,) for Furong"
        return not u.item and u.target is not None and not context.offer_open
    if u.kind is not Kind.COMMAND:
        return False
    mentioned = named(u.item.words, context.scene)
    if mentioned:
        return context.held in mentioned
    return context.held is not None or not context.offer_open


def decide(u: Understanding, context: Context) -> Decision:
    command = u.command or Command.GIVE   # a bare "give it to Furong" is understood as NO_INFO
    if command is Command.GRASP:
        return _grasp(u, context)
    if command is Command.GIVE:
        if context.held is None:
            return Decision(Action.REFUSE, refusal=Refusal.NOT_HOLDING)
        to = u.target or context.speaker
        return Decision(Action.ARM, (context.held,), to, step=Step(Op.GIVE, to=to))
    if command in PROGRAM_ACTIONS:
        action = PROGRAM_ACTIONS[command]
        if action is Action.RECORD and context.program.recording:
            return Decision(Action.REFUSE, refusal=Refusal.RECORDING)
        if action in {Action.EXECUTE, Action.CLEAR} and not context.program.steps:
            return Decision(Action.REFUSE, refusal=Refusal.NO_PROGRAM)
        return Decision(action)
    op = ARM_OPS[command]
    if op is Op.PUT_DOWN:
        if context.held is None:
            return Decision(Action.REFUSE, refusal=Refusal.NOT_HOLDING)
        return Decision(Action.ARM, (context.held,), step=Step(Op.PUT_DOWN, at=context.spot))
    return Decision(Action.ARM, step=Step(op))


def _grasp(u: Understanding, context: Context) -> Decision:
    """The object by name or alias ("grab the mug"), else by the requests' ranking."""
    if context.held is not None:
        return Decision(Action.REFUSE, (context.held,), refusal=Refusal.HOLDING)
    if not u.item:
        return Decision(Action.REFUSE, refusal=Refusal.WHICH)
    by_name = named(u.item.words, context.scene)
    if len(by_name) == 1:
        item = next(iter(by_name))
        return Decision(Action.ARM, (item,), step=Step(Op.GRASP, item=item))
    ranking = context.rank(u)
    if not ranking.items or ranking.salience < context.policy.nothing_fits_below:
        return Decision(Action.REFUSE, refusal=Refusal.NOT_HERE)
    if len(ranking.items) > 1 and ranking.gap < context.policy.choice_gap:
        return Decision(Action.REFUSE, ranking.items[:2], refusal=Refusal.WHICH)
    return Decision(Action.ARM, ranking.items[:1], step=Step(Op.GRASP, item=ranking.best))


def act(decision: Decision, robot: Robot, program: Program) -> tuple[Outcome, Program]:
    """Carry out a command decision; returns what happened and the program after it."""
    action = decision.action
    if action is Action.ARM:
        outcome = robot.run(decision.step)
        if not outcome.success:
            return outcome, program
        step = decision.step
        if step.op is Op.SAVE_POSITION:  # in a program, a saved position is a place to go to
            step = Step(Op.MOVE_TO, waypoint=robot.saved_positions)
        return outcome, program.adding(step)
    if action is Action.RECORD:
        return Outcome(True), Program(recording=True)
    if action is Action.EXECUTE:
        return robot.execute(program.steps), Program(program.steps)
    if action is Action.CLEAR:
        return Outcome(True, _steps(len(program.steps))), Program()
    # STOP: what is running stops; so does a recording, keeping what it recorded
    stopped = robot.stop()
    detail = _steps(len(program.steps)) if program.recording else ""
    return Outcome(stopped or program.recording, detail), Program(program.steps)


def recorded_handover(program: Program, decision: Decision, outcome: Outcome) -> Program:
    """A requested handover done while recording is replayed as grasp + give."""
    if not outcome.success:
        return program
    return program.adding(Step(Op.GRASP, item=decision.item), Step(Op.GIVE, to=decision.target))


def _steps(n: int) -> str:
    return f"{n} step{'s' if n != 1 else ''}"
