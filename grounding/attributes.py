"""Attribute and relation references ("the crimson parcel", "the cup next to the laptop"),
learned as Matuszek et al. learn them: attribute classifiers, then words x their outputs.

Attribute classifiers (logistic regressions) name each perceived object's colour from HSV cues
and its shape from its box, trained on the catalog's items under simulated lighting and
measurement noise. Each object then gets their outputs plus its size and place ranked within the
scene; each relation, every object's distance rank and side from the landmark. The language
model is one logistic regression over the products of the words said and those features
(Eq. 8): l_w x v_o for every word w and feature v, so no word is told what it means and "parcel"
or "crimson" are learned from the corpus. Its output for an object is r_o (Eq. 7).

Viewpoint: left and right are the ROBOT's (left = +y of the robot base frame, the side a
person standing behind the robot calls left), front is near the robot (small x), back the far
end. "Near me" is measured to the speaker's shoulder, "near you" to the robot base.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Mapping, Sequence

import cv2
import numpy as np
from scipy import sparse
from sklearn.feature_extraction import DictVectorizer
from sklearn.linear_model import LogisticRegression
from sklearn.pipeline import Pipeline, make_pipeline

from grounding.catalog import Catalog, load_catalog
from grounding.description import Reference
from grounding.object_index import object_index
from grounding.perception import DetectedObject
from grounding.ranking import Query, Ranking, evidence, standardise
from grounding.store import seal, unseal
from grounding.targets import resolve_person

HUE_CENTRES = np.arange(0.0, 360.0, 30.0)
HUE_WIDTH = 18.0           # degrees: neighbouring colour names overlap a little
POSITION_FLOOR = 0.05      # m: spreads below this are not a real left/right difference
ROBOT_WORDS = frozenset({"you", "yourself", "robot"})
MIN_WORD_COUNT = 2         # words seen fewer times in training are not learned
C = 1.0                    # inverse L2 strength: scikit-learn's default

# Besides the attribute classifiers' outputs (one per catalog colour name and shape), every
# object gets these, relative to the rest of the scene:
GEOMETRY_FEATURES = (
    "volume_z", "volume_rank", "biggest", "smallest", "length_z", "length_rank", "longest",
    "height_z", "height_rank", "tallest",
    "left_rank", "left_z", "leftmost", "rightmost", "middle",
    "back_rank", "back_z", "backmost", "frontmost",
    "bias",
)
AUGMENT = 150              # jittered views of each catalog item the attribute classifiers see
# A word naming the object's kind ("fruit") restricts the candidates to the objects the catalog
# files under it (name, alias or hypernym); when it files none, the language ranker's
# standardised score for the word is one more feature.
LANGUAGE_FEATURES = ("ranker",)
OUTSIDE_KIND = -30.0       # log-odds of an object the catalog does not file under the kind said
RELATION_FEATURES = ("near_rank", "nearest", "near_z", "left_of", "right_of", "behind", "in_front",
                     "left_nearest", "right_nearest", "is_landmark", "bias")


@dataclass(frozen=True)
class Landmark:
    """Where a relation's landmark is: a scene object (its index) or a person / the robot."""
    xy: tuple[float, float]
    index: int | None = None


# -- features ------------------------------------------------------------------------------------
def _rank(values: np.ndarray) -> np.ndarray:
    """0 for the smallest value in the scene, 1 for the largest."""
    if len(values) < 2:
        return np.full(len(values), 0.5)
    return np.argsort(np.argsort(values, kind="stable"), kind="stable") / (len(values) - 1)


def _z(values: np.ndarray, floor: float) -> np.ndarray:
    return (values - values.mean()) / max(float(values.std()), floor)


def _extreme(values: np.ndarray, largest: bool) -> np.ndarray:
    flags = np.zeros(len(values))
    if len(values):
        flags[int(np.argmax(values) if largest else np.argmin(values))] = 1.0
    return flags


def _colour(rgb: tuple[float, float, float]) -> list[float]:
    px = np.clip(np.asarray(rgb, dtype=np.float32).reshape(1, 1, 3), 0, 1)
    h, s, v = (float(x) for x in cv2.cvtColor(px, cv2.COLOR_RGB2HSV)[0, 0])
    distance = np.abs((HUE_CENTRES - h + 180.0) % 360.0 - 180.0)
    hues = s * min(v / 0.3, 1.0) * np.exp(-0.5 * (distance / HUE_WIDTH) ** 2)
    return [*hues, s, v, (1 - s) * v, 1 - v]


def _closeness(a: np.ndarray, b: np.ndarray, width: float) -> np.ndarray:
    return np.exp(-(((a - b) / np.maximum(np.maximum(a, b), 1e-6)) / width) ** 2)


def colour_cues(objects: Sequence[DetectedObject]) -> np.ndarray:
    return np.array([_colour(o.rgb) for o in objects]).reshape(len(objects), -1)


def shape_cues(objects: Sequence[DetectedObject]) -> np.ndarray:
    """What a box says about the shape inside it: a round footprint (cylinder, sphere), a round
    cross-section (capsule, sphere), all sides alike (sphere), elongation, flatness."""
    ext = np.array([o.extents for o in objects], dtype=float).reshape(len(objects), 3)
    length, width, height = ext[:, 0], ext[:, 1], ext[:, 2]
    return np.column_stack([
        _closeness(length, width, 0.12), _closeness(ext.max(1), ext.min(1), 0.2),
        _closeness(width, height, 0.12), np.log(length / np.maximum(width, 1e-3)),
        np.log(height / np.maximum(length, 1e-3)), np.log(height / np.maximum(width, 1e-3)),
    ])


def geometry_features(objects: Sequence[DetectedObject]) -> np.ndarray:
    """One row per object, one column per GEOMETRY_FEATURES entry."""
    ext = np.array([o.extents for o in objects], dtype=float).reshape(len(objects), 3)
    length, height = ext[:, 0], ext[:, 2]
    xy = np.array([o.centroid[:2] for o in objects], dtype=float).reshape(len(objects), 2)
    volume = np.log(np.maximum(ext.prod(1), 1e-9))
    y_rank = _rank(xy[:, 1])
    return np.column_stack([
        _z(volume, 0.3), _rank(volume), _extreme(volume, True), _extreme(volume, False),
        _z(length, 0.02), _rank(length), _extreme(length, True),
        _z(height, 0.02), _rank(height), _extreme(height, True),
        y_rank, _z(xy[:, 1], POSITION_FLOOR), _extreme(xy[:, 1], True), _extreme(xy[:, 1], False),
        1 - np.abs(2 * y_rank - 1),
        _rank(xy[:, 0]), _z(xy[:, 0], POSITION_FLOOR), _extreme(xy[:, 0], True), _extreme(xy[:, 0], False),
        np.ones(len(objects)),
    ])


@dataclass(frozen=True)
class AttributeClassifiers:
    """Matuszek's visual attribute classifiers: logistic regressions from colour cues to the
    catalog's colour names and from box cues to its shapes, trained on the catalog's items
    under simulated lighting and measurement noise."""
    colours: tuple[str, ...]
    colour: LogisticRegression
    shapes: tuple[str, ...]
    shape: LogisticRegression

    @property
    def names(self) -> tuple[str, ...]:
        return (*(f"colour_{c}" for c in self.colours), *(f"shape_{s}" for s in self.shapes))

    def outputs(self, objects: Sequence[DetectedObject]) -> np.ndarray:
        return np.column_stack([self.colour.predict_proba(colour_cues(objects)),
                                self.shape.predict_proba(shape_cues(objects))])


def _jittered(item, rng: np.random.Generator) -> DetectedObject:
    rgb = np.clip(np.asarray(item.rgb) * rng.uniform(0.55, 1.1) + rng.normal(0, 0.03, 3), 0, 1)
    size = np.asarray(item.size) * rng.uniform(0.9, 1.1, 3) + rng.normal(0, 0.003, 3)
    if item.shape == "sphere":
        size = np.full(3, size.mean())
    elif item.shape == "cylinder":
        size[:2] = size[:2].mean()
    length, width = sorted(np.maximum(size[:2], 0.005), reverse=True)
    return DetectedObject(item.name, (0.0, 0.0, 0.0), (float(length), float(width), float(max(size[2], 0.005))),
                          0.0, "", tuple(float(v) for v in rgb), 0)


def train_classifiers(catalog: Catalog, seed: int = 0) -> AttributeClassifiers:
    rng = np.random.default_rng(seed)
    views = [(item, _jittered(item, rng)) for item in catalog.items for _ in range(AUGMENT)]
    objects = [view for _, view in views]
    colour = LogisticRegression(C=10.0, max_iter=3000).fit(colour_cues(objects), [i.colour for i, _ in views])
    shape = LogisticRegression(C=10.0, max_iter=3000).fit(shape_cues(objects), [i.shape for i, _ in views])
    return AttributeClassifiers(tuple(colour.classes_), colour, tuple(shape.classes_), shape)


def attribute_features(objects: Sequence[DetectedObject], classifiers: AttributeClassifiers) -> np.ndarray:
    """One row per object: the classifiers' outputs, then GEOMETRY_FEATURES."""
    if not objects:
        return np.zeros((0, len(classifiers.names) + len(GEOMETRY_FEATURES)))
    return np.column_stack([classifiers.outputs(objects), geometry_features(objects)])


def relation_features(objects: Sequence[DetectedObject], landmark: Landmark) -> np.ndarray:
    """One row per object, one column per RELATION_FEATURES entry: where it is from the landmark."""
    xy = np.array([o.centroid[:2] for o in objects], dtype=float)
    offset = xy - np.asarray(landmark.xy)
    distance = np.hypot(offset[:, 0], offset[:, 1])
    is_landmark = np.zeros(len(objects))
    if landmark.index is not None:
        is_landmark[landmark.index] = 1.0
        distance[landmark.index] = np.inf
    finite = np.isfinite(distance)
    d = np.where(finite, distance, distance[finite].max(initial=0.0) + 1.0)
    near = 1 - _rank(d)

    def nearest_among(mask: np.ndarray) -> np.ndarray:
        flags = np.zeros(len(objects))
        if mask.any():
            flags[np.flatnonzero(mask)[np.argmin(d[mask])]] = 1.0
        return flags

    left, right = offset[:, 1] > 0, offset[:, 1] < 0
    return np.column_stack([
        near, _extreme(-d, True), -_z(d, POSITION_FLOOR),
        np.tanh(offset[:, 1] / 0.1), np.tanh(-offset[:, 1] / 0.1),
        np.tanh(offset[:, 0] / 0.1), np.tanh(-offset[:, 0] / 0.1),
        nearest_among(left & finite), nearest_among(right & finite), is_landmark,
        np.ones(len(objects)),
    ])


# -- the word model --------------------------------------------------------------------------------
@dataclass(frozen=True)
class Described:
    """One reference's words as the word model reads them."""
    words: tuple[str, ...]                                  # attribute words and their lemmas
    relations: tuple[tuple[tuple[str, ...], Landmark], ...]  # relation words with their landmark
    head: str | None = None                                 # a category head noun ("fruit")
    among: tuple[int, ...] | None = None                    # the objects of that kind, if known


@dataclass(frozen=True)
class WordModel:
    fingerprint: str
    words: tuple[str, ...]                # learned attribute words
    relation_words: tuple[str, ...]
    heads: tuple[str, ...]                # head nouns with their own language weight
    classifiers: AttributeClassifiers
    attribute_weights: np.ndarray         # (words, classifier outputs + GEOMETRY_FEATURES)
    relation_weights: np.ndarray          # (relation words, RELATION_FEATURES)
    language_weights: np.ndarray          # (1 + heads, LANGUAGE_FEATURES): any head, then each
    bias: float
    gate: Pipeline                        # P(a reference describes by attributes or places)

    def heard(self, said: Reference) -> bool:
        """Whether the utterance describes the object by attributes or places: the gate, learned
        from the attribute references against the plain training requests ("switch channels on
        the TV" is not a relation, "the one on the left" is a place)."""
        learned = any(w in self.words for w in (*said.words, *said.lemmas)) or any(
            w in self.relation_words for relation in said.relations for w in relation.words)
        return learned and self.gate.predict_proba([gate_features(said)])[0, 1] >= 0.5

    def knows(self, described: Described) -> bool:
        """Whether the reference says anything this model learned about attributes or places."""
        known = set(self.words)
        return any(w in known for w in described.words) or any(
            w in self.relation_words for words, _ in described.relations for w in words)

    def logits(self, described: Described, objects: Sequence[DetectedObject],
               language: np.ndarray | None = None) -> np.ndarray:
        """log-odds that each object is the one described; outside the kind said, none."""
        inner, subset, language, index = within(described, objects, language)
        if index is None:
            return self._logits(described, objects, language)
        total = np.full(len(objects), OUTSIDE_KIND)
        total[index] = self._logits(inner, subset, None)
        return total

    def _logits(self, described: Described, objects: Sequence[DetectedObject],
                language: np.ndarray | None) -> np.ndarray:
        total = np.full(len(objects), self.bias)
        rows = [self.words.index(w) for w in dict.fromkeys(described.words) if w in self.words]
        if rows:
            total += attribute_features(objects, self.classifiers) @ self.attribute_weights[rows].sum(axis=0)
        for words, landmark in described.relations:
            rows = [self.relation_words.index(w) for w in dict.fromkeys(words) if w in self.relation_words]
            if rows:
                total += relation_features(objects, landmark) @ self.relation_weights[rows].sum(axis=0)
        if language is not None and described.head is not None:
            weight = self.language_weights[0]
            if described.head in self.heads:
                weight = weight + self.language_weights[1 + self.heads.index(described.head)]
            total += language @ weight
        return total

    def probabilities(self, described: Described, objects: Sequence[DetectedObject],
                      language: np.ndarray | None = None) -> np.ndarray:
        """r_o (Eq. 7), normalised over the scene so that it ranks like the language ranking."""
        logits = self.logits(described, objects, language)
        odds = np.exp(logits - logits.max())
        return odds / odds.sum()


def within(described: Described, objects: Sequence[DetectedObject], language: np.ndarray | None):
    """The comparison class a kind word sets up: "the big fruit" is the biggest of the fruit, so
    sizes, places and ranks are taken among the objects of that kind. Returns the description,
    objects and language scores to use, and the class's indices (None: the whole scene)."""
    if described.among is None:
        return described, tuple(objects), language, None
    index = list(described.among)
    position = {j: k for k, j in enumerate(index)}
    relations = tuple((words, Landmark(landmark.xy, position.get(landmark.index)))
                      for words, landmark in described.relations)
    return replace(described, relations=relations, among=None), tuple(objects[i] for i in index), None, np.array(index)


@dataclass(frozen=True)
class Example:
    described: Described
    objects: tuple[DetectedObject, ...]
    target: int
    language: np.ndarray | None = None


class _Columns:
    """Column layout of the product features: words x attributes, relation words x relation
    features, then the language score (any head, then per head)."""

    def __init__(self, words, relation_words, heads, classifiers: AttributeClassifiers):
        self.classifiers = classifiers
        self.n_attributes = len(classifiers.names) + len(GEOMETRY_FEATURES)
        self.words = {w: i for i, w in enumerate(words)}
        self.relation_words = {w: i for i, w in enumerate(relation_words)}
        self.heads = {h: i for i, h in enumerate(heads)}
        self.relation_start = len(words) * self.n_attributes
        self.language_start = self.relation_start + len(relation_words) * len(RELATION_FEATURES)
        self.size = self.language_start + (1 + len(heads)) * len(LANGUAGE_FEATURES)

    def rows(self, example: Example) -> sparse.csr_matrix:
        n, na, nr = len(example.objects), self.n_attributes, len(RELATION_FEATURES)
        data, cols, rows = [], [], []

        def add(block: np.ndarray, start: int) -> None:
            r, c = np.nonzero(block)
            rows.extend(r)
            cols.extend(c + start)
            data.extend(block[r, c])

        known = [self.words[w] for w in dict.fromkeys(example.described.words) if w in self.words]
        if known:
            features = attribute_features(example.objects, self.classifiers)
            for i in known:
                add(features, i * na)
        for words, landmark in example.described.relations:
            known = [self.relation_words[w] for w in dict.fromkeys(words) if w in self.relation_words]
            if known:
                features = relation_features(example.objects, landmark)
                for i in known:
                    add(features, self.relation_start + i * nr)
        head = example.described.head
        if example.language is not None and head is not None:
            add(example.language, self.language_start)
            if head in self.heads:
                add(example.language, self.language_start + (1 + self.heads[head]) * len(LANGUAGE_FEATURES))
        return sparse.csr_matrix((data, (rows, cols)), shape=(n, self.size))


def _vocabulary(values) -> tuple[str, ...]:
    counts: dict[str, int] = {}
    for value in values:
        counts[value] = counts.get(value, 0) + 1
    return tuple(sorted(w for w, c in counts.items() if c >= MIN_WORD_COUNT))


def _restricted(example: Example) -> list[Example]:
    """An example within its kind's comparison class, and as the whole scene with the kind
    word's language scores (what is left when the catalog files nothing under the word)."""
    if example.described.among is None or example.target not in example.described.among:
        return [replace(example, described=replace(example.described, among=None))]
    inner, subset, _, index = within(example.described, example.objects, example.language)
    whole = replace(example, described=replace(example.described, among=None))
    return [Example(inner, subset, int(np.flatnonzero(index == example.target)[0])), whole]


def train(examples: Sequence[Example], classifiers: AttributeClassifiers, gate: Pipeline,
          fingerprint: str = "", c: float = C) -> WordModel:
    """Fit the word x feature logistic regression: each example's target is a positive, every
    other object of its scene a negative (Matuszek's per-object classifier)."""
    words = _vocabulary(w for e in examples for w in set(e.described.words))
    relation_words = _vocabulary(w for e in examples for ws, _ in e.described.relations for w in set(ws))
    heads = _vocabulary(e.described.head for e in examples if e.described.head and e.language is not None)
    examples = [e for example in examples for e in _restricted(example)]
    columns = _Columns(words, relation_words, heads, classifiers)
    x = sparse.vstack([columns.rows(e) for e in examples]).tocsr()
    y = np.concatenate([np.arange(len(e.objects)) == e.target for e in examples])
    fit = LogisticRegression(C=c, max_iter=5000, solver="lbfgs").fit(x, y)
    coef = fit.coef_[0]
    nr = len(RELATION_FEATURES)
    return WordModel(
        fingerprint=fingerprint, words=words, relation_words=relation_words, heads=heads,
        classifiers=classifiers,
        attribute_weights=coef[:columns.relation_start].reshape(len(words), columns.n_attributes),
        relation_weights=coef[columns.relation_start:columns.language_start].reshape(len(relation_words), nr),
        language_weights=coef[columns.language_start:].reshape(1 + len(heads), len(LANGUAGE_FEATURES)),
        bias=float(fit.intercept_[0]), gate=gate)


# -- from what was said to the model's input ------------------------------------------------------
_PHRASE_SCORES: dict[tuple[str, bytes], np.ndarray] = {}


def phrase_scores(phrase: str, weights: np.ndarray) -> np.ndarray:
    """The language ranker's standardised score of every catalog object for a short phrase
    ("fruit", "the laptop"): the same scores a request for it gets."""
    key = (phrase, weights.tobytes())
    if key not in _PHRASE_SCORES:
        index = object_index()
        words = tuple(phrase.split())
        _PHRASE_SCORES[key] = standardise(evidence(Query(phrase, words, phrase), index.names, index) @ weights)
    return _PHRASE_SCORES[key]


def scene_scores(phrase: str, objects: Sequence[DetectedObject], weights: np.ndarray) -> np.ndarray:
    index = object_index()
    return phrase_scores(phrase, weights)[index.rows([o.name for o in objects])]


def find_landmark(relation, objects: Sequence[DetectedObject], people: Mapping[str, tuple[float, float]],
                  speaker: str, weights: np.ndarray) -> Landmark | None:
    """A person by name or pronoun ("me" the speaker, "you" the robot at the base frame's origin),
    an object by the language ranker over the landmark's words ("the laptop")."""
    words = tuple(relation.landmark)
    if relation.person:
        word = words[-1]
        if word in ROBOT_WORDS:
            return Landmark((0.0, 0.0))
        person = resolve_person(word, tuple(people), speaker)
        return Landmark(tuple(people[person])) if person in people else None
    if not objects:
        return None
    best = int(np.argmax(scene_scores(" ".join(words), objects, weights)))
    return Landmark(tuple(objects[best].centroid[:2]), best)


def described(said: Reference, objects: Sequence[DetectedObject], people: Mapping[str, tuple[float, float]],
              speaker: str, weights: np.ndarray) -> tuple[Described, np.ndarray | None]:
    """The model's reading of a reference, and the head noun's language scores (None without one)."""
    relations = []
    for relation in said.relations:
        landmark = find_landmark(relation, objects, people, speaker, weights)
        if landmark is not None:
            relations.append((tuple(relation.words), landmark))
    words = tuple(dict.fromkeys((*said.words, *said.lemmas)))
    language, among = None, None
    if said.head:
        language = scene_scores(said.head, objects, weights).reshape(-1, 1)
        kind = np.flatnonzero(kind_match(said.head, objects))
        among = tuple(int(i) for i in kind) if len(kind) else None
    return Described(words, tuple(relations), said.head, among), language


def kind_match(head: str, objects: Sequence[DetectedObject]) -> np.ndarray:
    """1 for objects the catalog calls `head` by name, alias or hypernym (or its last word)."""
    catalog = load_catalog()
    last = head.split()[-1]
    out = []
    for o in objects:
        item = catalog.item(o.name)
        phrases = {p.lower() for p in (item.name, *item.aliases, *item.hypernyms)}
        out.append(float(head in phrases or last in {w for p in phrases for w in p.split()}))
    return np.array(out)


def attribute_ranking(model: WordModel, said: Sequence[Reference], language: Ranking,
                      objects: Sequence[DetectedObject], people: Mapping[str, tuple[float, float]],
                      speaker: str, weights: np.ndarray, prior: Ranking | None = None) -> Ranking | None:
    """The candidates of a language ranking re-ranked by what was said about their attributes
    and places (r_o, Eq. 7; the logits of several references add up), times a prior ranking's
    probabilities when the references name no kind ("I want fruit" ... "the yellow one").
    Scores are in the language ranking's units, as grounding.fusion keeps them. None when the
    references say nothing the model learned, or the candidates are not all seen."""
    names = [o.name for o in objects]
    if not language.items or any(name not in names for name in language.items):
        return None
    total, heads = np.zeros(len(objects)), False
    for one in said:
        description, scores = described(one, objects, people, speaker, weights)
        if model.knows(description):
            total += model.logits(description, objects, scores)
            heads = heads or description.head is not None
    if not total.any():
        return None
    rows = [names.index(name) for name in language.items]
    logits = total[rows]
    if prior is not None and not heads:
        by_name = dict(zip(prior.items, prior.probabilities))
        logits = logits + np.log(np.maximum([by_name.get(n, 0.0) for n in language.items], 1e-9))
    q = np.exp(logits - logits.max())
    q /= q.sum()
    scores = np.array(language.scores)
    offset = scores.max() + np.log(np.exp(scores - scores.max()).sum())
    order = np.argsort(-q, kind="stable")
    return Ranking(tuple(language.items[i] for i in order), tuple(float(np.log(q[i]) + offset) for i in order),
                   tuple(float(q[i]) for i in order))


def gate_features(said: Reference) -> dict[str, float]:
    """What the gate reads of a reference: its describing words, relation words, landmark kinds."""
    cues = {f"w:{w}": 1.0 for w in (*said.words, *said.lemmas)}
    if cues:
        cues[f"head:{said.head_kind}"] = 1.0
    for relation in said.relations:
        cues.update({f"r:{w}": 1.0 for w in relation.words})
        cues["landmark:person" if relation.person else "landmark:object"] = 1.0
    return cues


def train_gate(describing: Sequence[Reference], plain: Sequence[Reference]) -> Pipeline:
    rows = [gate_features(s) for s in (*describing, *plain)]
    labels = [1] * len(describing) + [0] * len(plain)
    keep = [i for i, row in enumerate(rows) if row]
    return make_pipeline(DictVectorizer(), LogisticRegression(C=1.0, max_iter=2000, class_weight="balanced")).fit(
        [rows[i] for i in keep], [labels[i] for i in keep])


def fit(cases, plain: Sequence[Reference], weights: np.ndarray, fingerprint: str, progress=None) -> WordModel:
    """The word model from training references: (what was said, perceived objects, people's
    positions, speaker, the object meant) per case, and its gate against references of plain
    requests; progress() is called after each case."""
    examples, said = [], []
    for one, objects, people, speaker, meant in cases:
        description, language = described(one, objects, people, speaker, weights)
        examples.append(Example(description, tuple(objects), [o.name for o in objects].index(meant), language))
        said.append(one)
        if progress is not None:
            progress()
    return train(examples, train_classifiers(load_catalog()), train_gate(said, plain), fingerprint)


def dumps(model: WordModel) -> bytes:
    return seal(model)


def loads(data: bytes) -> WordModel | None:
    model = unseal(data, WordModel)
    if model is None or not all(hasattr(model, f.name) for f in fields(WordModel)):
        return None  # unsigned, corrupt, or built by an older version of this module
    return model
