"""Append-only JSONL session logs: one line per turn, flushed and synced as it is written,
so a crash loses at most the turn in flight and never leaves an unreadable file."""
from __future__ import annotations

import json
import os
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from grounding.store import PROJECT_DIR


def sessions_dir(path: str | Path | None = None) -> Path:
    return Path(path or os.environ.get("HANDOVER_SESSIONS") or PROJECT_DIR / "sessions")


class SessionLog:
    def __init__(self, directory: Path, header: dict):
        directory.mkdir(parents=True, exist_ok=True)
        self.id = time.strftime("%Y%m%d-%H%M%S-") + uuid.uuid4().hex[:6]
        self.path = directory / f"{self.id}.jsonl"
        self._handle = open(self.path, "a", encoding="utf-8")
        self.append({"event": "start", "session": self.id, "time": time.time(), **header})

    def append(self, record: dict) -> None:
        # One write of one whole line, then fsync: readers see whole lines or nothing new.
        self._handle.write(json.dumps(record, ensure_ascii=False) + "\n")
        self._handle.flush()
        os.fsync(self._handle.fileno())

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


def read_records(path: Path) -> list[dict]:
    """Every whole line of a log; a torn last line (a crash mid-write) is skipped."""
    records = []
    with open(path, encoding="utf-8", errors="replace") as handle:
        for line in handle:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    return records


def summarise(path: Path) -> SessionSummary | None:
    records = read_records(path)
    if not records or records[0].get("event") != "start":
        return None
    start = records[0]
    rrs = [r["rr"] for r in records if r.get("event") == "turn" and r.get("rr") is not None]
    return SessionSummary(
        id=start.get("session", path.stem), path=path, started=start.get("time", 0.0),
        turns=sum(r.get("event") == "turn" for r in records), requests=len(rrs),
        mrr=sum(rrs) / len(rrs) if rrs else None, scene=tuple(start.get("scene", ())))


def list_sessions(directory: Path) -> list[SessionSummary]:
    if not directory.is_dir():
        return []
    found = (summarise(p) for p in sorted(directory.glob("*.jsonl")))
    return [s for s in found if s is not None]
