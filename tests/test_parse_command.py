"""`handover parse`: what the NLU understood, as tables or one JSON document."""
from __future__ import annotations

import io
import json
import subprocess

import pytest

from agent.cli import parse_command
from agent.cli.main import build_parser
from agent.evaluation.cases import InputError
from nlu import Command, Kind, RequestType
from tests.conftest import HANDOVER


def _run(argv: list[str], capsys) -> str:
    args = build_parser().parse_args(["parse", *argv])
    assert args.handler(args) == 0
    return capsys.readouterr().out


def test_understood_with_the_attribute_words():
    thirsty, red, grasp = parse_command.understood(
        ["I am thirsty", "no, the red one for Furong", "grasp the cup"], ("host", "Furong"), "host")
    assert thirsty.kind is Kind.REQUEST and thirsty.request_type is RequestType.FEELING
    assert thirsty.item.words == ("thirsty",) and thirsty.target == "host"
    assert red.kind is Kind.NO_INFO and red.target == "Furong" and red.negative
    assert "red" in red.reference.words
    assert grasp.kind is Kind.COMMAND and grasp.command is Command.GRASP and grasp.item.head == "cup"


def test_json_is_one_document_with_every_field(capsys):
    out = _run(["--json", "--users", "host,Mei", "--speaker", "mei", "give me the cup", "not the fork"], capsys)
    cup, fork = json.loads(out)
    assert cup["kind"] == "request" and cup["request_type"] == "clear" and cup["target"] == "Mei"
    assert cup["item"]["words"] == ["cup"]
    assert set(cup) >= {"text", "kind", "request_type", "item", "target", "negated", "command",
                        "reference", "deictic", "negative", "confidence", "reason"}
    assert set(cup["item"]) >= {"words", "phrase", "head", "verb"}
    assert fork["negative"] and fork["reference"]["head"] == "fork"


def test_stdin_one_text_a_line_as_tables(capsys, monkeypatch):
    monkeypatch.setattr("sys.stdin", io.StringIO("I am thirsty\n\n   \ngo home\n"))
    out = _run([], capsys)
    assert out.count("kind") == 2                      # blank lines are skipped
    assert "feeling" in out and "go_home" in out


def test_unknown_speaker_is_an_input_error():
    args = build_parser().parse_args(["parse", "--speaker", "bob", "hi"])
    with pytest.raises(InputError, match="unknown user: bob"):
        args.handler(args)


def test_cli_json_is_pure_json_on_stdout():
    done = subprocess.run([HANDOVER, "-v", "parse", "--json", "I am thirsty", "yes"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert [u["kind"] for u in json.loads(done.stdout)] == ["request", "yes"]
    assert all(line.startswith(("info:", "notice:")) for line in done.stderr.splitlines())
