"""rich tables the commands print."""
from __future__ import annotations

import time

from rich.table import Table

from agent.dialogue.policy import Policy
from agent.dialogue.session_log import SessionSummary
from agent.evaluation.requests import DecisionSummary, TypeSummary


def eval_table(rows: list[TypeSummary], title: str) -> Table:
    table = Table(title=title)
    for column in ("type", "n", "item slot", "place slot", "slot acc (Eq.5)", "MRR", "top-1",
                   "MiniLM baseline MRR"):
        table.add_column(column, justify="left" if column == "type" else "right")
    for row in rows:
        table.add_row(row.type, str(row.n), f"{row.item_accuracy:.3f}", f"{row.place_accuracy:.3f}",
                      f"{row.slot_accuracy:.3f}", f"{row.mrr:.3f}", f"{row.top1:.3f}",
                      f"{row.baseline_mrr:.3f}")
    return table


def sessions_table(sessions: list[SessionSummary]) -> Table:
    table = Table(title="sessions")
    for column in ("session", "started", "turns", "requests", "MRR", "scene"):
        table.add_column(column)
    for s in sessions:
        table.add_row(s.id, time.strftime("%Y-%m-%d %H:%M", time.localtime(s.started)), str(s.turns),
                      str(s.requests), f"{s.mrr:.3f}" if s.mrr is not None else "-",
                      f"{len(s.scene)} items")
    return table


def generalisation_table(result, title: str) -> Table:
    """MRR per held-out category and request type, pooled, and hand-written vs derived knowledge."""
    types = ("clear", "vague", "feeling", "all")
    table = Table(title=f"MRR, {title} ({result.seconds / 60:.1f} min)")
    for column in ("derived knowledge for", "fitted on", *types, "n", "MiniLM baseline"):
        table.add_column(column, justify="left" if column.startswith("derived") else "right")

    def add(label: str, rows, fitted: str) -> None:
        by_type = {row.type: row for row in rows}
        table.add_row(label, fitted, *(f"{by_type[t].mrr:.3f}" if t in by_type else "-" for t in types),
                      str(rows[-1].n), f"{rows[-1].baseline_mrr:.3f}")

    for held in result.held_out:
        add(f"{held.category} (held out)", held.rows, f"{held.fitted_on} lines")
    add("each held out, pooled", result.pooled, "")
    table.add_section()
    add("none: hand-written (cross-validated)", result.hand_written, "5 folds")
    add("all 41 (cross-validated)", result.derived, "5 folds")
    return table


def decision_table(rows: list[DecisionSummary], policy: Policy) -> Table:
    """The first decision on each request, beside MRR: success and how often it asks."""
    level = f"{policy.confidence:g}" if policy.confidence is not None else "uncalibrated"
    table = Table(title=f"first decision (conformal level {level}, set width {policy.choice_gap:.3f})")
    for column in ("type", "n", "success", "help rate", "handed at once", "of all, wrong at once", "MRR"):
        table.add_column(column, justify="left" if column == "type" else "right")
    for row in rows:
        table.add_row(row.type, str(row.n), f"{row.success:.3f}", f"{row.help_rate:.3f}", f"{row.at_once:.3f}",
                      f"{row.wrong_at_once:.3f}", f"{row.mrr:.3f}")
    return table
