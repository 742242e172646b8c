"""What the agent decided to do this turn, and what happened when it did."""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from grounding.ranking import Ranking
from nlu.understanding import Understanding


class Action(str, Enum):
    PROPOSE = "propose"            # "Do you mean the bottle, for you?"
    ASK_CHOICE = "ask_choice"      # "The bottle or the cup?"
    HAND_OVER = "hand_over"        # Grasp A to B, in the simulation
    NOTHING_FITS = "nothing_fits"  # nothing suits the request: says so, offers the closest
    GIVE_UP = "give_up"            # every candidate was turned down
    CANCEL = "cancel"              # "never mind"
    NOT_UNDERSTOOD = "not_understood"
    NOTHING_PENDING = "nothing_pending"  # "yes" with no question open
    UNSUPPORTED = "unsupported"    # a robot command this agent does not run


# Actions that put one item to the person as a yes/no question.
PROPOSALS = frozenset({Action.PROPOSE, Action.NOTHING_FITS})


@dataclass(frozen=True)
class Decision:
    action: Action
    items: tuple[str, ...] = ()    # the proposed / offered / handed-over item(s)
    target: str | None = None

    @property
    def item(self) -> str | None:
        return self.items[0] if self.items else None

    @property
    def proposes(self) -> bool:
        return self.action in PROPOSALS and bool(self.items)

    @property
    def command(self) -> str | None:
        """The paper's robot control language: "Grasp A to B"."""
        if self.action in {Action.PROPOSE, Action.NOTHING_FITS, Action.HAND_OVER} and self.item:
            return f"Grasp {self.item} to {self.target}"
        return None


@dataclass(frozen=True)
class Outcome:
    """The result of acting on a hand-over."""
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
