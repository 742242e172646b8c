"""Table 1 of Li et al. (2021) as dependency patterns: the teacher that labels the CRF's corpus.

Each rule identifies one sentence structure and labels every token item / target / none.
Rules run on the training corpus only; at run time the CRF tags the tokens.
"""
from __future__ import annotations

from dataclasses import dataclass

from spacy.tokens import Doc, Token

from nlu.lexicon import ABILITY_MODALS, LIGHT_VERBS, LINKING_VERBS, NEGATORS, PERSON_PRONOUNS, PLACEHOLDERS

ITEM, TARGET, NONE = "item", "target", "none"
NOUNS = {"NOUN", "PROPN"}
PREDICATIVE = {"acomp", "attr", "oprd"}
RESULT_DEPS = {"prt", "acomp", "oprd", "xcomp", "ccomp"}  # "keep it up", "get it open"
CLAUSE_DEPS = {"relcl", "acl", "ccomp", "advcl"}
SUBJECT_DEPS = {"nsubj", "nsubjpass"}
FEELING_POS = {"ADJ", "VERB", "ADV"}
GIVING_VERBS = frozenset({"give", "bring", "pass", "hand", "take", "put", "send", "deliver", "get", "leave"})
# Words that judge or point rather than describe ("the wrong one", "the other one").
NOT_DESCRIPTIVE = frozenset({"else", "please", "now", "here", "there", "too", "again", "instead",
                             "wrong", "right", "other", "same", "correct"})  # the small model tags some adjectives ("chilly") as adverbs


@dataclass(frozen=True)
class RuleLabels:
    structure: str
    labels: tuple[str, ...]


def is_person(token: Token, users: frozenset[str]) -> bool:
    return token.lower_ in PERSON_PRONOUNS or token.lower_ in users


def _scope(token: Token) -> list[Token]:
    """A phrase without its coordinated or apposed parts ("the spoon, not the fork"), nor a
    clause of its own ("no idea where her phone went" does not rule the phone out)."""
    found = [token]
    for child in token.children:
        if child.dep_ not in {"conj", "cc", "appos", "punct", "neg"} and not _own_clause(child):
            found += _scope(child)
    return found


def _own_clause(token: Token) -> bool:
    """A clause with a subject that names something ("where her phone went"), not a relative
    pronoun ("the one that is broken")."""
    return token.dep_ in CLAUSE_DEPS and any(c.dep_ in SUBJECT_DEPS and c.pos_ in NOUNS for c in token.children)


def _unable(verb: Token) -> bool:
    """Not being able to get at a thing ("can't find my phone", "couldn't reach the cup"): a verb
    that frames a request, under a modal of ability, with a plain object. "I can't keep my head
    up", "can't get it open" say what cannot be done with it, as before."""
    deps = {c.dep_ for c in verb.children}
    return (verb.lemma_.lower() in LIGHT_VERBS and "dobj" in deps and not deps & RESULT_DEPS
            and any(c.dep_ == "aux" and c.lemma_.lower() in ABILITY_MODALS for c in verb.children))


def lacked(verb: Token | None) -> bool:
    """"can't find", "couldn't reach": a verb of getting, negated under a modal of ability."""
    return verb is not None and _unable(verb) and any(c.dep_ == "neg" for c in verb.children)


def negated_tokens(doc: Doc) -> set[int]:
    """Tokens the speaker rules out: "not the fork", "I don't want the knife", "not for me"."""
    negated: set[int] = set()
    for token in doc:
        if token.lower_ not in NEGATORS or token.dep_ == "intj" or token.i == len(doc) - 1:
            continue
        if token.lower_ == "no" and doc[token.i + 1].is_punct:
            continue  # "No, ..." answers the question; it negates nothing in the sentence
        if token.dep_ == "neg" and lacked(token.head):
            continue  # "I can't find my phone": the speaker lacks it, and asks for it
        if token.dep_ == "neg" and token.head.pos_ in {"VERB", "AUX"} and token.head.i > token.i:
            scopes = [c for c in token.head.children if c.dep_ in {"dobj", "attr", "xcomp", "acomp"}]
        else:  # "not the fork", "not for me": the first noun phrase after the negator
            scopes = [next((t for t in doc[token.i + 1:token.i + 5]
                            if t.pos_ in NOUNS | {"PRON"}), None)]
        for scope in filter(None, scopes):
            negated |= {t.i for t in _scope(scope) if t.pos_ in NOUNS | {"PRON", "ADJ", "VERB"}}
    return negated


def _noun_group(noun: Token) -> list[Token]:
    """The noun with its compounds, adjectives and an "of" complement: "sports ball",
    "Italian food", "cup of tea"."""
    group = [noun] + [c for c in noun.children if (c.dep_ == "compound" and c.pos_ in NOUNS)
                      or (c.dep_ == "amod" and c.pos_ == "ADJ")]
    for prep in (c for c in noun.children if c.dep_ == "prep" and c.lower_ == "of"):
        group += [c for c in prep.children if c.dep_ == "pobj" and c.pos_ in NOUNS]
    return group


def _placeholder_content(token: Token) -> list[Token]:
    """What makes "something" specific: "something sour", "something to drink", "the red one"."""
    found = []
    following = token.doc[token.i + 1] if token.i + 1 < len(token.doc) else None
    if following is not None and following.pos_ in {"ADJ", "ADV"} and following.lower_ not in NOT_DESCRIPTIVE:
        found.append(following)
    for child in token.children:
        # "the long yellow one": the small parser hangs stacked adjectives on as advmod
        if child.dep_ in {"amod", "acomp", "advmod"} and child.pos_ in {"ADJ", "VERB"}:
            found.append(child)
        elif child.dep_ in {"relcl", "acl"} and child.pos_ in {"VERB", "AUX"}:
            if child.lemma_.lower() not in LIGHT_VERBS:
                found.append(child)
            found += _objects_of(child)
        elif child.dep_ == "prep" and child.lower_ in {"for", "with", "to"}:
            for pobj in (c for c in child.children if c.dep_ == "pobj"):
                found += [a for a in pobj.children if a.dep_ == "amod"] + _noun_group(pobj)
    return found


def _objects_of(verb: Token) -> list[Token]:
    found = []
    for child in verb.children:
        if child.dep_ in {"dobj", "attr", "oprd"} and child.pos_ not in {"PRON", "NUM", "DET"} \
                and child.lower_ not in PLACEHOLDERS:
            found += _noun_group(child)
        elif child.dep_ == "prep" and child.lower_ in {"with", "for"}:
            found += [g for p in child.children if p.dep_ == "pobj" and p.pos_ in NOUNS
                      for g in _noun_group(p)]
    return found


def _weather(doc: Doc) -> list[Token]:
    """Feeling: "It is raining", "It's pouring outside", "it will rain soon", "It's getting windy"."""
    found = []
    for token in doc:
        if token.lower_ == "it" and token.dep_ == "nsubj":
            verb = token.head
            complements = [c for c in verb.children if c.dep_ in PREDICATIVE]
            if verb.lemma_.lower() in LINKING_VERBS and complements:
                found += complements
            elif verb.pos_ == "VERB" and verb.lemma_.lower() not in LIGHT_VERBS:
                found.append(verb)
    return found


def _feeling(doc: Doc, users: frozenset[str]) -> list[Token]:
    """Feeling: Subject (user) + linking verb + adjective: "I am thirsty", "Furong is parched"."""
    found = []
    for token in doc:
        linked = token.dep_ in PREDICATIVE and token.head.lemma_.lower() in LINKING_VERBS
        # small-model tags: "parched", "dehydrated" come out as passive participles
        participle = token.tag_ in {"VBN", "VBG"} and token.dep_ in {"ROOT", "conj", "ccomp"} \
            and any(c.dep_ in {"auxpass", "aux"} and c.lemma_ == "be" for c in token.children) \
            and token.lemma_.lower() not in LIGHT_VERBS | LINKING_VERBS \
            and not any(c.dep_ in {"dobj", "xcomp"} for c in token.children)
        adjective_root = token.pos_ == "ADJ" and token.dep_ == "ROOT"
        if not (linked or participle or adjective_root) or token.pos_ not in FEELING_POS:
            continue
        verb = token if participle or adjective_root else token.head
        subjects = [c for c in verb.children if c.dep_ in {"nsubj", "nsubjpass"}]
        if any(s.lower_ == "it" for s in subjects):
            continue  # the weather rule's case
        found.append(token)
        found += [c for c in token.children if c.dep_ in {"conj", "acomp"} and c.pos_ in FEELING_POS]
        # "My throat is dry": the body part says where the feeling is
        found += [s for s in subjects if s.pos_ in NOUNS and not is_person(s, users)]
    return found


def _intransitive(doc: Doc) -> list[Token]:
    """Vague: Subject + modal + intransitive verb: "I want to read", "I'm going to go hiking"."""
    found = []
    for token in doc:
        if token.pos_ == "VERB" and token.dep_ in {"xcomp", "advcl", "ccomp", "ROOT", "conj", "pcomp"}:
            if token.lemma_.lower() in LIGHT_VERBS:
                continue
            if token.dep_ == "ROOT" and not any(c.dep_ == "aux" for c in token.children):
                continue  # a bare imperative root ("Grab the cup") frames the request
            found.append(token)
            found += _objects_of(token)
    return found


def _transitive(doc: Doc, users: frozenset[str]) -> list[Token]:
    """Clear/vague: (Subject + modal +) transitive verb + noun: "Can I have a cup of tea?"."""
    found = []
    for token in doc:
        if token.dep_ in {"dobj", "pobj", "attr", "nsubjpass", "appos", "conj", "ROOT"} \
                and token.pos_ in NOUNS and not is_person(token, users) \
                and token.lower_ not in PLACEHOLDERS and not _opener(token):
            if token.dep_ == "pobj" and token.head.lower_ not in {"for", "with", "of", "like"} \
                    and (token.head.head.pos_ != "VERB" or token.head.head.lemma_.lower() in GIVING_VERBS):
                continue  # "give it to the kid", "on the table": recipients and places, not items
            if token.dep_ == "conj" and token.head.pos_ not in NOUNS:
                continue
            found += _noun_group(token)
        elif token.dep_ in {"npadvmod", "advmod", "appos"} and token.lower_ not in PLACEHOLDERS \
                and not is_person(token, users) and token.pos_ in NOUNS | {"ADV"} \
                and any(c.dep_ in {"det", "poss"} for c in token.children) \
                and (token.head.lemma_.lower() in GIVING_VERBS or token.dep_ == "appos"):
            found += _noun_group(token)  # "Hand me the clock": the small model's misparsed object
    return found


def _situation(doc: Doc, users: frozenset[str]) -> list[Token]:
    """Feeling/vague without a named item: "I'm on a diet", "The baby won't stop crying"."""
    found = []
    for token in doc:
        if token.dep_ == "pobj" and token.pos_ in NOUNS and token.head.head.lemma_ == "be" \
                and token.head.head.dep_ == "ROOT":
            found += _noun_group(token)
        if token.dep_ in {"nsubj", "nsubjpass"} and token.pos_ in NOUNS \
                and not is_person(token, users) and token.lower_ not in PLACEHOLDERS:
            found += _noun_group(token)
    return found


def _opener(token: Token) -> bool:
    """A first word set off by a comma ("Nope, ...", "Robot, ..."): an interjection or an
    address, whatever the small model tags it."""
    doc = token.doc
    return token.i == 0 and len(doc) > 1 and doc[1].text == ","


def _placeholders(doc: Doc) -> list[Token]:
    """Vague: Predicate + something + indirect object + adjective/infinitive."""
    found = []
    for token in doc:
        if token.lower_ in PLACEHOLDERS and token.pos_ in {"PRON", "NOUN", "NUM"}:
            found += _placeholder_content(token)
    return found


def label(doc: Doc, users: frozenset[str]) -> RuleLabels:
    """Labels each token of a parsed sentence item / target / none, naming the structure found."""
    users = frozenset(u.lower() for u in users)
    negated = negated_tokens(doc)
    structures = [
        ("weather-it", _weather(doc)),
        ("feeling-linking", _feeling(doc, users)),
        ("something-modifier", _placeholders(doc)),
        ("transitive-noun", _transitive(doc, users)),
        ("intransitive-verb", _intransitive(doc)),
        ("situation", _situation(doc, users)),
    ]
    structure, items = "none", set()
    for name, found in structures:
        kept = {t.i for t in found if t.i not in negated and not _opener(t)
                and t.lower_ not in NOT_DESCRIPTIVE}
        if kept and structure == "none":
            structure = name
        items |= kept
    labels = []
    for token in doc:
        # a person is never the item; "Furong's monkey" is for Furong, "my monkey" says nothing
        person = is_person(token, users) and (token.dep_ != "poss" or token.lower_ in users)
        if person and token.i not in negated:
            labels.append(TARGET)
        elif token.i in items and not is_person(token, users):
            labels.append(ITEM)
        else:
            labels.append(NONE)
    return RuleLabels(structure, tuple(labels))
