"""`handover eval`: its output format, its table, and clear errors for bad corpora."""
import json
import subprocess

import pytest

from tests.conftest import HANDOVER

CASE = {"id": "t1", "text": "I am thirsty", "scene": ["bottle", "book", "apple"],
        "expected": ["bottle"], "type": "feeling", "target": "host", "item_words": ["thirsty"]}


def run(tmp_path, lines, *extra):
    corpus = tmp_path / "corpus.jsonl"
    corpus.write_bytes(lines if isinstance(lines, bytes) else
                       "\n".join(l if isinstance(l, str) else json.dumps(l) for l in lines).encode())
    return subprocess.run([HANDOVER, "eval", str(corpus), "--quiet", *extra],
                          capture_output=True, text=True, timeout=300)


def test_predictions_and_table(tmp_path):
    second = {**CASE, "id": "t2", "text": "Give Furong a book to read", "expected": ["book"],
              "type": "vague", "target": "Furong", "item_words": ["read", "book"]}
    out = tmp_path / "pred.jsonl"
    result = run(tmp_path, [CASE, second], "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert "feeling" in result.stdout and "MRR" in result.stdout and "baseline" in result.stdout
    assert "first decision" in result.stdout and "help rate" in result.stdout
    predictions = [json.loads(line) for line in out.read_text().splitlines()]
    assert [p["id"] for p in predictions] == ["t1", "t2"]
    for p in predictions:
        assert {"id", "type", "item_words", "target", "ranking", "rr", "decision", "offered"} <= set(p)
        assert len(p["item_words"]) <= 3
        assert p["decision"] in {"propose", "hand_over", "ask_choice", "ask_open", "nothing_fits"}
        assert p["offered"] and p["offered"] == p["ranking"][:len(p["offered"])]  # best first
    assert predictions[0]["ranking"][0] == "bottle" and predictions[0]["rr"] == 1.0
    assert sorted(predictions[0]["ranking"]) == sorted(CASE["scene"])
    assert predictions[1]["target"] == "Furong"


@pytest.mark.parametrize("lines, message", [
    (['{"id": 1, "text": "hi"'], "corpus.jsonl:1: not valid JSON"),
    ([CASE, {"id": "x", "text": "hi"}], "corpus.jsonl:2: missing field(s) scene, expected"),
    ([{**CASE, "scene": ["bottle", "unicorn"]}], "unknown item(s) 'unicorn'"),
    ([{**CASE, "expected": ["apple pie"]}], "unknown expected item(s) 'apple pie'"),
    ([{**CASE, "expected": ["cup"]}], "none of the expected items is in the scene"),
    ([{**CASE, "target": "Bob"}], "target 'Bob' is not one of the users"),
    ([{**CASE, "scene": "bottle"}], None),  # a single string is read as a one-item scene
    ([], "no records"),
    (b"\x00\x01\x02binary\xff", "binary file"),
    (b"\xff\xfe{}", "not UTF-8"),
])
def test_errors_name_the_line(tmp_path, lines, message):
    result = run(tmp_path, lines)
    if message is None:
        assert result.returncode == 0, result.stderr
        return
    assert result.returncode == 2
    assert message in result.stderr
    assert "Traceback" not in result.stderr


def test_missing_file(tmp_path):
    result = subprocess.run([HANDOVER, "eval", str(tmp_path / "nope.jsonl")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and "no such file" in result.stderr
