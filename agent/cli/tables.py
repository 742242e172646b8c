"""rich tables the commands print."""
from __future__ import annotations

import time

from rich.table import Table

from agent.dialogue.session_log import SessionSummary
from agent.evaluation.requests import TypeSummary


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
