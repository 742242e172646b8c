"""understand() on every kind and request type, target resolution, and the CRF's life cycle."""
import os
import shutil
import subprocess

import pytest

from grounding.store import cache_dir
from nlu import Kind, RequestType, understand
from nlu import model as nlu_model
from nlu.corpus import TRAIN_FILES
from tests.conftest import HANDOVER, PROJECT

USERS = ("host", "Furong")


@pytest.mark.parametrize("text, request_type, word", [
    ("Could you fetch me the mug, please?", RequestType.CLEAR, "mug"),
    ("I'd love a slice of pizza.", RequestType.CLEAR, "pizza"),
    ("I need to trim this ribbon.", RequestType.VAGUE, "trim"),
    ("My rabbit wants feeding.", RequestType.VAGUE, "rabbit"),
    ("I'm really parched.", RequestType.FEELING, "parched"),
    ("It is snowing hard.", RequestType.FEELING, "snowing"),
])
def test_request_types_and_item_words(text, request_type, word):
    u = understand(text, USERS, "host")
    assert u.kind is Kind.REQUEST
    assert u.request_type is request_type
    assert word in u.item.words
    assert len(u.item.words) <= 3


def test_item_context_has_phrase_head_and_verb():
    u = understand("I'm going to feed my monkey.", USERS, "host")
    assert {"feed", "monkey"} <= set(u.item.words)
    assert u.item.head == "monkey" and u.item.verb == "feed"
    assert "feed" in u.item.phrase and "monkey" in u.item.phrase


@pytest.mark.parametrize("text, kind", [
    ("yes please", Kind.YES),
    ("yep, that's the one", Kind.YES),
    ("no", Kind.NO),
    ("nope, not that", Kind.NO),
    ("the bottle please", Kind.REQUEST),
    ("No, I want something sour", Kind.NO_INFO),
    ("not for me, for Furong", Kind.NO_INFO),
    ("the other one", Kind.OTHER_ONE),
    ("never mind", Kind.NEVER_MIND),
    ("open the gripper", Kind.COMMAND),
    ("go home", Kind.COMMAND),
    ("", Kind.UNKNOWN),
    ("!!! ???", Kind.UNKNOWN),
    ("Je voudrais une pomme", Kind.UNKNOWN),
    ("blah blah qwerty", Kind.UNKNOWN),
])
def test_kinds(text, kind):
    assert understand(text, USERS, "host").kind is kind


def test_information_in_a_no():
    u = understand("No, I want something sour", USERS, "host")
    assert "sour" in u.item.words


@pytest.mark.parametrize("text, target", [
    ("Can I have the apple?", "host"),
    ("Give Furong the apple.", "Furong"),
    ("Furong is thirsty.", "Furong"),
    ("Please pass her the scissors.", "Furong"),
    ("I want Furong to have the book.", "Furong"),
    ("Bring the cup to me.", "host"),
])
def test_targets_resolve_to_users(text, target):
    assert understand(text, USERS, "host").target == target


def test_pronoun_is_ambiguous_with_several_other_users():
    u = understand("Please pass her the scissors.", ("host", "Furong", "Ana"), "host")
    assert u.target is None  # the dialogue falls back to the speaker


@pytest.mark.parametrize("text, users, target", [
    ("Give Ana the apple.", ("host", "Ana"), "Ana"),
    ("Bring the book to Tomasz.", ("host", "Tomasz"), "Tomasz"),
    ("Give the host a book to read.", ("host", "Furong"), "host"),
])
def test_any_user_name_is_a_target(text, users, target):
    """Names the corpus never saw: the tagger learned what a user's name is, not one name."""
    assert understand(text, users, users[-1]).target == target


def test_speaker_other_than_host():
    assert understand("Give me the apple.", USERS, "Furong").target == "Furong"


def test_negated_words():
    u = understand("Not the fork, the spoon please", USERS, "host")
    assert "fork" in u.negated and "spoon" in u.item.words and "fork" not in u.item.words


def test_crf_round_trip(tmp_path):
    """Train on a slice of the corpus, save, load: the same tags come back."""
    train_dir = tmp_path / "train"
    train_dir.mkdir()
    for name in TRAIN_FILES:
        lines = (PROJECT / "corpora" / "train" / name).read_text().splitlines()
        (train_dir / name).write_text("\n".join(lines[::12]) + "\n")
    model = nlu_model.train(train_dir=train_dir)
    assert (model.c1, model.c2) in nlu_model.C_GRID and 0.5 < model.cv_f1 <= 1.0
    path = nlu_model.save(model, tmp_path / "model.pkl")
    loaded = nlu_model._read(path)
    features = [{"bias": 1.0, "lower": "apple", "pos": "NOUN", "dep": "dobj"}]
    assert loaded.crf.predict_single(features) == model.crf.predict_single(features)


def test_corrupt_model_is_rebuilt_with_a_notice(tmp_path):
    """A truncated model file: the next run says so in one line and rebuilds it."""
    cache = tmp_path / "cache"
    shutil.copytree(cache_dir(), cache, ignore=shutil.ignore_patterns("panda*", "speech", "whisper*"))
    model_file = cache / "nlu-model.pkl"
    model_file.write_bytes(model_file.read_bytes()[:1000])
    result = subprocess.run([HANDOVER, "train", "--if-needed"], capture_output=True, text=True,
                            env={**os.environ, "HANDOVER_CACHE": str(cache)}, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "notice: the NLU model is unreadable" in result.stderr
    assert "Traceback" not in result.stderr
    assert nlu_model._read(model_file) is not None


def test_class_scores_are_the_classifiers_own():
    """understand() scores the two classifiers itself (sklearn's per-call checks cost ms a turn)."""
    import numpy as np

    from nlu import model as nlu_model
    from nlu.parse import parse_many
    from nlu.understand import _class_scores

    model = nlu_model.load()
    docs = parse_many(["I am thirsty", "no, something sour", "grab the cup", "yes please", "xyzzy"])
    for doc in docs:
        bag = nlu_model.bag_of_words(doc)
        assert np.allclose(_class_scores(model.intent, bag), model.intent.decision_function([bag])[0])
        row = nlu_model.type_features(doc, ["none"] * len(doc), model.object_words)
        assert np.allclose(_class_scores(model.request_type, row), model.request_type.decision_function([row])[0])


def test_tags_are_the_crfs_own():
    """understand() hands a sentence's features to crfsuite once for its tags and item marginals:
    the same as sklearn-crfsuite's predict_single and predict_marginals_single."""
    from nlu import model as nlu_model
    from nlu.features import sentence_features
    from nlu.parse import parse_many
    from nlu.rules import ITEM
    from nlu.understand import _tags

    model = nlu_model.load()
    for doc in parse_many(["I am thirsty", "no, something sour for Furong", "grab the cup", "xyzzy"]):
        rows = sentence_features(doc, frozenset({"host", "furong"}), model.object_words)
        tags, item = _tags(model.crf, rows)
        assert tags == model.crf.predict_single(rows)
        assert item == [m[ITEM] for m in model.crf.predict_marginals_single(rows)]
