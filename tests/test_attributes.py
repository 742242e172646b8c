"""Attribute and relation references: the parse (nlu/references.py), the perceived features and
the learned word model (grounding/attributes.py), the dev set and `handover eval` on it. Real
spaCy parses, the real seeded layouts and the word model `handover train` builds."""
import json
from pathlib import Path

import numpy as np
import pytest

from agent.dialogue.world_view import layout_view
from grounding import attributes
from grounding.catalog import load_catalog
from grounding.perception import DetectedObject
from nlu import understand
from nlu.references import recipient

PROJECT = Path(__file__).resolve().parent.parent
USERS = ("host", "Furong")
FRUIT_TABLE = ("apple", "banana", "orange", "frisbee", "book", "cup")


def reference(text: str, users: tuple[str, ...]):
    """What the utterance describes, as understand() reads it off its one parse."""
    return understand(text, users, users[0]).reference


@pytest.fixture(scope="module")
def words():
    from agent.learning.artefacts import attribute_model
    return attribute_model()


def test_describing_words_from_the_parse():
    said = reference("Give me the yellow fruit", USERS)
    assert said.words == ("yellow",) and said.head == "fruit" and not said.relations
    said = reference("Could you pass me the crimson parcel", USERS)
    assert said.words == ("crimson", "parcel") and said.head is None
    assert reference("I want the one on the left", USERS).words == ("left",)
    assert reference("the biggest one", USERS).lemmas == ("big",)


def test_relations_and_their_landmarks():
    said = reference("Can I have the cup next to the laptop?", USERS)
    assert said.head == "cup" and said.relations[0].words == ("next", "to")
    assert said.relations[0].landmark == ("laptop",) and not said.relations[0].person
    near = reference("Give me the one nearest the baseball glove", USERS).relations[0]
    assert near.landmark == ("baseball", "glove")
    person = reference("the thing closest to Furong", USERS).relations[0]
    assert person.person and person.landmark == ("furong",)
    left = reference("Give me the thing to the left of the hot dog", USERS).relations[0]
    assert left.words == ("to", "left", "of") and left.landmark == ("hot", "dog")


@pytest.mark.parametrize("text", ["Give it to me", "Bring the red one to Furong", "Can I have a cup of tea?",
                                  "I am thirsty", "the red one for me"])
def test_recipients_and_noun_phrases_are_not_relations(text):
    assert not reference(text, USERS).relations


def test_a_landmark_person_is_not_the_recipient():
    said = reference("the one closest to Furong", USERS)
    assert recipient("Furong", said, USERS, "host") is None
    assert recipient("Furong", reference("Bring Furong the one nearest me", USERS), USERS, "host") == "Furong"


def _object(name, x, y, extents, rgb=(0.5, 0.5, 0.5)):
    return DetectedObject(name, (x, y, extents[2] / 2), extents, 0.0, "", rgb, 0)


def test_geometry_is_relative_to_the_scene():
    objects = [_object("a", 0.4, 0.3, (0.2, 0.1, 0.1)), _object("b", 0.5, 0.0, (0.05, 0.05, 0.05)),
               _object("c", 0.6, -0.3, (0.1, 0.05, 0.3))]
    features = dict(zip(attributes.GEOMETRY_FEATURES, attributes.geometry_features(objects).T))
    assert list(features["leftmost"]) == [1, 0, 0] and list(features["rightmost"]) == [0, 0, 1]
    assert list(features["biggest"]) == [1, 0, 0] and list(features["smallest"]) == [0, 1, 0]
    assert list(features["tallest"]) == [0, 0, 1] and list(features["backmost"]) == [0, 0, 1]
    near = dict(zip(attributes.RELATION_FEATURES,
                    attributes.relation_features(objects, attributes.Landmark((0.5, 0.0), 1)).T))
    assert near["is_landmark"][1] == 1 and near["left_nearest"][0] == 1 and near["right_nearest"][2] == 1


def test_attribute_classifiers_recover_the_catalog(words):
    catalog = load_catalog()
    objects = [_object(i.name, 0, 0, tuple(sorted(i.size[:2], reverse=True)) + (i.size[2],), i.rgb)
               for i in catalog.items]
    outputs = words.classifiers.outputs(objects)
    n_colours = len(words.classifiers.colours)
    colours = [words.classifiers.colours[k] for k in outputs[:, :n_colours].argmax(1)]
    shapes = [words.classifiers.shapes[k] for k in outputs[:, n_colours:].argmax(1)]
    assert np.mean([c == i.colour for c, i in zip(colours, catalog.items)]) >= 0.9
    assert np.mean([s == i.shape for s, i in zip(shapes, catalog.items)]) >= 0.85


@pytest.mark.parametrize("text, expected", [
    ("Give me the yellow fruit", "banana"),      # the frisbee is yellow too
    ("Can I have the blue one?", "book"),
    ("I want the one on the left", "apple"),     # the robot's left: +y
    ("the one on the right please", "orange"),
    ("Hand me the parcel", "book"),              # the one box; "parcel" is learned, not listed
    ("the round orange thing", "orange"),
])
def test_references_resolve_on_a_seeded_table(words, ranker_model, text, expected):
    view = layout_view(FRUIT_TABLE, USERS)
    people = {name: at[:2] for name, at in view.shoulders}
    said = reference(text, USERS)
    assert words.heard(said)
    description, language = attributes.described(said, view.objects, people, "host", ranker_model.weights)
    p = words.probabilities(description, view.objects, language)
    assert view.objects[int(np.argmax(p))].name == expected


@pytest.mark.parametrize("text", ["I want something sweet", "Can I have a cup of tea?",
                                  "I'm about to go on a long bike ride.", "Furong has a test on Monday.",
                                  "I'd like to switch channels on the TV", "no, something with alcohol",
                                  "I want to fly something in the wind"])
def test_plain_requests_do_not_describe(words, text):
    assert not words.heard(reference(text, USERS))  # the gate, learned against plain requests


def test_dev_set_is_held_out_and_learnable():
    train = [json.loads(line) for line in (PROJECT / "corpora/attributes/train.jsonl").read_text().splitlines()]
    dev = [json.loads(line) for line in (PROJECT / "corpora/dev/attributes.jsonl").read_text().splitlines()]
    assert not {r["text"].lower() for r in dev} & {r["text"].lower() for r in train}
    assert not {(tuple(r["scene"]), r["seed"]) for r in dev} & {(tuple(r["scene"]), r["seed"]) for r in train}
    kinds = {r["type"] for r in dev}
    assert kinds == {"colour", "size", "shape", "position", "relation", "category+attribute"}


def test_dev_set_resolves_at_least_95_percent(words, ranker_model):
    from agent.evaluation import requests as evaluate
    from agent.evaluation.cases import eval_cases
    from grounding.ground import GroundingModel

    grounding = GroundingModel(ranker_model.weights, words)
    results = [evaluate.score(a, grounding)
               for a in evaluate.analyse(eval_cases(PROJECT / "corpora/dev/attributes.jsonl"), words)]
    summary = {row.type: row for row in evaluate.summarise(results)}
    assert summary["all"].top1 >= 0.95
    assert all(row.top1 >= 0.85 for row in summary.values())
