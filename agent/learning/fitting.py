"""Fitting the ranker's signal weights and calibrating the clarification policy.

Weights: a pairwise logistic model (an acceptable object vs. another one in the same scene).
Honest numbers come from cross-validation grouped by sentence, so the same sentence in two
scenes never sits on both sides of a split. The "nothing fits" floor comes from the labelled
requests. The candidate sets are split conformal sets calibrated on the dev requests; their
default level comes from the simulated dev dialogues (corpora/episodes/dev.jsonl), and so does
the lead at which a confident request is handed over without asking (with the dev requests).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import partial

import numpy as np
from sklearn.linear_model import LogisticRegression
from sklearn.model_selection import GroupKFold

from agent.dialogue.decision import Action
from agent.dialogue.manager import Learned
from agent.dialogue.policy import Policy, Proposal, lead_of
from agent.evaluation.requests import Analysis, CaseResult, score
from agent.evaluation.simulated_user import run_episode, summarise
from agent.evaluation.sweep import each, grounding_caches, sweep
from grounding.ground import GroundingModel
from grounding.ranking import standardise
from nlu import model as nlu_model
from nlu.understanding import RequestType

MAX_PAIRS_PER_CASE = 40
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
class LevelTradeOff:
    """The simulated dev dialogues at one conformal level."""
    level: float
    width: float            # the candidate set's width at this level
    successes: int
    mean_proposals: float
    question_rate: float
    mean_turns: float


CONFIDENCE_LEVELS = (0.8, 0.85, 0.9, 0.925, 0.95, 0.96, 0.97, 0.98, 0.99)


@dataclass(frozen=True)
class LevelChoice:
    level: float
    table: list[LevelTradeOff]
    first_proposals: list[Proposal]   # the dialogues' first yes/no proposals at the chosen level


def calibrate_confidence(episodes, learned: Learned, progress=None, jobs: int = 1,
                         backend: str = "loky") -> LevelChoice:
    """The default level: the one whose simulated dev dialogues reach the most goals in the
    fewest turns of the person (a question costs what it costs: the turn its answer takes),
    fewer questions breaking ties; a level whose set would be every object that fits (too many
    wanted objects would not fit on their own to reach it) is no choice. Every (level, episode)
    is one case of the sweep."""
    cases = [(level, episode) for level in CONFIDENCE_LEVELS for episode in episodes]
    work = partial(each, partial(_episode_at, learned), description="calibrating the confidence level")
    outcomes = list(sweep(work, cases, jobs, backend, progress, warm=_models_on_disk))
    table, by_level = [], {}
    for i, level in enumerate(CONFIDENCE_LEVELS):
        by_level[level] = outcomes[i * len(episodes):(i + 1) * len(episodes)]
        summary = summarise(by_level[level])
        table.append(LevelTradeOff(level, learned.policy.at_confidence(level).choice_gap, summary.successes,
                                   summary.mean_proposals, summary.mean_questions, summary.mean_turns))
    best = min((t for t in table if t.width < math.inf), key=lambda t: (-t.successes, round(t.mean_turns, 3), t.question_rate))
    return LevelChoice(best.level, table, [r.first for r in by_level[best.level] if r.first is not None])


def _episode_at(learned: Learned, case):
    level, episode = case
    return run_episode(episode, learned.at_confidence(level))


HAND_OVER_THRESHOLDS = tuple(i / 4 for i in range(25))   # leads 0 to 6, standardised units
HAND_OVER_MARGIN = 0.5   # above the largest lead of a wrong proposal on dev: held-out leads vary
REQUEST_KINDS = (RequestType.CLEAR, RequestType.VAGUE, RequestType.FEELING, None)


@dataclass(frozen=True)
class HandOverPoint:
    """The confident hand-over rule at one lead threshold, for one request type: the first
    proposals of the dev requests and of the simulated dev dialogues that it would hand over
    wrongly, and the confirmations ("yes", a turn of the person each) it saves."""
    kind: RequestType | None
    threshold: float
    wrong_requests: int
    saved_requests: int
    wrong_dialogues: int
    saved_dialogues: int

    @classmethod
    def of(cls, record: dict) -> "HandOverPoint":
        kind = record["kind"]
        return cls(**{**record, "kind": RequestType(kind) if kind is not None else None})

    @property
    def wrong(self) -> int:
        return self.wrong_requests + self.wrong_dialogues

    @property
    def saved(self) -> int:
        return self.saved_requests + self.saved_dialogues


def request_proposals(results: list[CaseResult], policy: Policy) -> list[Proposal]:
    """The dev requests whose first move is a yes/no proposal: its lead, whether the object is
    acceptable and for the right person, and the request's type as the classifier says it."""
    proposals = []
    for result in results:
        move = result.first_move(policy)
        if move.action is Action.PROPOSE:
            item = move.items[0]
            proposals.append(Proposal(lead_of(result.ranked, item),
                                      item in result.analysis.case.expected and result.place_ok,
                                      result.analysis.request.kind))
    return proposals


def hand_over_curve(requests: list[Proposal], dialogues: list[Proposal]) -> list[HandOverPoint]:
    def count(proposals, kind, threshold, right):
        return sum(p.kind == kind and p.lead >= threshold and p.right is right for p in proposals)
    return [HandOverPoint(kind, t, count(requests, kind, t, False), count(requests, kind, t, True),
                          count(dialogues, kind, t, False), count(dialogues, kind, t, True))
            for kind in REQUEST_KINDS for t in HAND_OVER_THRESHOLDS]


def hand_over_lead(requests: list[Proposal], dialogues: list[Proposal]) -> float:
    """The lead from which a clear request's first proposal is handed over at once (only clear
    requests are, Policy.confident): the lowest that would have handed nothing over wrongly on dev
    (so the one that saves the most turns with none wrong), plus a margin; never, with no clear
    proposals. The other types' curves are still drawn, to show why they are always confirmed."""
    proposals = [p for p in requests + dialogues if p.kind is RequestType.CLEAR]
    wrong = [p.lead for p in proposals if not p.right]
    return max(wrong, default=0.0) + HAND_OVER_MARGIN if proposals else math.inf


def with_nonconformity(learned: Learned, scores: tuple[float, ...]) -> Learned:
    """`learned` with the conformal calibration scores of the dev requests."""
    return replace(learned, policy=replace(learned.policy, nonconformity=tuple(sorted(scores))))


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
