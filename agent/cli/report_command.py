"""`handover report`: the evaluation report, over the trained parameters."""
from __future__ import annotations

from pathlib import Path

from grounding.store import CORPORA_DIR


def run(args) -> int:
    # the models load here, not when the command line is parsed (the chat greets first)
    from rich.progress import Progress

    from agent.evaluation.report import (
        DEFAULT_CORPORA,
        DEFAULT_DIALOGUES,
        Learning,
        build_report,
        check_out,
        write_report,
    )
    from agent.evaluation.cases import InputError
    from agent.learning.artefacts import dialogue_calibration, ranker, trained
    if args.memory_people < 0:
        raise InputError("--memory-people must be 0 or more")
    corpora = [Path(p) for p in (args.corpus or DEFAULT_CORPORA)]
    out = Path(args.out)
    check_out(out)
    model = ranker()
    calibration = dialogue_calibration()
    learning = Learning(trained(), model.cv_mrr, calibration.levels, calibration.hand_over)
    with Progress(transient=True, disable=getattr(args, "quiet", False)) as progress:
        memory = None
        if args.memory_people:
            from agent.dialogue.memory import MemoryWeights
            from agent.evaluation.memory_sessions import run_memory_bench, setting
            at = setting(learning.learned, people_count=args.memory_people, progress=progress)
            memory = run_memory_bench(learning.learned, MemoryWeights(), at, progress)
        report = build_report(corpora, out, learning, Path(args.episodes) if args.episodes else None,
                              Path(args.sessions) if args.sessions else None, progress, memory,
                              tuple(Path(p) for p in (args.dialogues or DEFAULT_DIALOGUES)))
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
    p.add_argument("--dialogues", action="append", metavar="PATH",
                   help="dialogue suites (YAML files or folders; repeatable) for the turns by dialogue act "
                        "and the pass rate per point (default corpora/dialogues and corpora/held_out)")
    p.add_argument("--memory-people", type=int, default=8, metavar="N",
                   help="simulated people for the memory section, as `handover memory-bench` (default 8; 0: none)")
    p.add_argument("--out", required=True, metavar="DIR", help="where index.html, report.md go")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(handler=run)

