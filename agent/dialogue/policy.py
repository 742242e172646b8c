"""When to ask instead of guess, and when to say nothing fits: thresholds calibrated on data.

The candidate set is a split conformal prediction set (Ren et al. 2023, "Robots that ask for
help"): an object's nonconformity is how far it trails the best object, in standardised score
units; on the dev requests, the nonconformity of the closest acceptable object is recorded, and
its finite-sample quantile at the chosen level is the set's width. An object that would not fit
on its own (under the nothing-fits floor) is never in a set: a wanted one that trails the best
and scores under the floor has an infinite score, so levels above the share of the others have
no finite width. A set of one object is proposed, a small one offered as a choice, a larger one
narrowed by an open question. A clear request's lone candidate that leads the runner-up by a
margin calibrated on the dev requests and dialogues is handed over without "Do you mean...?"
(issue 14 point 7; the person can still say "no, not that"). A vague or feeling request never
named what it wants, so it is always confirmed.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path

from agent.dialogue.decision import Action
from grounding.ranking import Ranking
from grounding.store import write_atomic
from nlu.understanding import RequestType

MAX_OFFERS = 6
MAX_CHOICE = 3  # a choice question names at most this many objects; more is asked openly


def conformal_width(nonconformity: tuple[float, ...], level: float) -> float:
    """The split-conformal threshold: the ceil((n + 1) * level)-th smallest calibration score
    (infinite when there are too few scores for the level)."""
    n = len(nonconformity)
    k = math.ceil((n + 1) * level)
    return sorted(nonconformity)[k - 1] if 1 <= k <= n else math.inf


def nonconformity(ranking: Ranking, wanted: tuple[str, ...], floor: float = -math.inf) -> float:
    """How far the closest wanted object trails the best one (standardised score units; a set
    at least that wide holds it). Infinite when no wanted object is ranked at all, or when each
    one trails the best and scores under the nothing-fits `floor`: no set offers what would not
    fit on its own."""
    trailing = [ranking.salience - score for i, (item, score) in enumerate(zip(ranking.items, ranking.scores))
                if item in wanted and fits(i, score, floor)]
    return round(min(trailing), 6) if trailing else math.inf


def opening_of(ranking: Ranking, wanted: tuple[str, ...], floor: float = -math.inf) -> "Opening":
    """A request's first ranking with the sets as offered under the nothing-fits `floor`: a
    runner-up that would not fit is never offered, so it asks nothing."""
    runner_up_fits = len(ranking.scores) < 2 or fits(1, ranking.scores[1], floor)
    return Opening(nonconformity(ranking, wanted, floor), ranking.gap if runner_up_fits else math.inf)


def fits(rank: int, score: float, floor: float) -> bool:
    """Whether the object at `rank` (0: the best) may be put forward: the best always is (the
    policy says so when nothing fits), any other only when it scores at the nothing-fits floor."""
    return rank == 0 or score >= floor


def lead_of(ranking: Ranking, item: str) -> float:
    """How far `item` leads the runner-up (minus infinity when it is not the best object)."""
    return ranking.gap if item == ranking.best else -math.inf


@dataclass(frozen=True)
class Opening:
    """A request's first ranking, as the report sees it: how far what is wanted trails the best
    object (its conformal score), and how far the best leads the runner-up."""
    nonconformity: float
    lead: float


@dataclass(frozen=True)
class Proposal:
    """A request's first yes/no proposal, as the confident hand-over rule sees it: how far the
    proposed object led the runner-up, whether it was what the person wanted (for them), and the
    request's type as the classifier said it."""
    lead: float
    right: bool
    kind: RequestType | None


@dataclass(frozen=True)
class Move:
    """What the policy makes of one ranking: the action and the objects it puts forward
    (for an open question, the candidates it narrows), best first."""
    action: Action
    items: tuple[str, ...]


@dataclass(frozen=True)
class Policy:
    # Scores are standardised over the catalog (see grounding.ranking.standardise).
    # The candidate set: the best object and every object behind it by at most this.
    choice_gap: float = 0.1
    # Say nothing fits (and offer the closest anyway) when the best object scores below this.
    nothing_fits_below: float = float("-inf")
    max_offers: int = MAX_OFFERS
    confidence: float | None = None         # the level choice_gap is the conformal width at
    nonconformity: tuple[float, ...] = ()   # dev requests: how far the closest acceptable object trailed
    # A clear request's first lone candidate that leads the runner-up by at least this is handed over at once.
    hand_over_lead: float = math.inf

    def at_confidence(self, level: float) -> "Policy":
        """The policy whose candidate sets hold a wanted object with probability `level`."""
        if not self.nonconformity:
            raise ValueError("this policy has no conformal calibration")
        return replace(self, confidence=level, choice_gap=conformal_width(self.nonconformity, level))

    def within(self, trailing: float) -> bool:
        """Whether an object that trails the best by this much is in the candidate set."""
        return trailing <= self.choice_gap and trailing < math.inf  # infinite: no set holds it

    def candidates(self, ranking: Ranking) -> tuple[str, ...]:
        """The conformal prediction set, best first: a choice of the cat, the dog or the cup is
        no choice, so an object that would not fit on its own is never in it (see nonconformity)."""
        return tuple(item for i, (item, score) in enumerate(zip(ranking.items, ranking.scores))
                     if self.within(ranking.salience - score) and fits(i, score, self.nothing_fits_below))

    def confident(self, ranking: Ranking, item: str, kind: RequestType | None) -> bool:
        """Whether `item` is clear enough to hand over without asking: the request is a clear one,
        and `item` is its best object, ahead of the runner-up by the calibrated margin."""
        return kind is RequestType.CLEAR and lead_of(ranking, item) >= self.hand_over_lead

    def move(self, ranking: Ranking, may_choose: bool = True, may_ask: bool = True,
             pointed: bool = False, described: bool = True, may_hand_over: bool = False,
             kind: RequestType | None = None, of_named_kind: frozenset[str] = frozenset()) -> Move:
        """The decision a ranking calls for. `may_choose` / `may_ask`: no choice / open question
        was asked yet; `pointed`: a pointing gesture says what the person means, so "nothing
        fits" does not apply; `described`: words said what is wanted (not "give me this" alone);
        `may_hand_over`: nothing was put forward yet, so a confident object (for a request of
        type `kind`) may be handed over; `of_named_kind`: the objects here of a kind the words
        name ("any fruit?"), to which the candidate set narrows when some of them are in it."""
        if not ranking.items:
            return Move(Action.GIVE_UP, ())
        if pointed and not described:  # the set's width is calibrated on words, and none were said
            return Move(Action.PROPOSE, ranking.items[:1])
        if not pointed and ranking.salience < self.nothing_fits_below:
            return Move(Action.NOTHING_FITS, ranking.items[:1])
        candidates = self.candidates(ranking)
        candidates = tuple(item for item in candidates if item in of_named_kind) or candidates
        if len(candidates) == 1:
            confident = may_hand_over and self.confident(ranking, candidates[0], kind)
            return Move(Action.HAND_OVER if confident else Action.PROPOSE, candidates)
        if len(candidates) > MAX_CHOICE and may_ask:
            return Move(Action.ASK_OPEN, candidates)
        if may_choose:
            return Move(Action.ASK_CHOICE, candidates[:MAX_CHOICE])
        return Move(Action.PROPOSE, candidates[:1])

    def save(self, path: Path) -> None:
        write_atomic(path, json.dumps(asdict(self), indent=2).encode())

    @classmethod
    def load(cls, path: Path) -> "Policy":
        return cls.of(json.loads(path.read_text()))

    @classmethod
    def of(cls, record: dict) -> "Policy":
        """A policy from its JSON record (lists back to tuples)."""
        return cls(**{**record, "nonconformity": tuple(record.get("nonconformity", ()))})
