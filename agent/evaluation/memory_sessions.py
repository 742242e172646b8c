"""Simulated people who each mean something of their own, over ten sessions: what memory buys them.

The requests are the dev requests with more than one acceptable object ("I need some cutlery":
the fork or the spoon). Each simulated person ranks the whole catalog in a private, seeded order
and always wants the first acceptable object in it: one always means the cup when thirsty,
another the bottle. People ask for the same few things again: each has a seeded repertoire of
REPERTOIRE requests, and each session draws a few of them,
answering as the simulated users do (simulated_user.run_episode, no hints: a plain "no", or the
goal's name to a choice). The same dialogues run without memory, so each session index has its
MRR with and without. Then:
  - new people: a person the memory never met, with everyone else's events in it, gets exactly the
    MRR of no memory;
  - dev: every trained person's memory ranks all dev requests (any acceptable object right, as in
    `handover eval`): memory must not cost more than 0.005 MRR there.
"""
from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rich.progress import Progress

from agent.dialogue.manager import Learned
from agent.dialogue.memory import Memory, MemoryWeights
from agent.evaluation import requests as evaluate
from agent.evaluation.cases import EvalCase, InputError, eval_cases
from agent.evaluation.simulated_user import Episode, run_episode
from grounding.catalog import load_catalog
from grounding.store import CORPORA_DIR

DEV_REQUESTS = CORPORA_DIR / "dev" / "dev.jsonl"
SESSIONS = 10
PEOPLE = 8
REQUESTS_PER_SESSION = 6
REPERTOIRE = 15                 # the requests each person makes, session after session
NEW_PEOPLE = 3
MAX_DEV_LOSS = 0.005            # the most dev MRR memory may cost
STAND_IN = "host"               # the speaker the corpus's requests were written for
WEIGHTS = (0.5, 1.0, 2.0, 4.0, 8.0)  # --calibrate's grid
FLOORS = (0.6, 0.75, 0.9)


@dataclass(frozen=True)
class SessionCurve:
    """MRR per session index (1 to SESSIONS), with memory and without, over the same dialogues."""
    with_memory: tuple[float, ...]
    without: tuple[float, ...]


@dataclass(frozen=True)
class MemoryBench:
    weights: MemoryWeights
    curve: SessionCurve
    new_people_mrr: float           # people the memory never met, with memory on
    new_people_without: float       # the same dialogues without memory
    dev_mrr: float                  # every dev request, ranked with each trained person's memory
    dev_without: float
    people: int
    requests_per_session: int
    seed: int

    @property
    def dev_loss(self) -> float:
        return self.dev_without - self.dev_mrr

    @property
    def gain(self) -> float:
        """Mean MRR gain over sessions 2 to 10 (session 1 starts cold either way)."""
        later = range(1, len(self.curve.with_memory))
        return float(np.mean([self.curve.with_memory[i] - self.curve.without[i] for i in later]))


@dataclass(frozen=True)
class Person:
    name: str
    order: dict[str, int]           # the catalog in the person's order of preference

    def wants(self, case: EvalCase) -> str:
        return min(case.expected, key=self.order.__getitem__)

    def episode(self, case: EvalCase, label: str) -> Episode:
        """The case as this person's request: they speak, and 'host' in it is them."""
        users = tuple(self.name if u == STAND_IN else u for u in case.users)
        target = case.target or case.speaker
        return Episode(f"{self.name}-{label}-{case.id}", case.scene, users, self.name, case.text,
                       self.wants(case), self.name if target == STAND_IN else target, ())


def people(count: int, seed: int, first: int = 0) -> list[Person]:
    names = load_catalog().names
    out = []
    for n in range(first, first + count):
        order = np.random.default_rng([seed, n]).permutation(len(names))
        out.append(Person(f"person{n + 1}", {names[i]: int(rank) for rank, i in enumerate(order)}))
    return out


def ambiguous(cases: list[EvalCase]) -> list[EvalCase]:
    """The requests a person's preference decides: more than one acceptable object, spoken by
    the stand-in speaker."""
    return [c for c in cases if len(c.expected) > 1 and c.speaker == STAND_IN]


def _sessions(pool: list[EvalCase], person: Person, seed: int, index: int, count: int, requests: int) -> list[list[Episode]]:
    """The person's episodes, session by session: people ask for the same few things again, so
    each has a repertoire of requests, and each session draws from it."""
    rng = np.random.default_rng([seed, index, 1])
    repertoire = [pool[i] for i in rng.choice(len(pool), size=min(REPERTOIRE, len(pool)), replace=False)]
    return [[person.episode(repertoire[i], f"s{s + 1}-{n}")
             for n, i in enumerate(rng.choice(len(repertoire), size=min(requests, len(repertoire)), replace=False))]
            for s in range(count)]


@dataclass(frozen=True)
class Setting:
    """What every memory weight is measured on: the people, their dialogues and the dev
    requests, with their results without memory (computed once)."""
    crowd: tuple[Person, ...]
    episodes: tuple[tuple[tuple[Episode, ...], ...], ...]     # person, session, request
    newcomers: tuple[tuple[Episode, ...], ...]                # new people, one session each
    cold: dict[str, float]                                     # rr by episode id, no memory
    analyses: tuple                                            # the dev requests, understood
    dev_without: float
    requests: int
    seed: int


def setting(learned: Learned, seed: int = 0, people_count: int = PEOPLE, requests: int = REQUESTS_PER_SESSION,
            corpus: Path = DEV_REQUESTS, progress: Progress | None = None) -> Setting:
    cases = eval_cases(corpus)
    pool = ambiguous(cases)
    if not pool:
        raise InputError(f"{corpus}: no request by {STAND_IN!r} with more than one acceptable object to prefer among")
    crowd = people(people_count, seed)
    episodes = [_sessions(pool, person, seed, p, SESSIONS, requests) for p, person in enumerate(crowd)]
    newcomers = [_sessions(pool, person, seed, p, 1, requests)[0]
                 for p, person in enumerate(people(NEW_PEOPLE, seed, first=people_count), start=people_count)]
    every = [e for person in episodes for session in person for e in session] + [e for s in newcomers for e in s]
    task = progress.add_task("dialogues without memory", total=len(every)) if progress else None
    cold = {}
    for episode in every:
        cold[episode.id] = run_episode(episode, learned).rr
        if progress:
            progress.advance(task)
    analyses = evaluate.analyse(cases, learned.grounding.words, progress)
    dev_without = float(np.mean([evaluate.score(a, learned.grounding).rr for a in analyses]))
    return Setting(tuple(crowd), tuple(tuple(tuple(s) for s in person) for person in episodes),
                   tuple(tuple(s) for s in newcomers), cold, tuple(analyses), dev_without, requests, seed)


def run_memory_bench(learned: Learned, weights: MemoryWeights, at: Setting,
                     progress: Progress | None = None) -> MemoryBench:
    """The people's sessions with memory at these weights, in a scratch memory file (the
    user's own memory is never touched)."""
    sessions = len(at.episodes[0]) if at.episodes else 0
    task = progress.add_task(f"sessions with memory (weight {weights.weight:g}, floor {weights.floor:g})",
                             total=len(at.crowd) * sessions + len(at.newcomers)) if progress else None
    with tempfile.TemporaryDirectory(prefix="handover-memory-") as scratch:
        memory = Memory.open(Path(scratch) / "memory.sqlite", weights)
        with_memory, without = np.zeros(sessions), np.zeros(sessions)
        for person in at.episodes:
            for s, episodes in enumerate(person):
                with_memory[s] += np.mean([run_episode(e, learned, memory).rr for e in episodes])
                without[s] += np.mean([at.cold[e.id] for e in episodes])
                if progress:
                    progress.advance(task)
        new_with, new_without = [], []
        for episodes in at.newcomers:
            new_with += [run_episode(e, learned, memory).rr for e in episodes]
            new_without += [at.cold[e.id] for e in episodes]
            if progress:
                progress.advance(task)
        dev_mrr = dev_with_memory(at.analyses, learned, memory, [p.name for p in at.crowd])
        memory.close()
    people_count = max(len(at.crowd), 1)
    return MemoryBench(weights, SessionCurve(tuple(with_memory / people_count), tuple(without / people_count)),
                       float(np.mean(new_with)), float(np.mean(new_without)), dev_mrr, at.dev_without,
                       len(at.crowd), at.requests, at.seed)


def dev_with_memory(analyses, learned: Learned, memory: Memory, names: list[str]) -> float:
    """Dev MRR (every acceptable object counts, as in `handover eval`) with each person's memory."""
    rrs = []
    for name in names:
        for analysis in analyses:
            prior = memory.prior(name, analysis.request.queries, analysis.case.scene)
            rrs.append(evaluate.score(analysis, learned.grounding, prior).rr)
    return float(np.mean(rrs))


def calibrate(learned: Learned, at: Setting, progress: Progress | None = None) -> tuple[MemoryBench, list[MemoryBench]]:
    """Each weight and floor of the grid on the simulated dev sessions; the chosen one helps the
    people most (mean gain over sessions 2-10) while costing dev at most MAX_DEV_LOSS."""
    grid = [run_memory_bench(learned, MemoryWeights(w, f), at, progress) for f in FLOORS for w in WEIGHTS]
    allowed = [b for b in grid if b.dev_loss <= MAX_DEV_LOSS] or [min(grid, key=lambda b: b.dev_loss)]
    return max(allowed, key=lambda b: b.gain), grid


def record(bench: MemoryBench) -> dict:
    """The bench as one JSON object."""
    return {"weight": bench.weights.weight, "floor": bench.weights.floor, "people": bench.people,
            "requests_per_session": bench.requests_per_session, "seed": bench.seed,
            "mrr_by_session": list(bench.curve.with_memory), "mrr_by_session_without": list(bench.curve.without),
            "gain": bench.gain, "new_people_mrr": bench.new_people_mrr,
            "new_people_without": bench.new_people_without, "dev_mrr": bench.dev_mrr,
            "dev_without": bench.dev_without, "dev_loss": bench.dev_loss}


def session_table(bench: MemoryBench):
    from rich.table import Table

    table = Table(title=f"MRR by session: {bench.people} simulated people, {bench.requests_per_session} requests "
                        f"a session (weight {bench.weights.weight:g}, floor {bench.weights.floor:g}, seed {bench.seed})")
    for column in ("session", "with memory", "without", "difference"):
        table.add_column(column, justify="right")
    for s, (mine, cold) in enumerate(zip(bench.curve.with_memory, bench.curve.without), 1):
        table.add_row(str(s), f"{mine:.3f}", f"{cold:.3f}", f"{mine - cold:+.3f}")
    return table


def summary_lines(bench: MemoryBench) -> list[str]:
    return [f"new people (never met, {NEW_PEOPLE}): MRR {bench.new_people_mrr:.3f} with memory, "
            f"{bench.new_people_without:.3f} without",
            f"every request of the corpus, with each person's memory: MRR {bench.dev_mrr:.4f}, "
            f"without {bench.dev_without:.4f} "
            f"(loss {bench.dev_loss:+.4f}; at most {MAX_DEV_LOSS} allowed)"]


def grid_table(grid: list[MemoryBench], chosen: MemoryBench):
    from rich.table import Table

    table = Table(title="memory weight and similarity floor on the simulated dev sessions")
    for column in ("weight", "floor", "session 1", "session 10", "mean gain, sessions 2-10", "dev loss", ""):
        table.add_column(column, justify="right")
    for b in grid:
        table.add_row(f"{b.weights.weight:g}", f"{b.weights.floor:g}", f"{b.curve.with_memory[0]:.3f}",
                      f"{b.curve.with_memory[-1]:.3f}", f"{b.gain:+.3f}", f"{b.dev_loss:+.4f}",
                      "chosen" if b is chosen else ("" if b.dev_loss <= MAX_DEV_LOSS else "dev loss too high"))
    return table
