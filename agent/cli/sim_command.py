"""CLI glue for the simulator: `handover sim handover ITEM --to USER` and `handover sim bench`.

The lead wires `register(subparsers)` into agent/cli.py (argparse). Handlers return the
process exit code: 0 success, 1 a handover that ran but failed, 2 a bad request.
"""
from __future__ import annotations

import argparse
import json
import logging
from functools import partial
from pathlib import Path

from agent.evaluation import sweep
from agent.learning import user_catalog

log = logging.getLogger(__name__)


def register(subparsers) -> None:
    """Add the `sim` subcommand (with `handover` and `bench`) to an argparse subparsers."""
    sim = subparsers.add_parser("sim", help="run the simulated Panda")
    sub = sim.add_subparsers(dest="sim_command", metavar="{handover,bench}")
    sub.required = True

    ho = sub.add_parser("handover", help="hand ITEM to a user in simulation")
    ho.add_argument("item", help="catalog item name (quote names with spaces)")
    ho.add_argument("--to", required=True, help="user who receives it (e.g. host, Furong)")
    ho.add_argument("--seed", type=int, default=0, help="layout / planner seed")
    ho.add_argument("--render", type=Path, default=None, metavar="DIR",
                    help="save before/after PNGs here (needs a Vulkan device)")
    ho.add_argument("--items", default=None, help="comma-separated scene items (default: seeded)")
    ho.add_argument("--users", default=None, help="comma-separated users (default: catalog users)")
    ho.add_argument("--json", action="store_true", help="print one JSON line")
    user_catalog.add_options(ho)
    ho.set_defaults(handler=_handover)

    be = sub.add_parser("bench", help="timing, perception and success numbers as JSON")
    be.add_argument("--seeds", default=None, metavar="A-B",
                    help="full scenes: on each seed, every item of a whole scenario (three "
                         "categories) to each user (instead of --items/--all/--trials)")
    be.add_argument("--items", default="banana,cup,book,apple", help="comma-separated items")
    be.add_argument("--all", action="store_true", help="every catalog item")
    be.add_argument("--trials", type=int, default=3, help="seeded 6-item scenes per item and user")
    be.add_argument("--no-perception", action="store_true",
                    help="skip the perception numbers (5 extra 12-item scenes)")
    sweep.add_options(be)
    be.set_defaults(handler=_bench)


def _split(text: str | None) -> list[str] | None:
    if text is None:
        return None
    return [x.strip() for x in text.split(",") if x.strip()]


def _error(msg: str) -> int:
    log.error("%s", msg)
    return 2


def _handover(args: argparse.Namespace) -> int:
    from grounding.catalog import load_catalog
    user_catalog.apply(args, models=False)  # no ranking here: only the objects' bodies
    catalog = load_catalog()
    users = tuple(_split(args.users) or catalog.users)
    items = _split(args.items)
    if args.item not in catalog.names:
        return _error(f"unknown item {args.item!r} (see corpora/objects.yaml)")
    if args.to not in users:
        return _error(f"unknown user {args.to!r} (users: {', '.join(users)})")
    if items is not None:
        unknown = catalog.unknown(items)
        if unknown:
            return _error(f"unknown scene item(s): {', '.join(unknown)}")
    from sim.assets import AssetsMissing
    from sim.quiet import stdout_to_stderr
    from sim.scene import render_available
    if args.render is not None and not render_available():
        log.warning("sim: no Vulkan rendering device: --render ignored, no PNGs saved "
                    "(run .ci/install-render.sh)")
    try:
        with stdout_to_stderr():   # mplib / OMPL print to stdout
            from sim.handover import run_handover
            result = run_handover(args.item, args.to, scene_items=items, users=users,
                                  seed=args.seed, render_dir=args.render)
    except AssetsMissing as exc:
        return _error(str(exc))
    except (KeyError, ValueError) as exc:
        return _error(str(exc).strip("'\""))
    except RuntimeError as exc:
        return _error(str(exc))
    if args.json:
        print(json.dumps(result.as_dict()))
    else:
        state = "delivered" if result.success else f"FAILED ({result.reason})"
        print(f"{result.item} -> {result.to}: {state}; {result.distance_m * 100:.1f} cm from the palm, "
              f"{result.grasp or '-'} grasp, {result.perception} perception, "
              f"sim {result.sim_s:.1f} s, wall {result.wall_s:.2f} s")
        for snap in result.snapshots:
            print(f"  saved {snap}")
    return 0 if result.success else 1


def _bench(args: argparse.Namespace) -> int:
    from grounding.catalog import load_catalog
    from sim.bench import full_jobs, parse_seeds, small_jobs
    catalog = load_catalog()
    if args.seeds is not None:
        try:
            jobs = full_jobs(parse_seeds(args.seeds))
        except ValueError as exc:
            return _error(f"--seeds: {exc}")
    else:
        items = list(catalog.names) if args.all else (_split(args.items) or [])
        unknown = catalog.unknown(items)
        if unknown or not items:
            return _error(f"unknown item(s): {', '.join(unknown)}" if unknown else "no items")
        jobs = small_jobs(items, args.trials)
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from sim.assets import AssetsMissing
    from sim.bench import run, wilson

    console = Console(stderr=True)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
               TextColumn("{task.fields[rate]}"), TimeRemainingColumn())
    with Progress(*columns, console=console, transient=True,
                  disable=logging.getLogger().level > logging.WARNING) as progress:
        task = progress.add_task("handovers", total=len(jobs), rate="")

        def map_trials(trial, jobs):  # a worker builds its simulator on its first trial
            results = (map(trial, jobs) if args.jobs == 1 else
                       sweep.sweep(partial(sweep.each, trial), jobs, args.jobs, args.backend, warm=None))
            done, ok = [], 0
            for result in results:  # the bar shows the success rate and its interval so far
                done.append(result)
                ok += int(result[0].success)
                low, high = wilson(ok, len(done))
                progress.update(task, advance=1, rate=f"{ok}/{len(done)} ok, 95% {low:.3f}-{high:.3f}")
            return done

        try:
            report = run(jobs, None, verbose=False, map_trials=map_trials,
                         perception=not args.no_perception)
        except AssetsMissing as exc:
            return _error(str(exc))
    summary = {k: report[k] for k in ("perception_source", "handovers", "successes", "success_rate",
                                      "wilson95", "retried", "failures_by_reason",
                                      "wall_s_median", "wall_s_p90", "wall_s_median_successes",
                                      "cpu_s_median", "sim_s_median", "render_s_per_frame_median",
                                      "perception",
                                      "failures")}
    if args.seeds is not None:
        summary["seeds"] = args.seeds
    low, high = report["wilson95"]
    console.print(f"{report['successes']}/{report['handovers']} handovers succeeded "
                  f"({report['success_rate']:.1%}, 95% Wilson interval {low:.1%}-{high:.1%}); "
                  f"median wall time {report['wall_s_median']} s")
    print(json.dumps(summary))
    return 0
