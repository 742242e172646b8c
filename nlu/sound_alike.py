"""Misheard scene words, put right by sound and checked against the audio: "hand me a fort"
becomes "hand me a fork" when a fork is on the table and the clip fits "fork" well enough.

Candidates: each noun phrase of the transcript (spaCy's noun chunks, without determiners, and
each shorter tail of one: "yellow first bat", "first bat", "bat") is compared with the scene's
item names and aliases and the people's names by sound, espeak-ng's IPA (Piper's bundled
phonemiser). The distance is a phoneme edit distance where a vowel for a vowel, or a vowel more or
less, costs half (a recogniser swaps vowels far more than consonants), over the longer length;
the NEAREST scene words within MAX_DISTANCE make candidate sentences.

Check: the recogniser scores every candidate sentence against the clip (log P(text | audio),
nlu.speech.Transcriber.likelihoods). The scene lends its own words a prior, SCENE_PRIOR in log
units: a candidate replaces the transcript when its score plus the prior beats the transcript's
(plus the prior too if the transcript already names a scene word). The prior is the one with the
best MRR on the odd-numbered scenes of the spoken dev set (`handover voice-bench --set dev
--sweep`), tuned on nothing else.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, Iterable, Sequence

MAX_DISTANCE = 0.5
NEAREST = 3
SCENE_PRIOR = 4.0
VOWELS = set("aeiouyæɑɒɔəɚɛɜɝɪʊʌɐɘɵɤɯøœ")
NOT_SOUNDS = re.compile("[ˈˌː ‿-]")
NOT_NAMING = {"det", "poss"}      # "the", "my": not part of what a phrase names
Likelihoods = Callable[[Sequence[str]], Sequence[float]]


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
def phonemes(phrase: str) -> str:
    """The phrase's sounds as IPA letters, without stress, length or word breaks."""
    sentences = _phonemizer().phonemize("en-us", phrase.replace("-", " "))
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


@dataclass(frozen=True)
class Candidate:
    text: str       # the transcript with one phrase replaced
    heard: str      # that phrase as heard
    word: str       # the scene word in its place
    score: float    # log P(text | audio)


@dataclass(frozen=True)
class Hearing:
    """A transcript and the scene readings of it, scored against the clip."""
    text: str
    score: float
    names_scene: bool               # the transcript already has a scene word for a phrase
    candidates: tuple[Candidate, ...]

    def best(self, prior: float = SCENE_PRIOR) -> str:
        top = max(self.candidates, key=lambda c: c.score, default=None)
        own = self.score + (prior if self.names_scene else 0.0)
        return top.text if top is not None and top.score + prior > own else self.text


def phrases(text: str) -> list[tuple[int, int]]:
    """(start, end) of each noun phrase of `text` and of each shorter tail of it."""
    from nlu.parse import nlp

    spans = set()
    for chunk in nlp()(text).noun_chunks:
        words = [t for t in chunk if t.dep_ not in NOT_NAMING and t.pos_ not in ("PRON", "DET")]
        for i in range(len(words)):
            spans.add((words[i].idx, words[-1].idx + len(words[-1].text)))
    return sorted(spans)


class SoundAlike:
    """`hear(text, likelihoods)` scores the scene readings of a transcript; `correct` is its
    best one. `words` are the scene's names (items, aliases, people)."""

    def __init__(self, words: Iterable[str], prior: float = SCENE_PRIOR):
        words = sorted({w.strip() for w in words if w.strip()})
        # sounded out now: a missing phonemiser is reported when the voice is set up, not mid-chat
        self.sounds = {word: phonemes(word) for word in words}
        self.lowered = {w.lower() for w in words}
        self.prior = prior

    def nearest(self, heard: str) -> list[tuple[float, str]]:
        """The NEAREST scene words within MAX_DISTANCE of `heard`, by sound."""
        sound = phonemes(heard)
        near = sorted((distance(sound, s), w) for w, s in self.sounds.items() if w.lower() != heard.lower())
        return [(d, w) for d, w in near[:NEAREST] if d <= MAX_DISTANCE]

    def readings(self, text: str) -> tuple[list[tuple[str, str, str]], bool]:
        """(sentence, heard, word) for each scene word that sounds like a phrase of `text`, and
        whether `text` already names a scene word."""
        found, names_scene = [], False
        for start, end in phrases(text):
            heard = text[start:end]
            names_scene |= heard.lower() in self.lowered
            found += [(text[:start] + word + text[end:], heard, word) for _, word in self.nearest(heard)]
        return found, names_scene

    def hear(self, text: str, likelihoods: Likelihoods) -> Hearing:
        readings, names_scene = self.readings(text)
        scores = likelihoods([text] + [sentence for sentence, _, _ in readings])
        return Hearing(text, scores[0], names_scene,
                       tuple(Candidate(s, h, w, score) for (s, h, w), score in zip(readings, scores[1:])))

    def correct(self, text: str, likelihoods: Likelihoods) -> str:
        return self.hear(text, likelihoods).best(self.prior)


def for_scene(scene: Iterable[str], users: Iterable[str], prior: float = SCENE_PRIOR) -> SoundAlike:
    """A SoundAlike for the scene's items (names and aliases) and the people at the table."""
    from grounding.catalog import load_catalog

    catalog = load_catalog()
    items = [w for name in scene for item in [catalog.item(name)] for w in (item.name, *item.aliases)]
    return SoundAlike(items + list(users), prior)
