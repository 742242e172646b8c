"""The training sentences written for this project (corpora/train/*.jsonl)."""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from grounding.catalog import load_catalog
from grounding.store import CORPORA_DIR

TRAIN_DIR = CORPORA_DIR / "train"
TRAIN_FILES = ("requests.jsonl", "feedback.jsonl", "commands.jsonl")


@dataclass(frozen=True)
class TrainingSentence:
    text: str
    intent: str  # request | yes | no | never_mind | other_one | command:<name>
    request_type: str | None  # clear | vague | feeling, for requests
    users: tuple[str, ...]    # the people at the table when it was said


def _intent(record: dict) -> str:
    kind = record["kind"]
    if kind == "command":
        return f"command:{record['command']}"
    return "no" if kind == "no_info" else kind


def training_paths(train_dir: Path = TRAIN_DIR) -> list[Path]:
    return [train_dir / name for name in TRAIN_FILES]


def load_training(train_dir: Path = TRAIN_DIR) -> list[TrainingSentence]:
    default_users = load_catalog().users
    sentences = []
    for path in training_paths(train_dir):
        for line in path.read_text().splitlines():
            if line.strip():
                record = json.loads(line)
                sentences.append(TrainingSentence(record["text"], _intent(record), record.get("type"),
                                                  tuple(record.get("users", default_users))))
    return sentences
