"""Reading evaluation corpora, episodes and dialogue suites, with errors that name the line."""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from grounding.catalog import load_catalog

MAX_FILE_BYTES = 50_000_000


class InputError(Exception):
    """Bad input, with a message meant for the person who wrote the file."""


@dataclass(frozen=True)
class EvalCase:
    id: str
    text: str
    scene: tuple[str, ...]
    expected: tuple[str, ...]
    type: str | None
    target: str | None
    item_words: tuple[str, ...]
    speaker: str
    users: tuple[str, ...]
    gesture: dict | None = None


def read_text(path: Path) -> str:
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise InputError(f"{path}: larger than {MAX_FILE_BYTES // 1_000_000} MB")
    data = path.read_bytes()
    if b"\x00" in data:
        raise InputError(f"{path}: this is a binary file, not text")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise InputError(f"{path}: not UTF-8 text (byte {error.start})") from None


def json_lines(path: Path) -> list[tuple[int, dict]]:
    records = []
    for number, line in enumerate(read_text(path).splitlines(), 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            raise InputError(f"{path}:{number}: not valid JSON ({error.msg})") from None
        if not isinstance(record, dict):
            raise InputError(f"{path}:{number}: expected a JSON object")
        records.append((number, record))
    if not records:
        raise InputError(f"{path}: no records in the file")
    return records


def _strings(value, where: str, field: str) -> tuple[str, ...]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise InputError(f"{where}: '{field}' must be a list of strings")
    return tuple(value)


def check_scene(scene: tuple[str, ...], where: str) -> None:
    if not scene:
        raise InputError(f"{where}: the scene is empty")
    unknown = load_catalog().unknown(list(scene))
    if unknown:
        raise InputError(f"{where}: unknown item(s) {', '.join(map(repr, unknown))}; "
                         f"items must be catalog names (see corpora/objects.yaml)")


def check_people(users: tuple[str, ...], speaker: str, where: str) -> None:
    if not users:
        raise InputError(f"{where}: 'users' is empty")
    if speaker not in users:
        raise InputError(f"{where}: speaker {speaker!r} is not one of the users {list(users)}")


def eval_cases(path: Path) -> list[EvalCase]:
    catalog = load_catalog()
    cases = []
    for number, record in json_lines(path):
        where = f"{path}:{number}"
        missing = [f for f in ("id", "text", "scene", "expected") if f not in record]
        if missing:
            raise InputError(f"{where}: missing field(s) {', '.join(missing)}")
        if not isinstance(record["text"], str):
            raise InputError(f"{where}: 'text' must be a string")
        scene = _strings(record["scene"], where, "scene")
        expected = _strings(record["expected"], where, "expected")
        check_scene(scene, where)
        unknown = catalog.unknown(list(expected))
        if unknown:
            raise InputError(f"{where}: unknown expected item(s) {', '.join(map(repr, unknown))}")
        if not set(expected) & set(scene):
            raise InputError(f"{where}: none of the expected items is in the scene")
        users = _strings(record.get("users", list(catalog.users)), where, "users")
        speaker = record.get("speaker", catalog.speaker)
        check_people(users, speaker, where)
        target = record.get("target")
        if target is not None and target not in users:
            raise InputError(f"{where}: target {target!r} is not one of the users {list(users)}")
        cases.append(EvalCase(
            id=str(record["id"]), text=record["text"], scene=scene, expected=expected,
            type=record.get("type"), target=target,
            item_words=_strings(record.get("item_words", []), where, "item_words"),
            speaker=speaker, users=users, gesture=record.get("gesture")))
    return cases
