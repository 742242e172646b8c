"""`handover bench [--json] [--repeats N] [--profile]`: how fast the product is on this machine.

Figures (each over N repeated runs; the median run is quoted):
  cold start     spawn `handover chat --no-sim --items ...` with a pipe; seconds until the greeting
                 and until the first reply
  warm turn      DialogueManager.turn (understand + rank + decide, TextOnly) over dev sentences,
                 p50 / p95 in ms, wall and this thread's CPU time (which other processes on a
                 busy machine inflate far less)
  eval           analyse + score over the dev set, instructions/s, per wall and per CPU second
  episodes       simulated episodes/s (agent/simulate.py's user)
  handover       simulated Panda wall time per handover (median of seeded runs)
  render         seconds per camera frame (n/a without a Vulkan device)
  memory         peak RSS (ru_maxrss) of this process and of the cold-start children

Targets: warm turn p50 <= 5 ms and p95 <= 8 ms, cold start <= 3 s, eval >= 500 instructions/s. A missed target is
said so; with --profile the missed parts are sampled with py-spy and the hot functions printed.

The lead wires `register(subparsers)` into agent/cli.py (handler returns the exit code).
"""
from __future__ import annotations

import json
import os
import resource
import select
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

from grounding.embeddings import forget_sentences
from grounding.ranking import catalog_evidence
from grounding.store import CORPORA_DIR

# issue 13's targets on the 2-core machine (at most / at least)
TARGETS = {"warm_turn_p50_ms": 5.0, "warm_turn_p95_ms": 8.0, "cold_start_s": 3.0, "eval_instructions_per_s": 500.0}
COLD_ITEMS = "bottle,apple,book,cup,banana"
COLD_TIMEOUT_S = 120.0
DEV = CORPORA_DIR / "dev" / "dev.jsonl"
EPISODES = CORPORA_DIR / "episodes" / "dev.jsonl"
TURN_SENTENCES = 200


def _median(values):
    return statistics.median(values) if values else None


def _pct(values, q):
    import numpy as np
    return float(np.percentile(values, q))


# ---- cold start ---------------------------------------------------------------------------

def _handover_cmd() -> list[str]:
    exe = Path(sys.executable).with_name("handover")
    if exe.exists():
        return [str(exe)]
    found = shutil.which("handover")
    return [found] if found else [sys.executable, "-m", "agent.cli.main"]


def cold_start_once(env: dict) -> dict:
    """Seconds from spawn to the greeting and to the first reply line on the pipe."""
    argv = _handover_cmd() + ["chat", "--no-sim", "--items", COLD_ITEMS]
    how = "handover chat --no-sim (pipe)"
    started = time.perf_counter()
    proc = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, env=env, cwd=env["HANDOVER_SESSIONS"])
    proc.stdin.write(b"I am thirsty\n")
    proc.stdin.flush()
    greeting = reply = None
    buffer = b""
    try:
        while reply is None and time.perf_counter() - started < COLD_TIMEOUT_S:
            ready, _, _ = select.select([proc.stdout], [], [], 1.0)
            if not ready:
                if proc.poll() is not None:
                    break
                continue
            chunk = os.read(proc.stdout.fileno(), 65536)
            if not chunk:
                break
            buffer += chunk
            lines = buffer.decode("utf-8", "replace").splitlines()
            now = time.perf_counter() - started
            robot_lines = [i for i, line in enumerate(lines)
                           if line.startswith("robot:") or line.startswith("ready")]
            if greeting is None and robot_lines:
                greeting = now
            if len(robot_lines) >= 2:
                reply = now
    finally:
        try:
            proc.stdin.close()
        except BrokenPipeError:
            pass
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return {"greeting_s": greeting, "first_reply_s": reply, "how": how}


def cold_start(repeats: int) -> dict:
    with tempfile.TemporaryDirectory() as sessions:
        env = {**os.environ, "HANDOVER_SESSIONS": sessions, "COLUMNS": "120"}
        runs = [cold_start_once(env) for _ in range(repeats)]
    greet = [r["greeting_s"] for r in runs if r["greeting_s"] is not None]
    first = [r["first_reply_s"] for r in runs if r["first_reply_s"] is not None]
    return {"how": runs[0]["how"], "runs_greeting_s": [round(x, 3) for x in greet],
            "greeting_s": _r(_median(greet), 3), "first_reply_s": _r(_median(first), 3),
            "failed_runs": sum(r["first_reply_s"] is None for r in runs)}


def _forget() -> None:
    """Empty the in-memory sentence and evidence caches: a repeat meets its sentences afresh."""
    forget_sentences()
    catalog_evidence.cache_clear()


def _r(x, digits):
    return None if x is None else round(x, digits)


# ---- in-process figures -------------------------------------------------------------------

def warm_turns(repeats: int, n: int = TURN_SENTENCES) -> dict:
    from agent.evaluation.cases import eval_cases
    from agent.learning.artefacts import trained
    learned = trained()
    cases = eval_cases(DEV)
    step = max(1, len(cases) // n)
    chosen = cases[::step][:n]
    for case in chosen[:20]:   # warm-up: models loaded, caches filled
        learned.manager(case.scene, case.users, case.speaker).turn(case.text)
    p50s, p95s, means, cpu_p50s, cpu_p95s = [], [], [], [], []
    for _ in range(repeats):
        _forget()  # each repeat meets its sentences as new input
        times, cpu = [], []
        for case in chosen:
            manager = learned.manager(case.scene, case.users, case.speaker)
            manager.look()  # the session's table is laid out when it starts, not in a turn
            t0, c0 = time.perf_counter(), time.thread_time()
            manager.turn(case.text)
            times.append((time.perf_counter() - t0) * 1000)
            cpu.append((time.thread_time() - c0) * 1000)
        p50s.append(_pct(times, 50))
        p95s.append(_pct(times, 95))
        means.append(statistics.mean(times))
        cpu_p50s.append(_pct(cpu, 50))
        cpu_p95s.append(_pct(cpu, 95))
    return {"sentences": len(chosen), "p50_ms": round(_median(p50s), 2),
            "p95_ms": round(_median(p95s), 2), "mean_ms": round(_median(means), 2),
            "runs_p95_ms": [round(x, 2) for x in p95s],
            "cpu_p50_ms": round(_median(cpu_p50s), 2), "cpu_p95_ms": round(_median(cpu_p95s), 2)}


def eval_throughput(repeats: int) -> dict:
    from agent.evaluation import requests as evaluate
    from agent.evaluation.cases import eval_cases
    from agent.learning.artefacts import trained
    cases = eval_cases(DEV)
    grounding = trained().grounding
    rates, cpu_rates = [], []
    for _ in range(repeats):
        _forget()
        t0, c0 = time.perf_counter(), time.process_time()
        results = [evaluate.score(a, grounding) for a in evaluate.analyse(cases, grounding.words)]
        rates.append(len(results) / (time.perf_counter() - t0))
        cpu_rates.append(len(results) / (time.process_time() - c0))
    return {"instructions": len(cases), "per_s": round(_median(rates), 1),
            "runs_per_s": [round(x, 1) for x in rates], "per_cpu_s": round(_median(cpu_rates), 1)}


def episode_throughput(repeats: int) -> dict:
    from agent.evaluation.simulated_user import read_episodes, run_episode
    from agent.learning.artefacts import trained
    learned = trained()
    episodes = read_episodes(EPISODES)
    who = "agent/evaluation/simulated_user.py"
    rates = []
    for _ in range(repeats):
        _forget()
        t0 = time.perf_counter()
        for episode in episodes:
            run_episode(episode, learned)
        rates.append(len(episodes) / (time.perf_counter() - t0))
    return {"episodes": len(episodes), "user": who, "per_s": round(_median(rates), 1),
            "runs_per_s": [round(x, 1) for x in rates]}


def handover_timing(repeats: int, item: str = "cup") -> dict:
    """Wall time per simulated handover (seeded scenes), and render time per frame."""
    try:
        from sim.bench import scene_for
        from sim.handover import HandoverSimulator
        from sim.quiet import silenced
    except Exception as error:   # noqa: BLE001 - sapien/mplib missing or broken
        return {"available": False, "reason": f"simulator not importable: {error}"}
    try:
        with silenced():
            t0 = time.perf_counter()
            sim = HandoverSimulator(scene_for(item, 0), seed=0, quiet=True)
            build_s = time.perf_counter() - t0
            walls, ok = [], 0
            for seed in range(max(repeats, 3)):
                sim.reset(seed=seed, items=scene_for(item, seed))
                result = sim.handover(item, sim.users[seed % len(sim.users)])
                walls.append(result.wall_s)
                ok += result.success
    except Exception as error:   # noqa: BLE001 - e.g. AssetsMissing: report, don't crash
        return {"available": False, "reason": f"{type(error).__name__}: {error}"}
    out = {"available": True, "item": item, "runs": len(walls), "successes": ok,
           "wall_s_median": round(_median(walls), 3), "build_s": round(build_s, 2),
           "perception": sim.perception}
    camera = sim.table.camera
    if camera is not None and len(getattr(camera, "render_times", [])) > 1:
        out["render_s_per_frame"] = round(_median(camera.render_times[1:]), 4)
    else:
        out["render_s_per_frame"] = None
        out["render_reason"] = ("n/a: no Vulkan rendering device, so the simulator runs "
                                "physics-only with ground-truth perception (no frames rendered)")
    return out


def peak_memory_mb() -> dict:
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    kids = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return {"self_mb": round(own, 1), "largest_child_mb": round(kids, 1)}


# ---- profiling a missed target ------------------------------------------------------------

# py-spy samples the very functions the figures come from
_PROFILE_SNIPPETS = {
    "eval": "from agent.cli.bench import eval_throughput\neval_throughput(1)\n",
    "warm_turn": "from agent.cli.bench import warm_turns\nwarm_turns(3)\n",
    "cold_start": ("from agent.learning.artefacts import trained\n"
                   f"trained().manager(tuple({COLD_ITEMS!r}.split(',')), ('host','Furong'), 'host')"
                   ".turn('I am thirsty')\n"),
}


def profile(part: str, top: int = 12) -> dict:
    """Sample `part` with py-spy; the functions where the samples land (inclusive and self)."""
    spy = Path(sys.executable).with_name("py-spy")
    if not spy.exists():
        return {"error": "py-spy is not installed in the venv"}
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "stacks.txt"
        script = Path(tmp) / "work.py"
        script.write_text(_PROFILE_SNIPPETS[part])
        proc = subprocess.run([str(spy), "record", "--format", "raw", "--rate", "100", "--nonblocking",
                               "-o", str(raw), "--", sys.executable, str(script)],
                              capture_output=True, text=True, timeout=900)
        if not raw.exists():
            return {"error": f"py-spy failed: {proc.stderr.strip()[-300:]}"}
        inclusive, own, total = Counter(), Counter(), 0
        for line in raw.read_text().splitlines():
            stack, _, count = line.rpartition(" ")
            if not stack or not count.isdigit():
                continue
            n = int(count)
            total += n
            frames = [_frame(f) for f in stack.split(";") if f]
            for f in set(frames):
                inclusive[f] += n
            if frames:
                own[frames[-1]] += n
    if not total:
        return {"error": "py-spy recorded no samples"}
    share = lambda c: [[f, round(100 * n / total, 1)] for f, n in c.most_common(top)]
    return {"samples": total, "inclusive_pct": share(inclusive), "self_pct": share(own)}


def _frame(frame: str) -> str:
    """'func (path/to/file.py:12)' -> 'func (file.py)' so one function is one row."""
    name, _, where = frame.partition(" (")
    path = where.rstrip(")").rsplit(":", 1)[0]
    for marker in ("site-packages/", "/work/main/"):
        if marker in path:
            path = path.split(marker, 1)[1]
            break
    return f"{name} ({path})"


# ---- the command ------------------------------------------------------------------------

def run_bench(repeats: int = 3, with_profile: bool = False, progress=None) -> dict:
    steps = [("cold_start", lambda: cold_start(repeats)),
             ("warm_turn", lambda: warm_turns(repeats)),
             ("eval", lambda: eval_throughput(repeats)),
             ("episodes", lambda: episode_throughput(repeats)),
             ("handover", lambda: handover_timing(repeats))]
    task = progress.add_task("benchmarking", total=len(steps)) if progress else None
    out: dict = {"repeats": repeats, "cpus": os.cpu_count(),
                 "load_average": [round(x, 2) for x in os.getloadavg()]}
    for name, step in steps:
        if progress:
            progress.update(task, description=f"bench: {name}")
        out[name] = step()
        if progress:
            progress.advance(task)
    out["memory"] = peak_memory_mb()
    measured = {"warm_turn_p50_ms": out["warm_turn"]["p50_ms"], "warm_turn_p95_ms": out["warm_turn"]["p95_ms"],
                "cold_start_s": out["cold_start"]["first_reply_s"],
                "eval_instructions_per_s": out["eval"]["per_s"]}
    verdicts = {}
    for key, target in TARGETS.items():
        value = measured[key]
        higher_better = key.endswith("_per_s")
        met = value is not None and (value >= target if higher_better else value <= target)
        verdicts[key] = {"value": value, "target": (">=" if higher_better else "<=") + f" {target:g}",
                         "met": met}
    out["targets"] = verdicts
    if with_profile:
        parts = {"warm_turn_p50_ms": "warm_turn", "warm_turn_p95_ms": "warm_turn", "cold_start_s": "cold_start",
                 "eval_instructions_per_s": "eval"}
        out["profiles"] = {}
        for key, verdict in verdicts.items():
            if not verdict["met"] and parts[key] not in out["profiles"]:
                if progress:
                    progress.update(task, description=f"profiling {parts[key]} with py-spy")
                out["profiles"][parts[key]] = profile(parts[key])
    return out


def render_text(r: dict) -> str:
    c, w, e, ep, h, m = (r[k] for k in ("cold_start", "warm_turn", "eval", "episodes", "handover",
                                         "memory"))
    lines = [f"handover bench: median of {r['repeats']} runs, {r['cpus']} CPUs, "
             f"load average {r['load_average'][0]}",
             f"  cold start to greeting   {_s(c['greeting_s'])}   first reply {_s(c['first_reply_s'])}"
             f"   ({c['how']}; runs {c['runs_greeting_s']})",
             f"  warm turn latency        p50 {w['p50_ms']:.1f} ms   p95 {w['p95_ms']:.1f} ms"
             f"   (CPU p50 {w['cpu_p50_ms']:.1f} / p95 {w['cpu_p95_ms']:.1f} ms; {w['sentences']} dev "
             "sentences, understand + rank + decide, TextOnly)",
             f"  eval throughput          {e['per_s']:.1f} instructions/s   ({e['per_cpu_s']:.1f} per CPU "
             f"second; analyse + score, {e['instructions']} dev cases; runs {e['runs_per_s']})",
             f"  episode throughput       {ep['per_s']:.1f} episodes/s   ({ep['episodes']} episodes, "
             f"{ep['user']})"]
    if h.get("available"):
        lines.append(f"  handover wall time       {h['wall_s_median']:.3f} s median   ({h['runs']} seeded "
                     f"runs of {h['item']!r}, {h['successes']} succeeded, {h['perception']} perception,"
                     f" scene build {h['build_s']} s)")
        render = (f"{h['render_s_per_frame'] * 1000:.1f} ms" if h["render_s_per_frame"] is not None
                  else h["render_reason"])
        lines.append(f"  render time per frame    {render}")
    else:
        lines.append(f"  handover wall time       n/a ({h['reason']})")
        lines.append(f"  render time per frame    n/a ({h['reason']})")
    lines.append(f"  peak memory (ru_maxrss)  {m['self_mb']:.0f} MB this process, "
                 f"{m['largest_child_mb']:.0f} MB largest child")
    lines.append("targets:")
    for key, v in r["targets"].items():
        state = "met" if v["met"] else "MISSED"
        lines.append(f"  {key:26s} {v['value']} (target {v['target']}): {state}")
    for part, prof in r.get("profiles", {}).items():
        lines.append(f"py-spy profile of {part}:")
        if "error" in prof:
            lines.append(f"  {prof['error']}")
            continue
        lines.append(f"  {prof['samples']} samples; inclusive time:")
        lines += [f"    {pct:5.1f}%  {f}" for f, pct in prof["inclusive_pct"]]
        lines.append("  self time:")
        lines += [f"    {pct:5.1f}%  {f}" for f, pct in prof["self_pct"]]
    if not all(v["met"] for v in r["targets"].values()) and "profiles" not in r:
        lines.append("(run with --profile to see where the time goes)")
    return "\n".join(lines)


def _s(x):
    return "n/a" if x is None else f"{x:.2f} s"


def run(args) -> int:
    from rich.progress import Progress
    if args.repeats < 1:
        from agent.evaluation.cases import InputError
        raise InputError("--repeats must be at least 1")
    with Progress(transient=True, disable=args.json or not sys.stderr.isatty()) as progress:
        result = run_bench(args.repeats, args.profile, progress)
    print(json.dumps(result) if args.json else render_text(result))
    return 0


def register(subparsers) -> None:
    """Add `bench` to an argparse subparsers (agent/cli.py calls args.handler(args))."""
    p = subparsers.add_parser("bench", help="latency, throughput and memory on this machine")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--repeats", type=int, default=3, help="runs per figure (median quoted)")
    p.add_argument("--profile", action="store_true",
                   help="sample missed targets with py-spy and print the hot functions")
    p.set_defaults(handler=run)
