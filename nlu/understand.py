"""understand(text, users, speaker): parse -> CRF tags -> kind, type, item words, target."""
from __future__ import annotations

import re
import unicodedata
from dataclasses import replace

import numpy as np
from sklearn.pipeline import Pipeline
from sklearn_crfsuite import CRF
from spacy.lang.en.stop_words import STOP_WORDS
from spacy.tokens import Doc, Token

from grounding.attributes import WordModel
from grounding.targets import OTHER_PERSON_WORDS, resolve_person
from nlu import model as nlu_model
from nlu.acts import ActModel, act_of
from nlu.features import sentence_features
from nlu.lexicon import DEMONSTRATIVES, LIGHT_VERBS, NEGATORS, PLACEHOLDERS
from nlu.parse import MAX_CHARS, parse
from nlu.references import antecedent, noun_form, recipient, references
from nlu.rules import ITEM, TARGET, negated_tokens
from nlu.understanding import Act, Command, ItemWords, Kind, RequestType, Understanding

MAX_ITEM_WORDS = 3
MIN_INTENT_CONFIDENCE = 0.55  # below this the utterance kind is a guess
MIN_KNOWN_WORDS = 0.5  # without a stop word, the share of words seen in training (or names)
CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")
INTENT_KINDS = {"request": Kind.REQUEST, "yes": Kind.YES, "no": Kind.NO,
                "never_mind": Kind.NEVER_MIND, "other_one": Kind.OTHER_ONE}


def clean(text: str) -> str:
    """Printable text only, whitespace collapsed, cut to a sentence-sized length."""
    text = unicodedata.normalize("NFKC", text)
    text = CONTROL.sub(" ", text)
    return " ".join(text.split())[:MAX_CHARS]


def _unknown(text: str, reason: str) -> Understanding:
    return Understanding(text=text, kind=Kind.UNKNOWN, confidence=0.0, reason=reason)


def _item_words(doc: Doc, tags: list[str], item_probability: list[float]) -> ItemWords:
    indices = [i for i, tag in enumerate(tags) if tag == ITEM and doc[i].is_alpha
               and doc[i].pos_ != "INTJ" and doc[i].lower_ not in PLACEHOLDERS]
    if not indices:
        return ItemWords()
    kept = sorted(sorted(indices, key=lambda i: -item_probability[i])[:MAX_ITEM_WORDS])
    tokens = [doc[i] for i in kept]
    # "please" parsed as a noun is no head: "pass me the hammer please" is about the hammer
    nominal = [t for t in tokens if t.pos_ in {"NOUN", "PROPN", "ADJ"} and not t.is_stop] or [
        t for t in tokens if t.pos_ in {"NOUN", "PROPN", "ADJ"}]
    head = max(nominal, key=lambda t: (t.dep_ in {"dobj", "pobj", "acomp", "attr"}, t.pos_ != "ADJ"),
               default=None)
    verb = next((t for t in tokens if t.pos_ == "VERB"), None) or _governing_verb(head)
    start = min([t.i for t in tokens] + ([verb.i] if verb is not None else []))
    end = max(t.i for t in tokens) + 1
    span = [t for t in doc[start:end] if t.pos_ not in {"DET", "PUNCT"}]
    return ItemWords(
        words=tuple(_keyword(t) for t in tokens),
        lemmas=tuple(t.lemma_.lower() for t in tokens),
        phrase=" ".join(t.text for t in span).lower(),
        head=noun_form(head) if head is not None else None,
        verb=verb.lemma_.lower() if verb is not None else None,
        said=tuple(t.lower_ for t in tokens),
    )


def _keyword(token: Token) -> str:
    """Nouns and plain verbs by lemma ("apples" -> "apple", but "glasses" stay glasses);
    participles and adjectives as said, since "parched" and "pouring" mean more than "parch" and "pour"."""
    if token.pos_ in {"NOUN", "PROPN"}:
        return noun_form(token)
    if token.tag_ in {"VB", "VBD", "VBZ", "VBP"}:
        return token.lemma_.lower()
    return token.lower_


def _names_a_thing(doc: Doc, item: ItemWords) -> bool:
    """A fragment whose item head is a noun ("some fruit please"); not a sentence ("yes, that
    would be lovely")."""
    return not _is_clause(doc) and any(t.pos_ == "NOUN" and not t.is_stop and noun_form(t) == item.head
                                       for t in doc)


def _governing_verb(token: Token | None) -> Token | None:
    while token is not None and token.head.i != token.i:
        token = token.head
        if token.pos_ == "VERB" and token.lemma_.lower() not in LIGHT_VERBS:
            return token
    return None


def _looks_unknown(doc: Doc, model: nlu_model.NluModel, users: tuple[str, ...]) -> bool:
    """Foreign text and gibberish: no English stop word (spaCy's list) and mostly words that
    neither the training corpus, the catalog nor the users' names contain. Noise first: mostly
    replacement characters, symbols and stray letters is no English, whatever lone "I" it holds."""
    tokens = [t for t in doc if not (t.is_punct or t.is_space or t.like_num)]
    junk = [t for t in tokens if t.lower_ not in STOP_WORDS and not (t.is_alpha and len(t) > 1)]
    if len(junk) * 2 > len(tokens):
        return True
    words = [t for t in doc if t.is_alpha]
    if not words or any(t.lower_ in STOP_WORDS for t in words):
        return not words
    vocabulary = model.intent.named_steps["dictvectorizer"].vocabulary_
    names = {u.lower() for u in users}
    known = [f"w:{t.lower_}" in vocabulary or t.lower_ in names or t.lemma_.lower() in model.object_words
             for t in words]
    return sum(known) / len(known) < MIN_KNOWN_WORDS


def _tags(crf: CRF, rows: list[dict]) -> tuple[list[str], list[float]]:
    """The CRF's best tags and each token's marginal probability of being an item, from the
    features handed to crfsuite once (predict_single and predict_marginals_single each convert
    them again, and the marginals of every label)."""
    tagger = crf.tagger_
    tagger.set(rows)
    return list(tagger.tag()), [tagger.marginal(ITEM, i) for i in range(len(rows))]


def _class_scores(pipeline: Pipeline, row: dict[str, float]) -> np.ndarray:
    """A fitted DictVectorizer + multinomial LogisticRegression's class scores for one row, as
    its decision_function computes them: sklearn's per-call validation costs milliseconds a turn."""
    vectorizer, classifier = (step for _, step in pipeline.steps)
    known = sorted((vectorizer.vocabulary_[name], value) for name, value in row.items()
                   if name in vectorizer.vocabulary_)
    columns = [column for column, _ in known]
    return classifier.coef_[:, columns] @ np.array([value for _, value in known]) + classifier.intercept_


def _target(doc: Doc, tags: list[str], users: tuple[str, ...], speaker: str) -> str | None:
    """The delivery person: a named or third person wins over "I" ("I want Furong to have it");
    "she" / "him" is whom the sentence mentioned before it."""
    people = [antecedent(doc[i], users, speaker) if doc[i].lower_ in OTHER_PERSON_WORDS
              else resolve_person(doc[i].text, users, speaker) for i, tag in enumerate(tags) if tag == TARGET]
    people = [p for p in people if p is not None]
    others = [p for p in people if p != speaker]
    return others[-1] if others else (people[0] if people else None)


def understand(text: str, users: tuple[str, ...] | list[str] = ("host", "Furong"),
               speaker: str = "host", words: WordModel | None = None,
               acts: ActModel | None = None) -> Understanding:
    """Everything the later stages need of one utterance, from one parse. With the attribute
    word model, an utterance the tagger finds no item in but that describes one ("the thing
    nearest to me") has its describing words as item words. With the act classifier, it also
    says what dialogue act the utterance is (else every utterance is a request)."""
    users = tuple(users)
    text = clean(text if isinstance(text, str) else str(text))
    if not text:
        return _unknown(text, "I didn't catch anything")
    if not any(ch.isalpha() for ch in text):
        return _unknown(text, "there are no words in that")
    doc = parse(text)
    said = references(doc, users)
    u = _understood(doc, text, users, speaker)
    u = replace(u, reference=said, deictic=any(t.lower_ in DEMONSTRATIVES for t in doc),
                negative=any(t.lower_ in NEGATORS for t in doc),
                act=act_of(doc, acts, bool(u.item)) if acts is not None else Act.REQUEST, clause=_is_clause(doc))
    return _described(u, users, speaker, words)


def _is_clause(doc: Doc) -> bool:
    """A sentence with a subject or an imperative ("I need to feed my monkey", "give me a cup"),
    not a fragment that answers a question ("something sour", "the red one", "to cut paper")."""
    if any(t.dep_ in {"nsubj", "nsubjpass", "expl", "csubj"} for t in doc):
        return True
    return any(t.dep_ == "ROOT" and t.tag_ == "VB" and not any(c.lower_ == "to" for c in t.children)
               for t in doc)


def _described(u: Understanding, users: tuple[str, ...], speaker: str, words: WordModel | None) -> Understanding:
    """What the utterance describes: the tagger misses some describing words ("the thing
    nearest to me", "no, the one on the right"), which then are its item words; and a person
    named only as a landmark ("the one closest to Furong") is not the recipient."""
    said = u.reference
    u = replace(u, target=recipient(u.target, said, users, speaker))
    if u.item or words is None or not words.heard(said) or (
            u.kind is Kind.COMMAND and u.command not in {Command.GIVE, Command.GRASP}):
        return u
    described = said.words + tuple(w for r in said.relations for w in (*r.words, *r.landmark))
    kind = Kind.NO_INFO if u.kind in {Kind.NO, Kind.NO_INFO} else Kind.REQUEST
    return replace(u, kind=kind, item=ItemWords(described, described, " ".join(described)),
                   command=None, reason="")


def _understood(doc: Doc, text: str, users: tuple[str, ...], speaker: str) -> Understanding:
    model = nlu_model.load()
    if _looks_unknown(doc, model, users):
        return _unknown(text, "I only understand English, and I don't know those words")
    user_set = frozenset(u.lower() for u in users)
    rows = sentence_features(doc, user_set, model.object_words)
    tags, item_probability = _tags(model.crf, rows)
    negated = negated_tokens(doc)
    tags = ["none" if i in negated else tag for i, tag in enumerate(tags)]

    bag = nlu_model.bag_of_words(doc)
    scores = _class_scores(model.intent, bag)
    probabilities = np.exp(scores - scores.max())
    probabilities /= probabilities.sum()  # multinomial logistic regression, as predict_proba
    best = probabilities.argmax()
    intent, confidence = model.intent.classes_[best], float(probabilities[best])
    item = _item_words(doc, tags, item_probability)
    target = _target(doc, tags, users, speaker)
    # a fragment naming a thing ("the cup") or a person ("those to Furong instead?") is a request
    if confidence < MIN_INTENT_CONFIDENCE:
        if not item and target is None:
            return _unknown(text, "I'm not sure what you mean")
        intent = "request"
    negated_words = tuple(doc[i].lemma_.lower() for i in sorted(negated)
                          if doc[i].lower_ not in PLACEHOLDERS)  # "not that" names nothing

    command = None
    if intent.startswith("command:"):
        kind, command = Kind.COMMAND, Command(intent.split(":", 1)[1])
    else:
        kind = INTENT_KINDS[intent]
    if kind is Kind.NO and (item or target or negated_words):
        kind = Kind.NO_INFO
    if kind is Kind.YES and (set(item.words) & model.object_words or _names_a_thing(doc, item)):
        kind = Kind.REQUEST  # "the bottle please", "yes, the cup", "some fruit please": it names a thing
    if kind is Kind.REQUEST and not item and target is None:
        return _unknown(text, "I couldn't tell what you would like")

    request_type = None
    if item and kind in {Kind.REQUEST, Kind.NO_INFO}:
        scores = _class_scores(model.request_type, nlu_model.type_features(doc, tags, model.object_words))
        request_type = RequestType(model.request_type.classes_[scores.argmax()])
    return Understanding(text=text, kind=kind, request_type=request_type, item=item, target=target,
                         negated=negated_words, command=command, confidence=confidence)
