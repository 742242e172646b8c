"""What each person meant before: their accepted hand-overs, choices and rejections, kept across
sessions in SQLite, and the prior they lend later rankings for that person only.

The memory is keyed by the speaker: the speaker chose the words, and the speaker's yes, no and
choice are what say which object those words meant. ("Furong is thirsty" said by the host is the
host's sense of it, learned from the host's answers.)

A past event counts towards a new request by how similar the two requests' opening sentences are
(MiniLM cosine above a floor), so "I am thirsty" also informs "I could do with a drink".
Each turn's events are written in one transaction (WAL journal): a killed process loses at most
the turn in flight.
"""
from __future__ import annotations

import json
import logging
import math
import sqlite3
import time
from collections import defaultdict
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from agent.dialogue.decision import Action, Decision
from agent.dialogue.state import RequestState
from grounding.embeddings import encode
from grounding.ranking import Query
from grounding.store import data_dir

MEMORY_FILE = "memory.sqlite"
APPLICATION_ID = 0x48414E44  # "HAND": tells our file from any other SQLite file
SCHEMA_VERSION = 1
SCHEMA = """
CREATE TABLE events (
    id INTEGER PRIMARY KEY,
    person TEXT NOT NULL COLLATE NOCASE,
    kind TEXT NOT NULL,
    item TEXT NOT NULL,
    passed_over TEXT NOT NULL,   -- JSON list: the other objects of a choice
    sentences TEXT NOT NULL,     -- JSON list: the request's utterances, the opening first
    words TEXT NOT NULL,         -- JSON list: their item words
    at REAL NOT NULL
);
CREATE INDEX events_by_person ON events (person);
"""

log = logging.getLogger(__name__)


class EventKind(str, Enum):
    ACCEPTED = "accepted"   # a proposal said yes to, and handed over
    CHOSEN = "chosen"       # one object of a choice question named, and handed over
    REJECTED = "rejected"   # an offer turned down


@dataclass(frozen=True)
class Event:
    kind: EventKind
    item: str
    sentences: tuple[str, ...]            # what was asked: the request's utterances
    words: tuple[str, ...] = ()           # and their item words
    passed_over: tuple[str, ...] = ()     # CHOSEN: the offers not chosen

    def evidence(self) -> dict[str, float]:
        """+1 for the object meant, -1 for each one it was not."""
        if self.kind is EventKind.REJECTED:
            return {self.item: -1.0}
        return {self.item: 1.0, **{other: -1.0 for other in self.passed_over}}


@dataclass(frozen=True)
class MemoryWeights:
    """How much a person's past lends a new ranking: `weight` standardised score units at full
    similarity and saturated evidence; events count from cosine `floor` up. The defaults are
    the choice of `handover memory-bench --calibrate` on the simulated dev sessions (README "Memory")."""
    weight: float = 4.0
    floor: float = 0.75


def events_of(before: RequestState | None, after: RequestState | None, decision: Decision) -> tuple[Event, ...]:
    """What one turn says about what the speaker meant: the open offer accepted, chosen or
    turned down. A turn that opens a new request, or hands over a plan or a passed-on object,
    says nothing about the request's words."""
    if before is None or not before.queries or not before.offered:
        return ()
    sentences = tuple(q.sentence for q in before.queries)
    words = tuple(dict.fromkeys(w for q in before.queries for w in q.words))
    if decision.action is Action.HAND_OVER:
        item = decision.item
        if decision.plan or decision.passed_from or item not in before.offered:
            return ()
        others = tuple(o for o in before.offered if o != item)
        kind = EventKind.CHOSEN if others else EventKind.ACCEPTED
        return (Event(kind, item, sentences, words, others),)
    if after is None or after.queries[:1] != before.queries[:1]:
        return ()  # cancelled, or replaced by a new request
    turned_down = [o for o in before.offered if o in after.rejected - before.rejected]
    return tuple(Event(EventKind.REJECTED, item, sentences, words) for item in turned_down)


class Memory:
    """One SQLite file of every person's events. Open it with Memory.open()."""

    def __init__(self, connection: sqlite3.Connection, path: Path, weights: MemoryWeights,
                 set_aside: Path | None = None, problem: str = ""):
        self._db = connection
        self.path = path
        self.weights = weights
        self.set_aside = set_aside      # an unreadable file found at `path` was moved here
        self.problem = problem          # and what was wrong with it
        self._events: dict[str, list[Event]] = {}   # by lower-cased person, read once

    @classmethod
    def open(cls, path: Path | None = None, weights: MemoryWeights = MemoryWeights()) -> "Memory":
        """The memory at `path` (default: in data_dir(), beside the session logs). A corrupt or foreign file
        is moved aside (Memory.notice says where) and a fresh memory started."""
        path = Path(path) if path is not None else data_dir() / MEMORY_FILE
        path.parent.mkdir(parents=True, exist_ok=True)
        try:
            return cls(_connect(path), path, weights)
        except _Unusable as problem:
            aside = path.with_name(f"{path.name}.unreadable-{time.strftime('%Y%m%d-%H%M%S')}")
            for suffix in ("", "-wal", "-shm"):
                extra = Path(f"{path}{suffix}")
                if extra.exists():
                    extra.replace(Path(f"{aside}{suffix}"))
            log.info("%s %s: moved it to %s", path, problem, aside)
            return cls(_connect(path), path, weights, set_aside=aside, problem=str(problem))

    @property
    def notice(self) -> str | None:
        if self.set_aside is None:
            return None
        return (f"the memory file {self.path} {self.problem}: it was moved to {self.set_aside} "
                "and an empty memory started")

    def close(self) -> None:
        self._db.close()

    # -- writing ----------------------------------------------------------------------------
    def record(self, person: str, events: Sequence[Event]) -> None:
        """One turn's events, in one transaction."""
        if not events:
            return
        now = time.time()
        with self._db:
            self._db.executemany(
                "INSERT INTO events (person, kind, item, passed_over, sentences, words, at) "
                "VALUES (?, ?, ?, ?, ?, ?, ?)",
                [(person, e.kind.value, e.item, json.dumps(e.passed_over), json.dumps(e.sentences),
                  json.dumps(e.words), now) for e in events])
        if person.lower() in self._events:  # else read on first use, these included
            self._events[person.lower()].extend(events)

    def forget(self, person: str) -> int:
        """Clear one person's memory; how many events it held."""
        with self._db:
            cursor = self._db.execute("DELETE FROM events WHERE person = ?", (person,))
        self._events.pop(person.lower(), None)
        return cursor.rowcount

    # -- reading ----------------------------------------------------------------------------
    def events(self, person: str) -> list[Event]:
        key = person.lower()
        if key not in self._events:
            self._events[key] = self._read(person)
        return self._events[key]

    def _read(self, person: str) -> list[Event]:
        rows = self._db.execute("SELECT kind, item, passed_over, sentences, words FROM events "
                                "WHERE person = ? ORDER BY id", (person,))
        return [Event(EventKind(kind), item, tuple(json.loads(sentences)), tuple(json.loads(words)),
                      tuple(json.loads(passed_over))) for kind, item, passed_over, sentences, words in rows]

    def prior(self, person: str, queries: Sequence[Query], scene: tuple[str, ...]) -> Mapping[str, float]:
        """Score shifts for the scene's objects from the person's past requests like this one
        (by their opening sentences); empty for a person with no such past."""
        past = self.events(person)
        if not past or not queries:
            return {}
        floor, weight = self.weights.floor, self.weights.weight
        similarity = encode([e.sentences[0] for e in past]) @ encode([queries[0].sentence])[0]
        strength = np.clip((similarity - floor) / (1.0 - floor), 0.0, 1.0)
        evidence: dict[str, float] = defaultdict(float)
        for event, s in zip(past, strength):
            if s > 0:
                for item, sign in event.evidence().items():
                    evidence[item] += sign * float(s)
        # tanh: many past events saturate rather than outweigh what is said now
        return {item: weight * math.tanh(v) for item, v in evidence.items() if item in scene and v}


class _Unusable(Exception):
    """The file at the memory's path is not a memory this code can read."""


def _connect(path: Path) -> sqlite3.Connection:
    # check_same_thread off: the chat opens it before its loader thread builds the manager
    connection = sqlite3.connect(path, check_same_thread=False)
    try:
        application, version = (connection.execute(f"PRAGMA {name}").fetchone()[0]
                                 for name in ("application_id", "user_version"))
        tables = connection.execute("SELECT count(*) FROM sqlite_master").fetchone()[0]
        if application == 0 and version == 0 and tables == 0:
            connection.execute("PRAGMA journal_mode = WAL")
            connection.executescript(f"BEGIN; {SCHEMA} PRAGMA application_id = {APPLICATION_ID}; "
                                     f"PRAGMA user_version = {SCHEMA_VERSION}; COMMIT;")
        elif application != APPLICATION_ID:
            raise _Unusable("is not a handover memory (another program's SQLite file)")
        elif version != SCHEMA_VERSION:
            raise _Unusable(f"has schema version {version}; this handover reads version {SCHEMA_VERSION}")
        elif connection.execute("PRAGMA quick_check").fetchone()[0] != "ok":
            raise _Unusable("is damaged")
        connection.execute("PRAGMA journal_mode = WAL")
        connection.execute("PRAGMA synchronous = FULL")
        return connection
    except sqlite3.DatabaseError as error:
        connection.close()
        raise _Unusable(f"is not a readable SQLite database ({error})") from None
    except _Unusable:
        connection.close()
        raise
