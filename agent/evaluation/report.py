"""`handover report`: one HTML + Markdown page with the li2021 figures and our numbers.

    handover report [--corpus PATH ...] [--episodes PATH] [--sessions DIR] --out DIR

Writes DIR/index.html and DIR/report.md (the same content) and the PNG plots they embed by
relative path: RR distributions per request type (li2021 Fig. 3, ours vs the MiniLM sentence
baseline), scenario-specific MRR grouped by category (Fig. 4), slot accuracy (Eq. 5) per type,
proposals / turns per simulated episode, ranker vs baseline MRR per type, the confusion
matrices of the NLU's two classifiers, the clarification trade-off curve, and a table
against the paper's published numbers.

The lead wires `register(subparsers)` into agent/cli.py; the handler returns the exit code and
raises agent.evaluation.cases.InputError for missing or bad input files (cli.main prints it, exit 2).
"""
from __future__ import annotations

import html
import io
import statistics
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from agent.dialogue.manager import Learned
from agent.dialogue.session_log import list_sessions
from agent.evaluation import requests as evaluate
from agent.evaluation import simulated_user as simulate
from agent.evaluation.cases import InputError, eval_cases, json_lines
from agent.evaluation.classifiers import classifier_confusions
from agent.evaluation.simulated_user import run_episode
from grounding.catalog import load_catalog
from grounding.store import CORPORA_DIR, check_writable, write_atomic

DEFAULT_CORPORA = (str(CORPORA_DIR / "dev" / "dev.jsonl"), str(CORPORA_DIR / "dev" / "unseen.jsonl"))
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
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    ax.plot([t.question_rate for t in table], [t.mean_proposals for t in table], "o-",
            color=OURS, ms=3)
    best = min(table, key=lambda t: abs(t.gap - chosen))
    ax.scatter([best.question_rate], [best.mean_proposals], s=80, color=PAPER, zorder=3,
               label=f"calibrated gap {chosen:g}")
    ax.set_xlabel("choice questions per dialogue")
    ax.set_ylabel("mean proposals to the goal")
    ax.legend(fontsize=8)
    return _save(fig, out, "trade_off.png")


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
    trade_off: tuple                  # the choice-gap calibration curve (fitting.DialogueTradeOff)


def build_report(corpora: list[Path], out: Path, learning: Learning, episodes: Path | None = None,
                 sessions: Path | None = None, progress=None) -> Report:
    started = time.perf_counter()
    loaded = [(Path(p), eval_cases(Path(p))) for p in corpora]   # all errors before any work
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
        + f". Policy: choice gap {policy.choice_gap:g}, nothing-fits floor "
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

    table = learning.trade_off
    report.sections.append(Section(
        "Clarification trade-off",
        "Choice questions vs proposals needed, over the simulated dev dialogues "
        "(corpora/episodes/dev.jsonl), as the choice gap grows from 0 to 1 standardised score "
        "units; a choice question counts as a proposal. The gap is calibrated on this curve.",
        image=plot_trade_off(table, policy.choice_gap, out),
        table=(["gap", "questions per dialogue", "mean proposals"],
               [[f"{t.gap:g}", _f(t.question_rate), _f(t.mean_proposals)] for t in table])))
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
