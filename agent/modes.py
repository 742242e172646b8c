"""Language only, gesture only and both (Matuszek et al. Fig. 10) on a corpus with gestures.

For each case: the language ranking (uniform when the words only point), the gesture's
per-object likelihood, and their fusion (grounding.fusion). Top-1 counts a tie for first place
fractionally (an utterance that says nothing about the item is right 1 time in n), and MRR
takes the expected item's rank. Peak F1 is Matuszek's per-object view: every object of every
case is one decision "is it meant?", made by a cutoff on its score (r_o, h'_o or the fused
probability), and the cutoff that gives the best F1 is taken. `calibrate` searches the gesture
width and the fusion floor for the best fused top-1 on a tuning split.
"""
from __future__ import annotations

from dataclasses import dataclass
from itertools import product

import numpy as np
from rich.table import Table

from agent.evaluate import Analysis, language_ranking
from grounding.fusion import EPSILON, Evidence, fuse
from grounding.gesture import WIDTH_DEG, likelihood
from grounding.ranking import Ranking

MODES = ("language", "gesture", "combined")
WIDTHS_DEG = (2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0)
EPSILONS = (0.01, 0.02, 0.05, 0.1, 0.2, 0.3)


@dataclass(frozen=True)
class Prepared:
    """A case's language ranking and the angle from its pointing ray to each candidate."""
    analysis: Analysis
    language: Ranking
    angles: np.ndarray   # over language.items

    @property
    def noise(self) -> float:
        return self.analysis.case.gesture.noise_deg


def prepare(analyses: list[Analysis], weights: np.ndarray) -> list[Prepared]:
    out = []
    for analysis in analyses:
        if analysis.pointing is None:
            continue
        language = language_ranking(analysis, weights)
        where = {o.name: o.centroid for o in analysis.seen}
        out.append(Prepared(analysis, language,
                            analysis.pointing.angles(np.array([where[n] for n in language.items]))))
    return out


def _credit(items: tuple[str, ...], values: np.ndarray, expected: tuple[str, ...]) -> tuple[float, float]:
    """(top-1, reciprocal rank) of the expected items, ties broken at random (their expectation)."""
    wanted = np.array([name in expected for name in items])
    if not wanted.any():
        return 0.0, 0.0
    top = np.isclose(values, values.max(), rtol=1e-9, atol=1e-12)
    best = values[wanted].max()
    tied = np.isclose(values, best, rtol=1e-9, atol=1e-12)
    ahead = int(((values > best) & ~tied).sum())
    positions = np.arange(ahead + 1, ahead + 1 + int((tied & ~wanted).sum()) + 1)
    return float((top & wanted).sum() / top.sum()), float(np.mean(1.0 / positions))


@dataclass(frozen=True)
class Scored:
    top1: float
    rr: float
    values: np.ndarray    # the mode's score of each candidate
    wanted: np.ndarray    # which candidates are expected


def _scored(items: tuple[str, ...], values: np.ndarray, expected: tuple[str, ...]) -> Scored:
    return Scored(*_credit(items, values, expected), values, np.array([n in expected for n in items]))


def results(cases: list[Prepared], width_deg: float = WIDTH_DEG,
            epsilon: float = EPSILON) -> dict[str, list[Scored]]:
    """Per mode, per case: top-1, reciprocal rank and the per-object scores."""
    out: dict[str, list[Scored]] = {mode: [] for mode in MODES}
    for case in cases:
        expected = case.analysis.case.expected
        items = case.language.items
        h = likelihood(case.angles, width_deg)
        fused = fuse(case.language, [Evidence("gesture", items, tuple(h))], epsilon)
        out["language"].append(_scored(items, np.array(case.language.probabilities), expected))
        out["gesture"].append(_scored(items, np.maximum(h, epsilon), expected))
        out["combined"].append(_scored(fused.items, np.array(fused.probabilities), expected))
    return out


def peak_f1(scored: list[Scored]) -> float:
    """The best F1 of "object meant" over every cutoff on the objects' scores."""
    values = np.concatenate([s.values for s in scored])
    wanted = np.concatenate([s.wanted for s in scored])
    order = np.argsort(-values, kind="stable")
    hits = np.cumsum(wanted[order])
    precision, recall = hits / np.arange(1, len(order) + 1), hits / max(int(wanted.sum()), 1)
    f1 = np.where(hits > 0, 2 * precision * recall / np.maximum(precision + recall, 1e-12), 0.0)
    return float(f1.max())


def modes_table(cases: list[Prepared], title: str, width_deg: float = WIDTH_DEG,
                epsilon: float = EPSILON) -> Table:
    """Rows: each noise level (all cases, then by utterance type); columns: top-1 and MRR per mode."""
    table = Table(title=f"{title} (gesture width {width_deg:g}°, floor ε {epsilon:g})")
    for column in ("noise", "type", "n", *(f"{m} top-1" for m in MODES), *(f"{m} MRR" for m in MODES),
                   *(f"{m} peak F1" for m in MODES)):
        table.add_column(column, justify="left" if column in {"noise", "type"} else "right")
    scored = results(cases, width_deg, epsilon)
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


def calibrate(cases: list[Prepared]) -> tuple[float, float, Table]:
    """The (width, epsilon) with the best fused top-1 over every case (MRR breaks ties)."""
    grid = []
    for width, epsilon in product(WIDTHS_DEG, EPSILONS):
        combined = results(cases, width, epsilon)["combined"]
        grid.append((float(np.mean([s.top1 for s in combined])), float(np.mean([s.rr for s in combined])),
                     width, epsilon))
    grid.sort(key=lambda row: (-row[0], -row[1], row[2], row[3]))
    table = Table(title="calibration: fused top-1 over the tuning split (best 10)")
    for column in ("width (deg)", "floor ε", "top-1", "MRR"):
        table.add_column(column, justify="right")
    for top1, mrr, width, epsilon in grid[:10]:
        table.add_row(f"{width:g}", f"{epsilon:g}", f"{top1:.3f}", f"{mrr:.3f}")
    return grid[0][2], grid[0][3], table
