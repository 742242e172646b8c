"""The one grounding function: what was said about one request, the table as the agent sees it
and any pointing gesture -> the Ranking of the scene's objects.

The dialogue manager, `handover eval`, the report, the benches and the simulated users all rank
through ground(); none of them ranks on its own.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np

from grounding.attributes import WordModel, attribute_ranking
from grounding.fusion import Evidence, fuse
from grounding.ranking import Query, Ranking, rank
from grounding.view import SceneView


@dataclass(frozen=True)
class GroundingModel:
    """The learned parameters grounding is given (agent/learning builds them)."""
    weights: np.ndarray              # the ranker's signal weights, one per ranking.FEATURES
    words: WordModel | None = None   # attribute and place words; None: words of the item only


def ground(queries: Sequence[Query], scene: tuple[str, ...], model: GroundingModel, speaker: str,
           look: Callable[[], SceneView | None] | None = None, excluded: frozenset[str] = frozenset(),
           pointed: Evidence | None = None, person_prior: Mapping[str, float] | None = None) -> Ranking:
    """Eq. 4 over the request's utterances; re-ranked by what the latest describing utterance
    says about attributes and places ("the red one", "no, the one next to the laptop"), with the
    utterances that describe nothing as the prior ("I want fruit" ... "the yellow one"); fused
    with the pointing gesture's evidence. `look` gives the table as seen, only when a describing
    utterance needs it (None: the objects cannot be laid out, words alone). `person_prior` shifts
    the words' scores per object (what the speaker meant before), before the gesture is fused in."""
    language = rank(list(queries), scene, model.weights, excluded)
    words = model.words
    heard = [words is not None and words.heard(q.reference) for q in queries]
    view = look() if any(heard) and look is not None else None
    if view is not None:
        plain = [q for q, h in zip(queries, heard) if not h]
        prior = rank(plain, scene, model.weights, excluded) if plain else None
        latest = [q.reference for q, h in zip(queries, heard) if h][-1:]
        language = attribute_ranking(words, latest, language, view.objects, view.people, speaker,
                                     model.weights, prior) or language
    if person_prior:
        language = language.shifted(person_prior)
    return fuse(language, [pointed] if pointed is not None else [])
