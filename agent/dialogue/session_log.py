"""Append-only JSONL session logs: one line per turn, flushed and synced as it is written,
so a crash loses at most the turn in flight and never leaves an unreadable file."""
from __future__ import annotations

import json
import math
import os
import time
import uuid
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING

from grounding.store import data_dir

if TYPE_CHECKING:  # the chat checks its sessions directory before spaCy loads
    from agent.dialogue.decision import Turn


LOG_TEXT_CHARS = 2000     # how much of a line that crashed a turn goes into the log


def sessions_dir(path: str | Path | None = None) -> Path:
    return Path(path or os.environ.get("HANDOVER_SESSIONS") or data_dir() / "sessions")


@dataclass(frozen=True)
class Header:
    """What the start record says of the session."""
    scene: tuple[str, ...]
    users: tuple[str, ...]
    speaker: str
    robot: str = "text"            # text or sim
    rendering: bool = False


def writable_sessions_dir(path: str | Path | None = None) -> Path:
    """The sessions directory, made if missing; ValueError when it cannot hold session logs."""
    directory = sessions_dir(path)
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise ValueError(f"{directory}: not a directory (--sessions needs one)") from None
    except OSError as error:
        raise ValueError(f"{directory}: cannot create the sessions directory ({error.strerror})") from None
    if not os.access(directory, os.W_OK | os.X_OK):
        raise ValueError(f"{directory}: the sessions directory is not writable")
    return directory


class SessionLog:
    """The one writer of session logs: a start record, then turns, commands and errors, then an
    end record (absent when the process was killed)."""

    def __init__(self, directory: Path, header: Header):
        directory.mkdir(parents=True, exist_ok=True)
        self.id = time.strftime("%Y%m%d-%H%M%S-") + uuid.uuid4().hex[:6]
        self.path = directory / f"{self.id}.jsonl"
        self._handle = open(self.path, "a", encoding="utf-8")
        self.append({"event": "start", "session": self.id, "time": time.time(), **asdict(header)})

    def append(self, record: dict) -> None:
        # One write of one whole line, then fsync: readers see whole lines or nothing new.
        self._handle.write(json.dumps(record, ensure_ascii=False) + "\n")
        self._handle.flush()
        os.fsync(self._handle.fileno())

    def append_turn(self, turn: Turn, seconds: float, mrr: float | None) -> None:
        self.append(TurnRecord.of(turn, seconds, mrr).to_json())

    def append_command(self, name: str) -> None:
        """A chat command (/scene, /point ...)."""
        self.append({"event": "command", "command": name, "time": time.time()})

    def append_error(self, text: str, error: Exception) -> None:
        """A line that crashed its turn, cut to LOG_TEXT_CHARS."""
        self.append({"event": "error", "user": text[:LOG_TEXT_CHARS], "time": time.time(),
                     "error": f"{type(error).__name__}: {error}"[:LOG_TEXT_CHARS]})

    def append_end(self, turns: int, requests: int, mrr: float | None) -> None:
        self.append({"event": "end", "time": time.time(), "turns": turns, "requests": requests,
                     "session_mrr": mrr})

    def close(self) -> None:
        if not self._handle.closed:
            self._handle.close()


@dataclass(frozen=True)
class SessionSummary:
    id: str
    path: Path
    started: float
    turns: int
    requests: int
    mrr: float | None
    scene: tuple[str, ...]
    rrs: tuple[float, ...] = ()      # the reciprocal rank of each closed request


def read_records(path: Path) -> list[dict]:
    """Every whole record of a log; a torn last line (a crash mid-write) and lines that are not
    records are skipped."""
    records = []
    with open(path, encoding="utf-8", errors="replace") as handle:
        for line in handle:
            try:
                record = json.loads(line)
            except (json.JSONDecodeError, RecursionError):
                continue
            if isinstance(record, dict):
                records.append(record)
    return records


def summarise(path: Path) -> SessionSummary | None:
    """The session's summary; None when the file is not a session log this schema reads."""
    try:
        records = read_records(path)
    except OSError:
        return None
    if not records or records[0].get("event") != "start":
        return None
    start = records[0]
    started, scene = start.get("time", 0.0), start.get("scene", ())
    if isinstance(started, bool) or not isinstance(started, (int, float)) \
            or not isinstance(scene, list) or not all(isinstance(n, str) for n in scene):
        return None
    try:
        started = float(started)
    except OverflowError:  # an integer beyond any float
        return None
    if not math.isfinite(started):
        return None
    turns = [t for t in map(TurnRecord.from_json, records) if t is not None]
    rrs = tuple(float(t.rr) for t in turns if t.rr is not None)
    return SessionSummary(
        id=str(start.get("session", path.stem)), path=path, started=started,
        turns=len(turns), requests=len(rrs), mrr=sum(rrs) / len(rrs) if rrs else None,
        scene=tuple(scene), rrs=rrs)


def list_sessions(directory: Path) -> list[SessionSummary]:
    if not directory.is_dir():
        return []
    found = (summarise(p) for p in sorted(directory.glob("*.jsonl")) if p.is_file())
    return [s for s in found if s is not None]


@dataclass(frozen=True)
class TurnRecord:
    """One turn as the log keeps it: the schema `sessions` and `report` read back."""
    turn: int
    user: str                      # what was said
    kind: str
    request_type: str | None
    item_words: tuple[str, ...]
    target: str | None
    negated: tuple[str, ...]
    ranking: tuple[tuple[str, float], ...] | None
    action: str
    items: tuple[str, ...]
    to: str | None
    command: str | None
    outcome: dict | None           # {"success": bool, "detail": str}
    reply: str
    rr: float | None               # set when the turn closed a request
    session_mrr: float | None
    seconds: float

    @classmethod
    def of(cls, turn: Turn, seconds: float, mrr: float | None) -> "TurnRecord":
        u, ranking = turn.understanding, turn.ranking
        return cls(
            turn=turn.number, user=turn.user, kind=u.kind.value,
            request_type=u.request_type.value if u.request_type else None,
            item_words=u.item.words, target=u.target, negated=u.negated,
            ranking=tuple((name, round(score, 4)) for name, score in zip(ranking.items, ranking.scores))
            if ranking else None,
            action=turn.decision.action.value, items=turn.decision.items, to=turn.decision.target,
            command=turn.decision.command,
            outcome={"success": turn.outcome.success, "detail": turn.outcome.detail} if turn.outcome else None,
            reply=turn.reply, rr=turn.closed_rr, session_mrr=mrr, seconds=round(seconds, 4))

    def to_json(self) -> dict:
        return {"event": "turn", **asdict(self)}

    @classmethod
    def from_json(cls, record: dict) -> "TurnRecord | None":
        """The record read back; None when it is not a whole turn record of this schema."""
        if record.get("event") != "turn":
            return None
        try:
            turn = cls(**{f.name: record[f.name] for f in fields(cls)})
        except (KeyError, TypeError):
            return None
        rr = turn.rr
        if rr is not None and (isinstance(rr, bool) or not isinstance(rr, (int, float)) or not 0 <= rr <= 1):
            return None
        return turn
