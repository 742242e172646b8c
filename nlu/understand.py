"""understand(text, users, speaker): parse -> CRF tags -> kind, type, item words, target."""
from __future__ import annotations

import re
import unicodedata
from dataclasses import replace

import numpy as np
from sklearn.pipeline import Pipeline
from sklearn_crfsuite import CRF
from spacy.lang.en.stop_words import STOP_WORDS
from spacy.tokens import Doc, Span, Token

from grounding.attributes import WordModel
from grounding.targets import OTHER_PERSON_WORDS, resolve_person
from nlu import model as nlu_model
from nlu.acts import ActModel, act_of
from nlu.features import sentence_features
from nlu.lexicon import DEMONSTRATIVES, LIGHT_VERBS, NEGATORS, PERSON_PRONOUNS, PLACEHOLDERS
from nlu.parse import MAX_CHARS, parse
from nlu.references import antecedent, body_owner, noun_form, owns_someone, recipient, references
from nlu.rules import ITEM, TARGET, label, lacked, negated_tokens
from nlu.understanding import Act, Command, ItemWords, Kind, RequestType, Understanding

MAX_ITEM_WORDS = 3
PAST_TAGS = {"VBD", "VBN"}  # "where her phone went": what happened to a thing
PART_FILLERS = frozenset({"and", "then", "also"})  # what opens a part after its comma or "and"
SUBJECT_PERSONS = PERSON_PRONOUNS | {"you"}  # "she's the skater", "you're the expert": who someone is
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
    objects = nlu_model.load().object_words  # "donut" alone parses as an interjection, "yes" is one
    indices = [i for i, tag in enumerate(tags) if tag == ITEM and doc[i].is_alpha
               and (doc[i].pos_ != "INTJ" or doc[i].lemma_.lower() in objects) and doc[i].lower_ not in PLACEHOLDERS]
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


def _tagged(doc: Doc, users: frozenset[str], model) -> tuple[list[str], list[float], set[int]]:
    """The tagger's tags of a parse (a negated word carries nothing), each token's probability of
    being an item's, and the negated tokens."""
    tags, item_probability = _tags(model.crf, sentence_features(doc, users, model.object_words))
    negated = negated_tokens(doc)
    return ["none" if i in negated else tag for i, tag in enumerate(tags)], item_probability, negated


def _class_scores(pipeline: Pipeline, row: dict[str, float]) -> np.ndarray:
    """A fitted DictVectorizer + multinomial LogisticRegression's class scores for one row, as
    its decision_function computes them: sklearn's per-call validation costs milliseconds a turn."""
    vectorizer, classifier = (step for _, step in pipeline.steps)
    known = sorted((vectorizer.vocabulary_[name], value) for name, value in row.items()
                   if name in vectorizer.vocabulary_)
    columns = [column for column, _ in known]
    return classifier.coef_[:, columns] @ np.array([value for _, value in known]) + classifier.intercept_


def _recipients(doc: Doc, tags: list[str], users: tuple[str, ...], speaker: str) -> list[tuple[Token, str]]:
    """Each word that names a recipient, with whom it names: "she" / "him" is whom the sentence
    mentioned before it; a user who owns someone else ("Furong's sister", "a friend of Furong's")
    only says whose they are."""
    named = [(doc[i], antecedent(doc[i], users, speaker) if doc[i].lower_ in OTHER_PERSON_WORDS
              else resolve_person(doc[i].text, users, speaker))
             for i, tag in enumerate(tags) if tag == TARGET and not owns_someone(doc[i], users)]
    return [(token, person) for token, person in named if person is not None]


def _given_to(token: Token) -> bool:
    """The person a verb gives to: its dative, or the first of two objects ("pass me the remote",
    which the parser may read as two direct objects)."""
    return token.dep_ == "dative" or token.dep_ == "dobj" and any(
        c.dep_ == "dobj" and c.i > token.i for c in token.head.children)


def _people(recipients: list[tuple[Token, str]]) -> tuple[str, ...]:
    return tuple(person for _, person in recipients)


def _target(recipients: list[tuple[Token, str]], speaker: str, in_need: str | None) -> str | None:
    """The delivery person: the one a verb of giving is for ("Furong reckons I watch too much
    telly, but pass me the remote"), else the one whose body is `in_need` ("Furong told such a
    long story that now my throat is dry"), else a named or third person wins over "I" ("I want
    Furong to have it")."""
    given = {person for token, person in recipients if _given_to(token)}
    if len(given) == 1:
        return given.pop()
    if in_need is not None and recipients:
        return in_need
    people = _people(recipients)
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
    u = _read(doc, text, users, speaker)
    u = replace(u, act=act_of(doc, acts, bool(u.item)) if acts is not None else Act.REQUEST,
                parts=_parts(doc, u, users, speaker))
    return _described(u, users, speaker, words)


def _read(doc: Doc, text: str, users: tuple[str, ...], speaker: str) -> Understanding:
    """What one parse says, before the dialogue act and the describing words."""
    u = _understood(doc, text, users, speaker)
    return replace(u, reference=references(doc, users), deictic=any(t.lower_ in DEMONSTRATIVES for t in doc),
                   negative=any(t.lower_ in NEGATORS for t in doc), clause=_is_clause(doc))


def _parts(doc: Doc, whole: Understanding, users: tuple[str, ...], speaker: str) -> tuple[Understanding, ...]:
    """The requests of a sentence that coordinates things or clauses ("the apple for me and the
    book for Furong", "I'm thirsty and Furong wants something to read", "hand me the cup then
    give Furong the apple", "book for Furong, remote for me"): the spans between its commas,
    "and"s and "then"s, each read from the one parse (no parse again). A span whose own reading
    finds no item keeps the item words the tagger found in it in the whole sentence ("fork" of
    "fork, spoon and bowl pls")."""
    deps = [t.dep_ for t in doc]
    subjects = deps.count("nsubj") + deps.count("nsubjpass")
    verbs_with_objects = sum(t.pos_ == "VERB" and any(c.dep_ == "dobj" for c in t.children) for t in doc)
    model = nlu_model.load()
    # clipped lists parse badly ("remote" as the root of "book for Furong, remote for me"), but
    # two object words between separators say as much as two conjuncts
    listed = any(t.text == "," or t.lower_ in PART_FILLERS for t in doc) and len(
        {w for w in whole.item.lemmas if w in model.object_words}) > 1
    if (deps.count("ROOT") < 2 and subjects < 2 and verbs_with_objects < 2 and "conj" not in deps
            and "appos" not in deps and not listed):
        return ()
    spans, start = [], 0
    for token in doc:
        if token.text == "," or token.lower_ == "and" or token.lower_ == "then" and token.i > start:
            spans.append(doc[start:token.i])
            start = token.i + 1
        elif token.i == start and token.lower_ in PART_FILLERS:
            start += 1  # ", and then also the cup"
    spans = [span for span in spans + [doc[start:]] if any(t.is_alpha for t in span)]
    if len(spans) < 2:
        return ()
    tags, item_probability, negated = _tagged(doc, frozenset(u.lower() for u in users), model)
    return tuple(_described(_part(span, tags, item_probability, negated, model.object_words, users, speaker),
                            users, speaker, None) for span in spans)


def _part(span: Span, tags: list[str], item_probability: list[float], negated: set[int],
          object_words: frozenset[str], users: tuple[str, ...], speaker: str) -> Understanding:
    """One span read alone, with the whole sentence's item words in it when alone it has none,
    else its object words ("fork" of "fork,spoon and bowl", which the tagger missed in both)."""
    alone = _alone(span)
    part = _read(alone, span.text, users, speaker)
    if part.item or part.kind in {Kind.COMMAND, Kind.NEVER_MIND}:
        return part  # not "yes": a lone "donut" parses as an interjection
    tags, probability = tags[span.start:span.end], item_probability[span.start:span.end]
    item = _item_words(alone, tags, probability) or _item_words(alone, [
        ITEM if t.lemma_.lower() in object_words and t.i + span.start not in negated else tag
        for t, tag in zip(alone, tags)], probability)
    return replace(part, kind=Kind.REQUEST, item=item, reason="") if item else part


def _alone(span: Span) -> Doc:
    """The span as a sentence of its own: what hung on a word outside it is its root, as when
    parsed alone ("the spoon" of "the fork and the spoon" is no conjunct)."""
    doc = span.as_doc()
    for token in span:
        if not span.start <= token.head.i < span.end:
            alone = doc[token.i - span.start]
            alone.head, alone.dep_ = alone, "ROOT"
    return doc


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
    u = replace(u, target=recipient(u.target, said, users, speaker),
                by_looks=words is not None and bool(said.words or said.relations) and words.heard(said))
    if u.item or not u.by_looks or (u.kind is Kind.COMMAND and u.command not in {Command.GIVE, Command.GRASP}):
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
    tags, item_probability, negated = _tagged(doc, user_set, model)

    bag = nlu_model.bag_of_words(doc)
    scores = _class_scores(model.intent, bag)
    probabilities = np.exp(scores - scores.max())
    probabilities /= probabilities.sum()  # multinomial logistic regression, as predict_proba
    best = probabilities.argmax()
    intent, confidence = model.intent.classes_[best], float(probabilities[best])
    item = _item_words(doc, tags, item_probability)
    if not item and intent == "request":  # the tagger missed what is wanted: the rules it learned from may not
        rules = label(doc, user_set).labels
        tags = [ITEM if rule == ITEM and tag != TARGET else tag for tag, rule in zip(tags, rules)]
        item = _item_words(doc, tags, item_probability)
    recipients = _recipients(doc, tags, users, speaker)
    people, target = _people(recipients), _target(recipients, speaker, body_owner(doc, users, speaker))
    # a fragment naming a thing ("the cup") or a person ("those to Furong instead?") is a request
    if confidence < MIN_INTENT_CONFIDENCE:
        if not item and target is None:
            return _unknown(text, "I'm not sure what you mean")
        intent = "request"
    negated_words = tuple(doc[i].lemma_.lower() for i in sorted(negated)
                          if doc[i].lower_ not in PLACEHOLDERS)  # "not that" names nothing

    command = None
    if intent.startswith("command:") and _claimed(doc):
        intent = "request"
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
                         negated=negated_words, command=command, confidence=confidence,
                         asked=_asked(doc, negated, user_set), mentioned=_mentioned(doc, negated, user_set),
                         people=people)


def _claimed(doc: Doc) -> bool:
    """A command's words said of the speaker, who claims the object ("I'll take the teddy bear",
    "we'll grab the cups"): the robot is told what to do in the imperative, or as "you"."""
    return any(t.dep_ == "ROOT" and any(c.dep_ == "dobj" for c in t.children)
               and any(c.dep_ == "nsubj" and c.lower_ in {"i", "we"} for c in t.children) for t in doc)


def _nouns(doc: Doc, negated: set[int], users: frozenset[str]) -> list[Token]:
    """The nouns that may name a thing, an adjective used as one included ("lost the remote"):
    not a compound's modifier, a placeholder or a person, named or said to be one ("she's the
    skater", "I'm a student")."""
    return [t for t in doc if (t.pos_ == "NOUN" or _nominal(t)) and t.is_alpha and t.i not in negated and t.dep_ != "compound"
            and t.lower_ not in PLACEHOLDERS and t.lower_ not in users and not _said_of_someone(t, users)]


def _said_of_someone(noun: Token, users: frozenset[str]) -> bool:
    """Whether the noun says what a person is: the attribute of "be" with a person as subject."""
    if noun.dep_ != "attr":
        return False
    subject = next((c for c in noun.head.children if c.dep_ == "nsubj"), None)
    return subject is not None and (subject.lower_ in users or subject.lower_ in SUBJECT_PERSONS)


def _asked(doc: Doc, negated: set[int], users: frozenset[str]) -> tuple[str, ...]:
    """The nouns the words ask for: each under a verb of wanting, having or passing ("bring me a
    blanket", "do you have a tablet?", "could do with a sugar fix"), or under no verb at all ("a
    fork please"); not a noun a content verb governs ("watch a film", "on this sofa" I'm freezing
    on) or one of the speaker's own ("finish my slides")."""
    return tuple(noun_form(t) for t in _nouns(doc, negated, users) if _asking(verb := _verb_above(t))
                 and not lacked(verb) and not any(c.dep_ == "poss" and c.pos_ == "PRON" for c in t.children))


def _mentioned(doc: Doc, negated: set[int], users: frozenset[str]) -> tuple[str, ...]:
    """The nouns a content verb governs or has as its subject, or a verb of getting that cannot:
    what the words tell of a thing, not ask for ("I've lost the remote", "dying for a cup of
    tea", "no idea where her phone went", "I can't find my phone")."""
    return tuple(noun_form(t) for t in _nouns(doc, negated, users)
                 if (verb := _verb_above(t)) is not None and verb.pos_ == "VERB"
                 and (_objected(t, verb) and (not _asking(verb) or lacked(verb)) or _subject_alone(t, verb)))


def _nominal(token: Token) -> bool:
    return token.pos_ == "ADJ" and token.dep_ in {"dobj", "pobj", "nsubj"} and any(c.dep_ == "det" for c in token.children)


def _objected(noun: Token, verb: Token) -> bool:
    return noun.dep_ in {"dobj", "pobj"} and verb in {noun.head, noun.head.head}


def _subject_alone(noun: Token, verb: Token) -> bool:
    """The subject of a past verb without an object: what happened to it ("where her phone went")."""
    return (noun.dep_ == "nsubj" and verb == noun.head and verb.tag_ in PAST_TAGS
            and not any(c.dep_ in {"dobj", "dative"} for c in verb.children))


def _verb_above(token: Token) -> Token | None:
    while token.head.i != token.i:
        token = token.head
        if token.pos_ in {"VERB", "AUX"}:
            return token
    return None


def _asking(verb: Token | None) -> bool:
    """A verb of wanting, having or passing, or any verb that passes to someone ("chuck me a towel")."""
    return verb is None or verb.lemma_.lower() in LIGHT_VERBS or any(c.dep_ == "dative" for c in verb.children)
