"""The dialogue manager: one turn = understand -> rank -> decide -> act, over one Session."""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np

from agent.dialogue import direct_commands as commands, replies
from agent.dialogue.decision import Action, Decision, Outcome, Turn
from agent.dialogue.policy import Policy
from agent.robots.protocol import Robot, TextOnly
from agent.dialogue.world_view import SceneView, layout_view
from agent.dialogue.session_log import SessionLog
from agent.dialogue.state import RequestState
from grounding.attributes import attribute_ranking
from grounding.fusion import Evidence, fuse
from grounding.gesture import Pointing, pointed
from grounding.ranking import Query, Ranking, named, rank, ruled_out
from nlu import ItemWords, Kind, Understanding, understand
from nlu.lexicon import NEGATORS
from nlu.parse import parse
from nlu.references import recipient, reference

TARGET_ONLY_KINDS = {Kind.REQUEST, Kind.NO_INFO, Kind.COMMAND}
# Closed-class words that refer by pointing ("give me this", "that one over there").
DEMONSTRATIVES = frozenset({"this", "that", "these", "those", "here", "there"})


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


class DialogueManager:
    def __init__(self, session: Session, weights: np.ndarray, policy: Policy,
                 robot: Robot | None = None, look: Callable[[], SceneView] | None = None):
        self.session = session
        self.weights = weights
        self.policy = policy
        self.robot = robot or TextOnly()
        # the table as the agent sees it now (the simulator's perception, or the seeded layout)
        self.look = look or (lambda: layout_view(session.scene, session.users))

    # -- the pipeline -------------------------------------------------------------------------
    def turn(self, text: str, gesture: Pointing | None = None) -> Turn:
        """One utterance, with the pointing gesture that came with it, if any."""
        started = time.perf_counter()
        session = self.session
        understanding = understand(text, session.users, session.speaker)
        understanding = self._with_description(understanding)
        evidence = self.pointed_evidence(gesture) if gesture is not None else None
        spot = gesture.table_spot() if gesture is not None else None  # "put it down there"
        decision, request, ranking, rr = self._decide(understanding, session.request, evidence, spot)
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

    def _with_description(self, u: Understanding) -> Understanding:
        """What the utterance describes: the tagger misses some describing words ("the thing
        nearest to me", "no, the one on the right"), which then are its item words; and a person
        named only as a landmark ("the one closest to Furong") is not the recipient."""
        from agent.learning.artefacts import attribute_model

        session = self.session
        said = reference(u.text, session.users)
        u = replace(u, target=recipient(u.target, said, session.users, session.speaker))
        if u.item or not attribute_model().heard(said) or (u.kind is Kind.COMMAND and u.command not in {"give", "grasp"}):
            return u
        words = said.words + tuple(w for r in said.relations for w in (*r.words, *r.landmark))
        kind = Kind.NO_INFO if u.kind in {Kind.NO, Kind.NO_INFO} else Kind.REQUEST
        return replace(u, kind=kind, item=ItemWords(words, words, " ".join(words)), command=None, reason="")

    def pointed_evidence(self, gesture: Pointing) -> Evidence:
        """What a pointing gesture says about each object of the chat's scene."""
        scene = set(self.session.scene)
        return pointed(gesture, [o for o in self.look().objects if o.name in scene])

    # -- decide -------------------------------------------------------------------------------
    def _decide(self, u: Understanding, request: RequestState | None, pointing: Evidence | None = None,
                spot: tuple[float, float] | None = None):
        """Returns (decision, request state after the turn, ranking or None, RR if it closed)."""
        if pointing is not None and not u.item and u.kind is not Kind.COMMAND and _deictic(u.text):
            return self._pointed_at(u, request, pointing)  # "give me this"; "put it there" is a command
        if pointing is not None and request is not None:
            request = replace(request, pointed=pointing)
        if u.kind is Kind.UNKNOWN:
            return Decision(Action.NOT_UNDERSTOOD), request, None, None
        if u.kind is Kind.NEVER_MIND:
            return Decision(Action.CANCEL), request, None, (0.0 if request else None)
        context = self._command_context(request, spot)
        if commands.is_command(u, context):
            return commands.decide(u, context), request, None, None

        if request is None or not request.offered:
            if u.kind in {Kind.YES, Kind.NO, Kind.OTHER_ONE} or (u.kind is Kind.NO_INFO and not u.item):
                return Decision(Action.NOTHING_PENDING), request, None, None
            return self._start(u, pointed=pointing)

        if u.kind is Kind.YES:
            if len(request.offered) > 1:  # "yes" to "the bottle or the cup?" chooses nothing
                return Decision(Action.ASK_CHOICE, request.offered, request.target), request, None, None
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
               pointed: Evidence | None = None):
        request = RequestState(queries=(), target=u.target or self.session.speaker, pointed=pointed)
        request = replace(request, rejected=ruled_out(u.negated, self.session.scene))
        decision, request, ranking, rr = self._propose(request.with_query(self._query(u)))
        if abandoned is not None:  # a new request mid-dialogue closes the old one unanswered
            self.session.rrs.append(0.0)
        return decision, request, ranking, rr

    def _refine(self, u: Understanding, request: RequestState):
        """"No, something sour": paper Eq. 4 with the new words; a bare "no, ..." moves on."""
        offered = request.offered
        request = request.rejecting(offered)
        request = replace(request, rejected=request.rejected | ruled_out(u.negated, self.session.scene))
        if not u.item:
            return self._propose(request)
        request = request.with_query(self._query(u))
        # "no, the apple": a correction that names one object decides, even one turned down earlier
        by_name = named(u.item.words, self.session.scene) - ruled_out(u.negated, self.session.scene) \
            - set(offered)
        if len(by_name) == 1:
            request = replace(request, rejected=request.rejected - by_name)
            return self._offer(request, tuple(by_name), self._ranking(request))
        return self._propose(request)

    def _pointed_at(self, u: Understanding, request: RequestState | None, pointing: Evidence):
        """"Give me this", "no, that one" with a pointing gesture: the words only point, so the
        gesture says which object; a "no" turns the open offer down first."""
        if request is None or not request.offered:
            request = RequestState(queries=(), target=u.target or self.session.speaker, pointed=pointing)
            return self._propose(request)
        negative = any(token.lower_ in NEGATORS for token in parse(u.text))
        if negative:
            request = request.rejecting(request.offered)
        request = replace(request, pointed=pointing, target=u.target or request.target)
        best = self._ranking(request).best
        if not negative and best in request.offered:  # "this one" at what was offered
            return self._accept(request, best)
        return self._propose(request)

    def _propose(self, request: RequestState):
        ranking = self._ranking(request)
        if request.offers >= self.policy.max_offers or not ranking.items:
            return Decision(Action.GIVE_UP), request, ranking, 0.0
        # "nothing fits" judges words; an object pointed at is what the person means
        if request.pointed is None and ranking.salience < self.policy.nothing_fits_below:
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

    def _answered(self, u: Understanding, request: RequestState):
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
        refined = request.with_query(self._query(u))
        ranking = self._ranking(refined)
        if ranking.best not in request.offered:
            return None  # neither offer fits best: more about the same request
        if negative:
            return self._offer(refined, (ranking.best,), ranking)
        return self._accept(request, ranking.best)

    # -- rank ---------------------------------------------------------------------------------
    def _ranking(self, request: RequestState) -> Ranking:
        language = rank(list(request.queries), self.session.scene, self.weights, request.rejected)
        language = self._described(request, language)
        return fuse(language, [e for e in (request.pointed,) if e is not None])

    def _described(self, request: RequestState, language: Ranking) -> Ranking:
        """Re-ranked by what the latest describing utterance says about attributes and places
        ("the red one", "no, the one next to the laptop"), with the ranking of the utterances that
        describe nothing as the prior ("I want fruit" ... "the yellow one")."""
        from agent.learning.artefacts import attribute_model

        session, words = self.session, attribute_model()
        said = [reference(q.sentence, session.users) for q in request.queries]
        if not any(words.heard(one) for one in said):
            return language
        plain = [q for q, one in zip(request.queries, said) if not words.heard(one)]
        prior = rank(plain, session.scene, self.weights, request.rejected) if plain else None
        try:
            view = self.look()
        except RuntimeError:  # the seeded layout cannot place this many objects: words alone
            return language
        people = {name: at[:2] for name, at in view.shoulders}
        latest = [one for one in said if words.heard(one)][-1:]
        return attribute_ranking(words, latest, language, view.objects, people, session.speaker,
                                 self.weights, prior) or language

    @staticmethod
    def _query(u: Understanding) -> Query:
        return Query(sentence=u.text, words=u.item.words, phrase=u.item.phrase)

    # -- act ----------------------------------------------------------------------------------
    def _command_context(self, request: RequestState | None, spot) -> commands.Context:
        session = self.session
        return commands.Context(
            session.scene, session.speaker, self.robot.held, session.program,
            offer_open=bool(request and request.offered),
            rank=lambda u: rank([self._query(u)], session.scene, self.weights),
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


def _deictic(text: str) -> bool:
    """The utterance refers by pointing: it has a demonstrative ("this", "that one", "there")."""
    return any(token.lower_ in DEMONSTRATIVES for token in parse(text))


def new_manager(scene: tuple[str, ...], users: tuple[str, ...], speaker: str,
                robot: Robot | None = None, log: SessionLog | None = None,
                choice_gap: float | None = None,
                look: Callable[[], SceneView] | None = None, model=None) -> DialogueManager:
    """A manager over a fresh session, with the trained weights and calibrated policy
    (choice_gap overrides the calibrated one, for exercising the choice-question branch)."""
    from agent.learning.artefacts import attribute_model, dialogue_policy, ranker

    model = model or ranker()
    attribute_model()  # loaded (or built) with the other models, not at the first describing turn
    policy = dialogue_policy() if choice_gap is None else replace(model.policy, choice_gap=choice_gap)
    return DialogueManager(Session(tuple(scene), tuple(users), speaker, log=log), model.weights,
                           policy, robot, look)
