"""Ranking and feedback re-ranking (li2021 Eq. 3-4, argmax)."""
from dataclasses import replace

import numpy as np

from grounding.catalog import load_catalog
from grounding.object_index import object_index
from grounding.ranking import FEATURES, Query, baseline_scores, evidence, rank, ruled_out

SCENE = ("apple", "orange", "banana", "bottle", "book")


def q(sentence, *words, phrase=""):
    return Query(sentence, tuple(words), phrase or " ".join(words))


def test_full_ranking_with_scores(ranker_model):
    ranking = rank([q("I am thirsty", "thirsty")], SCENE, ranker_model.weights)
    assert sorted(ranking.items) == sorted(SCENE)
    assert ranking.best == "bottle"
    assert list(ranking.scores) == sorted(ranking.scores, reverse=True)
    assert abs(sum(ranking.probabilities) - 1.0) < 1e-6


def test_scores_add_up_over_feedback(ranker_model):
    """Eq. 4: each object's score is the sum over every utterance of the request (reported as
    the mean, which orders the same)."""
    first, second = q("I want to eat fruit", "eat", "fruit"), q("No, something sour", "sour")
    both = rank([first, second], SCENE, ranker_model.weights)
    one, two = (rank([x], SCENE, ranker_model.weights) for x in (first, second))
    for name, score in zip(both.items, both.scores):
        expected = one.scores[one.items.index(name)] + two.scores[two.items.index(name)]
        assert abs(2 * score - expected) < 1e-4
    assert both.best == "orange"


def test_rejected_objects_drop_out(ranker_model):
    ranking = rank([q("I am thirsty", "thirsty")], SCENE, ranker_model.weights, frozenset({"bottle"}))
    assert "bottle" not in ranking.items and len(ranking.items) == 4


def test_negated_words_rule_objects_out():
    assert ruled_out(("fork",), ("fork", "spoon", "cup")) == frozenset({"fork"})
    assert ruled_out(("phone",), ("cell phone", "book")) == frozenset({"cell phone"})


def test_the_baseline_is_the_sentence_against_the_name():
    features = evidence(q("Can I have a banana?"), SCENE)
    assert features.shape == (len(SCENE), len(FEATURES))
    baseline = baseline_scores("Can I have a banana?", SCENE)
    assert np.allclose(baseline, features[:, FEATURES.index("sentence_name")], atol=1e-5)
    assert SCENE[int(np.argmax(baseline))] == "banana"


def test_ranker_beats_the_baseline_on_a_vague_request(ranker_model):
    query = q("I'm going to feed my monkey", "feed", "monkey", phrase="feed my monkey")
    assert rank([query], SCENE, ranker_model.weights).best == "banana"


def test_the_index_follows_the_catalog_asked_for():
    full = load_catalog()
    small = replace(full, items=full.items[:3])
    assert object_index(small).names == small.names
    assert object_index(full).names == full.names  # the latest one remembered is not handed back
    assert object_index(small).names == small.names
