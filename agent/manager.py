"""The dialogue manager: one turn = understand -> rank -> decide -> act, over one Session."""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np

from agent import replies
from agent.decision import Action, Decision, Outcome, Turn
from agent.policy import Policy
from agent.robot import Robot, TextOnly
from agent.session_log import SessionLog
from agent.state import RequestState
from grounding.ranking import Query, Ranking, named, rank, ruled_out
from nlu import Kind, Understanding, understand

TARGET_ONLY_KINDS = {Kind.REQUEST, Kind.NO_INFO, Kind.COMMAND}
ITEM_COMMANDS = {"grasp", "give"}


@dataclass
class Session:
    """All the dialogue state: the scene, the people, the open request and what was achieved."""
    scene: tuple[str, ...]
    users: tuple[str, ...]
    speaker: str
    request: RequestState | None = None
    rrs: list[float] = field(default_factory=list)
    turns: int = 0
    last_ranking: Ranking | None = None
    log: SessionLog | None = None

    @property
    def mrr(self) -> float | None:
        return sum(self.rrs) / len(self.rrs) if self.rrs else None


class DialogueManager:
    def __init__(self, session: Session, weights: np.ndarray, policy: Policy,
                 robot: Robot | None = None):
        self.session = session
        self.weights = weights
        self.policy = policy
        self.robot = robot or TextOnly()

    # -- the pipeline -------------------------------------------------------------------------
    def turn(self, text: str) -> Turn:
        started = time.perf_counter()
        session = self.session
        understanding = understand(text, session.users, session.speaker)
        decision, request, ranking, rr = self._decide(understanding, session.request)
        outcome = self._act(decision)
        session.request = None if rr is not None else request
        session.turns += 1
        if rr is not None:
            session.rrs.append(rr)
        if ranking is not None:
            session.last_ranking = ranking
        turn = Turn(session.turns, understanding.text, understanding, ranking, decision, outcome,
                    replies.reply(decision, understanding, outcome, session.speaker, request), rr)
        if session.log is not None:
            session.log.append(replies.log_record(turn, time.perf_counter() - started, session.mrr))
        return turn

    def reset(self) -> None:
        self.session.request = None

    # -- decide -------------------------------------------------------------------------------
    def _decide(self, u: Understanding, request: RequestState | None):
        """Returns (decision, request state after the turn, ranking or None, RR if it closed)."""
        if u.kind is Kind.UNKNOWN:
            return Decision(Action.NOT_UNDERSTOOD), request, None, None
        if u.kind is Kind.NEVER_MIND:
            return Decision(Action.CANCEL), request, None, (0.0 if request else None)
        if u.kind is Kind.COMMAND and u.command not in ITEM_COMMANDS:
            return Decision(Action.UNSUPPORTED), request, None, None

        if request is None or not request.offered:
            if u.kind in {Kind.YES, Kind.NO, Kind.OTHER_ONE} or (u.kind is Kind.NO_INFO and not u.item):
                return Decision(Action.NOTHING_PENDING), request, None, None
            return self._start(u)

        if u.kind is Kind.YES:
            if len(request.offered) > 1:  # "yes" to "the bottle or the cup?" chooses nothing
                return Decision(Action.ASK_CHOICE, request.offered, request.target), request, None, None
            return self._accept(request, request.offered[0])
        if u.kind in {Kind.NO, Kind.OTHER_ONE}:
            return self._propose(request.rejecting(request.offered))
        request = replace(request, target=u.target or request.target)
        if u.item:
            chosen = self._chosen(u, request)
            if chosen is not None:  # "the banana" to "apple or banana?"; "yes, the bottle"
                return self._accept(request, chosen)
        elif u.kind in TARGET_ONLY_KINDS and u.target:  # "not for me, for Furong"
            return self._offer(request, request.offered, self._ranking(request))
        if u.kind is Kind.NO_INFO or len(request.offered) > 1 or u.target is None:
            # "the red fruit" / "something crunchy" while an offer is open: more about the same
            return self._refine(u, request)
        return self._start(u, abandoned=request)  # "Actually, I'm thirsty": a new request

    def _start(self, u: Understanding, abandoned: RequestState | None = None):
        request = RequestState(queries=(), target=u.target or self.session.speaker)
        request = replace(request, rejected=ruled_out(u.negated, self.session.scene))
        decision, request, ranking, rr = self._propose(request.with_query(self._query(u)))
        if abandoned is not None:  # a new request mid-dialogue closes the old one unanswered
            self.session.rrs.append(0.0)
        return decision, request, ranking, rr

    def _refine(self, u: Understanding, request: RequestState):
        """"No, something sour": paper Eq. 4 with the new words; a bare "no, ..." moves on."""
        request = request.rejecting(request.offered)
        request = replace(request, rejected=request.rejected | ruled_out(u.negated, self.session.scene))
        if not u.item:
            return self._propose(request)
        request = request.with_query(self._query(u))
        by_name = named(u.item.words, self.session.scene) - request.rejected
        if len(by_name) == 1:  # "no, the apple": a correction that names the object decides
            return self._offer(request, tuple(by_name), self._ranking(request))
        return self._propose(request)

    def _propose(self, request: RequestState):
        ranking = self._ranking(request)
        if request.offers >= self.policy.max_offers or not ranking.items:
            return Decision(Action.GIVE_UP), request, ranking, 0.0
        if ranking.salience < self.policy.nothing_fits_below:
            # say so, but offer the closest thing: the person may still want it
            decision, request, _, _ = self._offer(request, ranking.items[:1], ranking)
            return Decision(Action.NOTHING_FITS, decision.items, decision.target), request, ranking, None
        if not request.asked_choice and len(ranking.items) > 1 and ranking.gap < self.policy.choice_gap:
            return self._offer(request, ranking.items[:2], ranking)
        return self._offer(request, ranking.items[:1], ranking)

    def _offer(self, request: RequestState, items: tuple[str, ...], ranking: Ranking):
        request = request.offering(items, choice=len(items) > 1)
        action = Action.ASK_CHOICE if len(items) > 1 else Action.PROPOSE
        return Decision(action, items, request.target), request, ranking, None

    def _accept(self, request: RequestState, item: str):
        return Decision(Action.HAND_OVER, (item,), request.target), request, None, 1.0 / request.offers

    def _chosen(self, u: Understanding, request: RequestState) -> str | None:
        """The offered item the answer picks: the one it names, or, failing that, the one it
        ranks best in the whole scene (if that is on offer)."""
        by_name = named(u.item.words, request.offered)
        if len(by_name) == 1:
            return next(iter(by_name))
        if len(request.offered) < 2:
            return None
        best = rank([self._query(u)], self.session.scene, self.weights, request.rejected).best
        return best if best in request.offered else None

    # -- rank ---------------------------------------------------------------------------------
    def _ranking(self, request: RequestState) -> Ranking:
        return rank(list(request.queries), self.session.scene, self.weights, request.rejected)

    @staticmethod
    def _query(u: Understanding) -> Query:
        return Query(sentence=u.text, words=u.item.words, phrase=u.item.phrase)

    # -- act ----------------------------------------------------------------------------------
    def _act(self, decision: Decision) -> Outcome | None:
        if decision.action is not Action.HAND_OVER:
            return None
        outcome = self.robot.hand_over(decision.item, decision.target)
        if not outcome.success:  # one retry: slips and planning failures are often transient
            retry = self.robot.hand_over(decision.item, decision.target)
            outcome = replace(retry, detail=f"{outcome.detail}; retried: {retry.detail}")
        return outcome


def new_manager(scene: tuple[str, ...], users: tuple[str, ...], speaker: str,
                robot: Robot | None = None, log: SessionLog | None = None,
                choice_gap: float | None = None) -> DialogueManager:
    """A manager over a fresh session, with the trained weights and calibrated policy
    (choice_gap overrides the calibrated one, for exercising the choice-question branch)."""
    from agent.models import ranker

    model = ranker()
    policy = model.policy if choice_gap is None else replace(model.policy, choice_gap=choice_gap)
    return DialogueManager(Session(tuple(scene), tuple(users), speaker, log=log), model.weights,
                           policy, robot)
