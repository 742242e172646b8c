"""Fuzzing (hypothesis, derandomised, no example database, so every CI run tries the same
cases): multi-turn chats over any text never raise; every input file reader either returns or
raises InputError; the command line parser either parses or exits. 2,900 cases, well under a minute."""
from __future__ import annotations

import contextlib
import io
import json
import math
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agent.cli.main import build_parser
from agent.dialogue.session_log import list_sessions, summarise
from agent.evaluation.cases import InputError, eval_cases
from agent.evaluation.simulated_user import read_episodes
from agent.evaluation.suites import load_file
from agent.learning.artefacts import trained
from grounding.catalog import load_catalog

CATALOG = load_catalog()
NAMES = CATALOG.names


def fuzz(examples: int):
    return settings(max_examples=examples, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.function_scoped_fixture])


# ---- text ------------------------------------------------------------------------------------
WORDS = ["give", "me", "the", "cup", "not", "for", "Furong", "host", "no", "yes", "something",
         "to", "drink", "read", "never", "mind", "other", "one", "red", "left", "this", "grasp",
         "put", "it", "down", "go", "home", "record", "execute", "program", "stop", "apple", "🍎",
         ",", "?", "\x00", "\n", "\u202e"]
TEXT = st.one_of(
    st.text(max_size=200),                                                      # any unicode but surrogates
    st.text(st.characters(max_codepoint=0x9f), max_size=80),                    # ASCII and C0/C1 controls
    st.lists(st.sampled_from(WORDS), max_size=15).map(" ".join),                # near-sentences
    st.binary(max_size=300).map(lambda b: b.decode("utf-8", errors="replace")),  # binary-ish
    st.tuples(st.text(min_size=1, max_size=40), st.integers(1, 400))            # long: up to 5k chars
    .map(lambda t: (t[0] * t[1])[:5000]),
)
PEOPLE = st.sampled_from([(("host", "Furong"), "host"), (("host", "Furong"), "Furong"),
                          (("Mei",), "Mei"), (("ana", "Bo", "Cy"), "Bo")])


@pytest.fixture(scope="module")
def learned():
    return trained()


@given(scene=st.lists(st.sampled_from(NAMES), min_size=1, max_size=8, unique=True), people=PEOPLE,
       texts=st.lists(TEXT, min_size=1, max_size=5))
@fuzz(1000)
def test_a_chat_over_any_text_never_raises(learned, scene, people, texts):
    users, speaker = people
    manager = learned.manager(tuple(scene), users, speaker)
    for text in texts:
        turn = manager.turn(text)
        assert isinstance(turn.reply, str) and turn.reply.strip()
        assert set(turn.decision.items) <= set(scene)


# ---- input files -----------------------------------------------------------------------------
HUGE = 10 ** 400  # a JSON integer that no float holds
NUMBER = st.integers() | st.floats() | st.sampled_from([HUGE, -HUGE])
SCALAR = st.one_of(st.none(), st.booleans(), NUMBER, st.text(max_size=20), st.sampled_from(NAMES))
JSON = st.recursive(SCALAR, lambda inner: st.lists(inner, max_size=4)
                    | st.dictionaries(st.text(max_size=8), inner, max_size=4), max_leaves=12)
SCENE = st.lists(st.sampled_from(NAMES), min_size=1, max_size=5, unique=True)
USER = st.sampled_from(["host", "Furong", "Mei", ""])
USERS = st.lists(USER, max_size=3, unique=True) | st.lists(USER, max_size=3)


def mostly(usual: st.SearchStrategy, odd: st.SearchStrategy) -> st.SearchStrategy:
    """`usual` five times in six (st.one_of would merge a strategy given twice)."""
    return st.integers(0, 5).flatmap(lambda i: usual if i < 5 else odd)  # shrinks towards usual


def plausible(fields: dict, required: tuple[str, ...] = ()) -> st.SearchStrategy:
    """Records of a format: its required fields (mostly) and some optional ones, each plausible
    or junk, now and then with a junk key."""
    values = {k: mostly(v, JSON) for k, v in fields.items()}
    whole = st.fixed_dictionaries({k: values[k] for k in required},
                                  optional={k: v for k, v in values.items() if k not in required})
    records = mostly(whole, st.fixed_dictionaries({}, optional=values))
    return st.tuples(records, st.dictionaries(st.text(max_size=8), JSON, max_size=1)).map(
        lambda pair: {**pair[1], **pair[0]})


def in_scene(fields, required: tuple[str, ...]):
    """A scene first, then records whose other fields name items of it (else few get far)."""
    return SCENE.flatmap(lambda scene: plausible({"scene": st.just(scene), **fields(st.sampled_from(scene))},
                                                 ("scene", *required)))


def gesture(item) -> st.SearchStrategy:
    return st.one_of(plausible({"point_at": item, "noise_deg": NUMBER}, ("point_at",)),
                     plausible({"point_to": st.lists(NUMBER, min_size=2, max_size=2), "noise_deg": NUMBER},
                               ("point_to",)), JSON)


def deep(n: int) -> str:
    return "[" * n + "]" * n


# built lazily: a strategy holding 100 kB strings costs hypothesis a 100 kB repr
NESTED = st.sampled_from([0, 50, 100_000]).map(deep) | st.just(100_000).map(lambda n: '{"a": ' * n)


def jsonl(record: st.SearchStrategy) -> st.SearchStrategy:
    """A file's text: JSON lines of the records, with blank, torn, deeply nested or junk lines."""
    dumped = record.map(json.dumps)
    line = mostly(dumped, st.one_of(dumped.map(lambda s: s[:len(s) // 2]), JSON.map(json.dumps),
                                    NESTED, st.text(max_size=40)))
    return st.lists(line, max_size=5).map("\n".join)


def contents(text: st.SearchStrategy) -> st.SearchStrategy:
    """The bytes of a file: mostly the format's text, else any bytes at all."""
    return mostly(text.map(str.encode), st.binary(max_size=200))


def reads_or_input_error(read, tmp_path: Path, data: bytes, name: str) -> None:
    path = tmp_path / name
    path.write_bytes(data)
    try:
        read(path)
    except InputError:
        pass


EVAL = in_scene(lambda item: {
    "id": st.text(max_size=5), "text": TEXT, "expected": st.lists(item, min_size=1, max_size=2),
    "type": st.sampled_from(["clear", "vague", "feeling"]), "target": USER, "item_words": st.lists(TEXT, max_size=2),
    "speaker": USER, "users": USERS, "gesture": gesture(item), "seed": NUMBER}, ("id", "text", "expected", "gesture"))
EPISODE = in_scene(lambda item: {
    "id": st.text(max_size=5), "users": USERS, "speaker": USER, "opening": TEXT, "goal": item,
    "target": USER, "hints": st.lists(TEXT, max_size=3)}, ("id", "opening", "goal"))
EXPECT = in_scene(lambda item: {
    "proposes": st.lists(item, max_size=3), "to": USER, "asks": st.booleans(), "offers": st.lists(item, max_size=3),
    "hands_over": item, "action": st.sampled_from(["propose", "ask_choice", "Hand_Over ", "x"]), "says": TEXT,
    "holds": item | st.none()}, ())
DIALOGUE = in_scene(lambda item: {
    "name": st.text(max_size=8), "users": USERS, "speaker": USER, "known_failure": TEXT, "choice_gap": NUMBER,
    "sim": st.booleans(), "turns": st.lists(plausible({"user": TEXT, "expect": EXPECT, "point_at": item,
                                                       "point_to": st.lists(NUMBER, max_size=2),
                                                       "noise_deg": NUMBER}, ("user",)),
                                min_size=1, max_size=3)}, ("name", "turns"))
YAML_TEXT = st.one_of(
    st.lists(DIALOGUE, max_size=3).map(lambda d: yaml.safe_dump(d, allow_unicode=True)),
    st.text(max_size=200),
    NESTED, st.just(5_000).map(lambda n: "- " * n),
    st.sampled_from(["a: &a [*a]", "!!python/object/apply:os.system [ls]", "- yes\n- on"]))
TURN_RECORD = plausible({"event": st.just("turn"), "turn": NUMBER, "user": TEXT, "rr": NUMBER,
                         "kind": st.text(max_size=8), "ranking": JSON, "seconds": NUMBER}, ("event",))
START = plausible({"event": st.just("start"), "session": JSON, "time": NUMBER, "scene": SCENE, "users": USERS},
                  ("event", "time", "scene"))
ITEM = plausible({
    "name": st.text(max_size=8), "category": st.sampled_from(["food", "x"]), "aliases": st.lists(st.text(max_size=5)),
    "description": TEXT, "colour": plausible({"name": st.text(max_size=5), "rgb": st.lists(NUMBER, max_size=4)},
                                             ("name", "rgb")),
    "shape": st.sampled_from(["box", "cylinder", "x"]), "size": st.lists(NUMBER, max_size=4)},
    ("name", "category", "description", "colour", "shape", "size"))
CATALOG_YAML = st.one_of(
    plausible({"items": st.lists(ITEM, max_size=3), "categories": st.lists(st.sampled_from(["food", "x"])),
               "users": USERS, "speaker": USER}, ("items", "categories", "users", "speaker")).map(yaml.safe_dump),
    st.text(max_size=100))


@given(data=contents(jsonl(EVAL)))
@fuzz(400)
def test_eval_corpus_reader(tmp_path, data):
    reads_or_input_error(eval_cases, tmp_path, data, "corpus.jsonl")


@given(data=contents(jsonl(EPISODE)))
@fuzz(300)
def test_episodes_reader(tmp_path, data):
    reads_or_input_error(read_episodes, tmp_path, data, "episodes.jsonl")


@given(data=contents(YAML_TEXT))
@fuzz(200)
def test_dialogue_file_reader(tmp_path, data):
    reads_or_input_error(load_file, tmp_path, data, "dialogues.yaml")


@given(data=contents(st.tuples(START.map(json.dumps), jsonl(TURN_RECORD | START)).map("\n".join)))
@fuzz(300)
def test_session_log_reader(tmp_path, data):
    """A session log is never an error: what is not one is skipped (None, or left out)."""
    path = tmp_path / "20260101-000000-abcdef.jsonl"
    path.write_bytes(data)
    summary = summarise(path)
    assert list_sessions(tmp_path) == ([summary] if summary else [])
    if summary is not None:
        assert math.isfinite(summary.started) and all(0 <= rr <= 1 for rr in summary.rrs)


@given(data=contents(CATALOG_YAML))
@fuzz(100)
def test_catalog_reader(tmp_path, data):
    reads_or_input_error(load_catalog.__wrapped__, tmp_path, data, "objects.yaml")


# ---- the command line ------------------------------------------------------------------------
TOKENS = ["chat", "eval", "dialogues", "simulate", "sessions", "sim", "handover", "bench", "report",
          "train", "parse", "transcribe", "voice-bench", "-v", "-q", "--verbose", "--quiet", "--json",
          "--items", "--users", "--speaker", "--categories", "--no-sim", "--out", "--draws", "--modes",
          "--calibrate", "--to", "--seed", "--render", "--trials", "--all", "--corpus", "--if-needed",
          "--voice", "--set", "--hotwords", "--jobs", "--backend", "--help", "-h", "--version", "--", "-",
          "=", "apple", "0", "-1", "1e9", "nan"]
ARGV = st.lists(st.sampled_from(TOKENS) | st.text(max_size=10)
                | st.tuples(st.sampled_from(TOKENS), st.text(max_size=6)).map("=".join), max_size=8)


@pytest.fixture(scope="module")
def parser():
    return build_parser()


@given(argv=ARGV)
@fuzz(600)
def test_the_parser_parses_or_exits(parser, argv):
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        try:
            parser.parse_args(argv)
        except SystemExit:
            pass
