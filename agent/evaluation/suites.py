"""Scripted dialogue suites: YAML files of dialogues, each turn with what the agent should do.

    - name: fruit-then-sour
      scene: [apple, orange, banana, bottle, book]
      users: [host, Furong]          # optional (default: the catalog's users)
      speaker: host                  # optional (default: the first user)
      turns:
        - user: I want to eat fruit
          expect: {proposes: [apple, banana, orange]}   # one of these
        - user: yes
          expect: {hands_over: apple, to: host}

A turn may come with a pointing gesture by the speaker: `point_at: ITEM` or `point_to: [x, y]`
(a spot on the table, metres), and optionally `noise_deg: N` (seeded by the dialogue and turn).

`expect` keys (all optional, all must hold):
    proposes    an item or a list: the agent proposes ("Do you mean ...?") one of them
    to          the person the proposal / choice / hand-over is for
    asks        true: the turn is a choice question (ASK_CHOICE); false: it is not
    offers      a list of two items: the choice question offers exactly these (any order)
    hands_over  an item: the agent hands it over
    action      the decision's action name (propose, ask_choice, hand_over, nothing_fits,
                give_up, cancel, not_understood, nothing_pending, arm, record, execute, clear,
                stop, refuse)
    says        a case-insensitive substring of the agent's reply
    holds       an item: the robot holds it after the turn; null: its hand is empty
    act         the dialogue act understood (greeting, thanks, goodbye, capabilities, ask_table,
                ask_where, ask_people, ask_history, undo, decline, out_of_scope, request)

A dialogue with `sim: true` runs on the SAPIEN simulation (agent.robots.simulated.SimRobot) instead of
the text-only robot: one simulator per set of users, restarted on each dialogue's scene.
"""
from __future__ import annotations

import json
import re
import zlib
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Iterator

import numpy as np
import yaml
from rich.console import Console
from rich.markup import escape

from agent.dialogue.decision import Action, Turn
from agent.dialogue.manager import Learned
from agent.evaluation.cases import (
    InputError,
    check_people,
    check_scene,
    gesture_spec,
)
from agent.evaluation.sweep import each, sweep
from agent.robots.simulated import SimRobot, SimUnavailable
from nlu.understanding import Act
from grounding.catalog import load_catalog
from grounding.store import read_yaml
from grounding.view import GestureSpec

DIALOGUE_KEYS = {"name", "scene", "users", "speaker", "turns", "known_failure", "choice_gap", "sim"}
GESTURE_KEYS = {"point_at", "point_to", "noise_deg"}
TURN_KEYS = {"user", "expect"} | GESTURE_KEYS
EXPECT_KEYS = {"proposes", "to", "asks", "offers", "hands_over", "action", "says", "holds", "act"}
EMPTY_HAND = ""  # Expect.holds for `holds: null`
SUFFIXES = (".yaml", ".yml")


class _Loader(yaml.SafeLoader):
    """Safe YAML where only true/false are booleans: `user: yes` / `user: no` stay the words
    a person types (YAML 1.1 would turn yes/no/on/off into booleans)."""


_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                              list("tTfF"))


@dataclass(frozen=True)
class Expect:
    proposes: tuple[str, ...] | None = None
    to: str | None = None
    asks: bool | None = None
    offers: tuple[str, ...] | None = None
    hands_over: str | None = None
    action: Action | None = None
    says: str | None = None
    holds: str | None = None          # an item, EMPTY_HAND, or None: not checked
    act: Act | None = None


@dataclass(frozen=True)
class ScriptedTurn:
    user: str
    expect: Expect
    gesture: GestureSpec | None = None


@dataclass(frozen=True)
class Dialogue:
    name: str
    file: Path
    scene: tuple[str, ...]
    users: tuple[str, ...]
    speaker: str
    turns: tuple[ScriptedTurn, ...]
    known_failure: str | None = None  # why the agent cannot pass this yet (reported as XFAIL)
    choice_gap: float | None = None   # overrides the calibrated policy, to test the choice branch
    sim: bool = False                 # run on the simulated robot

    @property
    def id(self) -> str:
        return f"{self.file.stem}::{self.name}"


@dataclass
class Result:
    dialogue: Dialogue
    passed: bool
    failed_turn: int | None = None        # 1-based
    mismatch: str = ""
    reply: str = ""
    transcript: list[Turn] = field(default_factory=list)

    def explain(self) -> str:
        if self.passed:
            return f"{self.dialogue.id}: passed"
        turn = self.dialogue.turns[self.failed_turn - 1]
        return (f"{self.dialogue.id}: turn {self.failed_turn} ({turn.user!r}): {self.mismatch}\n"
                f"    agent said: {self.reply!r}")


# -- reading --------------------------------------------------------------------------------
def suite_files(paths: list[Path]) -> list[Path]:
    files: list[Path] = []
    for path in map(Path, paths):
        if path.is_dir():
            found = sorted(p for p in path.rglob("*") if p.is_file() and p.suffix in SUFFIXES)
            if not found:
                raise InputError(f"{path}: no .yaml dialogue files in this directory")
            files.extend(found)
        else:  # read_text says what is wrong with anything but a file
            files.append(path)
    return files


def _items(value, where: str, key: str, scene: tuple[str, ...]) -> tuple[str, ...]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not value or not all(isinstance(v, str) for v in value):
        raise InputError(f"{where}: '{key}' must be an item name or a non-empty list of them")
    missing = [v for v in value if v not in scene]
    if missing:
        raise InputError(f"{where}: '{key}' names {', '.join(map(repr, missing))}, "
                         f"not in the scene {list(scene)}")
    return tuple(value)


def _expect(raw, where: str, scene: tuple[str, ...], users: tuple[str, ...]) -> Expect:
    if raw is None:
        return Expect()
    if not isinstance(raw, dict):
        raise InputError(f"{where}: 'expect' must be a mapping such as {{proposes: cup}}")
    unknown = sorted(set(map(str, raw)) - EXPECT_KEYS)
    if unknown:
        raise InputError(f"{where}: unknown expect key(s) {', '.join(map(repr, unknown))}; "
                         f"known: {', '.join(sorted(EXPECT_KEYS))}")
    values: dict = {}
    if "proposes" in raw:
        values["proposes"] = _items(raw["proposes"], where, "proposes", scene)
    if "offers" in raw:
        offers = _items(raw["offers"], where, "offers", scene)
        if len(set(offers)) != 2:
            raise InputError(f"{where}: 'offers' must list two different items")
        values["offers"] = offers
    if "hands_over" in raw:
        if not isinstance(raw["hands_over"], str):
            raise InputError(f"{where}: 'hands_over' must be one item name")
        values["hands_over"] = _items(raw["hands_over"], where, "hands_over", scene)[0]
    if "to" in raw:
        if raw["to"] not in users:
            raise InputError(f"{where}: 'to' is {raw['to']!r}, not one of the users {list(users)}")
        values["to"] = raw["to"]
    if "asks" in raw:
        if not isinstance(raw["asks"], bool):
            raise InputError(f"{where}: 'asks' must be true or false")
        values["asks"] = raw["asks"]
    if "action" in raw:
        try:
            values["action"] = Action(str(raw["action"]).strip().lower())
        except ValueError:
            raise InputError(f"{where}: unknown action {raw['action']!r}; known: "
                             f"{', '.join(a.value for a in Action)}") from None
    if "says" in raw:
        if not isinstance(raw["says"], str) or not raw["says"].strip():
            raise InputError(f"{where}: 'says' must be a non-empty string")
        values["says"] = raw["says"]
    if "act" in raw:
        try:
            values["act"] = Act(str(raw["act"]).strip().lower())
        except ValueError:
            raise InputError(f"{where}: unknown act {raw['act']!r}; known: "
                             f"{', '.join(a.value for a in Act)}") from None
    if "holds" in raw:
        values["holds"] = EMPTY_HAND if raw["holds"] is None else _items(raw["holds"], where, "holds", scene)[0]
    return Expect(**values)


def _dialogue(raw, path: Path, index: int, seen: set[str]) -> Dialogue:
    where = f"{path}: dialogue {index}"
    if not isinstance(raw, dict):
        raise InputError(f"{where}: each dialogue must be a mapping with name, scene and turns")
    name = raw.get("name")
    if isinstance(name, str) and name.strip():
        where = f"{path}: dialogue {index} ({name!r})"
    missing = [k for k in ("name", "scene", "turns") if k not in raw]
    if missing:
        raise InputError(f"{where}: missing field(s) {', '.join(missing)}")
    unknown = sorted(set(map(str, raw)) - DIALOGUE_KEYS)
    if unknown:
        raise InputError(f"{where}: unknown key(s) {', '.join(map(repr, unknown))}; "
                         f"known: {', '.join(sorted(DIALOGUE_KEYS))}")
    if not isinstance(name, str) or not name.strip():
        raise InputError(f"{where}: 'name' must be a non-empty string")
    if name in seen:
        raise InputError(f"{where}: another dialogue in this file is already called {name!r}")
    seen.add(name)

    scene = raw["scene"]
    if not isinstance(scene, list) or not all(isinstance(s, str) for s in scene):
        raise InputError(f"{where}: 'scene' must be a list of item names")
    scene = tuple(scene)
    check_scene(scene, where)
    if len(set(scene)) != len(scene):
        raise InputError(f"{where}: the scene lists an item twice")
    users = raw.get("users", list(load_catalog().users))
    if not isinstance(users, list) or not all(isinstance(u, str) for u in users):
        raise InputError(f"{where}: 'users' must be a list of names")
    users = tuple(users)
    speaker = raw.get("speaker", users[0] if users else None)
    if not isinstance(speaker, str):
        raise InputError(f"{where}: 'speaker' must be a name")
    check_people(users, speaker, where)

    turns = raw["turns"]
    if not isinstance(turns, list) or not turns:
        raise InputError(f"{where}: 'turns' must be a non-empty list")
    scripted = []
    for number, turn in enumerate(turns, 1):
        at = f"{where}, turn {number}"
        if not isinstance(turn, dict):
            raise InputError(f"{at}: each turn must be a mapping with 'user' (and 'expect')")
        if "user" not in turn:
            raise InputError(f"{at}: missing field 'user'")
        unknown = sorted(set(map(str, turn)) - TURN_KEYS)
        if unknown:
            raise InputError(f"{at}: unknown key(s) {', '.join(map(repr, unknown))}; "
                             f"known: user, expect, point_at, point_to, noise_deg")
        if not isinstance(turn["user"], str) or not turn["user"].strip():
            raise InputError(f"{at}: 'user' must be the (non-empty) sentence the person types")
        pointing = {k: turn[k] for k in GESTURE_KEYS if k in turn}
        gesture = gesture_spec(pointing, at, scene) if pointing else None
        scripted.append(ScriptedTurn(turn["user"], _expect(turn.get("expect"), at, scene, users), gesture))
    known_failure = raw.get("known_failure")
    if known_failure is not None and (not isinstance(known_failure, str) or not known_failure.strip()):
        raise InputError(f"{where}: 'known_failure' must say why, in words")
    choice_gap = raw.get("choice_gap")
    if choice_gap is not None and (isinstance(choice_gap, bool) or not isinstance(choice_gap, (int, float))):
        raise InputError(f"{where}: 'choice_gap' must be a number")
    sim = raw.get("sim", False)
    if not isinstance(sim, bool):
        raise InputError(f"{where}: 'sim' must be true or false")
    return Dialogue(name, path, scene, users, speaker, tuple(scripted), known_failure, choice_gap, sim)


def load_file(path: Path) -> list[Dialogue]:
    data = read_yaml(path, _Loader)
    if data is None:
        raise InputError(f"{path}: the file has no dialogues")
    if not isinstance(data, list):
        raise InputError(f"{path}: expected a list of dialogues (each starting with '- name:')")
    seen: set[str] = set()
    return [_dialogue(raw, path, index, seen) for index, raw in enumerate(data, 1)]


def load_suites(paths: list[Path]) -> list[Dialogue]:
    dialogues = []
    for path in suite_files(paths):
        dialogues.extend(load_file(path))
    return dialogues


# -- running --------------------------------------------------------------------------------
def _describe(turn: Turn) -> str:
    d = turn.decision
    parts = [d.action.value]
    if d.items:
        parts.append(" / ".join(d.items))
    if d.target and (d.proposes or d.action in {Action.ASK_CHOICE, Action.HAND_OVER}):
        parts.append(f"to {d.target}")
    return " ".join(parts)


def mismatch(expect: Expect, turn: Turn, held: str | None = None) -> str | None:
    """Why the turn does not meet the expectation (`held`: what the robot holds after it),
    or None when it does."""
    d = turn.decision
    got = _describe(turn)
    if expect.proposes is not None and not (d.proposes and d.item in expect.proposes):
        wanted = expect.proposes[0] if len(expect.proposes) == 1 else f"one of {list(expect.proposes)}"
        return f"expected a proposal of {wanted}, got {got}"
    if expect.hands_over is not None and not (d.action is Action.HAND_OVER and d.item == expect.hands_over):
        return f"expected to hand over {expect.hands_over}, got {got}"
    if expect.asks is True and d.action is not Action.ASK_CHOICE:
        return f"expected a choice question, got {got}"
    if expect.asks is False and d.action is Action.ASK_CHOICE:
        return f"expected no choice question, got {got}"
    if expect.offers is not None and not (d.action is Action.ASK_CHOICE
                                          and set(d.items) == set(expect.offers)):
        return f"expected the choice {' or '.join(expect.offers)}, got {got}"
    if expect.act is not None and turn.understanding.act is not expect.act:
        return f"expected the act {expect.act.value}, understood {turn.understanding.act.value} ({got})"
    if expect.action is not None and d.action is not expect.action:
        return f"expected {expect.action.value}, got {got}"
    if expect.to is not None and d.target != expect.to:
        return f"expected it for {expect.to}, got {got}"
    if expect.says is not None and expect.says.lower() not in turn.reply.lower():
        return f"expected the reply to contain {expect.says!r}"
    if expect.holds is not None and (held or EMPTY_HAND) != expect.holds:
        return (f"expected the robot to hold {expect.holds or 'nothing'}, "
                f"it holds {held or 'nothing'} ({got})")
    return None


def sim_robot(dialogue: Dialogue, robots: dict):
    """The simulated robot for a `sim: true` dialogue: one per set of users (a build compiles
    the renderer's shaders, seconds), restarted on this dialogue's scene."""
    robot = robots.get(dialogue.users)
    if robot is None:
        robot = robots[dialogue.users] = SimRobot(dialogue.scene, dialogue.users)
    else:
        robot.restart(dialogue.scene)
    return robot


def run_dialogue(dialogue: Dialogue, learned: Learned, robots: dict | None = None) -> Result:
    """Run one dialogue; a `sim: true` one on a simulator from `robots` (users -> SimRobot),
    or on one of its own."""
    own = {} if robots is None else None
    try:
        robot = sim_robot(dialogue, robots if own is None else own) if dialogue.sim else None
        if dialogue.choice_gap is not None:
            learned = learned.with_choice_gap(dialogue.choice_gap)
        return _run(dialogue, learned.manager(dialogue.scene, dialogue.users, dialogue.speaker, robot=robot))
    except SimUnavailable as exc:
        return Result(dialogue, passed=False, failed_turn=1, mismatch=str(exc))
    finally:
        for robot in (own or {}).values():
            robot.close()


def _run(dialogue: Dialogue, manager) -> Result:
    result = Result(dialogue, passed=True)
    for number, scripted in enumerate(dialogue.turns, 1):
        gesture = None
        if scripted.gesture is not None:
            rng = np.random.default_rng([zlib.crc32(dialogue.id.encode()), number])
            view = manager.look()
            if view is None:
                result.passed, result.failed_turn = False, number
                result.mismatch = "the objects could not be laid out to point at"
                break
            gesture = view.point(dialogue.speaker, scripted.gesture, rng)
        turn = manager.turn(scripted.user, gesture)
        result.transcript.append(turn)
        why = mismatch(scripted.expect, turn, manager.robot.held)
        if why is not None:
            result.passed, result.failed_turn, result.mismatch, result.reply = False, number, why, turn.reply
            break
    return result


def run_dialogues(dialogues: list[Dialogue], progress=None, *, learned: Learned) -> Iterator[Result]:
    """The dialogues' results, one by one (sweep's `work`); the `sim: true` ones share one
    simulator per set of users."""
    robots: dict = {}
    try:
        yield from each(partial(run_dialogue, learned=learned, robots=robots), dialogues, progress,
                        "running dialogue suites")
    finally:
        for robot in robots.values():
            robot.close()


def run_suites(paths: list[Path], learned: Learned, verbose: bool = False, jobs: int = 1,
               backend: str = "loky", as_json: bool = False) -> int:
    """Run the suites, a line per dialogue (or with `as_json` one JSON document at the end);
    1 if one failed."""
    console = Console(highlight=False, soft_wrap=True, quiet=as_json)
    dialogues = load_suites(paths or [Path("corpora/dialogues")])  # InputError -> exit 2 in cli
    passed = failed = known = 0
    records = []
    for result in sweep(partial(run_dialogues, learned=learned), dialogues, jobs, backend):
        dialogue = result.dialogue
        if verbose:
            console.print(f"[bold]{escape(dialogue.id)}[/]  scene: {escape(', '.join(dialogue.scene))}")
            for number, turn in enumerate(result.transcript, 1):
                console.print(f"    {number}. [bold]user:[/] {escape(dialogue.turns[number - 1].user)}")
                console.print(f"       agent: {escape(turn.reply)}  [dim]({escape(_describe(turn))}, "
                              f"{turn.understanding.kind.value})[/]")
        if dialogue.known_failure and not result.passed:
            known, status = known + 1, "xfail"
            console.print(f"[yellow]XFAIL[/] {escape(dialogue.id)}: {escape(dialogue.known_failure)}")
        elif dialogue.known_failure:  # fixed: the marker must go
            failed, status = failed + 1, "xpass"
            console.print(f"[red]XPASS[/] {escape(dialogue.id)} passes; remove its known_failure")
        elif result.passed:
            passed, status = passed + 1, "pass"
            console.print(f"[green]PASS[/] {escape(dialogue.id)}")
        else:
            failed, status = failed + 1, "fail"
            console.print(f"[red]FAIL[/] {escape(result.explain())}")
        records.append({"id": dialogue.id, "status": status, "failed_turn": result.failed_turn,
                        "mismatch": result.mismatch, "reply": result.reply})
    colour = "green" if not failed else "red"
    console.print(f"[{colour}]{passed} passed, {failed} failed[/]" + (f", {known} known failures" if known else ""))
    if as_json:
        print(json.dumps({"passed": passed, "failed": failed, "known_failures": known, "dialogues": records}))
    return 1 if failed else 0
