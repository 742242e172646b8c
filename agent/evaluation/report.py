"""`handover report`: one HTML + Markdown page with the li2021 figures and our numbers.

    handover report [--corpus PATH ...] [--episodes PATH] [--sessions DIR] --out DIR

Writes DIR/index.html and DIR/report.md (the same content) and the PNG plots they embed by
relative path: RR distributions per request type (li2021 Fig. 3, ours vs the MiniLM sentence
baseline), scenario-specific MRR grouped by category (Fig. 4), slot accuracy (Eq. 5) per type,
proposals / turns per simulated episode, ranker vs baseline MRR per type, the confusion
matrices of the NLU's two classifiers, the clarification trade-off against the conformal
level, the candidate sets' coverage and help rate, wrong hand-overs against confirmations saved
by the lead from which a request is handed over without asking, and a table against the paper's
published numbers.

The lead wires `register(subparsers)` into agent/cli.py; the handler returns the exit code and
raises agent.evaluation.cases.InputError for missing or bad input files (cli.main prints it, exit 2).
"""
from __future__ import annotations

import html
import io
import re
import statistics
import time
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from agent.dialogue.decision import Action
from agent.dialogue.manager import Learned
from agent.dialogue.session_log import list_sessions
from agent.evaluation import requests as evaluate
from agent.evaluation import simulated_user as simulate
from agent.evaluation.cases import InputError, eval_cases, json_lines
from agent.evaluation.classifiers import classifier_confusions
from agent.evaluation.simulated_user import run_episode
from agent.evaluation.suites import load_suites, run_dialogues
from grounding.catalog import load_catalog
from grounding.store import CORPORA_DIR, check_writable, write_atomic
from nlu.understanding import Act, RequestType

DEFAULT_CORPORA = (str(CORPORA_DIR / "dev" / "dev.jsonl"), str(CORPORA_DIR / "dev" / "unseen.jsonl"))
DEFAULT_DIALOGUES = (str(CORPORA_DIR / "dialogues"), str(CORPORA_DIR / "held_out"))
TYPES = ("clear", "vague", "feeling", "unseen")
# li2021 Sec. 4: MRR (Eq. 6-7) and slot accuracy (Eq. 5) per instruction type.
PAPER_MRR = {"clear": 0.776, "vague": 0.572, "feeling": 0.567, "all": 0.617, "unseen": 0.483}
PAPER_SLOT = {"clear": 0.710, "vague": 0.656, "feeling": 0.711}
RR_LEVELS = (1.0, 1 / 2, 1 / 3, 1 / 4)   # then "1/5 or less" and 0 (never found)
OURS, BASE, PAPER = "#c0392b", "#7f8c8d", "#2c3e50"


# ---- episodes -----------------------------------------------------------------------------

def read_episodes(path: Path) -> tuple[list, list[dict]]:
    """Episodes to simulate, or (if the file is `handover simulate --out` output) its records."""
    records = json_lines(path)
    if not all("success" in r and "opening" not in r for _, r in records):
        return simulate.read_episodes(path), []
    results = []
    for number, record in records:
        if not isinstance(record.get("proposals"), int) or \
                not isinstance(record.get("turns"), (int, list)):
            raise InputError(f"{path}:{number}: a result record needs integer 'proposals' and "
                             "'turns' (a count or the list of turns)")
        results.append({**record, "turns": _turn_count(record["turns"])})
    return [], results


def _turn_count(value) -> int:
    return len(value) if isinstance(value, list) else int(value)


def _simulate_all(episodes: list, learned: Learned, progress) -> list[dict]:
    task = progress.add_task("simulating episodes", total=len(episodes)) if progress else None
    out = []
    for episode in episodes:
        record = run_episode(episode, learned).record()
        out.append({**record, "turns": _turn_count(record["turns"])})
        if progress:
            progress.advance(task)
    return out


# ---- the report -------------------------------------------------------------------------

@dataclass
class Section:
    title: str
    text: str = ""
    image: str | None = None
    table: tuple[list[str], list[list[str]]] | None = None


@dataclass
class Report:
    title: str
    sections: list[Section] = field(default_factory=list)

    def markdown(self) -> str:
        out = [f"# {self.title}", ""]
        for s in self.sections:
            out += [f"## {s.title}", ""]
            if s.text:
                out += [s.text, ""]
            if s.image:
                out += [f"![{s.title}]({s.image})", ""]
            if s.table:
                head, rows = s.table
                out.append("| " + " | ".join(head) + " |")
                out.append("|" + "|".join("---" for _ in head) + "|")
                out += ["| " + " | ".join(r) + " |" for r in rows]
                out.append("")
        return "\n".join(out)

    def html(self) -> str:
        e = html.escape
        body = [f"<h1>{e(self.title)}</h1>"]
        for s in self.sections:
            body.append(f"<h2>{e(s.title)}</h2>")
            if s.text:
                body += [f"<p>{e(p)}</p>" for p in s.text.split("\n\n")]
            if s.image:
                body.append(f'<img src="{e(s.image)}" alt="{e(s.title)}">')
            if s.table:
                head, rows = s.table
                body.append("<table><thead><tr>" + "".join(f"<th>{e(h)}</th>" for h in head)
                            + "</tr></thead><tbody>")
                body += ["<tr>" + "".join(f"<td>{e(c)}</td>" for c in r) + "</tr>" for r in rows]
                body.append("</tbody></table>")
        style = ("body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em}"
                 "img{max-width:100%;display:block;margin:1em 0}"
                 "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;"
                 "text-align:right}td:first-child,th:first-child{text-align:left}")
        return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                f"<title>{e(self.title)}</title><style>{style}</style></head><body>\n"
                + "\n".join(body) + "\n</body></html>\n")


def _f(x: float | None) -> str:
    return "-" if x is None else f"{x:.3f}"


def _rr_bucket(rr: float) -> int:
    for i, level in enumerate(RR_LEVELS):
        if rr >= level - 1e-9:
            return i
    return len(RR_LEVELS) if rr > 0 else len(RR_LEVELS) + 1


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, out: Path, name: str) -> str:
    fig.tight_layout()
    png = io.BytesIO()
    fig.savefig(png, format="png", dpi=90)  # savefig(path) would write through a symlink
    _plt().close(fig)
    write_atomic(out / name, png.getvalue())
    return name


def plot_rr_distributions(by_type: dict[str, list], out: Path) -> str:
    plt = _plt()
    types = [t for t in TYPES if t in by_type] + [t for t in by_type if t not in TYPES]
    labels = ["1", "1/2", "1/3", "1/4", "≤1/5", "0"]
    fig, axes = plt.subplots(1, len(types), figsize=(3.4 * len(types), 3.2), squeeze=False,
                             sharey=True)
    for ax, t in zip(axes[0], types):
        results = by_type[t]
        x = np.arange(len(labels))
        for offset, attr, colour, name in ((-0.2, "rr", OURS, "ours"),
                                           (0.2, "baseline_rr", BASE, "MiniLM baseline")):
            counts = np.bincount([_rr_bucket(getattr(r, attr)) for r in results],
                                 minlength=len(labels)) / len(results)
            ax.bar(x + offset, counts, 0.4, color=colour, label=name)
        ax.set_xticks(x, labels)
        mrr = sum(r.rr for r in results) / len(results)
        median = statistics.median(r.rr for r in results)
        ax.set_title(f"{t} (n={len(results)})\nMRR {mrr:.3f}, median RR {median:.2g}", fontsize=9)
        ax.set_xlabel("reciprocal rank")
    axes[0][0].set_ylabel("share of instructions")
    axes[0][0].legend(fontsize=8)
    return _save(fig, out, "rr_distribution.png")


def scenario_mrr(results: list) -> dict[tuple[str, ...], tuple[float, float, int]]:
    """MRR per scenario (the set of categories in the scene), ours and baseline."""
    catalog = load_catalog()
    category = {item.name: item.category for item in catalog.items}
    groups: dict[tuple[str, ...], list] = defaultdict(list)
    for r in results:
        cats = tuple(c for c in catalog.categories if c in {category[n] for n in r.analysis.case.scene})
        groups[cats].append(r)
    return {k: (sum(r.rr for r in v) / len(v), sum(r.baseline_rr for r in v) / len(v), len(v))
            for k, v in groups.items()}


def plot_scenarios(per_scenario: dict, out: Path) -> str:
    plt = _plt()
    categories = load_catalog().categories
    fig, ax = plt.subplots(figsize=(9, 3.8))
    ours = [[v[0] for k, v in per_scenario.items() if c in k] for c in categories]
    base = [[v[1] for k, v in per_scenario.items() if c in k] for c in categories]
    positions = range(len(categories))
    for data, shift, colour, name in ((ours, -0.18, OURS, "ours"), (base, 0.18, BASE, "MiniLM baseline")):
        pos = [p + shift for p, d in zip(positions, data) if d]
        kept = [d for d in data if d]
        if kept:
            box = ax.boxplot(kept, positions=pos, widths=0.32, patch_artist=True, manage_ticks=False)
            for patch in box["boxes"]:
                patch.set_facecolor(colour)
                patch.set_alpha(0.6)
        ax.plot([], [], color=colour, lw=6, alpha=0.6, label=name)
    ax.set_xticks(list(positions), categories)
    ax.set_ylabel("scenario MRR")
    ax.set_ylim(0, 1.05)
    ax.set_title("Scenario-specific MRR grouped by the categories in the scene (li2021 Fig. 4)",
                 fontsize=10)
    ax.legend(fontsize=8, loc="lower right")
    return _save(fig, out, "scenario_mrr.png")


def plot_slots(rows: list, out: Path) -> str:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 3.4))
    x = np.arange(len(rows))
    for i, (attr, name, colour) in enumerate((("item_accuracy", "item slot", "#e67e22"),
                                              ("place_accuracy", "place slot", "#2980b9"),
                                              ("slot_accuracy", "slot accuracy (Eq. 5)", OURS))):
        ax.bar(x + (i - 1) * 0.25, [getattr(r, attr) for r in rows], 0.25, color=colour, label=name)
    paper = [(i, PAPER_SLOT[r.type]) for i, r in enumerate(rows) if r.type in PAPER_SLOT]
    if paper:
        ax.scatter([i + 0.25 for i, _ in paper], [v for _, v in paper], marker="D", color=PAPER,
                   zorder=3, label="li2021 slot accuracy")
    ax.set_xticks(x, [r.type for r in rows])
    ax.set_ylim(0, 1.08)
    ax.set_ylabel("accuracy")
    ax.legend(fontsize=8, loc="lower left")
    return _save(fig, out, "slot_accuracy.png")


def plot_ranker_vs_baseline(rows: list, out: Path) -> str:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 3.4))
    x = np.arange(len(rows))
    ax.bar(x - 0.27, [r.mrr for r in rows], 0.27, color=OURS, label="ranker (ours)")
    ax.bar(x, [r.baseline_mrr for r in rows], 0.27, color=BASE, label="MiniLM sentence baseline")
    ax.bar(x + 0.27, [PAPER_MRR.get(r.type, 0) for r in rows], 0.27, color=PAPER, label="li2021")
    ax.set_xticks(x, [r.type for r in rows])
    ax.set_ylim(0, 1.08)
    ax.set_ylabel("MRR")
    ax.legend(fontsize=8, loc="lower left")
    return _save(fig, out, "ranker_vs_baseline.png")


def plot_episodes(records: list[dict], out: Path) -> str:
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.2))
    for ax, key, colour in ((axes[0], "proposals", OURS), (axes[1], "turns", "#2980b9")):
        values = [r[key] for r in records]
        top = max(values + [1])
        ax.hist(values, bins=[b - 0.5 for b in range(0, top + 2)], color=colour, rwidth=0.85)
        ax.set_xlabel(f"{key} per episode")
        ax.set_ylabel("episodes")
        ax.set_title(f"median {statistics.median(values):g}, mean {statistics.mean(values):.2f}",
                     fontsize=9)
    return _save(fig, out, "episodes.png")


def plot_trade_off(table: list, chosen: float, out: Path) -> str:
    """The simulated dev dialogues against the conformal level (fitting.LevelTradeOff rows)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    levels = [t.level for t in table]
    for key, label, colour in (("mean_turns", "turns of the person", "#2980b9"),
                               ("mean_proposals", "proposals", OURS), ("question_rate", "questions", BASE)):
        ax.plot(levels, [getattr(t, key) for t in table], "o-", ms=3, color=colour, label=label)
    ax.axvline(chosen, color=PAPER, lw=1, ls="--", label=f"chosen level {chosen:g}")
    ax.set_xlabel("conformal level")
    ax.set_ylabel("per dialogue")
    ax.legend(fontsize=8)
    return _save(fig, out, "trade_off.png")


COVERAGE_LEVELS = (0.8, 0.85, 0.9, 0.925, 0.95, 0.96, 0.97, 0.98, 0.99)


@dataclass(frozen=True)
class CoverageRow:
    """At one conformal level: per set of requests, the share whose candidate set holds a wanted
    object (coverage) and the share whose set has more than one object (help rate)."""
    level: float
    width: float
    coverage: dict[str, float]
    help_rate: dict[str, float]


def coverage_rows(policy, named: dict[str, list]) -> list[CoverageRow]:
    """`named`: each set's Openings (the calibration set included, under its own name)."""
    rows = []
    for level in COVERAGE_LEVELS:
        at = policy.at_confidence(level)
        rows.append(CoverageRow(level, at.choice_gap,
                                {k: float(np.mean([at.within(o.nonconformity) for o in v])) for k, v in named.items() if v},
                                # a question is asked when the runner-up is in the set too
                                {k: float(np.mean([at.within(o.lead) for o in v])) for k, v in named.items() if v}))
    return rows


def plot_coverage(rows: list[CoverageRow], chosen: float, out: Path) -> str:
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    levels = [r.level for r in rows]
    for name in rows[0].coverage:
        axes[0].plot(levels, [r.coverage[name] for r in rows], "o-", ms=3, label=name)
        axes[1].plot(levels, [r.help_rate[name] for r in rows], "o-", ms=3, label=name)
    axes[0].plot(levels, levels, ":", color=BASE, label="the level")
    axes[0].set_ylabel("coverage")
    axes[1].set_ylabel("help rate (set of 2 or more)")
    for ax in axes:
        ax.axvline(chosen, color=PAPER, lw=1, ls="--")
        ax.set_xlabel("conformal level")
        ax.legend(fontsize=7)
    return _save(fig, out, "coverage.png")


def asking_sections(learning: "Learning", results: list, openings: dict[str, list], out: Path) -> list[Section]:
    """The conformal candidate sets: the level's trade-off on the dev dialogues, and coverage
    and help rate against the level."""
    policy, levels = learning.learned.policy, list(learning.trade_off)
    floor = policy.nothing_fits_below
    named = {"dev requests (calibration)": [r.opening(floor) for r in results if r.type != "unseen"],
             "unseen requests": [r.opening(floor) for r in results if r.type == "unseen"], **openings}
    rows = coverage_rows(policy, named)
    names = [k for k in named if named[k]]
    return [
        Section(
            "Clarification trade-off",
            "The simulated dev dialogues (corpora/episodes/dev.jsonl) at each conformal level: the person's "
            "turns (the opening and every answer), proposals (a choice question counts as one) and "
            "questions (choice and open). The default level is the one with the fewest "
            f"turns: {policy.confidence:g}.",
            image=plot_trade_off(levels, policy.confidence, out),
            table=(["level", "set width", "success", "turns", "proposals", "questions"],
                   [[f"{t.level:g}", _f(t.width), str(t.successes), _f(t.mean_turns), _f(t.mean_proposals),
                     _f(t.question_rate)] for t in levels])),
        Section(
            "Coverage and help rate of the candidate sets",
            "Split conformal sets calibrated on the dev requests (a set covers when it holds one acceptable "
            "object; for an episode, its goal), on the first ranking of each request. Help rate: the share "
            "whose set has two objects or more (a question is asked).",
            image=plot_coverage(rows, policy.confidence, out),
            table=(["level", "width", *[f"coverage: {n}" for n in names], *[f"help: {n}" for n in names]],
                   [[f"{r.level:g}", _f(r.width), *[_f(r.coverage[n]) for n in names],
                     *[_f(r.help_rate[n]) for n in names]] for r in rows])),
    ]


def _kind_name(kind) -> str:
    return kind.value if kind is not None else "untyped"


def plot_hand_over(curve: list, lead: float, out: Path) -> str:
    """Per request type, wrong hand-overs against turns saved as the lead threshold moves
    (fitting.HandOverPoint rows), the chosen lead of clear requests ringed."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4))
    for kind in dict.fromkeys(p.kind for p in curve):
        points = [p for p in curve if p.kind == kind]
        line, = ax.plot([p.saved for p in points], [p.wrong for p in points], "o-", ms=3, label=_kind_name(kind))
        chosen = [p for p in points if p.threshold >= lead]
        if kind is RequestType.CLEAR and chosen:
            ax.plot([chosen[0].saved], [chosen[0].wrong], "o", ms=9, mfc="none", color=line.get_color())
    ax.set_xlabel("confirmations saved (dev requests + dev dialogues)")
    ax.set_ylabel("wrong hand-overs")
    ax.set_title("over the lead threshold (ringed: the chosen one)", fontsize=9)
    ax.legend(fontsize=8)
    return _save(fig, out, "hand_over.png")


def hand_over_section(learning: "Learning", out: Path) -> Section:
    """Issue 14 point 7: the confident hand-over's thresholds, from their curves on dev."""
    lead, curve = learning.learned.policy.hand_over_lead, list(learning.hand_over)
    if not curve:
        return Section("Handing over without asking", "The calibration holds no hand-over curve.")
    kinds = list(dict.fromkeys(p.kind for p in curve))
    cell = {(p.kind, p.threshold): p for p in curve}
    return Section(
        "Handing over without asking",
        "A clear request's first lone candidate is handed over without \"Do you mean...?\" when it leads "
        "the runner-up by the threshold (standardised score units); the person can still say "
        "\"no, not that\", and the agent takes it back and goes on. Over the threshold: the first yes/no "
        "proposals of the dev requests (corpora/dev/dev.jsonl) and of the simulated dev dialogues "
        "(corpora/episodes/dev.jsonl) that would be handed over wrongly, and the confirmations saved (each a "
        "turn of the person). The rule: only a clear request (it names the object, or a command names it) is "
        "handed over at once; its threshold is the lowest with no wrong hand-over on dev, plus a margin for leads not seen there "
        f"(agent/learning/fitting.py); vague, feeling and untyped requests are always confirmed. Chosen: {lead:.2f}. Each cell: wrong "
        "hand-overs / confirmations saved, on the dev requests + the dev dialogues.",
        image=plot_hand_over(curve, lead, out),
        table=(["lead threshold", *[_kind_name(kind) for kind in kinds]],
               [[f"{t:g}", *[f"{cell[kind, t].wrong_requests}+{cell[kind, t].wrong_dialogues} / "
                             f"{cell[kind, t].saved_requests}+{cell[kind, t].saved_dialogues}" for kind in kinds]]
                for t in dict.fromkeys(p.threshold for p in curve)]))


def plot_sessions(rrs: list[float], out: Path) -> str:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5.5, 3.2))
    labels = ["1", "1/2", "1/3", "1/4", "≤1/5", "0"]
    counts = np.bincount([_rr_bucket(r) for r in rrs], minlength=len(labels))
    ax.bar(range(len(labels)), counts, color=OURS)
    ax.set_xticks(range(len(labels)), labels)
    ax.set_xlabel("RR of closed requests in chat sessions")
    ax.set_ylabel("requests")
    return _save(fig, out, "sessions_rr.png")


def plot_memory_sessions(bench, out: Path) -> str:
    """MRR by session index for the simulated people, with memory and without (memory_sessions.MemoryBench)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5.5, 3.4))
    sessions = range(1, len(bench.curve.with_memory) + 1)
    ax.plot(sessions, bench.curve.with_memory, "o-", ms=4, color=OURS, label="with memory")
    ax.plot(sessions, bench.curve.without, "o--", ms=4, color=BASE, label="without memory")
    ax.set_xticks(list(sessions))
    ax.set_xlabel("session")
    ax.set_ylabel("MRR of the session's dialogues")
    ax.set_title(f"{bench.people} simulated people with private preferences", fontsize=9)
    ax.legend(fontsize=8)
    return _save(fig, out, "memory_sessions.png")


def memory_section(bench, out: Path) -> Section:
    first, last = bench.curve.with_memory[0], bench.curve.with_memory[-1]
    return Section(
        "Memory of each person: MRR by session",
        f"{bench.people} simulated people (seed {bench.seed}), each with a private order of preference over the "
        f"catalog, make {bench.requests_per_session} of the dev requests with several acceptable objects a "
        f"session, over {len(bench.curve.with_memory)} sessions (`handover memory-bench`; weight "
        f"{bench.weights.weight:g}, similarity floor {bench.weights.floor:g}). MRR session 1 {first:.3f}, "
        f"session 10 {last:.3f} (without memory {bench.curve.without[-1]:.3f}). New people: "
        f"{bench.new_people_mrr:.3f} with memory, {bench.new_people_without:.3f} without. Dev requests ranked "
        f"with each person's memory: MRR {bench.dev_mrr:.4f} against {bench.dev_without:.4f} without.",
        image=plot_memory_sessions(bench, out),
        table=(["session", "with memory", "without"],
               [[str(i), _f(a), _f(b)] for i, (a, b) in enumerate(zip(bench.curve.with_memory, bench.curve.without), 1)]))


def plot_confusion(confusion, out: Path) -> str:
    """A heatmap coloured by the share of each true label, annotated with the counts."""
    plt = _plt()
    labels = [label.replace("command:", "cmd:") for label in confusion.labels]
    matrix = confusion.matrix
    shares = matrix / np.maximum(matrix.sum(axis=1, keepdims=True), 1)
    size = 2.5 + 0.42 * len(labels)
    fig, ax = plt.subplots(figsize=(size + 1, size))
    image = ax.imshow(shares, cmap="Reds", vmin=0, vmax=1)
    for (row, column), count in np.ndenumerate(matrix):
        if count:
            ax.text(column, row, str(count), ha="center", va="center", fontsize=7,
                    color="white" if shares[row, column] > 0.6 else "black")
    ticks = range(len(labels))
    ax.set_xticks(ticks, labels, rotation=60, ha="right", fontsize=8)
    ax.set_yticks(ticks, labels, fontsize=8)
    ax.set_xlabel("predicted")
    ax.set_ylabel("true")
    ax.set_title(f"{confusion.name}: accuracy {confusion.accuracy:.3f} (n={confusion.n})", fontsize=10)
    fig.colorbar(image, ax=ax, fraction=0.04, label="share of the true label")
    return _save(fig, out, f"confusion_{confusion.name.replace(' ', '_')}.png")


# ---- conversation: turns by dialogue act, pass rate per point ---------------------------------

POINT = re.compile(r"^(p\d+)-")   # a conversation dialogue's name starts with the point


@dataclass(frozen=True)
class ActRow:
    """The turns understood as one dialogue act, and how the agent handled them."""
    act: Act
    turns: int
    handled: tuple[tuple[Action, int], ...]   # the decisions' actions, most frequent first


@dataclass(frozen=True)
class PointRate:
    """One suite file's dialogues of one point: how many passed, and how many of their turns."""
    suite: str
    point: str
    dialogues: int
    dialogues_passed: int
    turns: int
    turns_passed: int


def turns_by_act(results: list) -> list[ActRow]:
    """Every turn the suites ran, by the act understood, with the actions it led to."""
    counts: dict[Act, Counter] = defaultdict(Counter)
    for result in results:
        for turn in result.transcript:
            counts[turn.understanding.act][turn.decision.action] += 1
    return [ActRow(act, sum(counts[act].values()), tuple(counts[act].most_common())) for act in Act if act in counts]


def _suite_name(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(CORPORA_DIR.resolve()))
    except ValueError:
        return str(path)


def point_rates(results: list) -> list[PointRate]:
    """Per suite file and point ("p6-..."): a turn passes when it met its expectation; the turns
    after a failed one are not run, and count as failed."""
    groups: dict[tuple[str, str], list] = defaultdict(list)
    for result in results:
        point = POINT.match(result.dialogue.name)
        if point:
            groups[(_suite_name(result.dialogue.file), point.group(1))].append(result)
    return [PointRate(suite, point, len(rs), sum(r.passed for r in rs), sum(len(r.dialogue.turns) for r in rs),
                      sum(len(r.dialogue.turns) if r.passed else r.failed_turn - 1 for r in rs))
            for (suite, point), rs in sorted(groups.items(), key=lambda g: (g[0][0], int(g[0][1][1:])))]


def plot_acts(rows: list[ActRow], out: Path) -> str:
    plt = _plt()
    actions = [a for a in Action if any(a is b for r in rows for b, _ in r.handled)]
    fig, ax = plt.subplots(figsize=(8, 0.35 * len(rows) + 1.6))
    left = np.zeros(len(rows))
    colours = plt.get_cmap("tab20")
    for k, action in enumerate(actions):
        widths = np.array([dict(r.handled).get(action, 0) for r in rows], dtype=float)
        ax.barh([r.act.value for r in rows], widths, left=left, color=colours(k % 20), label=action.value)
        left += widths
    ax.invert_yaxis()
    ax.set_xlabel("turns")
    ax.legend(fontsize=7, ncol=2, loc="lower right")
    return _save(fig, out, "acts.png")


def conversation_sections(results: list, out: Path) -> list[Section]:
    """Turns by dialogue act and how each was handled, over the suites run; and the pass rate
    per point of the conversation suites (the untuned set's among them)."""
    rows = turns_by_act(results)
    suites = sorted({_suite_name(r.dialogue.file) for r in results})
    sections = [Section(
        "Turns by dialogue act",
        f"{sum(r.turns for r in rows)} turns of {len(results)} scripted dialogues ({len(suites)} suite files: "
        f"{', '.join(suites)}), by the dialogue act the classifier understood, and the actions the agent "
        "decided on them. A dialogue stops at its first failed turn.",
        image=plot_acts(rows, out) if rows else None,
        table=(["act", "turns", "handled as"],
               [[r.act.value, str(r.turns), ", ".join(f"{a.value} {n}" for a, n in r.handled)] for r in rows]))]
    rates = point_rates(results)
    if rates:
        sections.append(Section(
            "Conversation suites: pass rate per point",
            "Dialogues named by issue 14's point (p1 dialogue acts, p2 the world kept, p3 a new request while a "
            "question is open, p4 several requests at once, p5 objects not on the table, p6 people, p7 handing "
            "over without asking). held_out/conversation_b.yaml was written before the code that handles it "
            "and never tuned on; held_out/conversation.yaml was seen while building; dialogues/ is developed "
            "against.",
            table=(["suite", "point", "dialogues passed", "turns passed", "turn pass rate"],
                   [[p.suite, p.point, f"{p.dialogues_passed}/{p.dialogues}", f"{p.turns_passed}/{p.turns}",
                     _f(p.turns_passed / p.turns)] for p in rates])))
    return sections


def _session_rrs(directory: Path) -> tuple[list[float], int]:
    if not directory.is_dir():
        raise InputError(f"{directory}: no such directory")
    sessions = list_sessions(directory)
    return [rr for s in sessions for rr in s.rrs], len(sessions)


@dataclass(frozen=True)
class Learning:
    """What the report says of the learned parameters (agent/learning builds them)."""
    learned: Learned
    cv_mrr: dict[str, float]          # the ranker's cross-validated MRR per type
    trade_off: tuple                  # the simulated dev dialogues at each level (fitting.LevelTradeOff)
    hand_over: tuple = ()             # the confident hand-over rule at each lead (fitting.HandOverPoint)


def build_report(corpora: list[Path], out: Path, learning: Learning, episodes: Path | None = None,
                 sessions: Path | None = None, progress=None, memory=None,
                 dialogues: tuple[Path, ...] = ()) -> Report:
    started = time.perf_counter()
    loaded = [(Path(p), eval_cases(Path(p))) for p in corpora]   # all errors before any work
    dialogue_list = load_suites(list(dialogues)) if dialogues else []
    episode_list, episode_results = read_episodes(episodes) if episodes else ([], [])
    session_data = _session_rrs(sessions) if sessions else None
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(f"{out}: cannot create the output directory ({error.strerror})") from None

    learned = learning.learned
    policy = learned.policy
    analyses, results = [], []
    for path, cases in loaded:
        a = evaluate.analyse(cases, learned.grounding.words, progress)
        analyses += a
        results += [evaluate.score(x, learned.grounding) for x in a]
    rows = evaluate.summarise(results)
    by_type: dict[str, list] = defaultdict(list)
    for r in results:
        by_type[r.type].append(r)

    if episode_list:
        episode_results = _simulate_all(episode_list, learned, progress)
        source = "simulated with the real dialogue manager and `handover simulate`'s simulated user"
    elif episode_results:
        source = f"results read from {episodes}"

    plot_task = progress.add_task("plotting", total=9) if progress else None

    def tick():
        if progress:
            progress.advance(plot_task)

    report = Report("handover: intention understanding report (vs. Li et al. 2021)")
    names = ", ".join(str(p) for p, _ in loaded)
    report.sections.append(Section(
        "Summary",
        f"Corpora: {names} ({len(results)} instructions). Ranker cross-validated MRR: "
        + ", ".join(f"{t} {v:.3f}" for t, v in learning.cv_mrr.items())
        + f". Policy: conformal level {policy.confidence:g} (set width {policy.choice_gap:.3f}), nothing-fits floor "
          f"{policy.nothing_fits_below:.3f}, at most {policy.max_offers} offers. "
          "Note: the MRR below is in-sample on dev (the weights were fitted on it); "
          "unseen is held out."))

    paper_rows = []
    for r in rows:
        paper_rows.append([r.type, str(r.n), _f(r.mrr), _f(PAPER_MRR.get(r.type)),
                           _f(r.baseline_mrr), _f(r.slot_accuracy), _f(PAPER_SLOT.get(r.type)),
                           _f(r.top1)])
    report.sections.append(Section(
        "Against the paper's published numbers",
        "li2021 reports MRR (Eq. 6-7) and slot accuracy (Eq. 5) per instruction type; "
        "its 0.483 is the MRR for untrained sentence structures (our unseen corpus).",
        table=(["type", "n", "MRR (ours)", "MRR (li2021)", "MiniLM baseline MRR",
                "slot acc (ours)", "slot acc (li2021)", "top-1"], paper_rows)))

    report.sections.append(Section(
        "Reciprocal rank distribution per request type (Fig. 3)",
        "Share of instructions at each reciprocal rank, ours vs the whole-sentence MiniLM baseline.",
        image=plot_rr_distributions(by_type, out)))
    tick()
    per_scenario = scenario_mrr([r for r in results if r.type != "unseen"] or results)
    report.sections.append(Section(
        "Scenario-specific MRR grouped by category (Fig. 4)",
        f"{len(per_scenario)} scenarios; each box holds the scenarios whose scene contains the "
        "category (groups intersect, as in the paper).",
        image=plot_scenarios(per_scenario, out)))
    tick()
    report.sections.append(Section("Slot accuracy per request type (Eq. 5)",
                                   image=plot_slots(rows, out)))
    tick()
    report.sections.append(Section("Ranker vs MiniLM sentence baseline per type (MRR)",
                                   image=plot_ranker_vs_baseline(rows, out)))
    tick()
    for confusion in classifier_confusions():
        report.sections.append(Section(
            f"Confusion matrix: the {confusion.name} classifier",
            f"Accuracy {confusion.accuracy:.3f} over the {confusion.n} training sentences, each "
            f"predicted by {confusion.folds}-fold cross-validation grouped by sentence frame "
            "(item and target words masked), so no frame is on both sides of a split."
            + (" 'no' includes a no with new information (understand() tells them apart after the "
               "classifier)." if "no" in confusion.labels else ""),
            image=plot_confusion(confusion, out)))
        tick()

    openings = {f"episodes {episodes.name}": simulate.openings(episode_list, learned)} if episode_list else {}
    report.sections += asking_sections(learning, results, openings, out)
    report.sections.append(hand_over_section(learning, out))
    tick()

    if episode_results:
        n = len(episode_results)
        ok = sum(bool(r["success"]) for r in episode_results)
        report.sections.append(Section(
            "Feedback turns and proposals per episode",
            f"{n} episodes from {episodes}, {source}: {ok}/{n} handed over the goal "
            f"({ok / n:.1%}); mean proposals {statistics.mean(r['proposals'] for r in episode_results):.2f}, "
            f"mean turns {statistics.mean(r['turns'] for r in episode_results):.2f}.",
            image=plot_episodes(episode_results, out)))
    else:
        report.sections.append(Section("Feedback turns and proposals per episode",
                                       "No episodes given (--episodes PATH)."))
    tick()

    if session_data is not None:
        rrs, count = session_data
        if rrs:
            report.sections.append(Section(
                "Chat sessions",
                f"{count} sessions in {sessions}, {len(rrs)} closed requests, "
                f"MRR {sum(rrs) / len(rrs):.3f}.", image=plot_sessions(rrs, out)))
        else:
            report.sections.append(Section("Chat sessions",
                                           f"{count} sessions in {sessions}; no closed requests."))
    tick()
    if memory is not None:  # a memory_sessions.MemoryBench
        report.sections.append(memory_section(memory, out))
    if dialogue_list:
        report.sections += conversation_sections(list(run_dialogues(dialogue_list, progress, learned=learned)), out)
    report.sections.append(Section(
        "Run", f"Generated {time.strftime('%Y-%m-%d %H:%M:%S')} in "
               f"{time.perf_counter() - started:.1f} s."))
    return report


def check_out(out: Path) -> None:
    """InputError, before any work, unless the report can go into `out`: it writes index.html,
    report.md and PNG figures there, as regular files."""
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: not a directory")
    for path in (out / "index.html", out / "report.md", *out.glob("*.png")):
        check_writable(path)


def write_report(report: Report, out: Path) -> tuple[Path, Path]:
    md, page = out / "report.md", out / "index.html"
    write_atomic(md, report.markdown().encode())
    write_atomic(page, report.html().encode())
    return page, md
