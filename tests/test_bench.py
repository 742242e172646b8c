"""`handover bench`'s in-process figures: wall time and, beside it, CPU time (its speed targets
are the bench's to measure, not a test's)."""
from agent.cli.bench import render_text, warm_turns


def test_warm_turns_report_cpu_time_beside_wall():
    turns = warm_turns(1, n=30)
    assert turns["sentences"] == 30
    # one thread's CPU time cannot exceed the wall time it was measured over, but the kernel
    # accounts it in ticks: a median may come out a fraction of a millisecond above the wall's
    assert 0 < turns["cpu_p50_ms"] <= turns["p50_ms"] + 1.0 and 0 < turns["cpu_p95_ms"]


def test_the_report_names_both_figures():
    result = {"repeats": 1, "cpus": 2, "load_average": [0.5],
              "cold_start": {"greeting_s": 0.3, "first_reply_s": 2.5, "how": "pipe", "runs_greeting_s": [0.3]},
              "warm_turn": {"p50_ms": 6.0, "p95_ms": 9.0, "cpu_p50_ms": 5.5, "cpu_p95_ms": 8.0, "sentences": 200},
              "eval": {"per_s": 450.0, "per_cpu_s": 480.0, "instructions": 735, "runs_per_s": [450.0]},
              "episodes": {"per_s": 100.0, "episodes": 150, "user": "simulated"},
              "handover": {"available": False, "reason": "no simulator"},
              "memory": {"self_mb": 900, "largest_child_mb": 600},
              "targets": {"warm_turn_p50_ms": {"value": 6.0, "target": "<= 5", "met": False}}}
    text = render_text(result)
    assert "CPU p50 5.5 / p95 8.0 ms" in text and "480.0 per CPU second" in text

