"""`handover eval`: slot accuracy (li2021 Eq. 5) and MRR (Eq. 6-7) per request type, side by
side with the whole-sentence MiniLM baseline."""
from __future__ import annotations

import json
import zlib
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from rich.progress import Progress

from agent.evaluation.cases import EvalCase
from grounding.attributes import WordModel, attribute_ranking
from grounding.embeddings import prefetch
from grounding.fusion import fuse
from grounding.gesture import Pointing, pointed
from grounding.object_index import object_index
from grounding.perception import DetectedObject
from grounding.ranking import Query, Ranking, baseline_scores, evidence, rank, ruled_out
from nlu import Understanding, understand
from nlu.parse import parse
from nlu.references import Reference, recipient, reference

MAX_KEYWORDS = 3


@dataclass(frozen=True)
class Analysis:
    """Everything about a case that does not depend on the ranker's weights."""
    case: EvalCase
    understanding: Understanding
    candidates: tuple[str, ...]      # the scene less what the sentence rules out
    rows: np.ndarray                 # the candidates' positions in the catalog
    catalog_features: np.ndarray     # evidence rows for every catalog object (the yardstick)
    baseline: np.ndarray             # the MiniLM sentence baseline's scores over the scene
    pointing: Pointing | None = None          # the case's gesture, simulated
    seen: tuple[DetectedObject, ...] = ()     # the objects as the agent sees them (the layout)
    reference: Reference | None = None        # what the sentence says about attributes and places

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

    @property
    def type(self) -> str:
        return self.analysis.case.type or "untyped"

    def record(self) -> dict:
        u, case = self.analysis.understanding, self.analysis.case
        return {"id": case.id, "type": case.type or (u.request_type.value if u.request_type else None),
                "item_words": list(u.item.words[:MAX_KEYWORDS]),
                "target": u.target or case.speaker, "ranking": list(self.ranking),
                "rr": round(self.rr, 4), "baseline_rr": round(self.baseline_rr, 4),
                "predicted_type": u.request_type.value if u.request_type else None,
                "kind": u.kind.value}


@lru_cache(maxsize=4096)
def _lemma(word: str) -> str:
    doc = parse(word.lower())
    return " ".join(t.lemma_.lower() for t in doc)


def analyse(cases: list[EvalCase], progress: Progress | None = None) -> list[Analysis]:
    task = progress.add_task("understanding", total=len(cases)) if progress else None
    understood = []
    for case in cases:
        understood.append(understand(case.text, case.users, case.speaker))
        if progress:
            progress.advance(task)
    queries = [Query(u.text, u.item.words, u.item.phrase) for u in understood]
    prefetch([t for q in queries for t in (q.sentence, q.phrase or q.sentence, *q.words)])
    task = progress.add_task("ranking", total=len(cases)) if progress else None
    index = object_index()
    analyses = []
    for case, u, query in zip(cases, understood, queries):
        excluded = ruled_out(u.negated, case.scene)
        candidates = tuple(n for n in case.scene if n not in excluded) or case.scene
        catalog = evidence(query, index.names, index)
        analyses.append(Analysis(case, u, candidates, np.array([index.position(n) for n in candidates]),
                                 catalog, baseline_scores(case.text, case.scene), *_gesture(case),
                                 reference(case.text, case.users) or None))
        if progress:
            progress.advance(task)
    return analyses


def _gesture(case: EvalCase) -> tuple[Pointing | None, tuple[DetectedObject, ...]]:
    """The case's pointing ray (noise seeded by the case id) and the layout it points into."""
    if case.gesture is None:
        return None, ()
    from agent.dialogue.world_view import layout_view

    view = layout_view(case.scene, case.users, case.seed)
    rng = np.random.default_rng(zlib.crc32(case.id.encode()))
    return view.point(case.speaker, case.gesture, rng), view.objects


def _seen(analysis: Analysis):
    """The layout the case's sentence is grounded in, and where the users stand; None when
    the sampler cannot lay this many objects out."""
    from agent.dialogue.world_view import layout_view

    case = analysis.case
    try:
        view = layout_view(case.scene, case.users, case.seed)
    except RuntimeError:  # too many objects for the table's reachable sector
        return None
    return view.objects, {name: at[:2] for name, at in view.shoulders}


def language_ranking(analysis: Analysis, weights: np.ndarray) -> Ranking:
    """The manager's language ranking of the candidates; none of an utterance whose words only
    point ("give me this"), as the manager does when a gesture comes with it."""
    u = analysis.understanding
    queries = [Query(u.text, u.item.words, u.item.phrase)] if u.item else []
    return rank(queries, analysis.candidates, weights)


def reciprocal_rank(order: list[str], expected: tuple[str, ...]) -> float:
    return next((1.0 / (i + 1) for i, name in enumerate(order) if name in expected), 0.0)


def score(analysis: Analysis, weights: np.ndarray, words: WordModel | None = None) -> CaseResult:
    """The case's ranking and its numbers; with the attribute word model, a sentence that
    describes attributes or places is ranked by them, as the manager ranks it."""
    case, u = analysis.case, analysis.understanding
    described = None
    seen = _seen(analysis) if words is not None and analysis.reference and words.heard(analysis.reference) else None
    if seen is not None:
        described = attribute_ranking(words, [analysis.reference], language_ranking(analysis, weights),
                                      *seen, case.speaker, weights)
    if analysis.pointing is not None:  # language fused with the gesture, as in the manager
        base = described or language_ranking(analysis, weights)
        order = list(fuse(base, [pointed(analysis.pointing, analysis.seen)]).items)
    elif described is not None:
        order = list(described.items)
    else:
        scores = analysis.features @ weights
        order = [analysis.candidates[i] for i in np.argsort(-scores, kind="stable")]
    order += [n for n in case.scene if n not in order]  # ruled-out objects go last
    baseline = analysis.baseline
    baseline_order = [case.scene[i] for i in np.argsort(-baseline, kind="stable")]
    gold = {_lemma(w) for w in case.item_words} | {w.lower() for w in case.item_words}
    keywords = u.item.words[:MAX_KEYWORDS]
    extracted = set(keywords) | set(u.item.lemmas[:MAX_KEYWORDS]) | {_lemma(w) for w in keywords}
    item_ok = bool(gold & extracted) if case.item_words else True
    target = recipient(u.target, analysis.reference, case.users, case.speaker) if analysis.reference else u.target
    place_ok = (target or case.speaker) == (case.target or case.speaker)
    return CaseResult(analysis, tuple(order), reciprocal_rank(order, case.expected),
                      reciprocal_rank(baseline_order, case.expected), item_ok, place_ok)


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


def summarise(results: list[CaseResult]) -> list[TypeSummary]:
    groups: dict[str, list[CaseResult]] = {}
    for result in results:
        groups.setdefault(result.type, []).append(result)
    order = ["clear", "vague", "feeling", "unseen"]
    names = sorted(groups, key=lambda t: (order.index(t) if t in order else len(order), t))
    rows = [_row(name, groups[name]) for name in names]
    if len(groups) > 1:
        rows.append(_row("all", results))
    return rows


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


def write_predictions(results: list[CaseResult], path) -> None:
    from grounding.store import write_atomic
    write_atomic(path, "".join(json.dumps(r.record()) + "\n" for r in results).encode())
