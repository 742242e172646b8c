"""`handover report`: the evaluation report, over the trained parameters."""
from __future__ import annotations

from pathlib import Path

from grounding.store import CORPORA_DIR


def run(args) -> int:
    # the models load here, not when the command line is parsed (the chat greets first)
    from rich.progress import Progress

    from agent.evaluation.report import (
        DEFAULT_CORPORA,
        Learning,
        build_report,
        check_out,
        write_report,
    )
    from agent.learning.artefacts import dialogue_calibration, ranker, trained
    corpora = [Path(p) for p in (args.corpus or DEFAULT_CORPORA)]
    out = Path(args.out)
    check_out(out)
    model = ranker()
    _, trade_off = dialogue_calibration()
    learning = Learning(trained(), model.cv_mrr, trade_off)
    with Progress(transient=True, disable=getattr(args, "quiet", False)) as progress:
        report = build_report(corpora, out, learning, Path(args.episodes) if args.episodes else None,
                              Path(args.sessions) if args.sessions else None, progress)
    page, md = write_report(report, out)
    print(f"wrote {page} and {md}")
    return 0


def register(subparsers) -> None:
    """Add `report` to an argparse subparsers (agent/cli/main.py calls args.handler(args))."""
    p = subparsers.add_parser("report", help="HTML/Markdown report with the li2021 figures")
    p.add_argument("--corpus", action="append", metavar="PATH",
                   help="JSONL corpus (repeatable; default corpora/dev/dev.jsonl and "
                        "corpora/dev/unseen.jsonl)")
    p.add_argument("--episodes", metavar="PATH", default=str(CORPORA_DIR / "episodes" / "dev.jsonl"),
                   help="episodes JSONL to simulate, or `handover simulate --out` results "
                        "(default corpora/episodes/dev.jsonl)")
    p.add_argument("--sessions", metavar="DIR", help="chat session logs to include")
    p.add_argument("--out", required=True, metavar="DIR", help="where index.html, report.md go")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(handler=run)

