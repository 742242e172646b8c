"""`handover chat` end to end: a person at a pseudo-terminal, a pipe, and the simulation on."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pexpect = pytest.importorskip("pexpect")

PROJECT = Path(__file__).resolve().parent.parent
HANDOVER = str(PROJECT / ".venv" / "bin" / "handover")
if not os.path.exists(HANDOVER):  # e.g. a venv somewhere else: the script next to this python
    HANDOVER = str(Path(sys.executable).parent / "handover")
LOAD_S = 300   # models load before the first prompt (~10 s; minutes if they must be retrained)
TURN_S = 30


def _env(tmp_path, **extra):
    env = dict(os.environ, HANDOVER_SESSIONS=str(tmp_path / "sessions"), NO_COLOR="1",
               TERM="dumb", COLUMNS="120", **extra)
    env.pop("FORCE_COLOR", None)
    return env


def _records(directory: Path) -> list[dict]:
    logs = sorted(directory.glob("*.jsonl"))
    assert len(logs) == 1, logs
    return [json.loads(line) for line in logs[0].read_text().splitlines()]


def test_chat_at_a_terminal(tmp_path):
    child = pexpect.spawn(f"{HANDOVER} chat --no-sim --items apple,orange,banana,bottle,book",
                          cwd=str(PROJECT), env=_env(tmp_path), encoding="utf-8",
                          timeout=TURN_S, dimensions=(50, 120))
    try:
        child.expect("you> ", timeout=LOAD_S)
        startup = child.before
        assert "Tell me what you need" in startup                          # the greeting
        assert "orange" in startup and "colour" in startup                 # the scene table

        child.sendline("I am thirsty")
        child.expect(r"Do you mean the bottle, for you\?")
        child.expect("session MRR - · 0 requests")
        child.expect("you> ")

        child.sendline("no, something sour")  # a proposal, or a choice when the calibrated set is wider
        child.expect(r"Do you mean the (orange|apple), for you\?|Which one: (.*)\?")
        offered, choice = child.match.group(1), child.match.group(2)
        child.expect("you> ")
        if choice is not None:
            assert "orange" in choice
            offered = "orange"
        child.sendline("yes" if choice is None else "the orange")
        child.expect(f"I handed the {offered} to you")
        child.expect("session MRR 0.500 · 1 request")
        child.expect("you> ")

        child.sendline("/why")
        child.expect("probability")
        child.expect("you> ")
        why = child.before
        assert offered in why and "bottle" not in why  # the rejected bottle is out of the ranking
        assert "book" in why

        child.sendline("/scene")
        child.expect("on the table")
        child.expect("you> ")
        assert all(name in child.before for name in ("apple", "orange", "banana", "bottle", "book"))

        child.sendline("\x01\x02 🤖🤖 \x7f")   # control characters and emoji: an apology, no crash
        child.expect("Sorry")
        child.expect("you> ")

        child.sendline("/quit")
        child.expect("Goodbye. Session MRR 0.500 over 1 request")
        child.expect("session log: ")
        child.expect(pexpect.EOF)
    finally:
        child.close()
    assert child.exitstatus == 0
    records = _records(tmp_path / "sessions")
    assert records[0]["event"] == "start" and records[0]["speaker"] == "host"
    assert records[0]["scene"] == ["apple", "orange", "banana", "bottle", "book"]
    turns = [r for r in records if r["event"] == "turn"]
    assert [t["action"] for t in turns[:3]] == ["propose", "propose" if choice is None else "ask_choice", "hand_over"]
    assert records[-1]["event"] == "end"


def test_chat_on_a_pipe(tmp_path):
    garbage = "x" * 100_000 + "\n" + "\x00\x1b[31m\x07" + "\n\n" + "🍎🍌" + "\n"
    script = "I am thirsty\nyes\n" + garbage + "/why\n"
    run = subprocess.run(
        [HANDOVER, "chat", "--no-sim", "--items", "bottle,apple,book"], input=script.encode()
        + b"\xff\xfe\xfd binary\n", capture_output=True, cwd=str(PROJECT), env=_env(tmp_path),
        timeout=LOAD_S)
    out = run.stdout.decode()
    assert run.returncode == 0, run.stderr.decode()
    assert "\x1b[" not in out                              # no ANSI on a pipe
    assert "loading" not in out                            # no spinner noise
    assert "Do you mean the bottle, for you?" in out
    assert "I handed the bottle to you" in out
    assert out.count("Sorry") >= 4                         # each bad line got an answer
    assert "100,000 characters" in out                     # echoed shortened, not 100 kB
    assert len(out) < 20_000
    assert "Goodbye. Session MRR 1.000 over 1 request" in out
    records = _records(tmp_path / "sessions")
    assert sum(r["event"] == "turn" for r in records) == 7
    assert not [r for r in records if r["event"] == "error"]


@pytest.mark.parametrize("argv, message", [
    (["--items", "bottle,unicorn"], "unknown item: unicorn (valid: "),
    (["--categories", "food,space"], "unknown category: space (valid: animal"),
    (["--users", "host,Furong", "--speaker", "Ana"], "unknown user: Ana (valid: host, Furong)"),
])
def test_chat_rejects_unknown_names(tmp_path, capsys, argv, message):
    from agent.cli.main import main
    assert main(["chat", "--no-sim", "--sessions", str(tmp_path / "sessions"), *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err and err.count("\n") == 1
    assert not (tmp_path / "sessions").exists()   # nothing loaded, nothing logged


def test_chat_with_the_simulation_on(tmp_path):
    """The issue's check: a request, a yes, and the object reaches the right person."""
    pytest.importorskip("sapien")
    from sim.assets import AssetsMissing, panda_paths
    try:
        panda_paths()
    except AssetsMissing as exc:  # pragma: no cover - set-up problem
        pytest.skip(str(exc))
    child = pexpect.spawn(f"{HANDOVER} chat --items bottle,apple,book", cwd=str(PROJECT),
                          env=_env(tmp_path), encoding="utf-8", timeout=90, dimensions=(50, 160))
    try:
        child.expect("you> ", timeout=LOAD_S + 60)
        child.sendline("Furong is thirsty")   # waits, if need be, for the models and the simulator
        child.expect("robot: simulated Panda", timeout=LOAD_S + 60)
        startup = child.before
        child.expect(r"Do you mean the bottle, for Furong\?")
        child.expect("you> ")
        child.sendline("yes")
        child.expect("I handed the bottle to Furong")
        child.expect(r"done Grasp bottle to Furong: delivered (onto|\d+ cm from) Furong's palm")
        child.expect("you> ")
        transcript = child.before
        child.sendintr()                     # Ctrl-C at the prompt ends the chat cleanly
        child.expect("Goodbye. Session MRR 1.000 over 1 request")
        child.expect(pexpect.EOF)
    finally:
        child.close()
    assert child.exitstatus == 0
    if "physics-only" not in startup:   # rendering: a snapshot of the delivered bottle
        assert "snapshot: " in transcript
        assert list((tmp_path / "sessions").glob("*-snapshots/after_bottle_to_Furong.png"))
    hand_over = [r for r in _records(tmp_path / "sessions") if r.get("action") == "hand_over"]
    assert hand_over[0]["to"] == "Furong" and hand_over[0]["outcome"]["success"] is True


def test_sim_robot_build_failure_is_one_clear_error():
    pytest.importorskip("sapien")
    from agent.robots.simulated import SimRobot, SimUnavailable
    with pytest.raises(SimUnavailable, match=r"^simulation unavailable: unknown item\(s\): unicorn$"):
        SimRobot(["unicorn"], ["host"], render=False)
