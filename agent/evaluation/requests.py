"""`handover eval`: slot accuracy (li2021 Eq. 5) and MRR (Eq. 6-7) per request type, side by
side with the whole-sentence MiniLM baseline."""
from __future__ import annotations

import json
import math
import zlib
from dataclasses import dataclass
from functools import lru_cache
from typing import Mapping

import numpy as np
from rich.progress import Progress

from agent.dialogue.decision import Action
from agent.dialogue.manager import next_move, opening_request, query_of
from agent.dialogue.policy import Move, Opening, Policy, opening_of
from agent.dialogue.state import RequestState
from agent.dialogue.world_view import layout_view, seen_layout
from agent.evaluation.cases import EvalCase
from grounding.attributes import WordModel
from grounding.embeddings import embed_ahead, prefetch
from grounding.fusion import Evidence
from grounding.gesture import pointed
from grounding.ground import GroundingModel, ground
from grounding.object_index import object_index
from grounding.ranking import Ranking, baseline_scores, catalog_evidence
from grounding.store import write_atomic
from nlu import Understanding, understand
from nlu.parse import AHEAD_BATCH, parse, parse_ahead
from nlu.understand import clean

MAX_KEYWORDS = 3
TYPE_ORDER = ("clear", "vague", "feeling", "unseen")


@dataclass(frozen=True)
class Analysis:
    """Everything about a case that does not depend on the ranker's weights."""
    case: EvalCase
    understanding: Understanding
    request: RequestState            # the request the sentence opens, as the manager opens it
    candidates: tuple[str, ...]      # the scene less what the sentence rules out
    rows: np.ndarray                 # the candidates' positions in the catalog
    catalog_features: np.ndarray     # evidence rows for every catalog object (the yardstick)
    baseline: np.ndarray             # the MiniLM sentence baseline's scores over the scene

    @property
    def features(self) -> np.ndarray:
        """Evidence rows for the candidates."""
        return self.catalog_features[self.rows]

    @property
    def expected_mask(self) -> np.ndarray:
        return np.array([name in self.case.expected for name in self.candidates])


@dataclass(frozen=True)
class CaseResult:
    analysis: Analysis
    ranking: tuple[str, ...]
    rr: float
    baseline_rr: float
    item_ok: bool
    place_ok: bool
    ranked: Ranking | None = None    # the grounding's ranking, with its scores

    def opening(self, floor: float) -> Opening:
        """The ranking's conformal score under the nothing-fits `floor` and its lead (any
        acceptable object is what is wanted)."""
        return opening_of(self.ranked, self.analysis.case.expected, floor)

    def first_move(self, policy: Policy) -> Move:
        """What the dialogue manager would do first with this request under `policy`."""
        return next_move(policy, self.ranked, self.analysis.request)

    @property
    def type(self) -> str:
        return self.analysis.case.type or "untyped"

    def record(self, policy: Policy) -> dict:
        u, case = self.analysis.understanding, self.analysis.case
        move = self.first_move(policy)
        return {"id": case.id, "type": case.type or (u.request_type.value if u.request_type else None),
                "item_words": list(u.item.words[:MAX_KEYWORDS]),
                "target": u.target or case.speaker, "ranking": list(self.ranking),
                "rr": round(self.rr, 4), "baseline_rr": round(self.baseline_rr, 4),
                "predicted_type": u.request_type.value if u.request_type else None,
                "kind": u.kind.value, "decision": move.action.value, "offered": list(move.items)}


@lru_cache(maxsize=4096)
def _lemma(word: str) -> str:
    doc = parse(word.lower())
    return " ".join(t.lemma_.lower() for t in doc)


def analyse(cases: list[EvalCase], words: WordModel | None = None,
            progress: Progress | None = None) -> list[Analysis]:
    """Each case understood (with the attribute word model, as the chat understands it) and its
    evidence computed, in large batches."""
    task = progress.add_task("understanding", total=len(cases)) if progress else None
    understood = []
    embed_ahead([clean(case.text) for case in cases])  # on the other core, while the cases are parsed
    for start in range(0, len(cases), AHEAD_BATCH):
        batch = cases[start:start + AHEAD_BATCH]
        parse_ahead([clean(case.text) for case in batch])
        for case in batch:
            understood.append(understand(case.text, case.users, case.speaker, words))
            if progress:
                progress.advance(task)
    queries = [query_of(u) for u in understood]
    prefetch([t for q in queries for t in (q.sentence, q.phrase or q.sentence, *q.words)])
    task = progress.add_task("ranking", total=len(cases)) if progress else None
    index = object_index()
    analyses = []
    for case, u, query in zip(cases, understood, queries):
        request = opening_request(u, case.speaker, case.scene, _pointed(case))
        candidates = tuple(n for n in case.scene if n not in request.rejected) or case.scene
        analyses.append(Analysis(case, u, request, candidates,
                                 np.array(index.rows(candidates)),
                                 catalog_evidence(query), baseline_scores(case.text, case.scene)))
        if progress:
            progress.advance(task)
    return analyses


def _pointed(case: EvalCase) -> Evidence | None:
    """What the case's pointing ray (noise seeded by the case id) says about its layout."""
    if case.gesture is None:
        return None
    view = layout_view(case.scene, case.users, case.seed)
    rng = np.random.default_rng(zlib.crc32(case.id.encode()))
    return pointed(view.point(case.speaker, case.gesture, rng), view.objects)


def ranking_of(analysis: Analysis, model: GroundingModel, person_prior: Mapping[str, float] | None = None) -> Ranking:
    """The case's ranking: the one grounding function, over the request the manager opens
    (shifted by what the speaker meant before, when given)."""
    case, request = analysis.case, analysis.request
    return ground(request.queries, case.scene, model, case.speaker,
                  lambda: seen_layout(case.scene, case.users, case.seed), request.rejected, request.pointed,
                  person_prior)


def reciprocal_rank(order: list[str], expected: tuple[str, ...]) -> float:
    return next((1.0 / (i + 1) for i, name in enumerate(order) if name in expected), 0.0)


def score(analysis: Analysis, model: GroundingModel, person_prior: Mapping[str, float] | None = None) -> CaseResult:
    """The case's ranking and its numbers (shifted by what the speaker meant before, when given)."""
    case, u = analysis.case, analysis.understanding
    ranked = ranking_of(analysis, model, person_prior)
    order = list(ranked.items)
    order += [n for n in case.scene if n not in order]  # ruled-out objects go last
    baseline = analysis.baseline
    baseline_order = [case.scene[i] for i in np.argsort(-baseline, kind="stable")]
    gold = {_lemma(w) for w in case.item_words} | {w.lower() for w in case.item_words}
    keywords = u.item.words[:MAX_KEYWORDS]
    extracted = set(keywords) | set(u.item.lemmas[:MAX_KEYWORDS]) | {_lemma(w) for w in keywords}
    item_ok = bool(gold & extracted) if case.item_words else True
    place_ok = (u.target or case.speaker) == (case.target or case.speaker)
    return CaseResult(analysis, tuple(order), reciprocal_rank(order, case.expected),
                      reciprocal_rank(baseline_order, case.expected), item_ok, place_ok, ranked)


@dataclass(frozen=True)
class TypeSummary:
    type: str
    n: int
    item_accuracy: float
    place_accuracy: float
    slot_accuracy: float
    mrr: float
    baseline_mrr: float
    top1: float


def by_type(results: list[CaseResult]) -> list[tuple[str, list[CaseResult]]]:
    """The results of each request type in the usual order, then all of them if types differ."""
    groups: dict[str, list[CaseResult]] = {}
    for result in results:
        groups.setdefault(result.type, []).append(result)
    names = sorted(groups, key=lambda t: (TYPE_ORDER.index(t) if t in TYPE_ORDER else len(TYPE_ORDER), t))
    return [(name, groups[name]) for name in names] + ([("all", results)] if len(groups) > 1 else [])


def summarise(results: list[CaseResult]) -> list[TypeSummary]:
    return [_row(name, group) for name, group in by_type(results)]


def _row(name: str, results: list[CaseResult]) -> TypeSummary:
    n = len(results)
    return TypeSummary(
        type=name, n=n,
        item_accuracy=sum(r.item_ok for r in results) / n,
        place_accuracy=sum(r.place_ok for r in results) / n,
        slot_accuracy=sum(r.item_ok and r.place_ok for r in results) / n,
        mrr=sum(r.rr for r in results) / n,
        baseline_mrr=sum(r.baseline_rr for r in results) / n,
        top1=sum(r.rr == 1.0 for r in results) / n)


QUESTIONS = frozenset({Action.ASK_CHOICE, Action.ASK_OPEN})


@dataclass(frozen=True)
class DecisionSummary:
    """The first decisions of one request type: success (an acceptable object proposed, handed
    over, or among those a question offers or narrows), help rate (the share asked about), and
    the share handed over at once (without asking), and of all, those handed over wrongly."""
    type: str
    n: int
    success: float
    help_rate: float
    mrr: float
    at_once: float = 0.0
    wrong_at_once: float = 0.0


def decision_summary(results: list[CaseResult], policy: Policy) -> list[DecisionSummary]:
    summaries = []
    for name, group in by_type(results):
        moves = [r.first_move(policy) for r in group]
        hits = [bool(set(m.items) & set(r.analysis.case.expected)) for m, r in zip(moves, group)]
        at_once = [m.action is Action.HAND_OVER for m in moves]
        summaries.append(DecisionSummary(
            name, len(group), sum(hits) / len(group),
            sum(m.action in QUESTIONS for m in moves) / len(group),
            sum(r.rr for r in group) / len(group),
            sum(at_once) / len(group), sum(a and not h for a, h in zip(at_once, hits)) / len(group)))
    return summaries


def write_predictions(results: list[CaseResult], path, policy: Policy) -> None:
    write_atomic(path, "".join(json.dumps(r.record(policy)) + "\n" for r in results).encode())
