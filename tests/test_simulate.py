"""`handover simulate`: simulated users over episodes, through the real agent (no mocks)."""
import json
from pathlib import Path

import pytest

from agent.cli.main import main
from agent.evaluation.cases import InputError
from agent.evaluation.simulated_user import read_episodes, run_episode
from agent.learning.artefacts import trained

EPISODES = [
    {"id": "s1", "scene": ["apple", "orange", "banana", "bottle", "book"], "users": ["host", "Furong"],
     "speaker": "host", "opening": "I fancy a bit of fruit", "goal": "orange", "target": "host",
     "hints": ["no, something sour"]},
    {"id": "s2", "scene": ["cup", "bottle", "book", "remote"], "users": ["host", "Furong"],
     "speaker": "host", "opening": "Could I have the book?", "goal": "book", "target": "Furong",
     "hints": []},
    {"id": "s3", "scene": ["laptop", "remote", "cell phone", "bottle"], "opening":
     "I want to flick through the TV channels", "goal": "remote", "hints": []},
]


def _write(path: Path, records) -> Path:
    path.write_text("".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in records))
    return path


def test_simulate_output_shape(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")  # every column's title on one line
    episodes = _write(tmp_path / "ep.jsonl", EPISODES)
    out = tmp_path / "out.jsonl"
    assert main(["simulate", str(episodes), "--out", str(out)]) == 0
    results = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["id"] for r in results] == ["s1", "s2", "s3"]
    for r in results:
        assert set(r) == {"id", "success", "proposals", "questions", "at_once", "wrong_at_once", "turns"}
        assert 0 <= r["wrong_at_once"] <= r["at_once"] <= r["proposals"]
        assert isinstance(r["success"], bool)
        assert 0 <= r["proposals"] <= 6 and r["questions"] >= 0
        asked = sum(t["action"] in {"ask_choice", "ask_open"} for t in r["turns"])
        assert r["questions"] == asked  # choice and open questions, each a turn of the person
        assert r["turns"][0]["user"] == next(e["opening"] for e in EPISODES if e["id"] == r["id"])
        assert all(set(t) == {"user", "agent", "action"} for t in r["turns"])
        if r["success"]:
            assert r["turns"][-1]["action"] == "hand_over"
    table = capsys.readouterr().out
    for column in ("episodes", "success rate", "mean proposals", "mean questions", "mean turns", "MRR",
                   "handed at once", "of them wrong"):
        assert column in table


def test_wrong_person_gets_its_for(tmp_path):
    (episode,) = read_episodes(_write(tmp_path / "ep.jsonl", [EPISODES[1]]))
    result = run_episode(episode, trained())
    users = [t["user"] for t in result.turns]
    assert users[0] == "Could I have the book?"
    assert "no, it's for Furong" in users
    assert result.success and result.proposals == 2 and result.rr == 0.5


def test_hint_then_plain_no(tmp_path):
    (episode,) = read_episodes(_write(tmp_path / "ep.jsonl", [dict(
        EPISODES[0], id="h", scene=["apple", "banana", "orange", "cup", "book"], goal="book",
        opening="I'd like the apple", hints=["no, something else"])]))
    result = run_episode(episode, trained().with_choice_gap(0.0))  # proposals only: a choice is answered "neither"
    users = [t["user"] for t in result.turns]
    assert users[:3] == ["I'd like the apple", "no, something else", "no"]


def test_defaults_for_users_speaker_target(tmp_path):
    (episode,) = read_episodes(_write(tmp_path / "ep.jsonl", [EPISODES[2]]))
    assert episode.users == ("host", "Furong") and episode.speaker == "host"
    assert episode.target == "host" and episode.hints == ()


@pytest.mark.parametrize("line, message", [
    ("{not json", ":1: not valid JSON"),
    ("[1, 2]", ":1: expected a JSON object"),
    (json.dumps({k: v for k, v in EPISODES[0].items() if k != "goal"}), ":1: missing field(s) goal"),
    (json.dumps(dict(EPISODES[0], scene=["apple", "spaceship"])), "unknown item(s) 'spaceship'"),
    (json.dumps(dict(EPISODES[0], goal="unicorn")), "unknown goal item 'unicorn'"),
    (json.dumps(dict(EPISODES[0], goal="cup")), "the goal 'cup' is not in the scene"),
    (json.dumps(dict(EPISODES[0], target="Ana")), "target 'Ana' is not one of the users"),
    (json.dumps(dict(EPISODES[0], speaker="Ana")), "speaker 'Ana' is not one of the users"),
    (json.dumps(dict(EPISODES[0], hints="no")), None),  # a single string is one hint: fine
    (json.dumps(dict(EPISODES[0], hints=[1])), "'hints' must be a list of strings"),
    (json.dumps(dict(EPISODES[0], colour="red")), "unknown field(s) 'colour'"),
])
def test_bad_episodes(tmp_path, capsys, line, message):
    path = _write(tmp_path / "bad.jsonl", [line])
    if message is None:
        assert read_episodes(path)[0].hints == ("no",)
        return
    with pytest.raises(InputError) as error:
        read_episodes(path)
    assert str(path) in str(error.value) and message in str(error.value)
    assert main(["simulate", str(path)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_error_names_the_right_line(tmp_path):
    path = _write(tmp_path / "bad.jsonl", [EPISODES[0], "", dict(EPISODES[1], goal="pizza")])
    with pytest.raises(InputError, match=rf"{path}:3: the goal 'pizza'"):
        read_episodes(path)


def test_duplicate_ids_and_empty_file(tmp_path):
    with pytest.raises(InputError, match=":2: id 's1' already used on line 1"):
        read_episodes(_write(tmp_path / "dup.jsonl", [EPISODES[0], EPISODES[0]]))
    empty = tmp_path / "empty.jsonl"
    empty.write_text("\n")
    with pytest.raises(InputError, match="no records"):
        read_episodes(empty)
    assert main(["simulate", str(tmp_path / "missing.jsonl")]) == 2
