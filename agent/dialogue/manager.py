"""The dialogue manager: one turn = understand -> rank -> decide -> act, over one Session."""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from itertools import accumulate
from typing import Callable

from spacy.lang.en.stop_words import STOP_WORDS

from agent.dialogue import direct_commands as commands
from agent.dialogue import replies, spelling
from agent.dialogue.decision import Action, Answer, Decision, Missing, Outcome, Turn
from agent.dialogue.policy import Move, Policy
from agent.dialogue.questions import open_question
from agent.dialogue.robot import Robot, TextOnly
from agent.dialogue.memory import Memory, events_of
from agent.dialogue.session_log import SessionLog
from agent.dialogue.state import RequestState
from agent.dialogue.world import Delivery, World
from agent.dialogue.world_view import seen_layout
from grounding.catalog import load_catalog
from grounding.fusion import Evidence
from grounding.gesture import Pointing, pointed
from grounding.ground import GroundingModel, ground
from grounding.ranking import Query, Ranking, named, ruled_out
from grounding.view import SceneView
from nlu import Kind, RequestType, Understanding, understand
from nlu import model as nlu_model
from nlu.acts import ActModel
from nlu.lexicon import PLACEHOLDERS
from nlu.understanding import Act, Command
from sim.program import Op

TARGET_ONLY_KINDS = {Kind.REQUEST, Kind.NO_INFO, Kind.COMMAND}
WORLD_ACTS = {Act.GREETING, Act.THANKS, Act.GOODBYE, Act.CAPABILITIES, Act.ASK_TABLE, Act.ASK_PEOPLE,
              Act.OUT_OF_SCOPE}  # answered from the world as it is, the open question kept
ABOUT_NOTHING = {Act.GREETING, Act.THANKS, Act.GOODBYE, Act.CAPABILITIES, Act.ASK_TABLE, Act.ASK_PEOPLE,
                 Act.DECLINE}  # acts that name no object: one that names an object on the table asks for it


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
    memory: Memory | None = None   # what each person meant in past sessions; None: sessions start cold
    program: commands.Program = commands.Program()   # direct commands recorded for replay
    handed: RequestState | None = None   # the request a direct hand-over just closed: "no, not that" reopens it
    world: World = field(init=False)   # the table, the hand and who has what, as turns go by

    def __post_init__(self) -> None:
        self.world = World.of(self.scene)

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
    acts: ActModel | None = None     # without it every utterance is a request

    def with_choice_gap(self, gap: float) -> "Learned":
        return replace(self, policy=replace(self.policy, choice_gap=gap))

    def at_confidence(self, level: float) -> "Learned":
        """Candidate sets that hold a wanted object with probability `level` (conformal)."""
        return replace(self, policy=self.policy.at_confidence(level))

    def manager(self, scene: tuple[str, ...], users: tuple[str, ...], speaker: str,
                robot: Robot | None = None, log: SessionLog | None = None,
                look: Callable[[], SceneView | None] | None = None,
                memory: Memory | None = None) -> "DialogueManager":
        """A manager over a fresh session."""
        return DialogueManager(Session(tuple(scene), tuple(users), speaker, log=log, memory=memory),
                               self, robot, look)


class DialogueManager:
    def __init__(self, session: Session, learned: Learned, robot: Robot | None = None,
                 look: Callable[[], SceneView | None] | None = None):
        self.session = session
        self.grounding = learned.grounding
        self.policy = learned.policy
        self.acts = learned.acts
        self.catalog = load_catalog()
        self.vocabulary = spelling.vocabulary(nlu_model.load())
        self.robot = robot or TextOnly()
        # the table as the agent sees it now (the simulator's perception, or the seeded layout)
        self.look = look or (lambda: seen_layout(session.scene, session.users))

    # -- the pipeline: understand -> rank -> decide -> act ---------------------------------------
    def turn(self, text: str, gesture: Pointing | None = None) -> Turn:
        """One utterance, with the pointing gesture that came with it, if any."""
        started = time.perf_counter()
        session = self.session
        understanding = self._understand(text)
        evidence = self.pointed_evidence(gesture) if gesture is not None else None
        spot = gesture.table_spot() if gesture is not None else None  # "put it down there"
        decided = self._decide(understanding, session.request, evidence, spot)
        if session.memory is not None:
            session.memory.record(session.speaker, events_of(session.request, decided.request, decided.decision))
        outcome = self._act(decided.decision)
        session.request = None if decided.closed_rr is not None else decided.request
        session.handed = decided.request if decided.decision.direct and outcome.success else None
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

    def _understand(self, text: str) -> Understanding:
        """What the utterance says, its misspelt object words read as the words they are closest
        to; when the tagger finds nothing wanted, the text with them corrected is read instead
        ("banan for me pls": an unknown word is no item to the tagger)."""
        def read(said: str) -> Understanding:
            return spelling.corrected(understand(said, self.session.users, self.session.speaker,
                                                 self.grounding.words, self.acts), self.vocabulary)
        u = read(text)
        if u.item or (fixed := spelling.corrected_text(u.text, self.vocabulary)) == u.text:
            return u
        again = read(fixed)
        return again if again.item and again.act is Act.REQUEST else u

    def reset(self) -> None:
        self.session.request = None

    def pointed_evidence(self, gesture: Pointing) -> Evidence:
        """What a pointing gesture says about each object of the chat's scene."""
        scene = set(self.table)
        view = self.look()
        return pointed(gesture, [o for o in view.objects if o.name in scene] if view else [])

    # -- decide -------------------------------------------------------------------------------
    def _decide(self, u: Understanding, request: RequestState | None, pointing: Evidence | None = None,
                spot: tuple[float, float] | None = None) -> Decided:
        if self.session.handed is not None and self._turns_down(u):
            return self._taken_back(u, self.session.handed)
        if self._conversation(u):
            return self._conversational(u, request)
        if pointing is not None and not u.item and u.kind is not Kind.COMMAND and u.deictic:
            return self._pointed_at(u, request, pointing)  # "give me this"; "put it there" is a command
        if pointing is not None and request is not None:
            request = replace(request, pointed=pointing)
        if u.kind is Kind.UNKNOWN:
            return Decided(Decision(Action.NOT_UNDERSTOOD), request)
        if u.kind is Kind.NEVER_MIND and u.act is Act.REQUEST and u.item:
            # "I'm bored out of my mind", "forget it. I'm freezing": the act classifier, which knows
            # requests from declines, hears a request with words of what is wanted
            return self._start(replace(u, kind=Kind.REQUEST), abandoned=request if request and request.offered else None)
        if u.kind is Kind.NEVER_MIND:
            return Decided(Decision(Action.CANCEL), request, closed_rr=0.0 if request else None)
        passed = self._passed_on(u, request)
        if passed is not None:
            return passed
        if u.kind is Kind.COMMAND and u.parts and len(named(u.item.words, self.table)) > 1 and not (
                request and request.offered):
            return self._start(u)  # "I'll take the racket and the ball": one hand grasps one, a plan hands both
        context = self._command_context(request, spot)
        if commands.is_command(u, context):
            return Decided(commands.decide(u, context), request)

        if request is not None and request.plan:
            planned = self._planned(u, request)
            if planned is not None:
                return planned
        if request is not None and request.question is not None:
            return self._answered_open(u, request)
        if request is None or not request.offered:
            # "ok then, something to read" with nothing asked: its words are a request
            if u.kind in {Kind.YES, Kind.NO, Kind.OTHER_ONE, Kind.NO_INFO} and not u.item:
                return Decided(Decision(Action.NOTHING_PENDING), request)
            return self._start(u, pointed=pointing)
        return self._answered_offer(u, request, pointing)

    def _answered_offer(self, u: Understanding, request: RequestState, pointing: Evidence | None) -> Decided:
        """What is said to the open proposal or choice question."""
        if u.kind is Kind.YES:
            if len(request.offered) > 1:  # "yes" to "the bottle or the cup?" chooses nothing
                return Decided(Decision(Action.ASK_CHOICE, request.offered, request.target), request)
            if u.item and self._ranking(request.with_query(query_of(u))).best != request.offered[0]:
                return self._refine(u, request)  # "ok then, something to read": its words want another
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
        if (u.kind is Kind.NO_INFO and u.clause and u.request_type is RequestType.FEELING
                and not named(u.item.words, request.offered)):
            # "no, I'm hungry actually": a feeling said anew is a new request, not more about the old
            # one ("no, something I can write with" still is), for the same person
            return self._start(replace(u, target=u.target or request.target), abandoned=request, pointed=pointing)
        if u.kind is Kind.NO_INFO or (not u.clause and (len(request.offered) > 1 or u.target is None)):
            # "the red fruit" / "something crunchy" while an offer is open: more about the same
            return self._refine(u, request)
        # "Actually, I'm thirsty", "oh wait, it's raining": a sentence that answers nothing is a new request
        return self._start(u, abandoned=request, pointed=pointing)

    @staticmethod
    def _turns_down(u: Understanding) -> bool:
        """Whether the words say no to what was just handed over ("no, not that", "no, something
        sour"); "no, it's for Furong" passes it on instead, and "put it back" only undoes it."""
        return u.kind in {Kind.NO, Kind.OTHER_ONE, Kind.NO_INFO} and u.act is Act.REQUEST and not (u.target and not u.item)

    def _taken_back(self, u: Understanding, handed: RequestState) -> Decided:
        """A "no" right after a direct hand-over: the object goes back on the table, the request
        is open again, and the words are read as the answer to that object proposed."""
        self.session.rrs.pop()  # the request was closed as met; it is not
        decided = self._answered_offer(u, handed, None)
        return replace(decided, decision=replace(decided.decision, taken_back=handed.offered[0]))

    def _conversation(self, u: Understanding) -> bool:
        """Whether the act is answered as such: an act that names an object on the table asks for
        it ("isn't that my backpack?"), "put it back" holding something is a command, and what the
        agent cannot do takes a sentence ("the book" is no task)."""
        if u.act is Act.REQUEST or u.act in ABOUT_NOTHING and named(u.item.words, self.table):
            return False
        if u.act is Act.UNDO and self.robot.held is not None:  # "put it back": what the hand holds
            return False
        return u.act is not Act.OUT_OF_SCOPE or u.clause

    def _conversational(self, u: Understanding, request: RequestState | None) -> Decided:
        """Greetings, questions about the world, undo, declining, what the agent cannot do."""
        world = self.session.world
        if u.act is Act.DECLINE:  # "no thanks, nothing": the open request ends
            return Decided(Decision(Action.CANCEL), request, closed_rr=0.0 if request else None)
        if u.act is Act.UNDO:
            if world.last is None:
                return Decided(Decision(Action.ANSWER, answer=Answer(u.act, world)), request)
            return Decided(Decision(Action.UNDO, (world.last.item,), world.last.to), request)
        if u.act in WORLD_ACTS:
            people = self.session.users if u.act is Act.ASK_PEOPLE else ()
            return Decided(Decision(Action.ANSWER, answer=Answer(u.act, world, people)), request)
        if u.act is Act.ASK_HISTORY:
            asked = self._people_named(u)
            return Decided(Decision(Action.ANSWER, answer=Answer(u.act, world, asked)), request)
        where = self._where(u)
        if where.item is None and where.asked and u.kind is Kind.REQUEST:
            return self._start(u)  # "where's that thing you fly?": the words describe what is wanted
        if where.item in world.table and not (request and request.offered):  # it is there: offer it
            request = opening_request(u, self.session.speaker, self.table).offering((where.item,))
            return Decided(Decision(Action.ANSWER, (where.item,), request.target, answer=where), request)
        return Decided(Decision(Action.ANSWER, answer=where), request)

    def _people_named(self, u: Understanding) -> tuple[str, ...]:
        """The people an utterance is about: its target, or the users it names."""
        if u.target is not None:
            return (u.target,)
        said = {w.strip("?!.,'s").lower() for w in u.text.split()}
        return tuple(user for user in self.session.users if user.lower() in said)

    def _where(self, u: Understanding) -> Answer:
        """Where the object asked about is: on the table (nearest to whom), with someone, or nowhere."""
        world = self.session.world
        words = u.item.words or u.reference.words
        asked = named(words, world.scene)
        if len(asked) != 1:
            return Answer(Act.ASK_WHERE, world, asked=u.item.phrase or " ".join(words))
        item = next(iter(asked))
        near = None
        view = self.look() if item in world.table else None
        seen = view.find(item) if view is not None else None
        if seen is not None and view.people:
            near = min(view.people, key=lambda p: (view.people[p][0] - seen.centroid[0]) ** 2
                       + (view.people[p][1] - seen.centroid[1]) ** 2)
        return Answer(Act.ASK_WHERE, world, item=item, near=near)

    def _passed_on(self, u: Understanding, request: RequestState | None) -> Decided | None:
        """"Actually, that one is for Furong" after a hand-over: the object goes on to them."""
        last = self.session.world.last
        if (last is None or self.robot.held is not None or (request is not None and request.offered)
                or u.target is None or u.target == last.to or u.kind is Kind.COMMAND and u.command
                not in {None, commands.Command.GIVE}):
            return None
        # "can I have the orange?" asks for it; "Furong wants something to read" for something new;
        # "Furong needs it more than me" means the one handed over
        refers_back = u.deictic or "it" in (w.strip(",.!?").lower() for w in u.text.split())
        if u.asked or named(u.item.words, self.catalog.names) or u.item and not refers_back:
            return None
        return Decided(Decision(Action.HAND_OVER, (last.item,), u.target, passed_from=last.to), request)

    def _plan(self, u: Understanding) -> tuple[Delivery, ...]:
        """"The apple for me and the book for Furong", "I'm thirsty and Furong wants something to
        read": each part that names one object on the table, or says who wants something in a
        sentence the policy would answer with one object, is a hand-over, for whom it names or
        for whom the part before it named."""
        if not u.item or not u.parts:
            return ()
        parts = [spelling.corrected(part, self.vocabulary) for part in u.parts]
        # a part read alone may take "he" for a user the whole sentence says it is not ("my nephew ...")
        targets = (p.target if p.target in u.people else None for p in parts)
        recipients = list(accumulate(targets, lambda to, target: target or to, initial=self.session.speaker))[1:]
        several = len({to for part, to in zip(parts, recipients) if part.item}) > 1  # not "oh" of "oh, and Furong..."
        if sum(bool(named(p.item.words, self.table)) for p in parts) < 2 and not several:
            return ()  # no two objects named, for one person: nothing says it is two requests
        plan = []
        for part, to in zip(parts, recipients):
            item = self._part_item(part, to, frozenset(d.item for d in plan), u.request_type, several)
            if item is not None:
                plan.append(Delivery(item, to))
        return tuple(plan) if len(plan) > 1 else ()

    def _part_item(self, part: Understanding, to: str, planned: frozenset[str],
                   whole: RequestType | None, several: bool) -> str | None:
        """The one object a part of a plan asks for: the one it names, else, for a sentence that
        says who wants it ("Furong wants something to read"), the one object the policy proposes
        on its words alone; none when an earlier part has it ("I'm thirsty, can I have the
        bottle?" asks once). A feeling, in the part or the `whole` utterance, names things in
        passing ("so many books to carry and my bag is full"). When the parts are for `several`
        people, each is a request of its own ("a drink for me"): its best object goes in the plan,
        which is confirmed before anything is handed over."""
        # a bare object named in a list is asked for whatever the rest feels ("donut and cake please, I'm celebrating")
        passing = part.request_type is RequestType.FEELING or whole is RequestType.FEELING and (
            part.clause or part.item.verb is not None)
        names = frozenset() if passing else named(part.item.words, self.table)
        if names or not part.item:
            return next(iter(names)) if len(names) == 1 and not names <= planned else None
        if part.kind not in {Kind.REQUEST, Kind.NO_INFO} or not several and (not part.clause or part.target is None):
            return None  # a sentence that says who wants it, not a fragment ("and a bag")
        request = RequestState(queries=(query_of(part),), target=to)
        ranking = self._ranking(request)
        if several:
            return next((item for item in ranking.items if item not in planned), None)
        move = next_move(self.policy, ranking, request)
        fits = move.action in {Action.PROPOSE, Action.HAND_OVER} and move.items[0] not in planned
        return move.items[0] if fits else None

    def _planned(self, u: Understanding, request: RequestState) -> Decided | None:
        """An answer to a proposed plan: yes carries it out, no drops it, and a correction that
        names one object changes the part for its person ("no, the apple for me"). None: news."""
        if u.kind is Kind.YES:
            return Decided(Decision(Action.HAND_OVER, request.offered, request.plan[0].to, plan=request.plan),
                           request, closed_rr=1.0 / request.offers)
        if u.kind in {Kind.NO, Kind.OTHER_ONE}:
            return Decided(Decision(Action.CANCEL), request, closed_rr=0.0)
        # the tagger takes a subject for no item ("no wait, the book goes to Furong"): the reference's head is one
        items = named(u.item.words, self.table) or named((u.reference.head,) if u.reference.head else (), self.table)
        if u.kind not in {Kind.NO_INFO, Kind.REQUEST}:
            return None
        planned = {d.item: d.to for d in request.plan}
        if len(items) == 1 and u.target is not None and planned.get(next(iter(items)), u.target) != u.target:
            # "no, the cake should go to Furong": the part changes hands
            item = next(iter(items))
            return self._propose_plan(request, tuple(Delivery(item, u.target) if d.item == item else d
                                                     for d in request.plan))
        kept, new = items & planned.keys(), items - planned.keys()
        if len(kept) == 1 and len(new) == 1:  # "swap the cup for the bowl": one planned, one not
            (old_item,), (new_item,) = kept, new
            return self._propose_plan(request, tuple(Delivery(new_item, d.to) if d.item == old_item else d
                                                     for d in request.plan))
        if len(items) != 1:
            return None
        item, out = next(iter(items)), ruled_out(u.negated, request.offered)  # "not the spoon, the fork"
        to = u.target or next((d.to for d in request.plan if d.item in out), self.session.speaker)
        out = out or {d.item for d in request.plan if d.to == to}
        if len(out) > 1:  # "no, the fork for me" when the bowl and the spoon are: the one of its kind
            out = {spelling.nearest_kind(item, tuple(sorted(out)))} - {None} or out
        if len(out) != 1:
            return None
        replaced = next(iter(out))
        plan = tuple(Delivery(item, d.to) if d.item == replaced else d for d in request.plan
                     if d.item != item or d.item == replaced)
        if plan == request.plan:
            return None
        return self._propose_plan(request, plan)

    @staticmethod
    def _propose_plan(request: RequestState, plan: tuple[Delivery, ...]) -> Decided:
        request = replace(request.offering(tuple(d.item for d in plan)), plan=plan)
        return Decided(Decision(Action.PROPOSE_PLAN, request.offered, plan[0].to, plan=plan), request)

    def _start(self, u: Understanding, abandoned: RequestState | None = None,
               pointed: Evidence | None = None) -> Decided:
        request = opening_request(u, self.session.speaker, self.table, pointed)
        handed_on = self._handed_on(u) if abandoned is None else None
        if handed_on is not None:
            return handed_on
        plan = self._plan(u)
        if plan:
            if abandoned is not None:
                self.session.rrs.append(0.0)
            decided = self._propose_plan(request, plan)
            return replace(decided, decision=replace(decided.decision, dropped=abandoned.offered if abandoned else ()))
        by_name = named(u.item.words, self.table) - request.rejected
        if not by_name and u.item.head and u.request_type is not RequestType.FEELING:
            by_name = set(spelling.kinds_of(u.item.head, self.table)) - request.rejected  # "some veg": the carrot
        # a request that names one object on the table ("I'd rather have the broccoli") proposes it
        decided = (self._offer(request, tuple(by_name), self._ranking(request)) if len(by_name) == 1
                   else self._propose(request))
        if abandoned is not None:  # a new request mid-dialogue closes the old one unanswered
            self.session.rrs.append(0.0)
            decided = replace(decided, decision=replace(decided.decision, dropped=abandoned.offered))
        missing = self._missing(u)
        if missing is None:
            if decided.decision.direct and u.command is not Command.GIVE and named(u.mentioned, decided.decision.items) - named(
                    u.asked, decided.decision.items):  # told of, not asked for ("I've lost the remote"): asked first;
                # a verb the command reading takes for giving asks ("pop the vase over to me")
                return replace(decided, decision=replace(decided.decision, action=Action.PROPOSE, direct=False),
                               closed_rr=None)
            return decided
        kin = (spelling.nearest_kind(missing.words, decided.decision.items)
               if decided.decision.action is Action.ASK_CHOICE and missing.holder is None else None)
        if kin is not None:  # no fork, but a spoon and a bowl: the spoon is the fork's kind
            offered = self._offer(request, (kin,), decided.ranking)
            decided = replace(offered, decision=replace(offered.decision, dropped=decided.decision.dropped))
        if decided.decision.action in {Action.NOTHING_FITS, Action.GIVE_UP} and not self._says_use(u, missing):
            # nothing else does its job: say so, and leave the request closed
            return Decided(Decision(Action.NOT_HERE, target=decided.decision.target, missing=missing,
                                    dropped=decided.decision.dropped), None, decided.ranking)
        if decided.decision.direct:  # a stand-in for what is not there is asked about, never handed over at once
            return replace(decided, decision=replace(decided.decision, action=Action.PROPOSE, direct=False,
                                                     missing=missing), closed_rr=None)
        return replace(decided, decision=replace(decided.decision, missing=missing))

    def _handed_on(self, u: Understanding) -> Decided | None:
        """"Furong has finished with the book, can I have it now?": an object the words name that
        someone they name has goes on from them to the other person they name."""
        world = self.session.world
        for item in named(u.item.words + u.asked, world.scene):
            holder = world.holder(item)
            others = [p for p in u.people if p != holder]
            if holder in u.people and others and item not in world.table:
                return Decided(Decision(Action.HAND_OVER, (item,), others[-1], passed_from=holder), None)
        return None

    def _missing(self, u: Understanding) -> Missing | None:
        """The object the words name when it is not on the table: a catalog object (maybe handed
        over) or, for a request by name, a thing the catalog does not have ("a knife")."""
        words, world = u.item.words, self.session.world
        said = tuple(w.strip(",.!?'").lower() for w in u.text.split())  # "scissors", whose lemma is "scissor"
        if not words or named(words + said, world.table):
            return None
        # a thing asked for that nothing here is, by name or kind ("hand me a towel, I spilled
        # water", "I need a sun hat, it's blazing")
        asked = next((Missing(next((w for w in said if w.startswith(noun)), noun))  # "chopsticks" as said
                      for noun in u.asked if spelling.other_thing((noun,), noun, world.table)), None)
        if asked is not None or u.request_type is RequestType.FEELING:
            return asked  # a feeling names other things in passing ("so many books to carry")
        # the things the words name, not what they do ("watch a film" names no watch)
        hits = named(tuple(w for w in words if w != u.item.verb) + u.asked, self.catalog.names)
        elsewhere = [name for name in self.catalog.names if name in hits]
        if elsewhere:
            name = elsewhere[0]
            said = u.item.head if u.item.head and named((u.item.head,), (name,)) else name
            return Missing(said, world.holder(name))
        head = u.item.head
        asks_for_something = any(w.strip(",.!?").lower() in PLACEHOLDERS for w in u.text.split())
        unheard = (u.item.verb is None and head not in self.vocabulary.known and not asks_for_something
                   and not spelling.kinds_of(head, self.catalog.names)  # not "something for my desk", "some veg"
                   and not spelling.names_no_thing(head))  # not "a sugar fix"
        asked_where = u.act is Act.ASK_WHERE and u.reference.head_kind == "noun"  # "where are my glasses?"
        other = u.request_type is RequestType.CLEAR and spelling.other_thing(words, head, world.table)  # "a hammer"
        return Missing(head) if head and head.isalpha() and (unheard or asked_where or other) else None

    def _says_use(self, u: Understanding, missing: Missing) -> bool:
        """Whether the words say more than the missing object's name ("some work done on a
        computer"): what it is for may still fit something here."""
        return any(w != missing.words and w not in STOP_WORDS and not named((w,), self.catalog.names)
                   for w in u.item.words)

    @property
    def table(self) -> tuple[str, ...]:
        """The candidates: what is on the table now."""
        return self.session.world.table

    def _refine(self, u: Understanding, request: RequestState) -> Decided:
        """"No, something sour": paper Eq. 4 with the new words; a bare "no, ..." moves on. To a
        choice, new words say which ("no, I want something sour" to "the apple, the banana or
        the orange?"): the offers stay candidates."""
        offered = request.offered
        choice_narrowed = len(offered) > 1 and bool(u.item)
        request = replace(request, offered=()) if choice_narrowed else request.rejecting(offered)
        request = replace(request, rejected=request.rejected | ruled_out(u.negated, self.table))
        if not u.item:
            return self._propose(request)
        request = request.with_query(query_of(u))
        # "no, the apple": a correction that names one object decides, even one turned down earlier
        by_name = named(u.item.words, self.table) - ruled_out(u.negated, self.table) - set(offered)
        if len(by_name) == 1:
            request = replace(request, rejected=request.rejected - by_name)
            return self._offer(request, tuple(by_name), self._ranking(request))
        decided = self._propose(request)
        missing = self._missing(u)  # "the tennis racket" to an offer, with none here: say so
        if missing is None or decided.decision.action not in {Action.PROPOSE, Action.ASK_CHOICE, Action.NOTHING_FITS}:
            return decided
        return replace(decided, decision=replace(decided.decision, missing=missing, direct=False))

    def _pointed_at(self, u: Understanding, request: RequestState | None, pointing: Evidence) -> Decided:
        """"Give me this", "no, that one" with a pointing gesture: the words only point, so the
        gesture says which object; a "no" turns the open offer down first."""
        if request is None or not request.offered:
            return self._propose(opening_request(u, self.session.speaker, self.table, pointing))
        if u.negative:
            request = request.rejecting(request.offered)
        request = replace(request, pointed=pointing, target=u.target or request.target)
        best = self._ranking(request).best
        if not u.negative and best in request.offered:  # "this one" at what was offered
            return self._accept(request, best)
        return self._propose(request)

    def _propose(self, request: RequestState) -> Decided:
        """The policy's move on the request's ranking: propose, offer a choice, ask openly, say
        nothing fits (offering the closest: the person may still want it) or give up."""
        ranking = self._ranking(request)
        move = next_move(self.policy, ranking, request)
        if request.offers >= self.policy.max_offers or move.action is Action.GIVE_UP:
            return Decided(Decision(Action.GIVE_UP), request, ranking, 0.0)
        if move.action is Action.NOTHING_FITS:
            request = request.offering(move.items)
            return Decided(Decision(Action.NOTHING_FITS, move.items, request.target), request, ranking)
        if move.action is Action.ASK_OPEN:
            beliefs = dict(zip(ranking.items, ranking.probabilities))
            question = open_question(move.items, tuple(beliefs[i] for i in move.items), self.catalog)
            request = request.asking(question)
            return Decided(Decision(Action.ASK_OPEN, move.items, request.target, question=question),
                           request, ranking)
        return self._offer(request, move.items, ranking)  # a proposal, a choice, or a confident hand-over

    def _offer(self, request: RequestState, items: tuple[str, ...], ranking: Ranking) -> Decided:
        """Put the items forward; a request's first, confident object is handed over at once."""
        at_once = (len(items) == 1 and may_hand_over(request)
                   and self.policy.confident(ranking, items[0], request.kind))
        request = request.offering(items, choice=len(items) > 1)
        if at_once:
            return Decided(Decision(Action.HAND_OVER, items, request.target, direct=True), request, ranking,
                           closed_rr=1.0 / request.offers)
        action = Action.ASK_CHOICE if len(items) > 1 else Action.PROPOSE
        return Decided(Decision(action, items, request.target), request, ranking)

    def _answered_open(self, u: Understanding, request: RequestState) -> Decided:
        """The answer to an open question: more words about the wanted object ("to play
        outside"), or words that name one object, which is then offered; a bare yes or no adds
        nothing, and the best guess is put forward."""
        request = replace(request, target=u.target or request.target)
        if not u.item or u.kind in {Kind.YES, Kind.NO, Kind.OTHER_ONE}:
            return self._propose(request.answered(None))
        request = request.answered(query_of(u))
        by_name = named(u.item.words, self.table) - request.rejected
        if len(by_name) == 1:
            return self._offer(request, tuple(by_name), self._ranking(request))
        return self._propose(request)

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
        if len(request.offered) < 2 or u.clause:  # a sentence that names neither is a new request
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
        memory = session.memory
        prior = memory.prior(session.speaker, request.queries, self.table) if memory is not None else None
        return ground(request.queries, self.table, self.grounding, session.speaker, self.look,
                      request.rejected, request.pointed, prior)

    # -- act ----------------------------------------------------------------------------------
    def _command_context(self, request: RequestState | None, spot) -> commands.Context:
        session = self.session
        return commands.Context(
            self.table, session.speaker, self.robot.held, session.program,
            offer_open=bool(request and request.offered),
            rank=lambda u: ground((query_of(u),), self.table, self.grounding, session.speaker),
            policy=self.policy, spot=spot)

    def _act(self, decision: Decision) -> Outcome | None:
        session = self.session
        if decision.taken_back is not None:  # the world's record, as for undo
            session.world = session.world.undoing()
        if decision.action in commands.COMMAND_ACTIONS:
            outcome, session.program = commands.act(decision, self.robot, session.program)
            if outcome.success and decision.step is not None:
                session.world = self._moved(decision)
            return outcome
        if decision.action is Action.UNDO:  # the world's record; the arm does not fetch it back
            session.world = session.world.undoing()
            return None
        if decision.action is not Action.HAND_OVER:
            return None
        if decision.plan:  # in order; a failed step is reported and the rest still done
            done = [self._hand_over(replace(decision, items=(d.item,), target=d.to, plan=())) for d in decision.plan]
            return Outcome(all(o.success for o in done), "; ".join(dict.fromkeys(o.detail for o in done if o.detail)),
                           next((o.snapshot for o in reversed(done) if o.snapshot), None))
        return self._hand_over(decision)

    def _hand_over(self, decision: Decision) -> Outcome:
        session = self.session
        outcome = self.robot.hand_over(decision.item, decision.target)
        if not outcome.success:  # one retry: slips and planning failures are often transient
            retry = self.robot.hand_over(decision.item, decision.target)
            outcome = replace(retry, detail=f"{outcome.detail}; retried: {retry.detail}")
        if outcome.success:
            session.world = session.world.delivering(decision.item, decision.target)
        session.program = commands.recorded_handover(session.program, decision, outcome)
        return outcome

    def _moved(self, decision: Decision) -> World:
        """The world after a direct command the arm carried out."""
        world, step = self.session.world, decision.step
        if step.op is Op.GRASP:
            return world.grasping(step.item)
        if step.op is Op.GIVE:
            return world.delivering(decision.item, step.to)
        if step.op in {Op.PUT_DOWN, Op.OPEN_GRIPPER}:
            return world.putting_down()
        return world


def next_move(policy: Policy, ranking: Ranking, request: RequestState) -> Move:
    """The policy's move on a request's ranking, given what the dialogue has asked so far."""
    return policy.move(ranking, may_choose=not request.asked_choice, may_ask=not request.asked_open,
                       pointed=request.pointed is not None, described=bool(request.queries),
                       may_hand_over=may_hand_over(request), kind=request.kind,
                       of_named_kind=of_named_kind(request, ranking.items))


def of_named_kind(request: RequestState, items: tuple[str, ...]) -> frozenset[str]:
    """The objects of `items` that are of the kind the request says it wants ("any fruit?", "a
    furry pet", "cutlery"), in the word's usual sense by WordNet; a kind that covers them all
    ("a thing") narrows nothing, nor does the name of an object ("raining cats and dogs")."""
    kinds = [frozenset(spelling.kinds_of(head, items, usual=True)) for q in request.queries
             if (head := q.reference.head) is not None and q.reference.head_kind == "name"
             and not named(tuple(head.split()), items)]
    return frozenset().union(*(k for k in kinds if len(k) < len(items)))


def may_hand_over(request: RequestState) -> bool:
    """A confident object may be handed over without asking only as the request's first offer,
    and only on words (the hand-over margin is calibrated on words, not on pointing)."""
    return request.offers == 0 and request.pointed is None


def query_of(u: Understanding) -> Query:
    """What grounding needs of an utterance."""
    return Query(sentence=u.text, words=u.item.words, phrase=u.item.phrase, reference=u.reference)


def opening_request(u: Understanding, speaker: str, scene: tuple[str, ...],
                    pointed: Evidence | None = None) -> RequestState:
    """The request an utterance opens: its words (none when they only point, "give me this"),
    less what it rules out ("not the fork"), for whom it names or the speaker."""
    pointing_only = pointed is not None and not u.item and u.kind is not Kind.COMMAND and u.deictic
    rejected = frozenset() if pointing_only else ruled_out(u.negated, scene)
    # Clear, so that a confident object may be handed over unasked (issue 14 point 7), only when
    # the words name one object here by its name or an alias ("pass the teddy bear") or describe
    # it by its looks ("the red one"); the classifier's "clear" on words that do neither ("a gale,
    # perfect for flying something") is no more than a guess at the object.
    names_one = len(named(u.item.words, scene) - rejected) == 1
    by_looks = u.by_looks and u.reference.head_kind in {"placeholder", "name"}
    clear = u.request_type in {RequestType.CLEAR, None} and (names_one or by_looks and u.request_type is not None)
    kind = RequestType.CLEAR if clear else None if u.request_type is RequestType.CLEAR else u.request_type
    return RequestState(queries=() if pointing_only else (query_of(u),), target=u.target or speaker,
                        kind=kind, rejected=rejected, pointed=pointed)
