"""Ranking scene objects against what was said (li2021 Eq. 3-4, with learned signal weights).

Each utterance gives evidence: similarities between its item words, their phrase and the whole
sentence on one side, and every object's names, description and common-knowledge phrases on the
other. A linear model, fitted on labelled requests, weighs the signals. Over a dialogue the
scores of all utterances about one request add up (Eq. 4, argmax); rejected objects drop out.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Mapping

import numpy as np

from grounding.description import Reference
from grounding.embeddings import encode, word_vector
from grounding.object_index import ObjectIndex, object_index

FEATURES = (
    "sentence_name",         # the whole sentence vs "a <name>": the MiniLM baseline alone
    "sentence_description",  # the whole sentence vs the object's description
    "sentence_knowledge",    # the whole sentence vs its best use / need / hypernym
    "phrase_label",          # the item phrase ("feed my monkey") vs the best of name and aliases
    "phrase_description",
    "phrase_knowledge",
    "word_label",            # the best single item word vs the best name or alias
    "word_knowledge",
    "glove_label",           # the same with GloVe word vectors
    "lexical",               # an item word is a word of the name or an alias ("mug")
)


@dataclass(frozen=True)
class Query:
    """What grounding needs of one utterance."""
    sentence: str
    words: tuple[str, ...] = ()
    phrase: str = ""
    reference: Reference = field(default_factory=Reference, compare=False)  # attributes, places


@dataclass(frozen=True)
class Ranking:
    items: tuple[str, ...]          # best first
    # Per utterance, scores are standardised over the whole catalog (0 = the median catalog
    # object, 1 = one standard deviation above it), then averaged over the utterances.
    scores: tuple[float, ...]
    probabilities: tuple[float, ...]

    @property
    def salience(self) -> float:
        """How far the best object stands out from a typical catalog object."""
        return self.scores[0] if self.items else float("-inf")

    @property
    def best(self) -> str | None:
        return self.items[0] if self.items else None

    @property
    def gap(self) -> float:
        """How far the best object is ahead of the runner-up."""
        return self.scores[0] - self.scores[1] if len(self.items) > 1 else float("inf")

    def without(self, excluded: set[str]) -> "Ranking":
        keep = [i for i, name in enumerate(self.items) if name not in excluded]
        return _ranking([self.items[i] for i in keep], np.array([self.scores[i] for i in keep]))

    def shifted(self, prior: Mapping[str, float]) -> "Ranking":
        """Each object's score plus its prior (0 for objects the prior does not name)."""
        return _ranking(list(self.items), np.array([s + prior.get(name, 0.0)
                                                    for name, s in zip(self.items, self.scores)]))


def _best_by_owner(similarities: np.ndarray, starts: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """For each text (row of similarities) and scene object, the best of that object's entries.
    Entries are stored grouped by owner, in catalog order (`starts`: where each owner's begin),
    so one reduceat does it."""
    return np.maximum.reduceat(similarities, starts, axis=1)[:, rows]


def _starts(owner: np.ndarray) -> np.ndarray:
    return np.searchsorted(owner, np.arange(owner.max() + 1))


@dataclass(frozen=True)
class _Layout:
    """What evidence needs of an index besides its vectors, derived once per catalog, not per turn."""
    label_starts: np.ndarray
    knowledge_starts: np.ndarray
    glove: np.ndarray              # the GloVe vectors of every name and alias, one matrix
    glove_starts: np.ndarray


_LAYOUTS: dict[ObjectIndex, _Layout] = {}  # by index identity: one per catalog


def _layout(index: ObjectIndex) -> _Layout:
    if index not in _LAYOUTS:
        vectors = [v for labels in index.glove_labels for v in labels]
        owners = [i for i, labels in enumerate(index.glove_labels) for _ in labels]
        _LAYOUTS[index] = _Layout(_starts(index.label_owner), _starts(index.knowledge_owner),
                                  np.array(vectors, dtype=np.float32), _starts(np.array(owners)))
    return _LAYOUTS[index]


def evidence(query: Query, scene: tuple[str, ...], index: ObjectIndex | None = None) -> np.ndarray:
    """The feature matrix: one row per scene object, one column per FEATURES entry."""
    index = index or object_index()
    layout = _layout(index)
    rows = np.array(index.rows(scene))
    words = [w for w in dict.fromkeys(query.words) if w]
    texts = [query.sentence, query.phrase or query.sentence, *words]
    vectors = encode(texts)
    names = vectors @ index.name_vectors[rows].T
    descriptions = vectors @ index.description_vectors[rows].T
    labels = _best_by_owner(vectors @ index.label_vectors.T, layout.label_starts, rows)
    knowledge = _best_by_owner(vectors @ index.knowledge_vectors.T, layout.knowledge_starts, rows)
    word_rows = slice(2, None) if words else slice(1, 2)
    word_vectors = [v for v in (word_vector([w]) for w in words) if v is not None]
    if word_vectors:
        glove = _best_by_owner(np.array(word_vectors) @ layout.glove.T, layout.glove_starts, rows).max(axis=0)
    else:
        glove = np.zeros(len(rows), dtype=np.float32)
    wanted = set(words)
    lexical = np.array([float(index.is_named(obj, wanted)) for obj in rows], dtype=np.float32)
    return np.column_stack([
        names[0], descriptions[0], knowledge[0],
        labels[1], descriptions[1], knowledge[1],
        labels[word_rows].max(axis=0), knowledge[word_rows].max(axis=0),
        glove, lexical,
    ])


@lru_cache(maxsize=4096)
def catalog_evidence(query: Query) -> np.ndarray:
    """The evidence rows of every catalog object: an utterance's are computed once, however
    many turns of its request rank it again (cleared when the catalog in use changes)."""
    index = object_index()
    return evidence(query, index.names, index)


def _ranking(names: list[str], scores: np.ndarray) -> Ranking:
    if not names:
        return Ranking((), (), ())
    order = np.argsort(-scores, kind="stable")
    sorted_scores = scores[order]
    exp = np.exp(sorted_scores - sorted_scores.max())
    return Ranking(tuple(names[i] for i in order), tuple(float(s) for s in sorted_scores),
                   tuple(float(p) for p in exp / exp.sum()))


def baseline_scores(sentence: str, scene: tuple[str, ...]) -> np.ndarray:
    """The whole-sentence MiniLM baseline: the sentence against "a <name>", nothing else."""
    index = object_index()
    return index.name_vectors[index.rows(scene)] @ encode([sentence])[0]


def standardise(catalog_scores: np.ndarray) -> np.ndarray:
    """Scores in units of the catalog's spread around its median object, so that utterances
    contribute on one scale and "nothing fits" has a scene-independent yardstick."""
    spread = float(catalog_scores.std()) or 1.0
    return (catalog_scores - np.median(catalog_scores)) / spread


def rank(queries: list[Query], scene: tuple[str, ...], weights: np.ndarray,
         excluded: frozenset[str] = frozenset()) -> Ranking:
    """Eq. 4 with argmax: each object's score summed over every utterance of this request
    (standardised per utterance over the whole catalog, and averaged: the order is the sum's)."""
    index = object_index()
    candidates = tuple(name for name in scene if name not in excluded)
    total = np.zeros(len(index.names))
    for query in queries:
        total += standardise(catalog_evidence(query) @ weights)
    return _ranking(list(candidates), total[index.rows(candidates)] / max(len(queries), 1))


def named(words: tuple[str, ...], scene: tuple[str, ...]) -> frozenset[str]:
    """Scene objects one of the words names, by a word of their name or an alias."""
    index = object_index()
    wanted = set(words)
    return frozenset(name for name, row in zip(scene, index.rows(scene)) if index.is_named(row, wanted))


def ruled_out(negated: tuple[str, ...], scene: tuple[str, ...]) -> frozenset[str]:
    """Scene objects a negated word names ("not the fork" rules out the fork)."""
    return named(negated, scene)
