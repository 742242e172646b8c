"""Language fused with other evidence about which object is meant (Matuszek et al. Eq. 9-10).

Every modality says, per scene object, how likely it is the one meant: language
(grounding.ranking.Ranking.probabilities), pointing (grounding.gesture), perceived attributes.
Below a floor epsilon a value is raised to it (Eq. 9), so a modality that says nothing about an
object does not veto it, and the floored values add up (Eq. 10). The result is a Ranking again,
so the dialogue manager's policy reads it as it reads a language ranking.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from grounding.ranking import Ranking

# Calibrated with the gesture width on corpora/dev/gesture_tune.jsonl
# (`handover eval corpora/dev/gesture_tune.jsonl --calibrate`): fused top-1 is flat from 0.01
# to 0.05 and 0.003 lower at 0.1. Matuszek et al. used 0.2 and found it insensitive too.
EPSILON = 0.01


@dataclass(frozen=True)
class Evidence:
    """One modality's probability, per object, that the object is the one meant."""
    source: str                      # "gesture", "attributes": for display
    items: tuple[str, ...]
    probabilities: tuple[float, ...]

    def of(self, names: Sequence[str]) -> np.ndarray:
        """The probabilities of these objects, 0 for an object this evidence does not cover."""
        by_name = dict(zip(self.items, self.probabilities))
        return np.array([by_name.get(name, 0.0) for name in names])


def floored_sum(language: np.ndarray, others: Sequence[np.ndarray], epsilon: float = EPSILON) -> np.ndarray:
    """k = max(r, eps) + sum of max(h, eps) (Eq. 9-10), elementwise: rows may be cases or draws."""
    k = np.maximum(language, epsilon)
    for h in others:
        k = k + np.maximum(h, epsilon)
    return k


def fuse(language: Ranking, evidence: Sequence[Evidence], epsilon: float = EPSILON) -> Ranking:
    """k_o = max(r_o, eps) + sum over the other modalities of max(h_o, eps), best first.

    The fused probabilities are k normalised over the candidates. The scores stay in the
    language ranking's units: log-probability plus the language scores' log-sum-exp, which
    gives back the language scores exactly when the fused distribution equals the language
    one (its probabilities are the softmax of its scores), so score gaps keep their meaning.
    """
    if not evidence or not language.items:
        return language
    names = language.items
    k = floored_sum(np.array(language.probabilities), [source.of(names) for source in evidence], epsilon)
    q = k / k.sum()
    scores = np.array(language.scores)
    offset = scores.max() + np.log(np.exp(scores - scores.max()).sum())
    order = np.argsort(-k, kind="stable")  # ties keep the language order
    return Ranking(tuple(names[i] for i in order), tuple(float(np.log(q[i]) + offset) for i in order),
                   tuple(float(q[i]) for i in order))

