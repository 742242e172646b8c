"""The NLU classifiers' cross-validated confusion matrices (the report's heatmaps)."""
from __future__ import annotations

from agent.evaluation.classifiers import classifier_confusions
from nlu.corpus import load_training


def test_confusions_cover_the_corpus_and_are_mostly_right():
    kind, request_type = classifier_confusions()
    sentences = load_training()
    assert kind.n == len(sentences) and request_type.n == sum(bool(s.request_type) for s in sentences)
    assert request_type.labels == ("clear", "feeling", "vague")
    assert {"request", "yes", "no", "command:grasp"} <= set(kind.labels)
    for confusion in (kind, request_type):
        assert confusion.matrix.shape == (len(confusion.labels),) * 2
        assert 0.9 < confusion.accuracy < 1.0   # held-out frames: good, and honestly not perfect
