"""Misheard object words, put right by sound: a noun in a transcript that sounds like a word of
the scene's item names (or the people's names) but is not one becomes that word, e.g. "hand me
a fort" -> "hand me a fork" when a fork is on the table.

Sound is espeak-ng's IPA (Piper's bundled phonemiser, in the voice extra); two words' distance
is a phoneme edit distance where a vowel for a vowel, or a vowel more or less, costs half (a
recogniser swaps vowels far more than consonants), over the longer word's length. Only the head
nouns of determined noun phrases are candidates (spaCy's parse: "the cape", "a fort"), as
a request names a thing; verbs, small words and bare nouns ("today", "at school") stay as heard.
THRESHOLD is the one with the best MRR on the odd-numbered scenes of the spoken dev set
(`handover voice-bench --set dev --sweep`), tuned on nothing else.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable

THRESHOLD = 0.25
VOWELS = set("aeiouyæɑɒɔəɚɛɜɝɪʊʌɐɘɵɤɯøœ")
NOT_SOUNDS = re.compile("[ˈˌː ‿-]")
NOUNS = {"NOUN", "PROPN"}
DETERMINED = {"det", "poss"}   # "the cola", "my brolly": how a request names a thing
WORD = re.compile(r"[A-Za-z][A-Za-z']*")


@dataclass(frozen=True)
class Snap:
    heard: str
    word: str
    distance: float


@lru_cache(maxsize=1)
def _phonemizer():
    from nlu.speech import SpeechUnavailable
    try:
        from piper.phonemize_espeak import EspeakPhonemizer
    except ImportError:
        raise SpeechUnavailable("piper-tts (its phonemiser) is not installed: install the voice extra "
                                "(pip install -e '.[voice]' or make voice)") from None
    return EspeakPhonemizer()


@lru_cache(maxsize=4096)
def phonemes(word: str) -> str:
    """The word's sounds as IPA letters, without stress, length or word breaks."""
    sentences = _phonemizer().phonemize("en-us", word)
    return NOT_SOUNDS.sub("", "".join("".join(s) for s in sentences))


def distance(a: str, b: str) -> float:
    """Edit distance between two phoneme strings (a vowel for a vowel, or a vowel added or
    dropped, 0.5; any other change 1), over the longer one's length: 0 for the same sounds."""
    if not a or not b:
        return 1.0

    def gap(p: str) -> float:
        return 0.5 if p in VOWELS else 1.0

    previous = [0.0]
    for y in b:
        previous.append(previous[-1] + gap(y))
    for x in a:
        current = [previous[0] + gap(x)]
        for j, y in enumerate(b, 1):
            swap = 0.0 if x == y else 0.5 if x in VOWELS and y in VOWELS else 1.0
            current.append(min(previous[j] + gap(x), current[j - 1] + gap(y), previous[j - 1] + swap))
        previous = current
    return previous[-1] / max(len(a), len(b))


def vocabulary(phrases: Iterable[str]) -> tuple[str, ...]:
    """The content words of names like "tennis racket" or "cup of tea" (no "of")."""
    from spacy.lang.en.stop_words import STOP_WORDS

    words = {w.lower() for phrase in phrases for w in WORD.findall(phrase)}
    return tuple(sorted(w for w in words if w not in STOP_WORDS and len(w) > 2))


class SoundAlike:
    """`correct(text)` puts the scene's words where the transcript has nouns that sound like them.
    `known` are words left alone (the catalog's, so an object not on the table keeps its name)."""

    def __init__(self, words: Iterable[str], known: Iterable[str] = (), threshold: float = THRESHOLD):
        self.words = vocabulary(words)
        self.known = set(self.words) | set(vocabulary(known))
        self.sounds = {word: phonemes(word) for word in self.words}
        self.threshold = threshold

    def nearest(self, heard: str) -> Snap | None:
        """The scene word that sounds most like `heard`, if within the threshold."""
        sound = phonemes(heard)
        best = min(((distance(sound, s), w) for w, s in self.sounds.items()), default=None)
        if best is None or best[0] > self.threshold:
            return None
        return Snap(heard, best[1], best[0])

    def snaps(self, text: str) -> list[tuple[int, int, Snap]]:
        """(start, end, snap) for each noun of `text` that should be a scene word."""
        from nlu.parse import nlp

        found = []
        for token in nlp()(text):
            word = token.text.lower()
            if (token.pos_ not in NOUNS or not WORD.fullmatch(token.text) or token.is_stop
                    or not any(child.dep_ in DETERMINED for child in token.children)
                    or word in self.known or token.lemma_.lower() in self.known):
                continue
            snap = self.nearest(word)
            if snap is not None:
                found.append((token.idx, token.idx + len(token.text), snap))
        return found

    def correct(self, text: str) -> str:
        for start, end, snap in reversed(self.snaps(text)):
            text = text[:start] + snap.word + text[end:]
        return text


def for_scene(scene: Iterable[str], users: Iterable[str], threshold: float = THRESHOLD) -> SoundAlike:
    """A SoundAlike for the scene's items (names and aliases) and the people at the table; every
    word the catalog knows (names, aliases, kinds, uses, needs, descriptions) is left as heard."""
    from grounding.catalog import load_catalog

    catalog = load_catalog()
    words = [w for name in scene for item in [catalog.item(name)] for w in (item.name, *item.aliases)]
    known = [w for item in catalog.items
             for w in (item.name, *item.aliases, *item.hypernyms, *item.uses, *item.needs, item.description)]
    return SoundAlike(words + list(users), known, threshold)
