"""What the agent decided to do this turn, and what happened when it did."""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from agent.dialogue.world import Delivery, World
from grounding.ranking import Ranking
from nlu.understanding import Act, Understanding
from sim.program import Step


class Action(str, Enum):
    PROPOSE = "propose"            # "Do you mean the bottle, for you?"
    ASK_CHOICE = "ask_choice"      # "The bottle or the cup?"
    ASK_OPEN = "ask_open"          # "What will you use it for?" (Decision.question)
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
    ANSWER = "answer"              # a greeting, a question about the world, ... (Decision.answer)
    UNDO = "undo"                  # the last hand-over taken back onto the table
    NOT_HERE = "not_here"          # the object asked for is not on the table, and nothing else fits
    PROPOSE_PLAN = "propose_plan"  # several hand-overs asked for at once, confirmed once (Decision.plan)


class Refusal(str, Enum):
    NOT_HOLDING = "not_holding"    # give / put down with an empty hand
    HOLDING = "holding"            # grasp with the hand full (Decision.items: what it holds)
    WHICH = "which"                # grasp what? (Decision.items: the two closest, if any)
    NOT_HERE = "not_here"          # nothing on the table fits the name
    NO_PROGRAM = "no_program"      # execute / clear with nothing recorded
    RECORDING = "recording"        # "record a program" while recording


@dataclass(frozen=True)
class Answer:
    """What a dialogue act other than a request is answered with: the world as it is now."""
    act: Act
    world: World
    people: tuple[str, ...] = ()       # ask_people: who is at the table; ask_history: who was asked about
    item: str | None = None            # ask_where: the object asked about, if it is one
    asked: str = ""                    # ask_where: the words asked about, when they name no object
    near: str | None = None            # ask_where: the person the object is nearest to


class Facet(str, Enum):
    """What an open question asks about the wanted object: catalog knowledge of the candidates."""
    USE = "use"          # "What will you use it for?": corpora/objects.yaml uses
    KIND = "kind"        # "What kind of thing is it?": its hypernyms
    COLOUR = "colour"    # "What colour is it?"


@dataclass(frozen=True)
class OpenQuestion:
    facet: Facet
    candidates: tuple[str, ...]    # the conformal set it narrows, best first
    gain: float                    # expected information gain over the candidates, bits


@dataclass(frozen=True)
class Missing:
    """The words named an object that is not on the table (and who has it, if it was handed over)."""
    words: str
    holder: str | None = None


# Actions that put one item to the person as a yes/no question.
PROPOSALS = frozenset({Action.PROPOSE, Action.NOTHING_FITS})


@dataclass(frozen=True)
class Decision:
    action: Action
    items: tuple[str, ...] = ()    # the proposed / offered / handed-over item(s)
    target: str | None = None
    step: Step | None = None       # Action.ARM: the command
    refusal: Refusal | None = None
    answer: Answer | None = None   # Action.ANSWER
    missing: Missing | None = None   # said first: what was asked for is not on the table
    dropped: tuple[str, ...] = ()  # said first: the open question a new request replaced
    passed_from: str | None = None  # Action.HAND_OVER of an object someone already had
    plan: tuple[Delivery, ...] = ()  # PROPOSE_PLAN, and the HAND_OVER that carries it out, in order
    question: OpenQuestion | None = None  # Action.ASK_OPEN
    direct: bool = False           # HAND_OVER of a confident request, without asking first
    taken_back: str | None = None  # said first: the object handed over at once and turned down, now on the table again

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
