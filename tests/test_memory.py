"""Memory of each person across sessions: real SQLite in a temporary directory, the real manager."""
import json
import re
import signal
import sqlite3
import subprocess
import sys
import textwrap

import pytest

from agent.dialogue.memory import APPLICATION_ID, Event, EventKind, Memory, MemoryWeights
from agent.learning.artefacts import trained
from grounding.ground import ground
from grounding.ranking import Query

SCENE = ("apple", "orange", "banana", "bottle", "cup", "book")
THIRSTY = "I am thirsty"


@pytest.fixture
def memory(tmp_path):
    opened = Memory.open(tmp_path / "memory.sqlite")
    yield opened
    opened.close()


def _second_choice(speaker: str, memory: Memory | None) -> str:
    """The drink the cold ranking puts second for "I am thirsty": what the person will want."""
    return trained().manager(SCENE, (speaker, "Furong"), speaker, memory=memory).turn(THIRSTY).ranking.items[1]


def _session(memory: Memory, speaker: str, goal: str) -> tuple[str, ...]:
    """One session: "I am thirsty", then no until the goal is offered, and it is taken."""
    manager = trained().manager(SCENE, (speaker, "Furong"), speaker, memory=memory)
    turn = manager.turn(THIRSTY)
    first = turn.ranking.items
    for _ in range(4):
        offered = turn.decision.items
        if offered == (goal,):
            turn = manager.turn("yes")
        elif goal in offered:
            turn = manager.turn(f"the {goal}")
        else:
            turn = manager.turn("no")
        if turn.decision.item == goal and turn.decision.action.value == "hand_over":
            break
    return first


def test_a_preference_learned_over_sessions_shifts_that_persons_ranking_only(memory):
    wanted = _second_choice("ada", None)
    cold = _session(memory, "ada", wanted)
    assert cold[0] != wanted
    for _ in range(3):
        later = _session(memory, "ada", wanted)
    assert later[0] == wanted                                           # ada's memory
    kinds = {e.kind for e in memory.events("ada")}
    assert kinds & {EventKind.ACCEPTED, EventKind.CHOSEN}
    stranger = trained().manager(SCENE, ("ben", "Furong"), "ben", memory=memory).turn(THIRSTY).ranking
    without = trained().manager(SCENE, ("ben", "Furong"), "ben").turn(THIRSTY).ranking
    assert stranger == without                                          # not ben's
    assert memory.prior("ben", (Query(THIRSTY),), SCENE) == {}


def test_a_similar_request_is_shifted_and_an_unrelated_one_is_not(memory):
    memory.record("ada", [Event(EventKind.ACCEPTED, "cup", (THIRSTY,), ("thirsty",))])
    assert memory.prior("ada", (Query("I am so thirsty right now"),), SCENE)["cup"] > 0
    assert memory.prior("ada", (Query("I want something to read"),), SCENE) == {}
    assert memory.prior("ada", (Query(THIRSTY),), ("apple", "book")) == {}  # no cup here


def test_rejections_and_choices_are_recorded_from_the_dialogue(memory):
    manager = trained().manager(SCENE, ("ada", "Furong"), "ada", memory=memory)
    first = manager.turn(THIRSTY).decision.items
    manager.turn("neither" if len(first) > 1 else "no")
    events = memory.events("ada")
    assert [(e.kind, e.item) for e in events] == [(EventKind.REJECTED, item) for item in first]
    assert all(e.sentences == (THIRSTY,) for e in events)


def test_events_persist_across_sessions_and_forget_clears_one_person(tmp_path):
    path = tmp_path / "memory.sqlite"
    first = Memory.open(path)
    first.record("ada", [Event(EventKind.CHOSEN, "cup", (THIRSTY,), ("thirsty",), ("bottle",))])
    first.record("Ben", [Event(EventKind.REJECTED, "book", ("something to read",))])
    first.close()
    again = Memory.open(path)
    assert again.events("ADA") == [Event(EventKind.CHOSEN, "cup", (THIRSTY,), ("thirsty",), ("bottle",))]
    assert again.forget("ada") == 1
    assert again.events("ada") == [] and len(again.events("ben")) == 1
    again.close()
    assert Memory.open(path).events("ada") == []


@pytest.mark.parametrize("content, problem", [
    (b"this is not a database at all" * 100, "not a readable SQLite database"),
    ("foreign", "another program's SQLite file"),
    ("newer", "schema version 99"),
])
def test_an_unreadable_file_is_set_aside_with_a_clear_message(tmp_path, content, problem):
    path = tmp_path / "memory.sqlite"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        with sqlite3.connect(path) as other:
            other.execute("CREATE TABLE notes (text TEXT)")
            if content == "newer":
                other.execute(f"PRAGMA application_id = {APPLICATION_ID}")  # ours, from a later version
                other.execute("PRAGMA user_version = 99")
    before = path.read_bytes()
    memory = Memory.open(path)
    assert memory.set_aside is not None and memory.set_aside.read_bytes() == before
    assert problem in memory.notice and str(memory.set_aside) in memory.notice
    memory.record("ada", [Event(EventKind.ACCEPTED, "cup", (THIRSTY,))])
    assert len(memory.events("ada")) == 1
    memory.close()


WRITER = textwrap.dedent("""
    import sys
    from agent.dialogue.memory import Event, EventKind, Memory
    memory = Memory.open(sys.argv[1])
    for turn in range(100000):
        memory.record("ada", [Event(EventKind.REJECTED, "bottle", (f"turn {turn}",)),
                              Event(EventKind.ACCEPTED, "cup", (f"turn {turn}",))])
        print(turn, flush=True)
""")


def test_a_killed_writer_loses_at_most_the_turn_in_flight(tmp_path):
    path = tmp_path / "memory.sqlite"
    writer = subprocess.Popen([sys.executable, "-c", WRITER, str(path)], stdout=subprocess.PIPE, text=True)
    acknowledged = -1
    while acknowledged < 30:
        acknowledged = int(writer.stdout.readline())
    writer.send_signal(signal.SIGKILL)
    writer.wait()
    memory = Memory.open(path)
    assert memory.set_aside is None
    events = memory.events("ada")
    turns = [int(e.sentences[0].split()[1]) for e in events]
    assert len(events) % 2 == 0                                  # no turn half written
    assert turns[::2] == turns[1::2] == list(range(len(events) // 2))
    assert len(events) // 2 >= acknowledged + 1                  # every acknowledged turn kept
    memory.close()


def test_the_prior_shifts_grounding_and_none_leaves_it_alone():
    model = trained().grounding
    queries = (Query(THIRSTY, ("thirsty",)),)
    plain = ground(queries, SCENE, model, "host")
    assert ground(queries, SCENE, model, "host", person_prior=None) == plain
    last = plain.items[-1]
    shifted = ground(queries, SCENE, model, "host", person_prior={last: 100.0})
    assert shifted.best == last and shifted.scores[0] == pytest.approx(plain.scores[-1] + 100.0)


def test_weights_scale_the_prior(tmp_path):
    strong = Memory.open(tmp_path / "memory.sqlite", MemoryWeights(weight=2.0, floor=0.6))
    strong.record("ada", [Event(EventKind.ACCEPTED, "cup", (THIRSTY,))])
    weak = Memory.open(tmp_path / "memory.sqlite", MemoryWeights(weight=0.5, floor=0.6))
    query = (Query(THIRSTY),)
    assert strong.prior("ada", query, SCENE)["cup"] == pytest.approx(4 * weak.prior("ada", query, SCENE)["cup"])
    strong.close()
    weak.close()


def test_chat_forget_and_no_memory(tmp_path):
    from agent.cli.main import main

    def chat(lines: str, folder: str, *options: str) -> str:
        done = subprocess.run([sys.executable, "-m", "agent.cli.main", "chat", "--no-sim", "--items", ",".join(SCENE),
                               "--users", "ada,Furong", "--sessions", str(tmp_path / folder / "sessions"), *options],
                              input=lines, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr
        return done.stdout

    said = chat(f"{THIRSTY}\nneither\n/forget\n/forget Furong\n/help\n", "on")
    assert re.search(r"forgot what ada meant before \([12] events?\)", said)   # the turned-down offers
    assert "forgot what Furong meant before (0 events)" in said
    assert "/forget [NAME]" in said
    assert Memory.open(tmp_path / "on" / "memory.sqlite").events("ada") == []  # beside the session logs
    said = chat(f"{THIRSTY}\nno\n/forget\n", "off", "--no-memory")
    assert "memory is off" in said
    assert not (tmp_path / "off" / "memory.sqlite").exists()
    assert main(["memory-bench", "--people", "0"]) == 2


def test_memory_bench_new_people_unaffected_and_the_report_section(tmp_path):
    from agent.evaluation import memory_sessions as bench
    from agent.evaluation.report import Report, memory_section
    from grounding.store import CORPORA_DIR

    lines = (CORPORA_DIR / "dev" / "dev.jsonl").read_text().splitlines()
    several = [line for line in lines if len(json.loads(line)["expected"]) > 1][:16]
    corpus = tmp_path / "dev16.jsonl"
    corpus.write_text("\n".join(several + lines[:4]) + "\n")
    at = bench.setting(trained(), seed=0, people_count=1, requests=2, corpus=corpus)
    result = bench.run_memory_bench(trained(), MemoryWeights(), at)
    assert len(result.curve.with_memory) == len(result.curve.without) == bench.SESSIONS
    assert result.curve.with_memory[0] == result.curve.without[0]     # session 1 starts cold
    assert result.new_people_mrr == result.new_people_without           # strangers are unaffected
    assert 0 < result.dev_mrr <= 1 and result.dev_without == pytest.approx(
        bench.dev_with_memory(at.analyses, trained(), Memory.open(tmp_path / "empty.sqlite"), ["nobody"]))
    section = memory_section(result, tmp_path)
    assert (tmp_path / section.image).stat().st_size > 1000
    assert "MRR by session" in Report("r", [section]).markdown()


def test_memory_bench_needs_requests_with_a_choice(tmp_path):
    from agent.cli.main import main
    from grounding.store import CORPORA_DIR

    lines = (CORPORA_DIR / "dev" / "dev.jsonl").read_text().splitlines()
    corpus = tmp_path / "single.jsonl"
    corpus.write_text("\n".join(line for line in lines[:40] if len(json.loads(line)["expected"]) == 1) + "\n")
    assert main(["memory-bench", "--corpus", str(corpus), "--quiet"]) == 2
