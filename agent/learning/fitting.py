"""Fitting the ranker's signal weights and calibrating the clarification policy.

Weights: a pairwise logistic model (an acceptable object vs. another one in the same scene).
Honest numbers come from cross-validation grouped by sentence, so the same sentence in two
scenes never sits on both sides of a split. The "nothing fits" floor comes from the labelled
requests; the choice-question gap from simulated dialogues (corpora/episodes/dev.jsonl).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import partial

import numpy as np
from sklearn.linear_model import LogisticRegression
from sklearn.model_selection import GroupKFold

from agent.dialogue.manager import Learned
from agent.evaluation.requests import Analysis, score
from agent.evaluation.simulated_user import run_episode, summarise
from agent.evaluation.sweep import each, grounding_caches, sweep
from grounding.ground import GroundingModel
from grounding.ranking import standardise
from nlu import model as nlu_model

MAX_PAIRS_PER_CASE = 40
# A choice question is worth asking when it saves a wrong first proposal about one time in
# seven or more: both cost the person a turn, and a wrong guess also costs a "no".
QUESTION_COST = 0.15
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
            rrs[i] = score(analyses[i], GroundingModel(weights)).rr
    return rrs


def standardised(analysis: Analysis, weights: np.ndarray) -> np.ndarray:
    """The candidates' scores on the catalog-standardised scale the dialogue uses."""
    return standardise(analysis.catalog_features @ weights)[analysis.rows]


@dataclass(frozen=True)
class DialogueTradeOff:
    gap: float
    mean_proposals: float
    question_rate: float


EPISODE_GAPS = tuple(round(g, 2) for g in np.linspace(0.0, 1.0, 11))


def calibrate_choice_gap(episodes, learned: Learned, progress=None, jobs: int = 1,
                         backend: str = "loky") -> tuple[float, list[DialogueTradeOff]]:
    """The gap from simulated dialogues, where each person wants one particular object (the
    labelled requests accept any suitable one, so there a question rarely pays), each question
    costing QUESTION_COST proposals. Every (gap, episode) is one case of the sweep."""
    cases = [(gap, episode) for gap in EPISODE_GAPS for episode in episodes]
    work = partial(each, partial(_episode_at, learned), description="calibrating the choice gap")
    outcomes = list(sweep(work, cases, jobs, backend, progress, warm=_models_on_disk))
    table = []
    for i, gap in enumerate(EPISODE_GAPS):
        summary = summarise(outcomes[i * len(episodes):(i + 1) * len(episodes)])
        table.append(DialogueTradeOff(gap, summary.mean_proposals, summary.mean_questions))
    # widen the gap while each step's extra questions pay for themselves in proposals saved:
    # stopping at the first step that does not keeps the choice clear of the noisy flat tail
    chosen = table[0]
    for wider in table[1:]:
        saved = chosen.mean_proposals - wider.mean_proposals
        if saved < QUESTION_COST * (wider.question_rate - chosen.question_rate):
            break
        chosen = wider
    return chosen.gap, table


def _episode_at(learned: Learned, case):
    gap, episode = case
    return run_episode(episode, learned.with_choice_gap(gap))


def _models_on_disk() -> None:
    """What calibration's workers read from the cache beyond the Learned they are given."""
    grounding_caches()
    nlu_model.load()


def nothing_fits_floor(analyses: list[Analysis], weights: np.ndarray) -> float:
    """The standardised score below which the best object is unlikely to be wanted."""
    best = [standardised(a, weights)[a.expected_mask].max() for a in analyses if a.expected_mask.any()]
    return float(np.quantile(best, FLOOR_QUANTILE))


def floor_detection(analyses: list[Analysis], weights: np.ndarray, floor: float) -> float:
    """Share of requests, with every acceptable object removed, that the floor catches."""
    caught = [standardised(a, weights)[~a.expected_mask].max() < floor
              for a in analyses if (~a.expected_mask).any()]
    return sum(caught) / max(len(caught), 1)
