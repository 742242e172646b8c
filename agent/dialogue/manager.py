"""The dialogue manager: one turn = understand -> rank -> decide -> act, over one Session."""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Callable

from agent.dialogue import direct_commands as commands
from agent.dialogue import replies
from agent.dialogue.decision import Action, Decision, Outcome, Turn
from agent.dialogue.policy import Policy
from agent.dialogue.robot import Robot, TextOnly
from agent.dialogue.session_log import SessionLog
from agent.dialogue.state import RequestState
from agent.dialogue.world_view import seen_layout
from grounding.fusion import Evidence
from grounding.gesture import Pointing, pointed
from grounding.ground import GroundingModel, ground
from grounding.ranking import Query, Ranking, named, ruled_out
from grounding.view import SceneView
from nlu import Kind, Understanding, understand

TARGET_ONLY_KINDS = {Kind.REQUEST, Kind.NO_INFO, Kind.COMMAND}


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
    program: commands.Program = commands.Program()   # direct commands recorded for replay

    @property
    def mrr(self) -> float | None:
        return sum(self.rrs) / len(self.rrs) if self.rrs else None


@dataclass(frozen=True)
class Decided:
    """The decide stage's result for one turn."""
    decision: Decision
    request: RequestState | None         # the open request after the turn
    ranking: Ranking | None = None
    closed_rr: float | None = None       # set when the turn closed the request


@dataclass(frozen=True)
class Learned:
    """What the manager is given: grounding's learned parameters and the calibrated policy
    (agent/learning builds them)."""
    grounding: GroundingModel
    policy: Policy

    def with_choice_gap(self, gap: float) -> "Learned":
        return replace(self, policy=replace(self.policy, choice_gap=gap))

    def manager(self, scene: tuple[str, ...], users: tuple[str, ...], speaker: str,
                robot: Robot | None = None, log: SessionLog | None = None,
                look: Callable[[], SceneView | None] | None = None) -> "DialogueManager":
        """A manager over a fresh session."""
        return DialogueManager(Session(tuple(scene), tuple(users), speaker, log=log), self, robot, look)


class DialogueManager:
    def __init__(self, session: Session, learned: Learned, robot: Robot | None = None,
                 look: Callable[[], SceneView | None] | None = None):
        self.session = session
        self.grounding = learned.grounding
        self.policy = learned.policy
        self.robot = robot or TextOnly()
        # the table as the agent sees it now (the simulator's perception, or the seeded layout)
        self.look = look or (lambda: seen_layout(session.scene, session.users))

    # -- the pipeline: understand -> rank -> decide -> act ---------------------------------------
    def turn(self, text: str, gesture: Pointing | None = None) -> Turn:
        """One utterance, with the pointing gesture that came with it, if any."""
        started = time.perf_counter()
        session = self.session
        understanding = understand(text, session.users, session.speaker, self.grounding.words)
        evidence = self.pointed_evidence(gesture) if gesture is not None else None
        spot = gesture.table_spot() if gesture is not None else None  # "put it down there"
        decided = self._decide(understanding, session.request, evidence, spot)
        outcome = self._act(decided.decision)
        session.request = None if decided.closed_rr is not None else decided.request
        session.turns += 1
        if decided.closed_rr is not None:
            session.rrs.append(decided.closed_rr)
        if decided.ranking is not None:
            session.last_ranking = decided.ranking
        turn = Turn(session.turns, understanding.text, understanding, decided.ranking, decided.decision,
                    outcome, replies.reply(decided.decision, understanding, outcome, session.speaker,
                                           decided.request), decided.closed_rr)
        if session.log is not None:
            session.log.append_turn(turn, time.perf_counter() - started, session.mrr)
        return turn

    def reset(self) -> None:
        self.session.request = None

    def pointed_evidence(self, gesture: Pointing) -> Evidence:
        """What a pointing gesture says about each object of the chat's scene."""
        scene = set(self.session.scene)
        view = self.look()
        return pointed(gesture, [o for o in view.objects if o.name in scene] if view else [])

    # -- decide -------------------------------------------------------------------------------
    def _decide(self, u: Understanding, request: RequestState | None, pointing: Evidence | None = None,
                spot: tuple[float, float] | None = None) -> Decided:
        if pointing is not None and not u.item and u.kind is not Kind.COMMAND and u.deictic:
            return self._pointed_at(u, request, pointing)  # "give me this"; "put it there" is a command
        if pointing is not None and request is not None:
            request = replace(request, pointed=pointing)
        if u.kind is Kind.UNKNOWN:
            return Decided(Decision(Action.NOT_UNDERSTOOD), request)
        if u.kind is Kind.NEVER_MIND:
            return Decided(Decision(Action.CANCEL), request, closed_rr=0.0 if request else None)
        context = self._command_context(request, spot)
        if commands.is_command(u, context):
            return Decided(commands.decide(u, context), request)

        if request is None or not request.offered:
            if u.kind in {Kind.YES, Kind.NO, Kind.OTHER_ONE} or (u.kind is Kind.NO_INFO and not u.item):
                return Decided(Decision(Action.NOTHING_PENDING), request)
            return self._start(u, pointed=pointing)

        if u.kind is Kind.YES:
            if len(request.offered) > 1:  # "yes" to "the bottle or the cup?" chooses nothing
                return Decided(Decision(Action.ASK_CHOICE, request.offered, request.target), request)
            return self._accept(request, request.offered[0])
        if u.kind in {Kind.NO, Kind.OTHER_ONE}:
            return self._propose(request.rejecting(request.offered))
        request = replace(request, target=u.target or request.target)
        if u.item:
            answered = self._answered(u, request)
            if answered is not None:
                return answered
        elif u.kind in TARGET_ONLY_KINDS and u.target:  # "not for me, for Furong"
            return self._offer(request, request.offered, self._ranking(request))
        if u.kind is Kind.NO_INFO or len(request.offered) > 1 or u.target is None:
            # "the red fruit" / "something crunchy" while an offer is open: more about the same
            return self._refine(u, request)
        return self._start(u, abandoned=request, pointed=pointing)  # "Actually, I'm thirsty": a new request

    def _start(self, u: Understanding, abandoned: RequestState | None = None,
               pointed: Evidence | None = None) -> Decided:
        decided = self._propose(opening_request(u, self.session.speaker, self.session.scene, pointed))
        if abandoned is not None:  # a new request mid-dialogue closes the old one unanswered
            self.session.rrs.append(0.0)
        return decided

    def _refine(self, u: Understanding, request: RequestState) -> Decided:
        """"No, something sour": paper Eq. 4 with the new words; a bare "no, ..." moves on."""
        offered = request.offered
        request = request.rejecting(offered)
        request = replace(request, rejected=request.rejected | ruled_out(u.negated, self.session.scene))
        if not u.item:
            return self._propose(request)
        request = request.with_query(query_of(u))
        # "no, the apple": a correction that names one object decides, even one turned down earlier
        by_name = named(u.item.words, self.session.scene) - ruled_out(u.negated, self.session.scene) \
            - set(offered)
        if len(by_name) == 1:
            request = replace(request, rejected=request.rejected - by_name)
            return self._offer(request, tuple(by_name), self._ranking(request))
        return self._propose(request)

    def _pointed_at(self, u: Understanding, request: RequestState | None, pointing: Evidence) -> Decided:
        """"Give me this", "no, that one" with a pointing gesture: the words only point, so the
        gesture says which object; a "no" turns the open offer down first."""
        if request is None or not request.offered:
            return self._propose(opening_request(u, self.session.speaker, self.session.scene, pointing))
        if u.negative:
            request = request.rejecting(request.offered)
        request = replace(request, pointed=pointing, target=u.target or request.target)
        best = self._ranking(request).best
        if not u.negative and best in request.offered:  # "this one" at what was offered
            return self._accept(request, best)
        return self._propose(request)

    def _propose(self, request: RequestState) -> Decided:
        ranking = self._ranking(request)
        if request.offers >= self.policy.max_offers or not ranking.items:
            return Decided(Decision(Action.GIVE_UP), request, ranking, 0.0)
        # "nothing fits" judges words; an object pointed at is what the person means
        if request.pointed is None and ranking.salience < self.policy.nothing_fits_below:
            # say so, but offer the closest thing: the person may still want it
            offered = self._offer(request, ranking.items[:1], ranking)
            decision = offered.decision
            return replace(offered, decision=Decision(Action.NOTHING_FITS, decision.items, decision.target))
        if not request.asked_choice and len(ranking.items) > 1 and ranking.gap < self.policy.choice_gap:
            return self._offer(request, ranking.items[:2], ranking)
        return self._offer(request, ranking.items[:1], ranking)

    @staticmethod
    def _offer(request: RequestState, items: tuple[str, ...], ranking: Ranking) -> Decided:
        request = request.offering(items, choice=len(items) > 1)
        action = Action.ASK_CHOICE if len(items) > 1 else Action.PROPOSE
        return Decided(Decision(action, items, request.target), request, ranking)

    @staticmethod
    def _accept(request: RequestState, item: str) -> Decided:
        return Decided(Decision(Action.HAND_OVER, (item,), request.target), request,
                       closed_rr=1.0 / request.offers)

    def _answered(self, u: Understanding, request: RequestState) -> Decided | None:
        """An answer with item words that settles the open offer: the offer it names ("the banana"
        to "apple or banana?"; "yes, the bottle"), or, to a choice, the offer the request with the
        answer ranks best in the whole scene. A "no, ..." never hands over by ranking: it turns a
        single offer down even when it names it ("no, to catch the ball"), and to a choice it has
        the best-fitting offer confirmed ("no, the long yellow one"). None: the answer is news."""
        negative = u.kind is Kind.NO_INFO
        if negative and len(request.offered) == 1:
            return None
        by_name = named(u.item.words, request.offered)
        if len(by_name) == 1:
            return self._accept(request, next(iter(by_name)))
        if len(request.offered) < 2:
            return None
        refined = request.with_query(query_of(u))
        ranking = self._ranking(refined)
        if ranking.best not in request.offered:
            return None  # neither offer fits best: more about the same request
        if negative:
            return self._offer(refined, (ranking.best,), ranking)
        return self._accept(request, ranking.best)

    # -- rank ---------------------------------------------------------------------------------
    def _ranking(self, request: RequestState) -> Ranking:
        session = self.session
        return ground(request.queries, session.scene, self.grounding, session.speaker, self.look,
                      request.rejected, request.pointed)

    # -- act ----------------------------------------------------------------------------------
    def _command_context(self, request: RequestState | None, spot) -> commands.Context:
        session = self.session
        return commands.Context(
            session.scene, session.speaker, self.robot.held, session.program,
            offer_open=bool(request and request.offered),
            rank=lambda u: ground((query_of(u),), session.scene, self.grounding, session.speaker),
            policy=self.policy, spot=spot)

    def _act(self, decision: Decision) -> Outcome | None:
        if decision.action in commands.COMMAND_ACTIONS:
            outcome, self.session.program = commands.act(decision, self.robot, self.session.program)
            return outcome
        if decision.action is not Action.HAND_OVER:
            return None
        outcome = self.robot.hand_over(decision.item, decision.target)
        if not outcome.success:  # one retry: slips and planning failures are often transient
            retry = self.robot.hand_over(decision.item, decision.target)
            outcome = replace(retry, detail=f"{outcome.detail}; retried: {retry.detail}")
        self.session.program = commands.recorded_handover(self.session.program, decision, outcome)
        return outcome


def query_of(u: Understanding) -> Query:
    """What grounding needs of an utterance."""
    return Query(sentence=u.text, words=u.item.words, phrase=u.item.phrase, reference=u.reference)


def opening_request(u: Understanding, speaker: str, scene: tuple[str, ...],
                    pointed: Evidence | None = None) -> RequestState:
    """The request an utterance opens: its words (none when they only point, "give me this"),
    less what it rules out ("not the fork"), for whom it names or the speaker."""
    pointing_only = pointed is not None and not u.item and u.kind is not Kind.COMMAND and u.deictic
    return RequestState(queries=() if pointing_only else (query_of(u),), target=u.target or speaker,
                        rejected=frozenset() if pointing_only else ruled_out(u.negated, scene),
                        pointed=pointed)
