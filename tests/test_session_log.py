"""Session logs survive kill -9: every line on disk is whole, and a torn last line is skipped."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from agent.dialogue.session_log import Header, SessionLog, TurnRecord, list_sessions, read_records, summarise

PROJECT = Path(__file__).resolve().parent.parent
HANDOVER = str(PROJECT / ".venv" / "bin" / "handover")
if not os.path.exists(HANDOVER):
    HANDOVER = str(Path(sys.executable).parent / "handover")
LOAD_S = 300   # models load before the first turn (~10 s; minutes if they must be retrained)


def _turns(directory: Path) -> list[dict]:
    logs = list(directory.glob("*.jsonl"))
    if not logs:
        return []
    return [r for r in read_records(logs[0]) if r.get("event") == "turn"]


def _wait_for_turns(directory: Path, n: int, process: subprocess.Popen, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while len(_turns(directory)) < n:
        assert process.poll() is None, "the chat ended before it was killed"
        assert time.monotonic() < deadline, f"no {n} turns logged within {timeout} s"
        time.sleep(0.1)


def test_kill_9_leaves_a_readable_log(tmp_path):
    sessions = tmp_path / "sessions"
    out = open(tmp_path / "stdout.txt", "wb")
    chat = subprocess.Popen([HANDOVER, "chat", "--no-sim", "--items", "bottle,apple,book",
                             "--sessions", str(sessions)],
                            stdin=subprocess.PIPE, stdout=out, stderr=subprocess.STDOUT,
                            cwd=str(PROJECT), env=dict(os.environ))
    try:
        chat.stdin.write(b"I am thirsty\nyes\n")
        chat.stdin.flush()
        _wait_for_turns(sessions, 2, chat, LOAD_S)
        chat.stdin.write(b"I'm bored\n")   # a third turn, maybe mid-write (proposed: no request closes)
        chat.stdin.flush()
        time.sleep(0.05)
        os.kill(chat.pid, signal.SIGKILL)
        assert chat.wait(timeout=30) == -signal.SIGKILL
    finally:
        if chat.poll() is None:
            chat.kill()
        chat.stdin.close()
        out.close()

    [log] = sessions.glob("*.jsonl")
    lines = log.read_text(encoding="utf-8").splitlines()
    records = [json.loads(line) for line in lines]          # every line on disk is whole
    assert records[0]["event"] == "start"
    assert records[0]["scene"] == ["bottle", "apple", "book"]
    assert records[0]["users"] == ["host", "Furong"] and records[0]["speaker"] == "host"
    turns = [r for r in records if r["event"] == "turn"]
    assert [t["user"] for t in turns[:2]] == ["I am thirsty", "yes"]
    assert turns[0]["action"] == "propose" and turns[0]["items"] == ["bottle"]
    assert turns[1]["action"] == "hand_over" and turns[1]["rr"] == 1.0
    assert not [r for r in records if r["event"] == "end"]   # killed: no goodbye was written

    listing = subprocess.run([HANDOVER, "sessions", "--dir", str(sessions)], capture_output=True,
                             text=True, cwd=str(PROJECT), timeout=60,
                             env=dict(os.environ, COLUMNS="200"))
    assert listing.returncode == 0, listing.stderr
    row = next(line for line in listing.stdout.splitlines() if log.stem in line)
    assert "1.000" in row and "3 items" in row

    summary = summarise(log)
    assert summary.mrr == 1.0 and summary.requests == 1 and summary.turns >= 2


def _turn(number: int, user: str, rr: float | None) -> dict:
    return TurnRecord(number, user, "request", None, (), None, (), None, "propose", (), None, None,
                      None, "", rr, None, 0.0).to_json()


def test_torn_last_line_is_skipped(tmp_path):
    log = SessionLog(tmp_path, Header(("bottle", "apple"), ("host",), "host"))
    log.append(_turn(1, "I am thirsty", None))
    log.append(_turn(2, "yes", 0.5))
    log.close()
    whole = json.dumps(_turn(3, "a book", 1.0))
    with open(log.path, "a", encoding="utf-8") as handle:   # a crash in the middle of a write
        handle.write(whole[: len(whole) // 2])

    records = read_records(log.path)
    assert [r["event"] for r in records] == ["start", "turn", "turn"]
    summary = summarise(log.path)
    assert summary.turns == 2 and summary.requests == 1 and summary.mrr == 0.5
    assert summary.scene == ("bottle", "apple")
    assert [s.id for s in list_sessions(tmp_path)] == [log.id]


def test_torn_line_with_invalid_utf8_is_skipped(tmp_path):
    log = SessionLog(tmp_path, Header(("cup",), ("host",), "host"))
    log.append(_turn(1, "café ☕", 1.0))
    log.close()
    with open(log.path, "ab") as handle:   # cut in the middle of a multi-byte character
        handle.write('{"event": "turn", "user": "☕'.encode()[:-1])
    summary = summarise(log.path)
    assert summary.turns == 1 and summary.mrr == 1.0


def test_odd_files_in_the_sessions_directory_are_skipped(tmp_path):
    good = SessionLog(tmp_path, Header(("cup",), ("host",), "host"))
    good.append(_turn(1, "a cup", 1.0))
    good.close()
    (tmp_path / "list.jsonl").write_text("[1, 2]\n")
    (tmp_path / "bad-rr.jsonl").write_text(json.dumps({"event": "start", "time": 1.0, "scene": []}) + "\n"
                                           + json.dumps({**_turn(1, "x", None), "rr": "x"}) + "\n")
    (tmp_path / "huge-time.jsonl").write_text('{"event": "start", "time": 1e400, "scene": []}\n')
    (tmp_path / "x.jsonl").mkdir()
    found = {s.id: s for s in list_sessions(tmp_path)}
    assert good.id in found and found[good.id].mrr == 1.0
    assert "huge-time" not in found and len(found) == 2   # the bad rr is skipped, its session kept


def test_chat_checks_its_sessions_directory_before_loading(tmp_path):
    regular = tmp_path / "a-file"
    regular.write_text("")
    done = subprocess.run([HANDOVER, "chat", "--no-sim", "--sessions", str(regular)], input="hello\n",
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "not a directory" in done.stderr
    assert "Traceback" not in done.stderr and "robot:" not in done.stdout
