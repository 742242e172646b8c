"""What the agent decided to do this turn, and what happened when it did."""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from grounding.ranking import Ranking
from nlu.understanding import Understanding
from sim.program import Step


class Action(str, Enum):
    PROPOSE = "propose"            # "Do you mean the bottle, for you?"
    ASK_CHOICE = "ask_choice"      # "The bottle or the cup?"
    HAND_OVER = "hand_over"        # Grasp A to B, in the simulation
    NOTHING_FITS = "nothing_fits"  # nothing suits the request: says so, offers the closest
    GIVE_UP = "give_up"            # every candidate was turned down
    CANCEL = "cancel"              # "never mind"
    NOT_UNDERSTOOD = "not_understood"
    NOTHING_PENDING = "nothing_pending"  # "yes" with no question open
    ARM = "arm"                    # a direct command (Decision.step) run on the arm
    RECORD = "record"              # start recording a program of direct commands
    EXECUTE = "execute"            # replay the recorded program
    CLEAR = "clear"                # forget the program
    STOP = "stop"                  # stop what runs (and the recording)
    REFUSE = "refuse"              # a direct command that cannot be done now (Decision.refusal)


class Refusal(str, Enum):
    NOT_HOLDING = "not_holding"    # give / put down with an empty hand
    HOLDING = "holding"            # grasp with the hand full (Decision.items: what it holds)
    WHICH = "which"                # grasp what? (Decision.items: the two closest, if any)
    NOT_HERE = "not_here"          # nothing on the table fits the name
    NO_PROGRAM = "no_program"      # execute / clear with nothing recorded
    RECORDING = "recording"        # "record a program" while recording


# Actions that put one item to the person as a yes/no question.
PROPOSALS = frozenset({Action.PROPOSE, Action.NOTHING_FITS})


@dataclass(frozen=True)
class Decision:
    action: Action
    items: tuple[str, ...] = ()    # the proposed / offered / handed-over item(s)
    target: str | None = None
    step: Step | None = None       # Action.ARM: the command
    refusal: Refusal | None = None

    @property
    def item(self) -> str | None:
        return self.items[0] if self.items else None

    @property
    def proposes(self) -> bool:
        return self.action in PROPOSALS and bool(self.items)

    @property
    def command(self) -> str | None:
        """The paper's robot control language: "Grasp A to B"; a direct command as it is run."""
        if self.action in {Action.PROPOSE, Action.NOTHING_FITS, Action.HAND_OVER} and self.item:
            return f"Grasp {self.item} to {self.target}"
        return self.step.describe() if self.step is not None else None


@dataclass(frozen=True)
class Outcome:
    """The result of acting on a hand-over or a direct command."""
    success: bool
    detail: str = ""
    snapshot: str | None = None


@dataclass(frozen=True)
class Turn:
    """One turn through the pipeline: understand -> rank -> decide -> act."""
    number: int
    user: str
    understanding: Understanding
    ranking: Ranking | None
    decision: Decision
    outcome: Outcome | None
    reply: str
    closed_rr: float | None = None  # set when this turn closed a request
