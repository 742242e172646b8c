"""Misspelt object words ("bananna", "sissors", "ornage"), read against the catalog's names and
aliases; and what kind of thing an object word names (WordNet): "veg" names the carrot, and a
"hammer" is nothing the catalog has.

An item word is corrected only when it is no word the agent knows (the catalog's names, aliases
and knowledge, the training corpus's words) and one object word is within one edit of it (two for
long words), counting a swap of two neighbouring letters as one edit (rapidfuzz's optimal string
alignment distance). A word GloVe has must also be far rarer than that object word (a noisy
channel: "banan", row 253,839 of GloVe's frequency order, is a typed "banana", row 10,705; "class"
is no misspelt "glass"). Only unknown item words are looked up, in a few hundred words.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, replace
from functools import lru_cache

from rapidfuzz import process
from rapidfuzz.distance import OSA

from grounding.catalog import load_catalog
from grounding.embeddings import word_vectors
from grounding.wordnet import PLANT, wordnet
from nlu.model import NluModel
from nlu.understanding import Kind, Understanding

MIN_LENGTH = 5        # shorter words are one edit from too many others ("cap", "cup")
LONG_WORD = 9         # from this length two edits are still a misspelling
# A word GloVe has is read as an object word one edit away only when it is this many times rarer:
# a slip of the keyboard is then likelier than the rare word ("bowel" for "bowl", not "cap" for "cup").
RARER = 20


@dataclass(frozen=True)
class Vocabulary:
    object_words: frozenset[str]   # what a misspelt word may be read as
    known: frozenset[str]          # the catalog's and the request corpus's words


@lru_cache(maxsize=1)
def _catalog_words() -> tuple[frozenset[str], frozenset[str], frozenset[str]]:
    """The words of the catalog's names and aliases, of its hypernyms, and of its knowledge."""
    labels, hypernyms, knowledge = set(), set(), set()
    for item in load_catalog().items:
        for label in (item.name, *item.aliases):
            labels.update(label.lower().split())
        for hypernym in item.hypernyms:
            hypernyms.update(hypernym.lower().split())
        for phrase in (*item.uses, *item.needs, item.description):
            knowledge.update(w.strip(".,'").lower() for w in phrase.split())
    return frozenset(labels), frozenset(hypernyms), frozenset(knowledge)


@lru_cache(maxsize=2)  # a manager per session: the corpus's words are gathered once
def vocabulary(model: NluModel) -> Vocabulary:
    """The catalog's words, and the words of the request corpus the utterance classifier saw."""
    labels, hypernyms, knowledge = _catalog_words()
    corpus = {name[2:] for name in model.intent.named_steps["dictvectorizer"].vocabulary_ if name.startswith("w:")}
    return Vocabulary(labels, labels | hypernyms | knowledge | corpus)


def corrected(u: Understanding, vocabulary: Vocabulary) -> Understanding:
    """The understanding with misspelt item words read as the object words they are closest to."""
    item = u.item
    # the lemma first ("bananna"), then the word as typed: an unknown "sissors" is lemmatised
    # to "sissor", two edits from "scissors" where the typed word is one
    typed = dict(zip(item.words, item.said))
    fixes = {w: closest(w, vocabulary) or closest(typed.get(w, w), vocabulary) for w in item.words}
    fixes = {w: fix for w, fix in fixes.items() if fix is not None}
    if not fixes:
        return u
    typed_fixes = {typed.get(w, w): fix for w, fix in fixes.items()}
    phrase = " ".join(fixes.get(w, typed_fixes.get(w, w)) for w in item.phrase.split())
    # an object's name is a request, as understand() reads "the bottle please" ("the bowel please")
    kind = Kind.REQUEST if u.kind is Kind.YES else u.kind
    return replace(u, kind=kind, item=replace(item, words=tuple(fixes.get(w, w) for w in item.words),
                                   lemmas=tuple(fixes.get(w, w) for w in item.lemmas), phrase=phrase,
                                   head=fixes.get(item.head, item.head)),
                   asked=tuple(fixes.get(w, typed_fixes.get(w, w)) for w in u.asked),
                   mentioned=tuple(fixes.get(w, typed_fixes.get(w, w)) for w in u.mentioned))


def corrected_text(text: str, vocabulary: Vocabulary) -> str:
    """The text with each misspelt object word written as the word it is closest to ("banan for
    me pls" -> "banana for me pls"), for a sentence the tagger found nothing wanted in."""
    return re.sub(r"[A-Za-z]+", lambda m: closest(m.group().lower(), vocabulary) or m.group(), text)


def closest(word: str, vocabulary: Vocabulary) -> str | None:
    """The object word `word` is a misspelling of, when one clearly is (see the module's note)."""
    if len(word) < MIN_LENGTH or not word.isalpha() or word in vocabulary.known:
        return None
    allowed = 2 if len(word) >= LONG_WORD else 1
    close = process.extract(word, vocabulary.object_words, scorer=OSA.distance, score_cutoff=allowed, limit=2)
    if not close or len(close) > 1 and close[1][1] == close[0][1]:
        return None  # nothing close, or two words equally close: no guess
    best = close[0][0]
    vectors = word_vectors()
    rank, best_rank = vectors.frequency_rank(word), vectors.frequency_rank(best)
    if rank is not None and (best_rank is None or rank < RARER * best_rank):
        return None  # a word in its own right
    return best


# -- what kind of thing a word names (WordNet) --------------------------------------------------
@lru_cache(maxsize=1024)
def _kinds(name: str) -> frozenset[int]:
    """The WordNet sense an object called `name` (or its last word: "sports ball") has, as
    grounding/knowledge.py picks it (the first thing one can hold, not the plant: the banana on a
    table is the fruit), and every sense above it: a carrot is a root vegetable, a vegetable, ..."""
    wn = wordnet()
    things = [s for s in wn.synsets(name if wn.lemma(name) else name.split()[-1]) if s.physical]
    things = [s for s in things if s.lexfile != PLANT] or things
    found: set[int] = set()
    todo = [s.offset for s in things[:1]]
    while todo:
        offset = todo.pop()
        if offset not in found:
            found.add(offset)
            todo += wn.synset(offset, "n").hypernyms
    return frozenset(found)


@lru_cache(maxsize=4096)
def _senses(word: str, usual: bool = False) -> frozenset[int]:
    things = [s.offset for s in wordnet().synsets(word) if s.physical]
    return frozenset(things[:1] if usual else things)


def kinds_of(word: str, names: tuple[str, ...], usual: bool = False) -> tuple[str, ...]:
    """The objects (by catalog name, with their aliases) that are a kind of what the word names:
    "veg" names the carrot, "fruit" the banana; a word for no thing names none. `usual`: in the
    word's most frequent sense of a thing only (a "toy" is no toy dog)."""
    senses = _senses(word, usual)
    catalog = load_catalog()
    return tuple(name for name in names if senses and any(
        senses & _kinds(label) for label in (name, *catalog.item(name).aliases)))


def other_thing(words: tuple[str, ...], head: str | None, names: tuple[str, ...]) -> bool:
    """Whether the words ask for a thing the catalog has nothing of ("a hammer", "a pillow"): the
    head's usual sense is a thing one can hold and is not said in what the catalog knows of the
    objects `names` ("a drink" is what a bottle is for), and no word names a catalog object or a
    kind some catalog object is ("veg"). The other words may be said there: "reading" of "my
    reading glasses" is what a book is for, and the glasses are still not here."""
    if head is None or not _first_is_thing(head):
        return False
    labels, _, _ = _catalog_words()
    catalog = load_catalog()
    knowledge = {w.strip(".,'").lower() for name in names for item in (catalog.item(name),)
                 for phrase in (*item.uses, *item.needs, item.description, *item.hypernyms) for w in phrase.split()}
    return head not in knowledge and not any(w in labels or kinds_of(w, catalog.names, usual=True) for w in words)


def _first_is_thing(word: str) -> bool:
    senses = wordnet().synsets(word)
    return bool(senses) and senses[0].physical


def names_no_thing(word: str) -> bool:
    """Whether WordNet knows the word and its usual sense is no thing one can hold (the "fix" of
    "a sugar fix", an "idea")."""
    return bool(wordnet().synsets(word)) and not _first_is_thing(word)


def nearest_kind(word: str, names: tuple[str, ...]) -> str | None:
    """The one object of `names` most like what the word names by WordNet's kinds (a fork is
    cutlery as a spoon is, a bowl only a utensil): the one sharing most kinds above it, if one does."""
    kinds = _kinds(word)
    shared = sorted(((len(kinds & _kinds(name)), name) for name in names), reverse=True)
    if not shared or not shared[0][0] or len(shared) > 1 and shared[1][0] == shared[0][0]:
        return None
    return shared[0][1]
