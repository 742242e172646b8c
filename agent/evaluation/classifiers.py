"""Confusion matrices of the NLU's two classifiers (utterance kind, request type), predicted
by cross-validation over the training corpus.

The corpus is grown from templates, so a plain split would test a frame on sentences that
differ from their training twins only in the item word. Folds are grouped by frame instead
(the sentence with the words the rules tag item or target masked), so every sentence is
predicted by a model that never saw its frame.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from sklearn.metrics import confusion_matrix
from sklearn.model_selection import GroupKFold, cross_val_predict

from nlu import model as nlu_model
from nlu import rules
from nlu.corpus import load_training
from nlu.parse import parse_many

FOLDS = 5


@dataclass(frozen=True)
class Confusion:
    name: str
    labels: tuple[str, ...]
    matrix: np.ndarray  # rows: the true label, columns: the predicted one, in `labels` order
    folds: int

    @property
    def n(self) -> int:
        return int(self.matrix.sum())

    @property
    def accuracy(self) -> float:
        return float(np.trace(self.matrix) / self.n)


def _confusion(name: str, estimator, x: list, y: list[str], groups: list[str]) -> Confusion:
    predicted = cross_val_predict(estimator, x, y, groups=groups, cv=GroupKFold(FOLDS))
    labels = tuple(sorted(set(y)))
    return Confusion(name, labels, confusion_matrix(y, predicted, labels=list(labels)), FOLDS)


@lru_cache(maxsize=1)
def classifier_confusions() -> tuple[Confusion, Confusion]:
    """The utterance-kind and request-type classifiers, refitted (same pipelines and
    features as the trained model) on each fold's training frames."""
    model = nlu_model.load()
    sentences = load_training()
    docs = parse_many([s.text for s in sentences])
    tags = [rules.label(d, frozenset(u.lower() for u in s.users)).labels for d, s in zip(docs, sentences)]
    frames = [" ".join(t.lower_ if tag == rules.NONE else tag for t, tag in zip(d, ts))
              for d, ts in zip(docs, tags)]
    kind = _confusion("utterance kind", model.intent, [nlu_model.bag_of_words(d) for d in docs],
                      [s.intent for s in sentences], frames)
    requests = [i for i, s in enumerate(sentences) if s.request_type]
    request_type = _confusion(
        "request type", model.request_type,
        [nlu_model.type_features(docs[i], list(tags[i]), model.object_words) for i in requests],
        [sentences[i].request_type for i in requests], [frames[i] for i in requests])
    return kind, request_type
