"""Reading evaluation corpora, episodes and dialogue suites, with errors that name the line."""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from grounding.catalog import load_catalog
from grounding.store import InputError, read_text

if TYPE_CHECKING:  # grounding.view pulls in OpenCV: only load it when a file has gestures
    from grounding.view import GestureSpec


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
    gesture: GestureSpec | None = None
    seed: int = 0                    # the layout seed: where the objects stand on the table


def json_lines(path: Path) -> list[tuple[int, dict]]:
    records = []
    for number, line in enumerate(read_text(path).splitlines(), 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            raise InputError(f"{path}:{number}: not valid JSON ({error.msg})") from None
        except RecursionError:
            raise InputError(f"{path}:{number}: nested too deeply to read") from None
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
    if len({u.lower() for u in users}) != len(users):  # as chat's --users: who would "her" be?
        raise InputError(f"{where}: 'users' has a name twice: {', '.join(users)}")
    if speaker not in users:
        raise InputError(f"{where}: speaker {speaker!r} is not one of the users {list(users)}")


def gesture_spec(raw, where: str, scene: tuple[str, ...]) -> GestureSpec:
    """A described pointing gesture: {"point_at": ITEM} or {"point_to": [x, y]}, and "noise_deg"."""
    from agent.dialogue.world_view import table_error
    from grounding.view import MAX_NOISE_DEG, GestureSpec

    example = '{"point_at": "apple", "noise_deg": 5} or {"point_to": [0.4, 0.1]}'
    if not isinstance(raw, dict):
        raise InputError(f"{where}: a gesture must be a mapping such as {example}")
    unknown = sorted(set(map(str, raw)) - {"point_at", "point_to", "noise_deg"})
    if unknown:
        raise InputError(f"{where}: unknown gesture key(s) {', '.join(map(repr, unknown))}; "
                         f"known: point_at, point_to, noise_deg")
    if ("point_at" in raw) == ("point_to" in raw):
        raise InputError(f"{where}: a gesture has one of 'point_at' (an item) or 'point_to' "
                         f"([x, y] on the table, metres), e.g. {example}")
    noise = raw.get("noise_deg", 0.0)
    if isinstance(noise, bool) or not isinstance(noise, (int, float)) or not 0 <= noise <= MAX_NOISE_DEG:
        raise InputError(f"{where}: 'noise_deg' must be a number of degrees from 0 to {MAX_NOISE_DEG:g}")
    if "point_at" in raw:
        item = raw["point_at"]
        if not isinstance(item, str) or item not in scene:
            raise InputError(f"{where}: 'point_at' must name an item in the scene {list(scene)}")
        return GestureSpec(point_at=item, noise_deg=float(noise))
    spot = raw["point_to"]
    if (not isinstance(spot, list) or len(spot) != 2
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in spot)):
        raise InputError(f"{where}: 'point_to' must be [x, y], two numbers (metres on the table)")
    try:
        x, y = float(spot[0]), float(spot[1])
    except OverflowError:  # an integer beyond any float
        raise InputError(f"{where}: 'point_to' must be [x, y], two numbers (metres on the table)") from None
    problem = table_error(x, y)
    if problem:
        raise InputError(f"{where}: 'point_to' {problem}")
    return GestureSpec(point_to=(x, y), noise_deg=float(noise))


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
        if record.get("type") is not None and not isinstance(record["type"], str):
            raise InputError(f"{where}: 'type' must be a string such as \"clear\"")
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
        gesture = record.get("gesture")
        if gesture is not None:
            gesture = gesture_spec(gesture, where, scene)
        seed = record.get("seed", 0)
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise InputError(f"{where}: 'seed' (the layout seed) must be a whole number >= 0")
        cases.append(EvalCase(
            id=str(record["id"]), text=record["text"], scene=scene, expected=expected,
            type=record.get("type"), target=target,
            item_words=_strings(record.get("item_words", []), where, "item_words"),
            speaker=speaker, users=users, gesture=gesture, seed=seed))
    return cases
