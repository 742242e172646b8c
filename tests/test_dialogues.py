"""The scripted dialogue suites under corpora/dialogues, run through the real agent (no mocks),
and the runner's handling of broken suite files."""
from pathlib import Path

import pytest

from agent.cli.main import main
from agent.evaluation.cases import InputError
from agent.evaluation.suites import load_file, load_suites, run_dialogue
from agent.learning.artefacts import trained

PROJECT = Path(__file__).resolve().parent.parent
SUITES = PROJECT / "corpora" / "dialogues"
DIALOGUES = load_suites([SUITES])


def test_enough_dialogues_in_several_files():
    assert len(DIALOGUES) >= 60
    assert len({d.file for d in DIALOGUES}) >= 5


def _case(dialogue):
    marks = [pytest.mark.xfail(reason=dialogue.known_failure, strict=True)] if dialogue.known_failure else []
    return pytest.param(dialogue, marks=marks, id=dialogue.id)


@pytest.mark.parametrize("dialogue", [_case(d) for d in DIALOGUES if not d.sim])  # sim: test_commands
def test_dialogue(dialogue):
    result = run_dialogue(dialogue, trained())
    assert result.passed, result.explain()


# -- broken files: a clear message naming the file (and dialogue), exit 2, no traceback --------
def _write(tmp_path: Path, text: str, name: str = "suite.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


GOOD_TURNS = "  turns:\n    - user: give me the cup\n      expect: {proposes: cup}\n"


@pytest.mark.parametrize("text, message", [
    ("- name: a\n  scene: [cup\n", "not valid YAML"),
    ("name: a\n", "expected a list of dialogues"),
    ("", "no dialogues"),
    ("- name: a\n  scene: [cup, book]\n", "missing field(s) turns"),
    ("- scene: [cup]\n" + GOOD_TURNS, "missing field(s) name"),
    ("- name: a\n  scene: [cup, book]\n  colour: red\n" + GOOD_TURNS, "unknown key(s) 'colour'"),
    ("- name: a\n  scene: [cup, spaceship]\n" + GOOD_TURNS, "unknown item(s) 'spaceship'"),
    ("- name: a\n  scene: [cup]\n  users: [host]\n  speaker: Bob\n" + GOOD_TURNS,
     "speaker 'Bob' is not one of the users"),
    ("- name: a\n  scene: [cup, book]\n  turns:\n    - user: hi\n      expect: {proposes: bottle}\n",
     "not in the scene"),
    ("- name: a\n  scene: [cup, book]\n  turns:\n    - user: hi\n      expect: {to: Ana}\n",
     "'to' is 'Ana'"),
    ("- name: a\n  scene: [cup, book]\n  turns:\n    - user: hi\n      expect: {grabs: cup}\n",
     "unknown expect key(s) 'grabs'"),
    ("- name: a\n  scene: [cup, book]\n  turns:\n    - expect: {proposes: cup}\n",
     "turn 1: missing field 'user'"),
    ("- name: a\n  scene: [cup, book]\n  turns:\n    - user: hi\n      expect: {asks: maybe}\n",
     "'asks' must be true or false"),
    ("- name: a\n  scene: [cup, book]\n  turns:\n    - user: hi\n      expect: {action: dance}\n",
     "unknown action 'dance'"),
    ("- name: a\n  scene: [cup]\n" + GOOD_TURNS + "- name: a\n  scene: [cup]\n" + GOOD_TURNS,
     "already called 'a'"),
])
def test_broken_suite_messages(tmp_path, capsys, text, message):
    path = _write(tmp_path, text)
    with pytest.raises(InputError) as error:
        load_file(path)
    assert str(path) in str(error.value)
    assert message in str(error.value)
    assert main(["dialogues", str(path)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_error_names_the_dialogue(tmp_path):
    path = _write(tmp_path, "- name: good\n  scene: [cup]\n" + GOOD_TURNS
                  + "- name: broken-one\n  scene: [cup, unicorn]\n" + GOOD_TURNS)
    with pytest.raises(InputError, match=r"dialogue 2 \('broken-one'\)"):
        load_file(path)


def test_yaml_error_names_the_line(tmp_path):
    path = _write(tmp_path, "- name: a\n  scene: [cup]\n  turns:\n    - user: hi\n   bad: [\n")
    with pytest.raises(InputError, match=rf"{path}:\d+: not valid YAML"):
        load_file(path)


def test_missing_path_and_empty_directory(tmp_path):
    assert main(["dialogues", str(tmp_path / "nope.yaml")]) == 2
    assert main(["dialogues", str(tmp_path)]) == 2


def test_yes_and_no_stay_words(tmp_path):
    path = _write(tmp_path, "- name: a\n  scene: [cup]\n  turns:\n    - user: yes\n    - user: no\n")
    assert [t.user for t in load_file(path)[0].turns] == ["yes", "no"]


def test_runner_reports_pass_fail_and_exit_code(tmp_path, capsys):
    path = _write(tmp_path, """
- name: passes
  scene: [cup, book, scissors]
  turns:
    - user: I'm bored
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book, to: host}
- name: fails-on-purpose
  scene: [cup, book, scissors]
  turns:
    - user: I'm bored
      expect: {proposes: scissors}
""")
    assert main(["dialogues", str(path)]) == 1
    out = capsys.readouterr().out
    assert "PASS" in out and "suite::passes" in out
    assert "FAIL suite::fails-on-purpose: turn 1" in out
    assert "expected a proposal of scissors, got propose book" in out
    assert "agent said: 'Do you mean the book" in out
    assert "1 passed, 1 failed" in out
