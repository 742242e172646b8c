"""Asking only when it matters: conformal candidate sets, open questions chosen by information
gain, and the simulated user's answers to them (real models)."""
import math

import pytest

from agent.dialogue.decision import Action, Facet
from agent.dialogue.policy import MAX_CHOICE, Policy, conformal_width, nonconformity
from agent.dialogue.questions import information_gain, open_question
from agent.evaluation.simulated_user import Episode, open_answer, run_episode
from agent.learning.artefacts import trained
from grounding.catalog import load_catalog
from grounding.ranking import Ranking

FRUIT = ("apple", "orange", "banana", "bottle", "book")
WIDE_TABLE = ("frisbee", "kite", "sports ball", "tennis racket", "skateboard", "baseball bat", "book", "cup")


def _ranking(items, scores) -> Ranking:
    return Ranking(tuple(items), tuple(scores), tuple(1 / len(items) for _ in items))


def test_conformal_width_is_the_finite_sample_quantile():
    scores = tuple(float(i) for i in range(9))  # n = 9
    assert conformal_width(scores, 0.5) == 4.0    # ceil(10 * 0.5) = 5th smallest
    assert conformal_width(scores, 0.85) == 8.0   # ceil(8.5) = 9th
    assert conformal_width(scores, 0.95) == math.inf  # ceil(9.5) = 10 > n: no finite set covers


def test_set_size_decides_the_move():
    ranking = _ranking(["a", "b", "c", "d", "e"], [3.0, 2.8, 2.6, 2.4, 0.0])
    assert Policy(choice_gap=0.1).move(ranking).action is Action.PROPOSE
    choice = Policy(choice_gap=0.5).move(ranking)
    assert choice.action is Action.ASK_CHOICE and choice.items == ("a", "b", "c")
    wide = Policy(choice_gap=1.0).move(ranking)
    assert wide.action is Action.ASK_OPEN and wide.items == ("a", "b", "c", "d")
    assert Policy(choice_gap=1.0).move(ranking, may_ask=False).items == ("a", "b", "c")[:MAX_CHOICE]
    assert Policy(choice_gap=1.0).move(ranking, may_ask=False, may_choose=False).action is Action.PROPOSE
    assert Policy(choice_gap=0.1, nothing_fits_below=5.0).move(ranking).action is Action.NOTHING_FITS


def test_nonconformity_is_how_far_the_closest_wanted_object_trails():
    ranking = _ranking(["a", "b", "c"], [2.0, 1.5, 0.5])
    assert nonconformity(ranking, ("a",)) == 0.0
    assert nonconformity(ranking, ("c", "b")) == 0.5
    assert nonconformity(ranking, ("z",)) == math.inf


def test_calibrated_levels_widen_the_set():
    policy = trained().policy
    assert policy.nonconformity and policy.confidence is not None
    widths = [policy.at_confidence(level).choice_gap for level in (0.8, 0.9, 0.95, 0.99)]
    assert widths == sorted(widths)
    # at each level, at least that share of the dev requests' own scores is inside the set
    for level in (0.9, 0.95):
        at = policy.at_confidence(level)
        assert sum(at.within(n) for n in policy.nonconformity) / len(policy.nonconformity) >= level


def test_information_gain_over_uses_of_distinct_objects():
    catalog = load_catalog()
    toys = {"frisbee": 0.5, "kite": 0.5}
    # no use of one is a use of the other: the answer tells them apart entirely
    assert information_gain(toys, catalog, Facet.USE) == pytest.approx(1.0)
    assert information_gain(toys, catalog, Facet.KIND) < 1.0  # both are toys
    question = open_question(tuple(toys), tuple(toys.values()), catalog)
    assert question.facet is Facet.USE and question.gain == pytest.approx(1.0)
    # "eat a fruit" is a use of all three: answering it tells nothing, so the gain is less
    fruit = {"apple": 1 / 3, "orange": 1 / 3, "banana": 1 / 3}
    assert 0 < information_gain(fruit, catalog, Facet.USE) < math.log2(3)


def test_a_wide_set_asks_openly_and_the_answer_narrows_it():
    learned = trained().with_choice_gap(50.0)  # every object in the set: ask what it is for
    manager = learned.manager(WIDE_TABLE, ("host", "Furong"), "host")
    asked = manager.turn("I want to play outside")
    assert asked.decision.action is Action.ASK_OPEN
    assert asked.decision.question.facet is Facet.USE
    assert "use it for" in asked.reply
    answer = open_answer(asked.decision.question, load_catalog().item("kite"))
    assert answer.startswith("I want to ") and answer[len("I want to "):] in load_catalog().item("kite").uses
    then = manager.turn(answer)
    assert then.decision.action is not Action.ASK_OPEN  # asked once per request
    assert then.decision.item == "kite"


def test_the_simulated_user_answers_an_open_question_from_its_goal():
    episode = Episode("open", WIDE_TABLE, ("host", "Furong"), "host", "I want to play outside", "kite", "host", ())
    result = run_episode(episode, trained().with_choice_gap(50.0))
    assert [t["action"] for t in result.turns][0] == "ask_open"
    assert result.success and result.questions >= 1
    assert result.said == len(result.turns)
