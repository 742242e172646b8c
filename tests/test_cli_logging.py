"""The global -v/-q: the logging level, plain lines on stderr, and -q implying eval's --quiet."""
from __future__ import annotations

import logging

import pytest

from agent.cli import main as cli


def _loud(args) -> int:
    log = logging.getLogger("agent.test")
    log.info("loading")
    log.warning("rebuilding")
    log.error("broken")
    return 0


@pytest.mark.parametrize("flags, lines", [
    ([], ["notice: rebuilding", "error: broken"]),
    (["-v"], ["info: loading", "notice: rebuilding", "error: broken"]),
    (["--quiet"], ["error: broken"]),
])
def test_level_and_plain_lines(monkeypatch, capsys, flags, lines):
    monkeypatch.setattr(cli, "_sessions", _loud)
    handlers = list(logging.getLogger().handlers)
    assert cli.main([*flags, "sessions"]) == 0
    out = capsys.readouterr()
    assert out.err.splitlines() == lines and out.out == ""
    assert logging.getLogger().handlers == handlers     # main() leaves no handler behind


def test_global_quiet_implies_the_commands_quiet(monkeypatch):
    seen = []
    monkeypatch.setattr(cli, "_eval", lambda args: seen.append(args.quiet) or 0)
    assert cli.main(["-q", "eval", "x.jsonl"]) == 0
    assert cli.main(["eval", "x.jsonl"]) == 0
    assert seen == [True, False]


def test_an_input_error_is_one_error_line(capsys):
    assert cli.main(["parse", "--speaker", "bob", "hi"]) == 2
    assert capsys.readouterr().err == "error: unknown user: bob (valid: host, Furong)\n"


def test_subcommand_verbose_is_its_own():
    args = cli.build_parser().parse_args(["dialogues", "-v"])
    assert args.verbose and args.log_level == logging.WARNING
    args = cli.build_parser().parse_args(["-v", "dialogues"])
    assert not args.verbose and args.log_level == logging.INFO
