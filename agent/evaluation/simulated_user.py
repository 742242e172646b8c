"""Simulated users: each episode is a person who wants one item for one person.

One JSON object per line:
    {"id", "scene", "users", "speaker", "opening", "goal", "target", "hints": [...]}
(`users` defaults to the catalog's users, `speaker` to the first user, `target` to the speaker,
`hints` to none.)

The simulated person says `opening`, then answers every question truthfully and simply:
    proposal of the goal, for the target      -> "yes"
    proposal of the goal, for someone else    -> "no, it's for <target>" ("for me" for the speaker)
    proposal of another item                  -> the next unused hint, then a plain "no"
    choice question offering the goal         -> "the <goal>" (", for <target>" if the agent's
                                                 question is for someone else)
    choice question without the goal          -> the next unused hint, then "neither"
    open question ("What will you use it for?") -> the goal's own catalog knowledge of that
                                                 facet: one of its uses, kinds or its colour
                                                 (which one: by the episode's id)
    hand-over without asking, of the goal for the target -> success
    hand-over without asking, of anything else           -> answered as a proposal of it: the
                                                            agent takes it back and goes on, or
                                                            passes it on to the target
The episode succeeds when the agent hands the goal to the target within MAX_PROPOSALS
proposals (a choice question counts as a proposal, and as a question; an open question as a
question only; a hand-over without asking, or an object passed on to another person, as a
proposal, and a wrong hand-over without asking also as wrong at once).
It fails on a wrong hand-over that was asked for (the person said yes or chose it), on "nothing
fits", "give up", "not understood", or anything else that ends the request without the goal.
Every utterance of the person is a turn: the cost of a question is the turn it takes.
"""
from __future__ import annotations

import json
import math
import zlib
from dataclasses import asdict, dataclass, field
from functools import partial
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.progress import Progress
from rich.table import Table

from agent.dialogue.decision import Action, Decision, Facet, OpenQuestion
from agent.dialogue.manager import Learned
from agent.dialogue.memory import Memory
from agent.evaluation.cases import (
    InputError,
    _strings,
    check_people,
    check_scene,
    json_lines,
)
from agent.dialogue.policy import Opening, Proposal, lead_of, opening_of
from agent.dialogue.questions import facet_values
from agent.evaluation.sweep import each, sweep
from grounding.catalog import Item, load_catalog
from grounding.store import write_atomic

MAX_PROPOSALS = 6
MAX_TURNS = 20          # a safety net: an episode that neither succeeds nor fails stops here
REQUIRED = ("id", "scene", "opening", "goal")
KNOWN = {"id", "scene", "users", "speaker", "opening", "goal", "target", "hints"}


@dataclass(frozen=True)
class Episode:
    id: str
    scene: tuple[str, ...]
    users: tuple[str, ...]
    speaker: str
    opening: str
    goal: str
    target: str
    hints: tuple[str, ...]


@dataclass
class EpisodeResult:
    id: str
    success: bool
    proposals: int = 0
    questions: int = 0
    turns: list[dict] = field(default_factory=list)
    reason: str = ""
    at_once: int = 0        # hand-overs without asking (counted among the proposals)
    wrong_at_once: int = 0  # of those, the wrong ones (taken back or passed on)
    first: Proposal | None = None   # the first yes/no proposal or hand-over without asking

    @property
    def rr(self) -> float:
        return 1.0 / self.proposals if self.success and self.proposals else 0.0

    @property
    def said(self) -> int:
        """The person's utterances: the opening and every answer."""
        return len(self.turns)

    def record(self) -> dict:
        return {"id": self.id, "success": self.success, "proposals": self.proposals,
                "questions": self.questions, "at_once": self.at_once, "wrong_at_once": self.wrong_at_once,
                "turns": self.turns}


# -- reading --------------------------------------------------------------------------------
def read_episodes(path: Path) -> list[Episode]:
    catalog = load_catalog()
    episodes, seen = [], {}
    for number, record in json_lines(path):
        where = f"{path}:{number}"
        missing = [f for f in REQUIRED if f not in record]
        if missing:
            raise InputError(f"{where}: missing field(s) {', '.join(missing)}")
        unknown = sorted(set(record) - KNOWN)
        if unknown:
            raise InputError(f"{where}: unknown field(s) {', '.join(map(repr, unknown))}; "
                             f"known: {', '.join(sorted(KNOWN))}")
        episode_id = str(record["id"])
        if episode_id in seen:
            raise InputError(f"{where}: id {episode_id!r} already used on line {seen[episode_id]}")
        seen[episode_id] = number
        if not isinstance(record["opening"], str) or not record["opening"].strip():
            raise InputError(f"{where}: 'opening' must be a non-empty string")
        scene = _strings(record["scene"], where, "scene")
        check_scene(scene, where)
        goal = record["goal"]
        if not isinstance(goal, str):
            raise InputError(f"{where}: 'goal' must be one item name")
        if catalog.unknown([goal]):
            raise InputError(f"{where}: unknown goal item {goal!r}")
        if goal not in scene:
            raise InputError(f"{where}: the goal {goal!r} is not in the scene")
        users = _strings(record.get("users", list(catalog.users)), where, "users")
        speaker = record.get("speaker", users[0] if users else catalog.speaker)
        if not isinstance(speaker, str):
            raise InputError(f"{where}: 'speaker' must be a name")
        check_people(users, speaker, where)
        target = record.get("target", speaker)
        if not isinstance(target, str) or target not in users:
            raise InputError(f"{where}: target {target!r} is not one of the users {list(users)}")
        hints = _strings(record.get("hints", []), where, "hints")
        if any(not h.strip() for h in hints):
            raise InputError(f"{where}: a hint is empty")
        episodes.append(Episode(episode_id, scene, users, speaker, record["opening"], goal,
                                target, hints))
    return episodes


# -- running --------------------------------------------------------------------------------
def _for(target: str, speaker: str) -> str:
    return "me" if target == speaker else target


def open_answer(question: OpenQuestion, goal: Item, choice: int = 0) -> str:
    """What a person who wants `goal` answers an open question, from the goal's catalog
    knowledge (`choice` picks among several true answers; the description when there is none)."""
    values = facet_values(goal, question.facet)
    if not values:
        return goal.description
    value = values[choice % len(values)]
    if question.facet is Facet.USE:
        return f"I want to {value}"
    if question.facet is Facet.KIND:
        return f"a {value}"
    return f"the {value} one"


def run_episode(episode: Episode, learned: Learned, memory: Memory | None = None) -> EpisodeResult:
    """One simulated dialogue with a manager given these parameters (and the speaker's memory)."""
    manager = learned.manager(episode.scene, episode.users, episode.speaker, memory=memory)
    goal = load_catalog().item(episode.goal)
    result = EpisodeResult(episode.id, success=False)
    hints = list(episode.hints)
    text = episode.opening
    for _ in range(MAX_TURNS):
        turn = manager.turn(text)
        decision = turn.decision
        result.turns.append({"user": text, "agent": turn.reply, "action": decision.action.value})
        action = decision.action
        right = decision.item == episode.goal and decision.target == episode.target
        if result.proposals == 0 and (action is Action.PROPOSE or decision.direct) and turn.ranking is not None:
            proposed = manager.session.request or manager.session.handed  # neither after a failed hand-over
            result.first = Proposal(lead_of(turn.ranking, decision.item), right, proposed.kind if proposed else None)
        if decision.direct or decision.passed_from is not None:  # handed over without a question
            result.proposals += 1
        if decision.direct:
            result.at_once += 1
            result.wrong_at_once += not right
        if action is Action.HAND_OVER and (right or not decision.direct):
            ok = right and (turn.outcome is None or turn.outcome.success)
            result.success = ok
            if not right:
                result.reason = f"handed over the {decision.item} to {decision.target}"
            elif not ok:
                result.reason = f"hand-over failed: {turn.outcome.detail}"
            return result
        request = manager.session.request
        pending = request.offered if request else ()
        if action is Action.NOT_UNDERSTOOD and request is not None and request.question is not None:
            decision = Decision(Action.ASK_OPEN, request.question.candidates, request.target,
                                question=request.question)  # asked again: answered again
            action = decision.action
        elif action is Action.NOT_UNDERSTOOD and pending:
            # the agent asks its open question again: answer it again, as a person would
            decision = Decision(Action.PROPOSE if len(pending) == 1 else Action.ASK_CHOICE,
                                pending, manager.session.request.target)
            action = decision.action
        elif action is Action.ASK_OPEN:
            result.questions += 1
        elif not (decision.proposes or action is Action.ASK_CHOICE or decision.direct):
            result.reason = action.value
            return result
        elif not decision.direct:
            result.proposals += 1
            result.questions += action is Action.ASK_CHOICE
        if result.proposals > MAX_PROPOSALS:
            result.proposals = MAX_PROPOSALS
            result.reason = f"more than {MAX_PROPOSALS} proposals"
            return result
        if action is Action.ASK_OPEN:
            text = open_answer(decision.question, goal, zlib.crc32(episode.id.encode()))
        elif action is Action.ASK_CHOICE:
            if episode.goal in decision.items:
                text = f"the {episode.goal}"
                if decision.target != episode.target:
                    text += f", for {_for(episode.target, episode.speaker)}"
            else:  # a wrong choice is a wrong proposal: say why, as to any other
                text = hints.pop(0) if hints else "neither"
        elif decision.item == episode.goal:
            text = ("yes" if decision.target == episode.target
                    else f"no, it's for {_for(episode.target, episode.speaker)}")
        else:
            text = hints.pop(0) if hints else "no"
    result.reason = f"no outcome after {MAX_TURNS} turns"
    return result


def openings(episodes: list[Episode], learned: Learned) -> list[Opening]:
    """Each episode's first ranking, through the dialogue manager as the person says it: how far
    the goal trails the best object."""
    found = []
    for episode in episodes:
        ranking = learned.manager(episode.scene, episode.users, episode.speaker).turn(episode.opening).ranking
        found.append(opening_of(ranking, (episode.goal,), learned.policy.nothing_fits_below) if ranking and ranking.items
                     else Opening(math.inf, 0.0))
    return found


@dataclass(frozen=True)
class Summary:
    episodes: int
    successes: int
    mean_proposals: float
    mean_questions: float
    mrr: float
    mean_turns: float = 0.0   # the person's utterances per dialogue, the opening included
    at_once: int = 0          # hand-overs without asking (each also counted as a proposal)
    wrong_at_once: int = 0    # of those, the wrong ones (taken back or passed on)

    @property
    def success_rate(self) -> float:
        return self.successes / self.episodes if self.episodes else 0.0


def summarise(results: list[EpisodeResult]) -> Summary:
    n = len(results)
    return Summary(
        episodes=n,
        successes=sum(r.success for r in results),
        mean_proposals=sum(r.proposals for r in results) / n if n else 0.0,
        mean_questions=sum(r.questions for r in results) / n if n else 0.0,
        mrr=sum(r.rr for r in results) / n if n else 0.0,
        mean_turns=sum(r.said for r in results) / n if n else 0.0,
        at_once=sum(r.at_once for r in results), wrong_at_once=sum(r.wrong_at_once for r in results))


def write_results(results: list[EpisodeResult], path: Path) -> None:
    lines = "".join(json.dumps(r.record(), ensure_ascii=False) + "\n" for r in results)
    write_atomic(path, lines.encode("utf-8"))


def run_episodes(path: Path, learned: Learned, out: Path | None = None, quiet: bool = False,
                 jobs: int = 1, backend: str = "loky", as_json: bool = False) -> Summary:
    """Simulate the file's episodes and print their tables, or with `as_json` one JSON document."""
    episodes = read_episodes(Path(path))  # InputError -> exit 2 in cli
    console = Console(highlight=False)
    with Progress(console=Console(stderr=True), transient=True, disable=quiet) as progress:
        work = partial(each, partial(run_episode, learned=learned), description="simulating")
        results = list(sweep(work, episodes, jobs, backend, progress))
    if out is not None:
        write_results(results, Path(out))

    summary = summarise(results)
    failures = [(e, r) for e, r in zip(episodes, results) if not r.success]
    if as_json:
        print(json.dumps({"episodes_file": str(path), **asdict(summary), "success_rate": summary.success_rate,
                          "failures": [{"id": r.id, "reason": r.reason, "proposals": r.proposals}
                                       for _, r in failures]}))
        return summary
    table = Table(title=f"handover simulate {path}")
    for column in ("episodes", "success rate", "mean proposals", "mean questions", "mean turns", "MRR",
                   "handed at once", "of them wrong"):
        table.add_column(column, justify="right")
    table.add_row(str(summary.episodes), f"{summary.success_rate:.1%} ({summary.successes})",
                  f"{summary.mean_proposals:.2f}", f"{summary.mean_questions:.2f}",
                  f"{summary.mean_turns:.2f}", f"{summary.mrr:.3f}", str(summary.at_once), str(summary.wrong_at_once))
    console.print(table)
    if failures:
        failed = Table(title="failed episodes")
        for column in ("id", "opening", "goal", "target", "why", "proposals"):
            failed.add_column(column)
        for episode, result in failures:
            failed.add_row(escape(episode.id), escape(episode.opening), escape(episode.goal),
                           escape(episode.target), escape(result.reason), str(result.proposals))
        console.print(failed)
    return summary
