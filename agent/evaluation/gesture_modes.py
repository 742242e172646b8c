"""Language only, gesture only and both (Matuszek et al. Fig. 10) on a corpus with gestures.

For each case: the language ranking (uniform when the words only point), the gesture's
per-object likelihood, and their fusion (grounding.fusion). Top-1 counts a tie for first place
fractionally (an utterance that says nothing about the item is right 1 time in n), and MRR
takes the expected item's rank. Peak F1 is Matuszek's per-object view: every object of every
case is one decision "is it meant?", made by a cutoff on its score (r_o, h'_o or the fused
probability), and the cutoff that gives the best F1 is taken. With draws > 1 every case is
pointed again with fresh noise (draw 0 is the case's own ray) and the numbers are expectations
over the draws: one draw of 40 cases moves top-1 by several points. `calibrate` searches the
gesture width (a base and a share of the ray's stated error) and the fusion floor for the best
fused top-1 on a tuning split.
"""
from __future__ import annotations

import zlib
from dataclasses import dataclass
from itertools import product

import numpy as np
from rich.table import Table

from agent.dialogue.world_view import layout_view
from agent.evaluation.requests import Analysis
from grounding.fusion import EPSILON, floored_sum
from grounding.gesture import WIDTH, Pointing, Width, likelihood
from grounding.ground import GroundingModel, ground
from grounding.ranking import Ranking
from grounding.view import SceneView

MODES = ("language", "gesture", "combined")
BASES_DEG = (2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0)
SCALES = (0.0, 0.5, 0.71, 1.0, 1.5, 2.0)
EPSILONS = (0.01, 0.02, 0.05, 0.1, 0.2, 0.3)


@dataclass(frozen=True)
class Prepared:
    """A case's language ranking and the angle from each pointing ray (draws x candidates)."""
    analysis: Analysis
    language: Ranking
    angles: np.ndarray   # row 0: the case's own ray; columns: language.items

    @property
    def noise(self) -> float:
        return self.analysis.case.gesture.noise_deg


def _rays(view: SceneView, analysis: Analysis, draws: int) -> list[Pointing]:
    """The case's ray (as eval points it), then draws - 1 more of the same gesture, each seeded by
    the case id and draw."""
    case = analysis.case
    seed = zlib.crc32(case.id.encode())
    return [view.point(case.speaker, case.gesture, np.random.default_rng(seed)),
            *(view.point(case.speaker, case.gesture, np.random.default_rng([seed, i])) for i in range(1, draws))]


def prepare(analyses: list[Analysis], weights: np.ndarray, draws: int = 1) -> list[Prepared]:
    """The cases with a gesture: their language-only ranking and their rays' angles."""
    out = []
    for analysis in analyses:
        case, request = analysis.case, analysis.request
        if case.gesture is None:
            continue
        language = ground(request.queries, case.scene, GroundingModel(weights), case.speaker,
                          excluded=request.rejected)
        view = layout_view(case.scene, case.users, case.seed)
        where = {o.name: o.centroid for o in view.objects}
        points = np.array([where[n] for n in language.items])
        out.append(Prepared(analysis, language, np.array([ray.angles(points) for ray in _rays(view, analysis, draws)])))
    return out


def _credit(values: np.ndarray, wanted: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per row (draw) of values: (top-1, reciprocal rank) of the wanted columns, ties broken at
    random (their expectation)."""
    if not wanted.any():
        return np.zeros(len(values)), np.zeros(len(values))
    top = np.isclose(values, values.max(axis=1, keepdims=True), rtol=1e-9, atol=1e-12)
    best = np.where(wanted, values, -np.inf).max(axis=1, keepdims=True)
    tied = np.isclose(values, best, rtol=1e-9, atol=1e-12)
    ahead = ((values > best) & ~tied).sum(axis=1)
    others = (tied & ~wanted).sum(axis=1)
    # the mean of 1/p over the tied positions ahead + 1 .. ahead + 1 + others
    harmonic = np.concatenate([[0.0], np.cumsum(1.0 / np.arange(1, values.shape[1] + 1))])
    return (top & wanted).sum(axis=1) / top.sum(axis=1), (harmonic[ahead + others + 1] - harmonic[ahead]) / (others + 1)


@dataclass(frozen=True)
class Scored:
    top1: float           # the mean over draws
    rr: float
    values: np.ndarray    # the mode's score of each candidate, per draw
    wanted: np.ndarray    # which candidates are expected, per draw


def _scored(values: np.ndarray, wanted: np.ndarray) -> Scored:
    top1, rr = _credit(values, wanted)
    return Scored(float(top1.mean()), float(rr.mean()), values, np.broadcast_to(wanted, values.shape))


def _fused(case: Prepared, width: Width, epsilon: float) -> tuple[np.ndarray, np.ndarray]:
    """(the gesture's likelihoods, the fused probabilities), per draw and candidate."""
    h = likelihood(case.angles, width.of(case.noise))
    k = floored_sum(np.array(case.language.probabilities), [h], epsilon)
    return h, k / k.sum(axis=1, keepdims=True)


def _wanted(case: Prepared) -> np.ndarray:
    return np.array([name in case.analysis.case.expected for name in case.language.items])


def results(cases: list[Prepared], width: Width = WIDTH, epsilon: float = EPSILON) -> dict[str, list[Scored]]:
    """Per mode, per case: top-1, reciprocal rank and the per-object scores."""
    out: dict[str, list[Scored]] = {mode: [] for mode in MODES}
    for case in cases:
        wanted = _wanted(case)
        h, fused = _fused(case, width, epsilon)
        out["language"].append(_scored(np.broadcast_to(np.array(case.language.probabilities), h.shape), wanted))
        out["gesture"].append(_scored(np.maximum(h, epsilon), wanted))
        out["combined"].append(_scored(fused, wanted))
    return out


def peak_f1(scored: list[Scored]) -> float:
    """The best F1 of "object meant" over every cutoff on the objects' scores."""
    values = np.concatenate([s.values.ravel() for s in scored])
    wanted = np.concatenate([s.wanted.ravel() for s in scored])
    order = np.argsort(-values, kind="stable")
    hits = np.cumsum(wanted[order])
    precision, recall = hits / np.arange(1, len(order) + 1), hits / max(int(wanted.sum()), 1)
    f1 = np.where(hits > 0, 2 * precision * recall / np.maximum(precision + recall, 1e-12), 0.0)
    return float(f1.max())


def modes_table(cases: list[Prepared], title: str, width: Width = WIDTH, epsilon: float = EPSILON) -> Table:
    """Rows: each noise level (all cases, then by utterance type); columns: top-1 and MRR per mode."""
    draws = cases[0].angles.shape[0] if cases else 1
    over = f", mean of {draws} noise draws" if draws > 1 else ""
    table = Table(title=f"{title} (gesture width {width}, floor ε {epsilon:g}{over})")
    for column in ("noise", "type", "n", *(f"{m} top-1" for m in MODES), *(f"{m} MRR" for m in MODES),
                   *(f"{m} peak F1" for m in MODES)):
        table.add_column(column, justify="left" if column in {"noise", "type"} else "right")
    scored = results(cases, width, epsilon)
    types = sorted({c.analysis.case.type or "untyped" for c in cases})
    for noise in sorted({c.noise for c in cases}):
        for kind in ("all", *types):
            rows = [i for i, c in enumerate(cases) if c.noise == noise
                    and (kind == "all" or (c.analysis.case.type or "untyped") == kind)]
            if not rows:
                continue
            top1 = [np.mean([scored[m][i].top1 for i in rows]) for m in MODES]
            mrr = [np.mean([scored[m][i].rr for i in rows]) for m in MODES]
            f1 = [peak_f1([scored[m][i] for i in rows]) for m in MODES]
            style = "bold" if kind == "all" else ""
            table.add_row(f"{noise:g}°", kind, str(len(rows)), *(f"{v:.3f}" for v in top1 + mrr + f1),
                          style=style)
    return table


def calibrate(cases: list[Prepared]) -> tuple[Width, float, Table]:
    """The (width, epsilon) with the best fused top-1 over every case (MRR breaks ties, then the
    narrower base, the smaller noise scale and the smaller floor)."""
    grid = []
    for base, scale, epsilon in product(BASES_DEG, SCALES, EPSILONS):
        credit = [_credit(_fused(c, Width(base, scale), epsilon)[1], _wanted(c)) for c in cases]
        grid.append((float(np.mean([t.mean() for t, _ in credit])), float(np.mean([r.mean() for _, r in credit])),
                     base, scale, epsilon))
    grid.sort(key=lambda row: (-round(row[0], 9), -round(row[1], 9), row[2], row[3], row[4]))
    table = Table(title="calibration: fused top-1 over the tuning split (best 10)")
    for column in ("width", "floor ε", "top-1", "MRR"):
        table.add_column(column, justify="right")
    for top1, mrr, base, scale, epsilon in grid[:10]:
        table.add_row(str(Width(base, scale)), f"{epsilon:g}", f"{top1:.3f}", f"{mrr:.3f}")
    return Width(grid[0][2], grid[0][3]), grid[0][4], table
