"""Fitting the ranker's signal weights and calibrating the clarification policy on labelled cases.

Weights: a pairwise logistic model (an acceptable object vs. another one in the same scene).
Honest numbers come from cross-validation grouped by sentence, so the same sentence in two
scenes never sits on both sides of a split.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from sklearn.linear_model import LogisticRegression
from sklearn.model_selection import GroupKFold

from agent.evaluate import Analysis, score
from agent.policy import Policy
from grounding.ranking import standardise

MAX_PAIRS_PER_CASE = 40
# A choice question is worth asking when it saves a wrong first proposal about one time in
# seven or more: both cost the person a turn, and a wrong guess also costs a "no".
QUESTION_COST = 0.15
UTILITY_TOLERANCE = 0.002  # the curve is flat near its top: take the fewest questions there
FLOOR_QUANTILE = 0.03  # at most 3% of answerable requests would be told "nothing fits"


def _pairs(analyses: list[Analysis], rng: np.random.Generator) -> np.ndarray:
    rows = []
    for analysis in analyses:
        mask = analysis.expected_mask
        if not mask.any() or mask.all():
            continue
        positives, negatives = analysis.features[mask], analysis.features[~mask]
        pairs = (positives[:, None, :] - negatives[None, :, :]).reshape(-1, positives.shape[1])
        if len(pairs) > MAX_PAIRS_PER_CASE:
            pairs = pairs[rng.choice(len(pairs), MAX_PAIRS_PER_CASE, replace=False)]
        rows.append(pairs)
    return np.concatenate(rows)


def fit_weights(analyses: list[Analysis], seed: int = 0) -> np.ndarray:
    pairs = _pairs(analyses, np.random.default_rng(seed))
    x = np.concatenate([pairs, -pairs])
    y = np.concatenate([np.ones(len(pairs)), np.zeros(len(pairs))])
    model = LogisticRegression(fit_intercept=False, C=1.0, max_iter=5000).fit(x, y)
    return model.coef_[0]


def cross_validated_rr(analyses: list[Analysis], folds: int = 5) -> list[float]:
    """Each case's RR under weights fitted without any case that shares its sentence."""
    groups = [a.case.text.lower().strip() for a in analyses]
    rrs = [0.0] * len(analyses)
    for train, test in GroupKFold(n_splits=folds).split(analyses, groups=groups):
        weights = fit_weights([analyses[i] for i in train])
        for i in test:
            rrs[i] = score(analyses[i], weights).rr
    return rrs


@dataclass(frozen=True)
class TradeOff:
    gap: float
    question_rate: float
    first_offer_success: float


def standardised(analysis: Analysis, weights: np.ndarray) -> np.ndarray:
    """The candidates' scores on the catalog-standardised scale the dialogue uses."""
    return standardise(analysis.catalog_features @ weights)[analysis.rows]


def trade_off(analyses: list[Analysis], weights: np.ndarray, gaps: list[float]) -> list[TradeOff]:
    """For each gap: how often the agent would ask, and how often its first offer succeeds."""
    rows = []
    for analysis in analyses:
        scores = standardised(analysis, weights)
        order = np.argsort(-scores)
        hits = analysis.expected_mask[order]
        gap = scores[order[0]] - scores[order[1]] if len(scores) > 1 else float("inf")
        rows.append((gap, bool(hits[0]), bool(hits[:2].any())))
    table = []
    for threshold in gaps:
        asks = [gap < threshold for gap, _, _ in rows]
        success = [top2 if ask else top1 for ask, (_, top1, top2) in zip(asks, rows)]
        table.append(TradeOff(threshold, sum(asks) / len(rows), sum(success) / len(rows)))
    return table


def calibrate(analyses: list[Analysis], weights: np.ndarray) -> tuple[Policy, list[TradeOff]]:
    gaps = [round(g, 3) for g in np.linspace(0.0, 1.0, 41)]
    table = trade_off(analyses, weights, gaps)
    utility = [t.first_offer_success - QUESTION_COST * t.question_rate for t in table]
    best = next(t for t, u in zip(table, utility) if u >= max(utility) - UTILITY_TOLERANCE)
    return Policy(choice_gap=best.gap, nothing_fits_below=nothing_fits_floor(analyses, weights)), table


def nothing_fits_floor(analyses: list[Analysis], weights: np.ndarray) -> float:
    """The standardised score below which the best object is unlikely to be wanted."""
    best = [standardised(a, weights)[a.expected_mask].max() for a in analyses if a.expected_mask.any()]
    return float(np.quantile(best, FLOOR_QUANTILE))


def floor_detection(analyses: list[Analysis], weights: np.ndarray, floor: float) -> float:
    """Share of requests, with every acceptable object removed, that the floor catches."""
    caught = [standardised(a, weights)[~a.expected_mask].max() < floor
              for a in analyses if (~a.expected_mask).any()]
    return sum(caught) / max(len(caught), 1)
