"""The words of a referring expression, from the parse: what describes the object ("the crimson
parcel", "the big one on the left") and where it is relative to a landmark ("the cup next to the
laptop", "the one nearest me").

Nothing here knows what a word means: grounding/attributes.py learns that from a corpus. The
parse says which words modify the wanted thing (its head noun's modifiers, a place phrase such
as "on the left") and which words stand between it and a landmark. A landmark is a person (a
pronoun, a user's name, the robot) or a word that names a catalog object; the small parser often
hangs "nearest the glove" on the verb, so a relation is read from the words between the head
and the landmark rather than from the arcs alone.
"""
from __future__ import annotations

from functools import lru_cache

from spacy.tokens import Doc, Token

from grounding.attributes import ROBOT_WORDS
from grounding.catalog import load_catalog
from grounding.description import Reference, Relation
from grounding.targets import OTHER_PERSON_WORDS, SPEAKER_WORDS, resolve_person
from grounding.wordnet import wordnet
from nlu.lexicon import NEGATORS, PLACEHOLDERS

MODIFIER_DEPS = {"amod", "compound", "nmod", "advmod", "acomp", "npadvmod", "conj", "nummod",
                 "appos", "oprd", "attr", "dep"}
HEAD_DEPS = {"dobj", "ROOT", "attr", "pobj", "nsubj", "nsubjpass", "appos", "conj", "npadvmod",
             "oprd", "dative"}
NOMINAL = {"NOUN", "PROPN", "NUM", "ADJ", "PRON"}
GROUP_POS = {"NOUN", "PROPN", "ADJ"}
RECIPIENT_PREPS = frozenset({"to", "for"})   # "give it to me": the delivery person, not a landmark
POINTING = frozenset({"it", "this", "that", "these", "those"})
MAX_RELATION_WORDS = 5
CLAUSE_POS = {"AUX", "PRON", "CCONJ", "SCONJ"}  # and infinitives: "something to eat with"
PERSON_LEXFILE = "18"  # WordNet's noun.person: "daughter", "friend", "neighbour", "mum"
BODY_LEXFILE = "08"  # noun.body: "throat", "hands", "mouth"
ANIMAL_OR_BODY_LEXFILES = frozenset({BODY_LEXFILE, "05"})  # and noun.animal ("bunny")
MENTION_DEPS = {"nsubj", "nsubjpass", "dobj", "pobj", "dative", "poss", "appos", "conj"}  # arguments, not "Hand"


@lru_cache(maxsize=1)
def _object_words() -> frozenset[str]:
    """Words that can name a catalog object: its name, aliases and broader terms."""
    words = set()
    for item in load_catalog().items:
        for phrase in (item.name, *item.aliases, *item.hypernyms):
            words.update(phrase.lower().split())
    return frozenset(words)


def _is_person(token: Token, users: frozenset[str]) -> bool:
    lowered = token.lower_
    return (lowered in SPEAKER_WORDS or lowered in OTHER_PERSON_WORDS or lowered in users
            or lowered in ROBOT_WORDS or token.lemma_.lower() in ROBOT_WORDS)


def _names_object(token: Token) -> bool:
    return token.pos_ not in {"ADP", "DET", "VERB", "AUX"} and (
        token.lower_ in _object_words() or noun_form(token) in _object_words())


def _head(doc: Doc, users: frozenset[str]) -> Token | None:
    """The wanted thing: the first argument noun (or placeholder) that is not a person."""
    candidates = [t for t in doc if t.dep_ in HEAD_DEPS and t.pos_ in NOMINAL and not _is_person(t, users)
                  and not (t.pos_ == "ADJ" and t.dep_ == "pobj")  # "scared of the dark"
                  and (t.pos_ != "PRON" or t.lower_ in PLACEHOLDERS) and t.lower_ not in POINTING]
    nouns = [t for t in candidates if t.pos_ != "ADJ"]
    return (nouns or candidates or [None])[0]


def _landmark_groups(doc: Doc, start: int, users: frozenset[str]) -> list[tuple[int, int, bool]]:
    """(first, last, is a person) of each landmark phrase after token `start`: a person, or the
    end of a run of nouns and adjectives that names an object ("the hot dog", "nearest the cup")."""
    groups, i = [], start + 1
    while i < len(doc):
        if _is_person(doc[i], users) and doc[i].pos_ in {"PRON", "PROPN", "NOUN"}:
            groups.append((i, i, True))
        elif doc[i].pos_ in GROUP_POS:
            j = i
            while j + 1 < len(doc) and doc[j + 1].pos_ in GROUP_POS and not _is_person(doc[j + 1], users):
                j += 1
            if _names_object(doc[j]):
                first = j
                while first > i and (doc[first - 1].pos_ in {"NOUN", "PROPN"} or _names_object(doc[first - 1])):
                    first -= 1
                groups.append((first, j, False))
            i = j
        i += 1
    return groups


@lru_cache(maxsize=1)
def _object_names() -> frozenset[str]:
    return frozenset(n.lower() for item in load_catalog().items for n in (item.name, *item.aliases))


def _name_tokens(head: Token) -> list[Token]:
    """The head with the modifiers that make a catalog name with it ("hot dog", "red apple";
    but "orange" stays a colour in "the orange toy")."""
    parts = [c for c in head.lefts if c.dep_ in {"compound", "amod"}] + [head]
    for start in range(len(parts) - 1):
        if " ".join(t.lower_ for t in parts[start:-1]) + " " + head.lemma_.lower() in _object_names():
            return parts[start:]
    return [head]


def _infinitive(token: Token) -> bool:
    return token.tag_ == "VB" and token.i > 0 and token.nbor(-1).lower_ == "to"


def _relations(doc: Doc, head: Token | None, users: frozenset[str]) -> tuple[list[Relation], set[int]]:
    """Relations to landmarks after the head, and the tokens they use."""
    relations, used = [], set()
    boundary = head.i if head is not None else next((t.i for t in doc if t.dep_ == "ROOT"), 0)
    for first, last, person in _landmark_groups(doc, boundary, users):
        between = [t for t in doc[boundary + 1:first] if not (t.is_punct or t.pos_ == "DET")]
        boundary = last
        if not between or len(between) > MAX_RELATION_WORDS or any(
                t.pos_ in CLAUSE_POS or t.lower_ in NEGATORS or _infinitive(t) for t in between):
            continue  # "something to eat with, but not the fork": a clause, not a relation
        if person and between[-1].lower_ in RECIPIENT_PREPS and (
                between[-1].lower_ == "for" or len(between) == 1 or between[-2].pos_ not in {"ADJ", "ADV"}):
            continue  # "give it to me", "the red one for Furong"; not "closest to me"
        if [t.lower_ for t in between] == ["of"]:
            continue  # "a cup of tea": one noun phrase
        if not any(t.pos_ in {"ADP", "ADJ", "ADV"} or t.dep_ == "prep" for t in between):
            continue
        landmark = tuple(t.lower_ for t in doc[first:last + 1])
        relations.append(Relation(tuple(t.lower_ for t in between), landmark, person))
        used |= {t.i for t in between} | set(range(first, last + 1))
    return relations, used


def _pobj(prep: Token) -> Token | None:
    return next((c for c in prep.children if c.dep_ == "pobj"), None)


def _places(doc: Doc, head: Token | None, used: set[int], users: frozenset[str]) -> list[Token]:
    """Place phrases on the wanted thing or the main verb: a preposition whose object names no
    landmark and belongs to nobody ("on the left", "at the far end"; not "on my back", not
    "something to read on the train")."""
    found = []
    for token in doc:
        obj = _pobj(token) if token.pos_ == "ADP" else None
        if token.i in used or obj is None or obj.i in used or token.lower_ in RECIPIENT_PREPS \
                or _is_person(obj, users) or _names_object(obj) or token.head.i not in _anchors(doc, head) \
                or any(c.dep_ == "poss" for c in obj.children):
            continue
        found += [token, obj] + [c for c in obj.children if c.dep_ in {"amod", "compound"}]
    return found


def _anchors(doc: Doc, head: Token | None) -> set[int]:
    """Where a place phrase about the wanted thing hangs: on it, or on the main verb."""
    return {t.i for t in doc if t.dep_ == "ROOT"} | ({head.i, head.head.i} if head is not None else set())


def _kind(head: Token | None) -> str:
    """What the head is: nothing, a placeholder ("one"), an adjective ("the biggest"), a word
    naming a catalog object or kind ("fruit"), or another noun ("parcel", "ride")."""
    if head is None:
        return "none"
    if head.lower_ in PLACEHOLDERS:
        return "placeholder"
    if head.pos_ == "ADJ":
        return "adjective"
    return "name" if _names_object(head) else "noun"


def _modifiers(token: Token, used: set[int]) -> list[Token]:
    found = []
    for child in token.children:
        if child.i in used or child.is_punct or child.dep_ in {"det", "prep", "cc", "case", "neg"}:
            continue
        if child.dep_ == "relcl":  # "the one that is red"
            found += [c for c in child.children if c.dep_ in {"acomp", "attr", "oprd"} and c.i not in used]
            found += [m for c in child.children if c.dep_ in {"acomp", "attr"} for m in _modifiers(c, used)]
        elif child.dep_ in MODIFIER_DEPS and child.is_alpha:
            found += [child, *_modifiers(child, used)]
    return found


def references(doc: Doc, users: tuple[str, ...] = ()) -> Reference:
    user_set = frozenset(u.lower() for u in users)
    head = _head(doc, user_set)
    relations, used = _relations(doc, head, user_set)
    tokens: list[Token] = []
    if head is not None:
        tokens += [head] if head.pos_ == "ADJ" else []  # "the biggest": the adjective is the head
        tokens += _modifiers(head, used)
        tokens += [head] if head.lower_ not in PLACEHOLDERS and head.pos_ != "ADJ" else []
    tokens += _places(doc, head, used | {t.i for t in tokens}, user_set)
    name = _name_tokens(head) if head is not None and head.pos_ in {"NOUN", "PROPN"} \
        and head.lower_ not in PLACEHOLDERS else []
    if name and not _names_object(head):
        name = []  # "the parcel": a describing word, not a catalog name or kind
    tokens = [t for t in sorted(set(tokens), key=lambda t: t.i)  # a place's preposition says little
              if t.i not in used and t not in name and t.is_alpha and not _is_person(t, user_set)
              and t.lower_ not in PLACEHOLDERS and t.pos_ != "ADP"]
    noun_head = " ".join(noun_form(t) if t is head else t.lower_ for t in name) or None
    return Reference(words=tuple(t.lower_ for t in tokens),
                     lemmas=tuple(t.lemma_.lower() for t in tokens),
                     head=noun_head, relations=tuple(relations), head_kind=_kind(head))


def noun_form(token: Token) -> str:
    """A word's lemma, except a plural that names a thing of its own: "glasses" are spectacles
    and "scissors" one tool, where "apples" are apples and "strings" a string section."""
    lemma = token.lemma_.lower()
    if token.tag_ == "NNS" and token.is_alpha and token.lower_ != lemma and _own_plural(token.lower_, lemma):
        return token.lower_
    return lemma


@lru_cache(maxsize=4096)
def _own_plural(plural: str, singular: str) -> bool:
    """WordNet lists the plural as a word whose most frequent sense is a thing a hand can hold,
    of another kind than the singular's (glass is a substance) or with no singular at all."""
    if wordnet().lemma(plural) != plural:
        return False  # "apples": only the suffix rule finds it
    sense = wordnet().synsets(plural)[0]
    single = wordnet().synsets(singular)
    return sense.physical and (not single or single[0].lexfile != sense.lexfile)


@lru_cache(maxsize=4096)
def _lexfiles(lemma: str) -> tuple[str, ...]:
    """WordNet's lexicographer file of each noun sense of the word, most frequent first."""
    return tuple(s.lexfile for s in wordnet().synsets(lemma))


def _person_noun(lemma: str) -> bool:
    return PERSON_LEXFILE in _lexfiles(lemma)


def _third_person(token: Token, users: frozenset[str]) -> bool:
    """A person who is not at the table, mentioned as a noun phrase: "my daughter", "a friend of
    mine", "Tom". A word that names a catalog object ("the dog") is the object, not a person."""
    if token.dep_ not in MENTION_DEPS or _is_person(token, users) or _names_object(token):
        return False  # a user, a pronoun, the robot ("Robot, give her ...") or an object
    return token.pos_ == "PROPN" or token.pos_ == "NOUN" and _person_noun(token.lemma_.lower())


def owns_someone(token: Token, users: tuple[str, ...]) -> bool:
    """A user named as the one a person not at the table belongs to: "Furong's sister", "a friend
    of Furong's". A pet or a body part ("Furong's bunny", "Furong's mouth") is the user's own
    need: a word with an animal's or a body part's sense besides a person's is not a person."""
    owned = token.head if token.dep_ == "poss" else token.head.head if (
        token.dep_ == "pobj" and token.head.lower_ == "of") else None
    if owned is None or not _third_person(owned, frozenset(u.lower() for u in users)):
        return False
    lexfiles = set(_lexfiles(owned.lemma_.lower()))
    return owned.pos_ == "PROPN" or PERSON_LEXFILE in lexfiles and not lexfiles & ANIMAL_OR_BODY_LEXFILES


def body_owner(doc: Doc, users: tuple[str, ...], speaker: str) -> str | None:
    """Whose body the sentence says is in need ("now my throat is dry", "Furong's hands are
    freezing"): the one possessor of a body part, by WordNet's usual sense of the noun."""
    owners = set()
    for token in doc:
        if token.pos_ == "NOUN" and _lexfiles(token.lemma_.lower())[:1] == (BODY_LEXFILE,):  # its usual sense
            owners |= {antecedent(c, users, speaker) if c.lower_ in OTHER_PERSON_WORDS
                       else resolve_person(c.text, users, speaker) for c in token.children if c.dep_ == "poss"}
    owners.discard(None)
    return owners.pop() if len(owners) == 1 else None


def antecedent(pronoun: Token, users: tuple[str, ...], speaker: str) -> str | None:
    """Who "she" / "him" is: the nearest person the sentence mentions before it, a user ("Furong
    looks bored, give her a book") or someone not at the table, who leaves the speaker to receive
    ("my daughter is sad, give her the bear"); with no one before it, the other user at the table."""
    user_set = frozenset(u.lower() for u in users)
    for token in reversed(pronoun.doc[:pronoun.i]):
        if token.lower_ in user_set:
            return resolve_person(token.text, users, speaker)
        if _third_person(token, user_set):
            return speaker
    return resolve_person(pronoun.text, users, speaker)


def recipient(target: str | None, said: Reference, users: tuple[str, ...], speaker: str) -> str | None:
    """The delivery person, unless they were only named as a landmark ("the one closest to
    Furong" is for the speaker)."""
    landmarks = {resolve_person(r.landmark[-1], users, speaker) for r in said.relations if r.person}
    return None if target in landmarks else target
