"""The dialogue-act classifier (issue 14): greeting, thanks, ..., or a request that goes on to
the request pipeline. A DictVectorizer + logistic regression over the parse understand() has
already made, trained on corpora/train/acts.yaml and the request corpus, C chosen by
cross-validation. Built and cached by agent/learning/artefacts.py (act_model)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import yaml
from sklearn.feature_extraction import DictVectorizer
from sklearn.linear_model import LogisticRegression
from sklearn.metrics import f1_score
from sklearn.model_selection import StratifiedKFold, cross_val_predict
from sklearn.pipeline import Pipeline, make_pipeline
from spacy.tokens import Doc, Token

from grounding.store import CORPORA_DIR
from nlu.corpus import TrainingSentence, load_training
from nlu.model import bag_of_words, object_words
from nlu.parse import parse_many
from nlu.understanding import Act

ACTS_CORPUS = CORPORA_DIR / "train" / "acts.yaml"
C_GRID = (1.0, 3.0, 10.0)
# Requests outnumber the other acts 40 to 1; how much of their weight they keep (a request read
# as another act is lost, an act read as a request is answered wrongly) is cross-validated too.
REQUEST_WEIGHTS = (1.0, 0.3, 0.1)
CV_FOLDS = 5
MIN_ACT_CONFIDENCE = 0.6  # below this the act is a guess: the utterance goes on as a request
# ... and below this when the request pipeline found the words of a wanted item in it: two models
# disagree, and a request lost costs more than an answer missed
MIN_ACT_CONFIDENCE_OVER_ITEM = 0.8
PUT_BACK = "back"
WH_TAGS = {"WP", "WRB", "WDT", "WP$"}
OPENER_POS = {"INTJ", "CCONJ", "PUNCT", "SCONJ"}
OBJECT_DEPS = {"dobj", "dative", "obj", "iobj"}


@dataclass(frozen=True)
class ActModel:
    fingerprint: str
    classifier: Pipeline
    object_words: frozenset[str]
    c: float
    request_weight: float
    cv_macro_f1: float


def act_features(doc: Doc, words: frozenset[str]) -> dict[str, float]:
    """The utterance classifiers' words and frame, with lemmas ("got" is "get"), the question
    word, the subject and whether it names a catalog object; and the frame with the openers
    ("hmm, ...", "and ...") left off, the question word's role and verb, the verb's particles
    ("set it back down"), and the person of the subject and possessor ("your gripper")."""
    feats = bag_of_words(doc)
    feats.update({f"l:{t.lemma_.lower()}": 1.0 for t in doc if t.is_alpha})
    core = _core(doc)
    if core:
        feats[f"core_first:{core[0].lower_}"] = 1.0
        feats[f"core_first2:{'_'.join(t.lower_ for t in core[:2])}"] = 1.0
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    wh = next((t for t in doc if t.tag_ in WH_TAGS and t.lower_ != "that"), None)  # not a relative "that"
    if wh is not None:
        feats[f"wh:{wh.lower_}"] = 1.0
        # "which fruit went ...": the question word's phrase is the subject
        phrase = wh.head if wh.dep_ == "det" else wh
        feats[f"wh_role:{phrase.dep_}"] = 1.0
        feats[f"wh_phrase:{wh.lower_}_{phrase.lemma_.lower()}"] = 1.0
        feats[f"wh_at_start:{bool(core) and core[0] == wh}"] = 1.0
        if root is not None:
            feats[f"wh_root:{wh.lower_}_{root.lemma_.lower()}"] = 1.0
    subject = next((t for t in doc if t.dep_ in {"nsubj", "nsubjpass"}), None)
    # who or what the sentence is about generalises beyond the words: "my tummy ..." is no command
    feats[f"subj:{subject.lower_ if subject is not None else None}"] = 1.0
    feats[f"subj_pos:{subject.pos_ if subject is not None else None}"] = 1.0
    feats[f"subj_person:{_person(subject)}"] = 1.0
    feats.update({f"poss_person:{_person(t)}": 1.0 for t in doc if t.dep_ == "poss"})
    feats.update({f"root_tag:{t.tag_}": 1.0 for t in doc if t.dep_ == "ROOT"})
    if root is not None:
        # "I'll pass" declines, "pass the salt" asks
        feats[f"root_object:{root.lemma_.lower()}_{any(c.dep_ in OBJECT_DEPS for c in root.children)}"] = 1.0
    feats.update({f"verb_particle:{verb.lemma_.lower()}_{particle.lemma_.lower()}": 1.0
                  for verb in doc if verb.pos_ == "VERB" for particle in _particles(verb)})
    named = [t for t in doc if t.lemma_.lower() in words or t.lower_ in words]
    if named:
        feats["object_word"] = 1.0
        feats.update({f"object_role:{t.dep_}": 1.0 for t in named})
    return feats


def _core(doc: Doc) -> list[Token]:
    """The tokens after the openers: interjections, conjunctions, punctuation, and a first word
    set off by a comma ("so, ...", "right, ...")."""
    start = 0
    while start < len(doc) and doc[start].tag_ not in WH_TAGS and (doc[start].pos_ in OPENER_POS or (
            start + 1 < len(doc) and doc[start + 1].text == "," and doc[start].pos_ != "PRON")):
        start += 1
    return list(doc[start:])


def _person(token: Token | None) -> str | None:
    """The grammatical person ("1", "2", "3") of a pronoun, else the part of speech ("NOUN")."""
    if token is None:
        return None
    person = token.morph.get("Person")
    return person[0] if person else token.pos_


def _particles(verb: Token) -> list[Token]:
    """The verb's particles and adverbs of direction, with those they carry ("back down")."""
    near = [c for c in verb.children if c.dep_ in {"prt", "advmod"}]
    return near + [g for c in near for g in c.children if g.dep_ in {"prt", "advmod"}]


def training_set() -> tuple[list[str], list[str]]:
    """(texts, acts): the hand-written act sentences, and every request-corpus sentence as a
    request, "never mind" ones as a decline and "put it back" ones as an undo."""
    texts, labels = [], []
    for act, lines in yaml.safe_load(ACTS_CORPUS.read_text()).items():
        Act(act)  # a typo in the corpus fails here, not at run time
        texts += [str(line) for line in lines]
        labels += [act] * len(lines)
    for sentence in load_training():
        texts.append(sentence.text)
        labels.append(_act_of_training(sentence).value)
    return texts, labels


def _act_of_training(sentence: TrainingSentence) -> Act:
    if sentence.intent == "never_mind":
        return Act.DECLINE
    # "put it back" is an undo: with the hand full the manager sends an undo to the put-down
    # command, with it empty it takes the last handover back
    if sentence.intent == "command:put_down" and PUT_BACK in sentence.text.lower().split():
        return Act.UNDO
    return Act.REQUEST


def _classifier(c: float, request_weight: float, labels: list[str]) -> Pipeline:
    weights = {label: request_weight if label == Act.REQUEST.value else 1.0 for label in set(labels)}
    return make_pipeline(DictVectorizer(), LogisticRegression(C=c, max_iter=3000, class_weight=weights))


def train(fingerprint: str) -> ActModel:
    texts, labels = training_set()
    words = object_words()
    rows = [act_features(doc, words) for doc in parse_many(texts)]
    folds = StratifiedKFold(CV_FOLDS, shuffle=True, random_state=0)
    scores = {(c, w): f1_score(labels, cross_val_predict(_classifier(c, w, labels), rows, labels, cv=folds),
                               average="macro")
              for c in C_GRID for w in REQUEST_WEIGHTS}
    (c, weight), cv_f1 = max(scores.items(), key=lambda kv: kv[1])
    classifier = _classifier(c, weight, labels)
    classifier.fit(rows, labels)
    return ActModel(fingerprint, classifier, words, c, weight, float(cv_f1))


def act_of(doc: Doc, model: ActModel, item: bool = False) -> Act:
    """The utterance's act; a request when the classifier is unsure (surer still when `item`:
    the tagger found a wanted item's words), and when any of its sentences surely is one ("Hi!
    Can I have an apple?", "Where is my phone? I need it."). A sentence it is unsure of says
    nothing: a greeting followed by a sentence it cannot place is a greeting."""
    floor = MIN_ACT_CONFIDENCE_OVER_ITEM if item else MIN_ACT_CONFIDENCE
    sentences = list(doc.sents)
    if len(sentences) == 1:
        return _act(doc, model, floor) or Act.REQUEST
    acts = [act for sentence in sentences if (act := _act(sentence.as_doc(), model, floor)) is not None]
    return Act.REQUEST if not acts or Act.REQUEST in acts else acts[-1]


def _act(doc: Doc, model: ActModel, floor: float) -> Act | None:
    """The act the classifier gives with at least `floor` probability, else None. Scored
    directly, as understand() scores its classifiers: sklearn's per-call validation costs
    milliseconds."""
    vectorizer, classifier = (step for _, step in model.classifier.steps)
    known = [(vectorizer.vocabulary_[name], value)
             for name, value in act_features(doc, model.object_words).items() if name in vectorizer.vocabulary_]
    scores = classifier.intercept_.copy()
    if known:
        columns, values = zip(*known)
        scores += classifier.coef_[:, list(columns)] @ np.array(values)
    probabilities = np.exp(scores - scores.max())
    probabilities /= probabilities.sum()
    best = int(probabilities.argmax())
    act = Act(classifier.classes_[best])
    # the item's words make an act less likely, not a request ("Where's the cup? Pass it over.")
    return act if probabilities[best] >= (MIN_ACT_CONFIDENCE if act is Act.REQUEST else floor) else None
