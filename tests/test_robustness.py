"""Robustness: nlu.understand and one dialogue turn never crash, whatever the text."""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agent.learning.artefacts import trained
from nlu import Kind, Understanding, understand

SCENE = ("bottle", "cup", "apple", "book", "banana", "scissors")
USERS = ("host", "Furong")
SETTINGS = settings(deadline=None, max_examples=40, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

EXPLICIT = {
    "empty": "",
    "blank": "   \t  ",
    "100 kB line": "please give me the red cup and " * 3300,
    "control characters": "give\x07 me\x1b[31m the \x08cup\r\x0b\x0c\x7f",
    "NUL bytes": "give me\x00 the\x00cup\x00",
    "emoji": "🍺🍺 I'm thirsty 😩🥤 give me 🍎",
    "emoji only": "🤖👉🍌",
    "French": "Donne-moi la bouteille d'eau, s'il te plaît.",
    "Chinese": "请把杯子递给我，谢谢。",
    "Arabic (RTL)": "أعطني الكوب من فضلك",
    "Hebrew (RTL) with bidi marks": "\u202eתן לי את הספר\u202c please",
    "surrogate-free odd unicode": "g\u0301ive me the c\u0327up \ufeff\u200b\u2028",
    "only punctuation": "?!?!...,,;;",
    "numbers": "1234567890 " * 10,
}


@pytest.fixture(scope="module")
def manager_factory():
    trained().manager(SCENE, USERS, "host")   # load the models once
    return lambda: trained().manager(SCENE, USERS, "host")


def _check_understanding(u) -> None:
    assert isinstance(u, Understanding)
    assert isinstance(u.kind, Kind)
    assert u.target is None or u.target in USERS


def _check_turn(turn) -> None:
    assert isinstance(turn.reply, str) and turn.reply.strip()
    for item in turn.decision.items:
        assert item in SCENE


@given(st.text(max_size=300))
@SETTINGS
def test_understand_any_text(text):
    _check_understanding(understand(text, USERS, "host"))


@given(st.text(alphabet=st.characters(codec="utf-8"), max_size=120)
       | st.lists(st.sampled_from(["give", "me", "the", "cup", "not", "for", "Furong", "no",
                                   "yes", "something", "to", "drink", "read", "never", "mind",
                                   "other", "one", "🍎", ",", "?", "\x00", "\n"]),
                  max_size=20).map(" ".join))
@SETTINGS
def test_one_turn_any_text(manager_factory, text):
    _check_turn(manager_factory().turn(text))


@given(st.lists(st.text(max_size=60), min_size=2, max_size=4))
@settings(deadline=None, max_examples=15, derandomize=True)
def test_a_few_turns_any_text(manager_factory, texts):
    manager = manager_factory()
    for text in texts:
        _check_turn(manager.turn(text))


@pytest.mark.parametrize("text", EXPLICIT.values(), ids=EXPLICIT.keys())
def test_explicit_cases(manager_factory, text):
    _check_understanding(understand(text, USERS, "host"))
    _check_turn(manager_factory().turn(text))


@pytest.mark.parametrize("text", EXPLICIT.values(), ids=EXPLICIT.keys())
def test_explicit_cases_mid_dialogue(manager_factory, text):
    """The same inputs as the answer to an open proposal."""
    manager = manager_factory()
    manager.turn("I am thirsty")
    _check_turn(manager.turn(text))


def test_real_request_still_works(manager_factory):
    turn = manager_factory().turn("Could I have the banana, please?")
    assert turn.decision.items and turn.decision.items[0] == "banana"
