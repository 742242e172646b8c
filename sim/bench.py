"""Measurements: handover success per item and user, wall time, render time, perception.

    python -m sim.bench                   # quick: a few items in 6-item scenes, JSON summary
    python -m sim.bench --all             # every catalog item to every user over --trials seeds
    python -m sim.bench --seeds 1000-1028 # full scenes: every item of seed's scenario to each user

A full scene is a scenario (three categories, seed % 35 of `Catalog.scenarios()`) with all its
items, laid out with the seed. `handover sim bench` runs the same on joblib workers.
"""
from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
import zlib
from collections import defaultdict
from functools import lru_cache, partial

import numpy as np

from grounding.catalog import load_catalog
from grounding.perception import compare
from sim.handover import KINDS, HandoverResult, HandoverSimulator
from sim.perceive import perceive
from sim.quiet import silenced

SCENE_SIZE = 6
USERS = ("host", "Furong")  # HandoverSimulator's default users


def scene_for(item: str, seed: int, n: int = SCENE_SIZE) -> list[str]:
    names = [x for x in load_catalog().names if x != item]
    rng = np.random.default_rng([seed, zlib.crc32(item.encode())])
    return [item] + [str(x) for x in rng.choice(names, n - 1, replace=False)]


def full_scene(seed: int) -> tuple[str, ...]:
    """Every item of one scenario (three categories), chosen by the seed."""
    catalog = load_catalog()
    scenarios = catalog.scenarios()
    return catalog.scene_of(scenarios[seed % len(scenarios)])


def small_jobs(items: list[str], trials: int) -> list[tuple]:
    """Each item to each user in `trials` seeded 6-item scenes."""
    return [(item, user, seed, tuple(scene_for(item, seed)))
            for item in items for user in USERS for seed in range(trials)]


def full_jobs(seeds: range) -> list[tuple]:
    """Every item of each seed's full scene to each user."""
    return [(item, user, seed, full_scene(seed))
            for seed in seeds for item in full_scene(seed) for user in USERS]


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """The Wilson score interval of k successes in n trials (95% for z = 1.96)."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def perception_numbers(sim: HandoverSimulator, scenes: int = 5, n_items: int = 12) -> dict:
    if sim.table.camera is None:
        return {"available": False, "reason": "no rendering device (ground-truth perception)"}
    names = list(load_catalog().names)
    rows, times = [], []
    for seed in range(scenes):
        rng = np.random.default_rng(1000 + seed)
        sim.reset(seed=seed, items=[str(x) for x in rng.choice(names, n_items, replace=False)])
        t0 = time.perf_counter()
        dets = perceive(sim.table)
        times.append(time.perf_counter() - t0)
        truths = sim.table.ground_truth()
        rep = compare(dets, truths)
        cat = {t.name: t.colour for t in truths}
        rep["colour_match"] = sum(1 for d in dets if d.colour == cat.get(d.name))
        rows.append(rep)
    return {
        "available": True, "scenes": scenes, "items_per_scene": n_items,
        "found": f"{sum(r['found'] for r in rows)}/{sum(r['objects'] for r in rows)}",
        "centroid_err_mean_m": round(statistics.mean(r["centroid_err_mean_m"] for r in rows), 5),
        "centroid_err_max_m": round(max(r["centroid_err_max_m"] for r in rows), 5),
        "size_err_mean_m": round(statistics.mean(r["size_err_mean_m"] for r in rows), 5),
        "size_err_max_m": round(max(r["size_err_max_m"] for r in rows), 5),
        "colour_name_matches_catalog": f"{sum(r['colour_match'] for r in rows)}/{sum(r['found'] for r in rows)}",
        "perceive_s_median": round(statistics.median(times), 4),
        "mesh_items": mesh_item_errors(sim, [n for n in names if n in sim.table.bodies], scenes),
    }


def mesh_item_errors(sim: HandoverSimulator, items: list[str], scenes: int) -> dict:
    """Per mesh-bodied item, over `scenes` seeded scenes of them all: how often the camera found
    it, its worst centroid and box-size errors."""
    seen: dict[str, list[dict]] = defaultdict(list)
    for seed in range(scenes):
        sim.reset(seed=seed, items=items)
        dets = perceive(sim.table)
        for truth in sim.table.ground_truth():
            seen[truth.name].append(compare(dets, [truth]))
    return {name: {"found": f"{sum(r['found'] for r in rows)}/{len(rows)}",
                   "centroid_err_max_m": round(max(r["centroid_err_max_m"] or 0 for r in rows), 5),
                   "size_err_max_m": round(max(r["size_err_max_m"] or 0 for r in rows), 5)}
            for name, rows in seen.items()}


@lru_cache(maxsize=2)
def simulator(render: bool | None) -> HandoverSimulator:
    """This process's simulator, reset for every trial: a build compiles the renderer's shaders."""
    with silenced():
        return HandoverSimulator(scene_for(load_catalog().names[0], 0), users=USERS, seed=0,
                                 render=render, quiet=True)


def trial(job: tuple, render: bool | None, verbose: bool) -> tuple[HandoverResult, list[float]]:
    """One seeded handover (item, user, seed, scene) on this process's simulator, and its
    frames' render times."""
    item, user, seed, scene = job
    sim = simulator(render)
    camera = sim.table.camera
    frames = len(camera.render_times) if camera is not None else 0
    with silenced():
        sim.reset(seed=seed, items=list(scene))
        res = sim.handover(item, user)
    if verbose:
        print(f"{item:15s} -> {user:7s} seed {seed}: {'ok ' if res.success else 'FAIL'} "
              f"{res.grasp:4s} d={res.distance_m:.3f} wall={res.wall_s:.2f}s {res.reason}",
              file=sys.stderr, flush=True)
    return res, camera.render_times[frames:] if camera is not None else []


def run(jobs: list[tuple], render: bool | None, verbose: bool, map_trials=None,
        perception: bool = True) -> dict:
    """`map_trials(fn, jobs)` runs fn on each (item, user, seed, scene) and returns the results
    in order (default: one by one here; the CLI passes a parallel sweep)."""
    t_build = time.perf_counter()
    sim = simulator(render)  # here first: it checks the assets before any worker builds one
    build_s = time.perf_counter() - t_build
    work = partial(trial, render=render, verbose=verbose)
    done = map_trials(work, jobs) if map_trials else [work(job) for job in jobs]
    per = defaultdict(lambda: defaultdict(lambda: [0, 0]))
    walls, ok_walls, cpus, sims, failures = [], [], [], [], []
    kinds = dict.fromkeys(KINDS, 0)
    retried = 0
    for (item, user, seed, scene), (res, _) in zip(jobs, done):
        per[item][user][1] += 1
        per[item][user][0] += int(res.success)
        walls.append(res.wall_s)
        cpus.append(res.cpu_s)
        sims.append(res.sim_s)
        retried += int(res.attempts > 1)
        if res.success:
            ok_walls.append(res.wall_s)
        else:
            kinds[res.failure] += 1
            failures.append({"item": item, "to": user, "seed": seed, "scene_size": len(scene),
                             "grasp": res.grasp, "reason": res.failure, "detail": res.reason,
                             "distance_m": round(res.distance_m, 3)})
    rt = [t for _, times in done for t in times]
    render_s = round(statistics.median(rt), 4) if rt else None
    perc = None
    if perception:
        with silenced():
            perc = perception_numbers(sim)
    total = sum(v[1] for u in per.values() for v in u.values())
    ok = sum(v[0] for u in per.values() for v in u.values())
    low, high = wilson(ok, total)
    return {
        "perception_source": sim.perception,
        "handovers": total, "successes": ok, "success_rate": round(ok / max(total, 1), 4),
        "wilson95": [round(low, 4), round(high, 4)],
        "retried": retried,
        "failures_by_reason": {k: v for k, v in kinds.items() if v},
        "wall_s_median": round(statistics.median(walls), 3) if walls else None,
        "wall_s_p90": round(float(np.percentile(walls, 90)), 3) if walls else None,
        "wall_s_median_successes": round(statistics.median(ok_walls), 3) if ok_walls else None,
        # wall time moves with the machine's load (other processes); CPU time much less
        "cpu_s_median": round(statistics.median(cpus), 3) if cpus else None,
        "sim_s_median": round(statistics.median(sims), 2) if sims else None,
        "build_s_first_scene": round(build_s, 2),
        "render_s_per_frame_median": render_s,
        "perception": perc,
        "per_item": {item: {u: f"{v[0]}/{v[1]}" for u, v in users.items()} for item, users in per.items()},
        "failures": failures,
    }


def parse_seeds(text: str) -> range:
    """"1000-1028" (inclusive) or "7" -> a range of seeds; ValueError if it is neither."""
    low, _, high = text.partition("-")
    first, last = int(low), int(high or low)
    if first < 0 or last < first:
        raise ValueError(f"bad seed range {text!r}: expected A-B with 0 <= A <= B")
    return range(first, last + 1)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sim.bench")
    ap.add_argument("--all", action="store_true", help="every catalog item")
    ap.add_argument("--items", default="", help="comma-separated items (default: 4 items)")
    ap.add_argument("--trials", type=int, default=3)
    ap.add_argument("--seeds", default=None, help="A-B: full scenes on these seeds instead")
    ap.add_argument("--no-render", action="store_true")
    ap.add_argument("--table", action="store_true", help="print a per-item table to stderr")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args(argv)
    catalog = load_catalog()
    items = list(catalog.names) if args.all else (
        [x.strip() for x in args.items.split(",") if x.strip()] or ["banana", "cup", "book", "apple"])
    unknown = catalog.unknown(items)
    if unknown:
        print(f"error: unknown item(s): {', '.join(unknown)}", file=sys.stderr)
        return 2
    try:
        jobs = full_jobs(parse_seeds(args.seeds)) if args.seeds else small_jobs(items, args.trials)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    report = run(jobs, False if args.no_render else None, args.verbose)
    if args.table:
        users = list(next(iter(report["per_item"].values())).keys())
        print(f"{'item':15s} " + " ".join(f"{u:>8s}" for u in users), file=sys.stderr)
        for item, row in report["per_item"].items():
            print(f"{item:15s} " + " ".join(f"{row[u]:>8s}" for u in users), file=sys.stderr)
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
