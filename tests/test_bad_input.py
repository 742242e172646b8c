"""Issue 18: bad input and bad output paths end in a one-line error (exit 2), never a traceback,
a replaced device node or a followed symlink; `--json` and the `--fail-under/--fail-over` gates."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest
import yaml

from agent.cli.main import main
from agent.dialogue.decision import Action
from agent.evaluation import report
from agent.evaluation.cases import InputError, eval_cases, json_lines
from agent.evaluation.simulated_user import read_episodes
from agent.evaluation.suites import load_file
from agent.learning import artefacts
from agent.learning.artefacts import trained
from grounding import catalog
from grounding.catalog import CATALOG_PATH, load_catalog
from grounding.store import write_atomic
from nlu import Kind
from tests.conftest import HANDOVER

CASE = {"id": "t1", "text": "I am thirsty", "scene": ["bottle", "book", "apple"],
        "expected": ["bottle"], "type": "feeling"}
EPISODE = {"id": "e1", "scene": ["cup", "bottle", "book"], "opening": "Could I have the book?",
           "goal": "book"}
SUITE = """
- name: passes
  scene: [cup, book, scissors]
  turns:
    - user: I'd like to read the book
      expect: {proposes: book}
- name: fails-on-purpose
  scene: [cup, book, scissors]
  turns:
    - user: I'd like to read the book
      expect: {proposes: scissors}
"""
DEEP_JSON = "[" * 100_000 + "]" * 100_000


def _lines(path: Path, records) -> Path:
    path.write_text("".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in records))
    return path


def _one_line_error(capsys, *needles) -> None:
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    for needle in needles:
        assert needle in err, err


@pytest.fixture
def no_work(monkeypatch):
    """Loading a model is the start of the work: a bad --out must be refused before it."""
    def refuse():
        raise AssertionError("the work started before --out was checked")
    for name in ("trained", "ranker", "dialogue_calibration"):
        monkeypatch.setattr(artefacts, name, refuse)


def _bad_target(tmp_path: Path, kind: str) -> tuple[Path, Path | None]:
    """(the --out path, the file a symlink points at)."""
    path = tmp_path / f"out-{kind}"
    if kind == "fifo":
        os.mkfifo(path)
        return path, None
    if kind == "directory":
        path.mkdir()
        return path, None
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me")
    path.symlink_to(victim)
    return path, victim


MESSAGES = {"fifo": "not a regular file", "directory": "is a directory", "symlink": "symbolic link"}


# -- 1. --out onto a device node, a directory or a symlink -------------------------------------
@pytest.mark.parametrize("kind", MESSAGES)
def test_write_atomic_writes_regular_files_only(tmp_path, kind):
    path, victim = _bad_target(tmp_path, kind)
    with pytest.raises(InputError, match=MESSAGES[kind]):
        write_atomic(path, b"data")
    assert path.is_fifo() if kind == "fifo" else path.is_dir() if kind == "directory" else path.is_symlink()
    assert victim is None or victim.read_text() == "keep me"


def test_write_atomic_under_a_file(tmp_path):
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError, match="file is not a directory"):
        write_atomic(tmp_path / "file" / "sub" / "out.jsonl", b"data")


@pytest.mark.parametrize("command", ["eval", "simulate"])
@pytest.mark.parametrize("kind", MESSAGES)
def test_out_is_refused_before_the_run(tmp_path, capsys, no_work, command, kind):
    source = _lines(tmp_path / "in.jsonl", [CASE if command == "eval" else EPISODE])
    path, _ = _bad_target(tmp_path, kind)
    assert main([command, str(source), "--out", str(path)]) == 2
    _one_line_error(capsys, str(path), MESSAGES[kind])


def test_report_refuses_a_symlink_in_its_directory(tmp_path, capsys, no_work):
    out = tmp_path / "report"
    out.mkdir()
    victim = tmp_path / "victim.png"
    victim.write_bytes(b"keep me")
    (out / "rr_distribution.png").symlink_to(victim)
    assert main(["report", "--out", str(out)]) == 2
    _one_line_error(capsys, "rr_distribution.png", "symbolic link")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    assert main(["report", "--out", str(fifo)]) == 2
    _one_line_error(capsys, "not a directory")


def test_report_figures_replace_a_symlink_never_follow_it(tmp_path):
    """Even past the check (a link made during the run), a figure never writes through a link."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    victim = tmp_path / "victim.png"
    victim.write_bytes(b"keep me")
    (tmp_path / "fig.png").symlink_to(victim)
    with pytest.raises(InputError, match="symbolic link"):
        report._save(plt.figure(), tmp_path, "fig.png")
    assert victim.read_bytes() == b"keep me"


# -- 2. eval lines: a non-string type, duplicate users, not a file -----------------------------
@pytest.mark.parametrize("lines, line", [
    ([{**CASE, "type": 5}], 1),
    ([{**CASE, "type": ["x"]}], 1),
    ([CASE, {**CASE, "id": "t2", "type": 5}], 2),
])
def test_type_must_be_a_string(tmp_path, lines, line):
    path = _lines(tmp_path / "c.jsonl", lines)
    with pytest.raises(InputError, match=rf"c.jsonl:{line}: 'type' must be a string"):
        eval_cases(path)


@pytest.mark.parametrize("users", [["host", "host"], ["host", "Host"]])
def test_eval_rejects_duplicate_users_as_chat_does(tmp_path, users):
    path = _lines(tmp_path / "c.jsonl", [{**CASE, "users": users, "speaker": "host"}])
    with pytest.raises(InputError, match="c.jsonl:1: 'users' has a name twice"):
        eval_cases(path)


@pytest.mark.parametrize("path, message", [(None, "is a directory"), ("/dev/null", "not a regular file")])
def test_eval_says_what_the_path_is(tmp_path, capsys, path, message):
    assert main(["eval", path or str(tmp_path)]) == 2
    _one_line_error(capsys, message)


# -- 3. deeply nested input ----------------------------------------------------------------------
@pytest.mark.parametrize("read", [eval_cases, read_episodes, report.read_episodes, json_lines])
def test_deep_json_line(tmp_path, read):
    path = _lines(tmp_path / "deep.jsonl", [CASE, DEEP_JSON])
    with pytest.raises(InputError, match="deep.jsonl:2: nested too deeply"):
        read(path)


def test_deep_yaml_suite(tmp_path):
    path = tmp_path / "deep.yaml"
    path.write_text("- name: a\n  scene: " + "[" * 50_000 + "]" * 50_000 + "\n")
    with pytest.raises(InputError, match="deep.yaml:2: nested too deeply"):
        load_file(path)


# -- 4. a malformed catalog ------------------------------------------------------------------------
REAL = CATALOG_PATH.read_text()


@pytest.mark.parametrize("text, message", [
    ("items: [\n", "not valid YAML"),
    ("", "expected a mapping with users, speaker, categories and items"),
    ("users: [host]\nspeaker: host\ncategories: [food]\nitems:\n", "'items': Input should be a list"),
    (REAL.replace("    description: A small furry toy cat that meows, purrs and chases mice.\n", "", 1),
     "item 2 ('cat'), 'description': Field required"),
    (REAL.replace("users: [host, Furong]\n", "", 1), "'users': Field required"),
    (REAL.replace("  - name: dog\n", "  - name: cat\n", 1), "item 3 ('cat'): the name is already used"),
    (REAL.replace("size: [0.1, 0.045, 0.06]", "size: big", 1), "item 3 ('dog'), 'size': Input should be a list"),
    (REAL.replace("category: animal", "category: animals", 1), "item 1 ('bird'): 'category' 'animals'"),
    ("items: " + "[" * 50_000 + "]" * 50_000, "objects.yaml:1: nested too deeply"),
])
def test_bad_catalog(tmp_path, text, message):
    path = tmp_path / "objects.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as error:
        load_catalog(path)
    assert str(error.value).startswith(f"{path}") and message in str(error.value)
    assert "\n" not in str(error.value)


def test_missing_catalog(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        load_catalog(tmp_path / "objects.yaml")


def test_real_catalog_loads_as_before():
    raw = yaml.safe_load(REAL)
    loaded = load_catalog()
    assert loaded.names == tuple(r["name"] for r in raw["items"])
    assert (loaded.users, loaded.speaker, loaded.categories) == (
        tuple(raw["users"]), raw["speaker"], tuple(raw["categories"]))
    for item, r in zip(loaded.items, raw["items"]):
        assert (item.category, item.aliases, item.needs, item.description, item.colour, item.rgb,
                item.shape, item.size) == (r["category"], tuple(r.get("aliases", ())),
                                           tuple(r.get("needs", ())), r["description"],
                                           r["colour"]["name"], tuple(r["colour"]["rgb"]),
                                           r["shape"], tuple(r["size"]))


def test_cli_shows_a_bad_catalog_in_one_line(tmp_path, capsys, monkeypatch):
    bad = tmp_path / "objects.yaml"
    bad.write_text(REAL.replace("size: [0.1, 0.045, 0.06]", "size: big", 1))
    monkeypatch.setattr(catalog, "CATALOG_PATH", bad)
    load_catalog.cache_clear()
    try:
        assert main(["eval", str(_lines(tmp_path / "c.jsonl", [CASE]))]) == 2
    finally:
        monkeypatch.undo()
        load_catalog.cache_clear()
    _one_line_error(capsys, str(bad), "item 3 ('dog'), 'size'")


# -- 5. random bytes while an offer is open ------------------------------------------------------
GARBAGE = [  # bytes a cat on the keyboard or a binary paste gives, read with errors="replace"
    b"\t\x15\x14i\x84\xa1\xbb\x15\xfd\xea\xde\xbe[j\xc0\x95\x04FM\x8a\xaa",
    b"\xffgp\x04\xae\xa2\xa4\x12K\x83O\xc2\x96\xf0!+\x14!sB\x14\x99\x07\xe5\xa9RL\xeb\xbe\xc3\x11.'\xdai",
    b"a\xa2\x95\xc4\x1ej\x13\xa1\x7f\xaf\xe1s\x85\xb0S\x9c\x08\xb6\x1dM\xb4\x0b\xfb\x1f\x0c{\x17\x06s",
    b"E\xd1z\t\xf8\x90I\xbdJ;\xa4\xa3&\xb8bf\x97\xd9",
    b"\xd0\xc7\x0b\x97{l-I~m\xe7\xa3\x05\x80\xd7B\xa9\xc6f\x98",
]


@pytest.mark.parametrize("data", GARBAGE, ids=[f"bytes{i}" for i in range(len(GARBAGE))])
def test_random_bytes_leave_the_offer_open(data):
    manager = trained().manager(("apple", "orange", "banana", "bottle", "book"), ("host", "Furong"), "host")
    offer = manager.turn("I want to eat fruit").decision
    assert offer.action in {Action.PROPOSE, Action.ASK_CHOICE}
    turn = manager.turn(data.decode("utf-8", "replace"))
    assert turn.understanding.kind is Kind.UNKNOWN
    assert turn.decision.action is Action.NOT_UNDERSTOOD
    assert manager.session.request.offered == offer.items


# -- 6. --json and the thresholds ----------------------------------------------------------------
def _json(capsys) -> dict:
    return json.loads(capsys.readouterr().out)  # the whole of stdout is one document


def test_eval_json_and_fail_under(tmp_path, capsys):
    wrong = {**CASE, "id": "t2", "type": "vague", "expected": ["book"]}  # the bottle comes first
    corpus = _lines(tmp_path / "c.jsonl", [CASE, wrong])
    assert main(["eval", str(corpus), "--quiet", "--json"]) == 0
    rows = {row["type"]: row for row in _json(capsys)["rows"]}
    assert set(rows) == {"feeling", "vague", "all"} and rows["all"]["n"] == 2
    assert main(["eval", str(corpus), "--quiet", "--json", "--fail-under", "mrr=0.9"]) == 1
    assert rows["all"]["mrr"] < 0.9 and "mrr is" in capsys.readouterr().err
    assert main(["eval", str(corpus), "--quiet", "--fail-under", "mrr=0.1", "--fail-under", "slot=0"]) == 0


def test_eval_json_is_all_of_stdout_in_a_fresh_process(tmp_path):
    corpus = _lines(tmp_path / "c.jsonl", [CASE])
    result = subprocess.run([HANDOVER, "eval", str(corpus), "--json", "--fail-under", "top1=1"],
                            check=False, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert [row["type"] for row in json.loads(result.stdout)["rows"]] == ["feeling"]


@pytest.mark.parametrize("argv", [
    ["eval", "c.jsonl", "--fail-under", "speed=1"],
    ["eval", "c.jsonl", "--fail-under", "mrr"],
    ["eval", "c.jsonl", "--fail-under", "mrr=high"],
    ["eval", "c.jsonl", "--fail-under", "mrr=1.5"],
    ["eval", "c.jsonl", "--fail-over", "mrr=0.5"],
    ["simulate", "e.jsonl", "--fail-under", "proposals=2"],
    ["simulate", "e.jsonl", "--fail-over", "proposals=-1"],
])
def test_bad_thresholds_exit_2(argv):
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2


def test_simulate_json_and_thresholds(tmp_path, capsys):
    episodes = _lines(tmp_path / "e.jsonl", [EPISODE])
    assert main(["simulate", str(episodes), "--json", "--fail-under", "success=1"]) == 0
    summary = _json(capsys)
    assert summary["episodes"] == 1 and summary["success_rate"] == 1.0 and summary["failures"] == []
    assert main(["simulate", str(episodes), "--json", "--fail-over", "proposals=0.5"]) == 1
    assert "proposals is 1.000, over --fail-over 0.5" in capsys.readouterr().err


def test_dialogues_json(tmp_path, capsys):
    suite = tmp_path / "suite.yaml"
    suite.write_text(SUITE)
    assert main(["dialogues", str(suite), "--json"]) == 1
    result = _json(capsys)
    assert (result["passed"], result["failed"]) == (1, 1)
    assert [(d["id"], d["status"]) for d in result["dialogues"]] == [
        ("suite::passes", "pass"), ("suite::fails-on-purpose", "fail")]
    assert result["dialogues"][1]["failed_turn"] == 1


def test_sessions_json(tmp_path, capsys):
    assert main(["sessions", "--dir", str(tmp_path), "--json"]) == 0
    assert _json(capsys) == {"dir": str(tmp_path), "sessions": []}
