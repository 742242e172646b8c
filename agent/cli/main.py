"""The `handover` command line."""
from __future__ import annotations

import argparse
import json
import logging
import math
import sys
from contextlib import contextmanager
from dataclasses import asdict
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from agent.cli.outcome import add_json, add_thresholds, verdict
from agent.evaluation import sweep
from agent.evaluation.cases import InputError
from agent.learning import user_catalog
from grounding.store import CORPORA_DIR, check_writable

MAX_DRAWS = 1000  # eval --draws: noise draws per pointing case
MAX_PEOPLE = 100  # memory-bench --people
FIT_CORPUS = CORPORA_DIR / "dev" / "dev.jsonl"  # what the ranker is fitted on: generalise's default


def _version() -> str:
    try:
        return version("handover")
    except PackageNotFoundError:
        return "unknown"


def _confidence(text: str) -> float:
    try:
        level = float(text)
    except ValueError:
        level = math.nan
    if not 0 < level < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a level between 0 and 1 (e.g. 0.9)")
    return level


def _add_confidence(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--confidence", type=_confidence, metavar="LEVEL",
                        help="candidate sets hold the wanted object with this probability "
                             "(conformal, calibrated on the dev requests; default chosen on the dev dialogues)")


def _learned(args):
    """The trained parameters, at the --confidence level asked for."""
    from agent.learning.artefacts import trained
    learned = trained()
    return learned.at_confidence(args.confidence) if args.confidence is not None else learned


def _eval(args) -> int:
    from functools import partial

    from rich.console import Console
    from rich.progress import Progress

    from agent.cli.tables import decision_table, eval_table
    from agent.evaluation import requests as evaluate
    from agent.evaluation.cases import eval_cases

    if not 1 <= args.draws <= MAX_DRAWS:
        raise InputError(f"--draws must be from 1 to {MAX_DRAWS}")
    if args.json and (args.modes or args.calibrate):
        raise InputError("--json prints the eval table only: it does not go with --modes or --calibrate")
    if args.out:
        check_writable(Path(args.out))  # now, not after the run
    user_catalog.apply(args)
    cases = eval_cases(Path(args.corpus))
    learned = _learned(args)
    grounding = learned.grounding
    with Progress(console=Console(stderr=True), transient=True, disable=args.quiet) as progress:
        work = partial(sweep.scored, grounding=grounding)
        results = list(sweep.sweep(work, cases, args.jobs, args.backend, progress))
    analyses = [r.analysis for r in results]
    if args.out:
        evaluate.write_predictions(results, Path(args.out), learned.policy)
    rows = evaluate.summarise(results)
    decisions = evaluate.decision_summary(results, learned.policy)
    if args.json:
        print(json.dumps({"corpus": args.corpus, "rows": [asdict(row) for row in rows],
                          "confidence": learned.policy.confidence,
                          "first_decisions": [asdict(row) for row in decisions]}))
    else:
        Console().print(eval_table(rows, title=f"handover eval {args.corpus}"))
        Console().print(decision_table(decisions, learned.policy))
    if args.modes or args.calibrate:
        _modes(args, analyses, grounding.weights)
    overall = rows[-1]  # "all", or the one type there is
    return verdict({"mrr": overall.mrr, "slot": overall.slot_accuracy, "top1": overall.top1}, args)


def _modes(args, analyses, weights) -> None:
    from rich.console import Console

    from agent.evaluation import gesture_modes as modes

    prepared = modes.prepare(analyses, weights, args.draws)
    if not prepared:
        raise InputError(f"{args.corpus}: no line has a 'gesture': --modes and --calibrate need them")
    console = Console(width=max(Console().width, 150))  # twelve columns of numbers
    if args.calibrate:
        width, epsilon, grid = modes.calibrate(prepared)
        console.print(grid)
        console.print(modes.modes_table(prepared, f"modes at the best setting, {args.corpus}", width, epsilon))
    if args.modes:
        console.print(modes.modes_table(prepared, f"language / gesture / combined, {args.corpus}"))


def _train(args) -> int:
    from rich.console import Console

    from agent.learning.artefacts import act_model, attribute_model, dialogue_calibration, train_all
    from agent.learning.artefacts import ranker as load_ranker

    if args.if_needed:
        load_ranker()  # builds only what is missing or stale, with a notice
        attribute_model()
        act_model()
        dialogue_calibration(args.jobs, args.backend)
        return 0
    nlu, ranker = train_all(args.jobs)
    console = Console()
    console.print(f"CRF: c1={nlu.c1} c2={nlu.c2} (cross-validated token F1 {nlu.cv_f1:.3f})")
    console.print("ranker weights: " + ", ".join(f"{w:+.2f}" for w in ranker.weights))
    console.print(f"nothing-fits floor {ranker.policy.nothing_fits_below:.2f}; with every acceptable object removed, "
                  f"{ranker.nothing_fits_caught:.0%} of dev requests get 'nothing really fits'")
    console.print("cross-validated MRR: " + ", ".join(f"{t} {v:.3f}" for t, v in ranker.cv_mrr.items()))
    words = attribute_model()
    console.print(f"attribute words: {len(words.words)} describing, {len(words.relation_words)} relational, "
                  f"{len(words.heads)} kind words")
    policy = dialogue_calibration(args.jobs, args.backend).policy
    console.print(f"candidate sets: conformal level {policy.confidence:g} (chosen on simulated dialogues), "
                  f"width {policy.choice_gap:.3f}; a clear request handed over without asking from a lead of "
                  f"{policy.hand_over_lead:.2f}")
    return 0


def _sessions(args) -> int:
    from rich.console import Console

    from agent.cli.tables import sessions_table
    from agent.dialogue.session_log import list_sessions, sessions_dir

    directory = sessions_dir(args.dir)
    found = list_sessions(directory)
    if args.json:
        print(json.dumps({"dir": str(directory), "sessions": [asdict(s) for s in found]}, default=str))
        return 0
    if not found:
        print(f"no sessions in {directory}")
        return 0
    Console().print(sessions_table(found))
    return 0


def _chat(args) -> int:
    from agent.cli.chat import run_chat
    user_catalog.apply(args)
    return run_chat(args)


def _dialogues(args) -> int:
    from agent.evaluation.suites import run_suites
    from agent.learning.artefacts import trained
    if args.json and args.verbose:
        raise InputError("--json prints the results only: it does not go with --verbose")
    user_catalog.apply(args)
    return run_suites([Path(p) for p in args.paths], trained(), verbose=args.verbose,
                      jobs=args.jobs, backend=args.backend, as_json=args.json)


def _simulate(args) -> int:
    from agent.evaluation.simulated_user import run_episodes
    if args.out:
        check_writable(Path(args.out))  # now, not after the run
    user_catalog.apply(args)
    summary = run_episodes(Path(args.episodes), _learned(args), Path(args.out) if args.out else None,
                           jobs=args.jobs, backend=args.backend, as_json=args.json)
    return verdict({"success": summary.success_rate, "mrr": summary.mrr,
                    "proposals": summary.mean_proposals, "questions": summary.mean_questions}, args)


def _memory_bench(args) -> int:
    from rich.console import Console
    from rich.progress import Progress

    from agent.dialogue.memory import MemoryWeights
    from agent.evaluation import memory_sessions as bench
    from agent.learning.artefacts import trained

    if not 1 <= args.people <= MAX_PEOPLE:
        raise InputError(f"--people must be from 1 to {MAX_PEOPLE}")
    learned = trained()
    with Progress(console=Console(stderr=True), transient=True, disable=args.quiet) as progress:
        at = bench.setting(learned, args.seed, args.people, corpus=Path(args.corpus), progress=progress)
        if args.calibrate:
            result, grid = bench.calibrate(learned, at, progress)
        else:
            result, grid = bench.run_memory_bench(learned, MemoryWeights(), at, progress), []
    if args.json:
        print(json.dumps({**bench.record(result), "grid": [bench.record(b) for b in grid]}))
        return 0
    console = Console()
    if grid:
        console.print(bench.grid_table(grid, result))
    console.print(bench.session_table(result))
    for line in bench.summary_lines(result):
        console.print(line)
    return 0


def _generalise(args) -> int:
    from rich.console import Console
    from rich.progress import Progress

    from agent.cli.tables import generalisation_table
    from agent.evaluation.cases import eval_cases
    from agent.learning.artefacts import trained
    from agent.learning.generalisation import generalise

    cases = eval_cases(Path(args.corpus))
    trained()  # the NLU, built on the built-in catalog
    with Progress(console=Console(stderr=True), transient=True, disable=args.quiet) as progress:
        result = generalise(cases, progress)
    if args.json:
        print(json.dumps(asdict(result)))
    else:
        console = Console(width=max(Console().width, 110))  # nine columns of numbers
        console.print(generalisation_table(result, f"handover generalise {args.corpus}"))
        names = result.new_names
        console.print(f"item slot on {names.n} clear lines with the object words replaced by names the tagger never "
                      f"saw: {names.item_accuracy:.3f} (as written: {names.original_accuracy:.3f}); e.g. "
                      + "; ".join(names.examples[:3]), soft_wrap=True)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="handover",
        description="A robot assistant that works out which object you want and hands it over.")
    parser.add_argument("--version", action="version", version=f"handover {_version()}")
    # dest log_level, not verbose/quiet: a subcommand's own --verbose/--quiet default would overwrite it
    loudness = parser.add_mutually_exclusive_group()
    loudness.add_argument("-v", "--verbose", dest="log_level", action="store_const", const=logging.INFO,
                          default=logging.WARNING, help="also log what is being done (to stderr)")
    loudness.add_argument("-q", "--quiet", dest="log_level", action="store_const", const=logging.ERROR,
                          help="log errors only, and no progress bars (implies eval/report --quiet)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    from agent.cli import (  # light: the voice extra loads only when used
        voice,
        voice_bench,
    )

    chat = sub.add_parser("chat", help="talk to the robot (the main job)")
    chat.add_argument("--categories", help="scene = every item of these categories, e.g. food,kitchen,indoor")
    chat.add_argument("--items", help="scene = these catalog items, comma-separated")
    chat.add_argument("--users", default="host,Furong", help="people at the table (default host,Furong)")
    chat.add_argument("--speaker", help="who is typing (default: the first user)")
    chat.add_argument("--no-sim", action="store_true", help="text only: no physics simulation")
    chat.add_argument("--sessions", help="where session logs go (default ~/.local/share/handover/sessions)")
    chat.add_argument("--no-memory", action="store_true",
                      help="start cold: neither use nor keep what each person meant in past sessions")
    user_catalog.add_options(chat)
    voice.add_chat_options(chat)
    chat.set_defaults(handler=_chat)

    train = sub.add_parser("train", help="rebuild the CRF tagger, classifiers and ranker weights")
    train.add_argument("--if-needed", action="store_true",
                       help="build only what is missing or out of date (what `make` runs)")
    sweep.add_options(train)  # the CRF grid, and the level choice's simulated dialogues
    train.set_defaults(handler=_train)

    ev = sub.add_parser("eval", help="slot accuracy and MRR per request type on a JSONL corpus")
    ev.add_argument("corpus")
    ev.add_argument("--out", help="write one prediction per line here")
    ev.add_argument("--quiet", action="store_true", help="no progress bar")
    ev.add_argument("--modes", action="store_true",
                    help="lines with a gesture: top-1 and MRR of language only, gesture only and both, per noise level")
    ev.add_argument("--calibrate", action="store_true",
                    help="lines with a gesture: search the gesture width and fusion floor (on a tuning split)")
    ev.add_argument("--draws", type=int, default=1,
                    help="with --modes/--calibrate: point every case N times with fresh noise and average")
    sweep.add_options(ev)
    add_json(ev)
    user_catalog.add_options(ev)
    add_thresholds(ev, {"mrr": 1, "slot": 1, "top1": 1})
    _add_confidence(ev)
    ev.set_defaults(handler=_eval)

    dialogues = sub.add_parser("dialogues", help="run scripted dialogue suites (YAML)")
    dialogues.add_argument("paths", nargs="*", default=[str(CORPORA_DIR / "dialogues")],
                           help="suite files or folders (default: the packaged corpora/dialogues)")
    dialogues.add_argument("--verbose", "-v", action="store_true", help="print every turn")
    sweep.add_options(dialogues)
    user_catalog.add_options(dialogues)
    add_json(dialogues)
    dialogues.set_defaults(handler=_dialogues)

    simulate = sub.add_parser("simulate", help="run simulated users over episodes (JSONL)")
    simulate.add_argument("episodes")
    simulate.add_argument("--out", help="write one result per episode here")
    sweep.add_options(simulate)
    user_catalog.add_options(simulate)
    add_json(simulate)
    add_thresholds(simulate, {"success": 1, "mrr": 1}, {"proposals": math.inf, "questions": math.inf})
    _add_confidence(simulate)
    simulate.set_defaults(handler=_simulate)

    memory = sub.add_parser("memory-bench", help="simulated people over 10 sessions: MRR by session with memory")
    memory.add_argument("--corpus", default=str(FIT_CORPUS),
                        help="the requests (default corpora/dev/dev.jsonl): those with several acceptable objects "
                             "make the sessions, all of them the check that memory costs no MRR")
    memory.add_argument("--people", type=int, default=8, help="simulated people (default 8)")
    memory.add_argument("--seed", type=int, default=0, help="who prefers what, and which requests (default 0)")
    memory.add_argument("--calibrate", action="store_true",
                        help="search the memory's weight and similarity floor (the grid, then the chosen one)")
    memory.add_argument("--quiet", action="store_true", help="no progress bar")
    add_json(memory)
    memory.set_defaults(handler=_memory_bench)

    general = sub.add_parser("generalise", help="MRR on objects with derived knowledge only (leave one category out)")
    general.add_argument("corpus", nargs="?", default=str(FIT_CORPUS),
                         help="the labelled requests (default corpora/dev/dev.jsonl, what the ranker is fitted on)")
    general.add_argument("--quiet", action="store_true", help="no progress bar")
    add_json(general)
    general.set_defaults(handler=_generalise)

    sessions = sub.add_parser("sessions", help="list past chat sessions with their MRR")
    sessions.add_argument("--dir", help="the sessions directory (default ~/.local/share/handover/sessions)")
    add_json(sessions)
    sessions.set_defaults(handler=_sessions)

    from agent.cli import bench, parse_command, sim_command
    from agent.cli import report_command as report

    parse_command.register(sub)
    report.register(sub)
    bench.register(sub)
    sim_command.register(sub)
    voice.register(sub)
    voice_bench.register(sub)
    return parser


class _PlainFormatter(logging.Formatter):
    """No colour, no timestamps: "notice: ..." and "error: ..." lines, as the commands printed
    before they logged."""

    def format(self, record: logging.LogRecord) -> str:
        name = "notice" if record.levelno == logging.WARNING else record.levelname.lower()
        return f"{name}: {super().format(record)}"


@contextmanager
def _logging_to_stderr(level: int):
    """Plain lines on stderr while the command runs; undone afterwards, as tests call main()
    in-process (a handler left behind would write to their closed capture streams)."""
    root = logging.getLogger()
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_PlainFormatter())
    previous = root.level
    root.addHandler(handler)
    root.setLevel(level)
    try:
        yield
    finally:
        root.removeHandler(handler)
        root.setLevel(previous)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.log_level >= logging.ERROR and hasattr(args, "quiet"):
        args.quiet = True  # the global -q also hides eval's and report's progress bars
    with _logging_to_stderr(args.log_level):
        return _run(parser, args)


def _run(parser: argparse.ArgumentParser, args) -> int:
    if not getattr(args, "handler", None):
        parser.print_help()
        return 0
    try:
        return args.handler(args) or 0
    except InputError as error:
        logging.getLogger(__name__).error("%s", error)
        return 2
    except KeyboardInterrupt:
        print("", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
