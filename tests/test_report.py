"""`handover report` on a small corpus, loaded in headless Chromium: every plot must load."""
from __future__ import annotations

import argparse
import json
import re
import subprocess
from pathlib import Path

import pytest

from agent.cli import report_command
from agent.evaluation import report
from agent.evaluation.cases import InputError
from grounding.store import CORPORA_DIR

CHROMIUM = Path("/usr/bin/chromium")
SLICE = 40
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage", "--virtual-time-budget=5000"]
# Runs after the page (and its images) loaded; writes what Chromium saw into the DOM.
PROBE = """<script>
window.addEventListener('load', function () {
  var out = [].map.call(document.images, function (i) {
    return {src: i.getAttribute('src'), w: i.naturalWidth, h: i.naturalHeight, ok: i.complete};
  });
  var pre = document.createElement('pre');
  pre.id = 'probe';
  pre.textContent = 'PROBE' + JSON.stringify(out) + 'EBORP';
  document.body.appendChild(pre);
});
</script>"""


def _parser():
    parser = argparse.ArgumentParser(prog="handover")
    report_command.register(parser.add_subparsers(dest="command"))
    return parser


def _slice(tmp_path: Path, name: str, source: Path, n: int) -> Path:
    # every 18th dev line: several scenarios and all three request types
    lines = source.read_text().splitlines()
    step = max(1, len(lines) // n)
    path = tmp_path / name
    path.write_text("\n".join(lines[::step][:n]) + "\n")
    return path


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    corpus = _slice(tmp, "dev40.jsonl", CORPORA_DIR / "dev" / "dev.jsonl", SLICE)
    unseen = _slice(tmp, "unseen5.jsonl", CORPORA_DIR / "dev" / "unseen.jsonl", 5)
    episodes = _slice(tmp, "episodes8.jsonl", CORPORA_DIR / "episodes" / "dev.jsonl", 8)
    suite = tmp / "talk.yaml"  # two short dialogues: the default runs every suite
    suite.write_text("- name: p1-hello\n  scene: [cup, book]\n  turns:\n    - user: hello robot\n"
                     "      expect: {act: greeting}\n- name: p6-she\n  scene: [cup, book]\n  users: [host, Furong]\n"
                     "  turns:\n    - user: she wants something to read\n      expect: {to: Furong}\n")
    out = tmp / "out"
    args = _parser().parse_args(["report", "--corpus", str(corpus), "--corpus", str(unseen),
                                 "--episodes", str(episodes), "--dialogues", str(suite), "--out", str(out),
                                 "--quiet"])
    assert args.handler(args) == 0
    return out


def test_writes_html_markdown_and_plots(built):
    page, md = (built / "index.html").read_text(), (built / "report.md").read_text()
    images = re.findall(r'<img src="([^"]+)"', page)
    assert len(images) >= 6
    for name in images:
        assert not Path(name).is_absolute() and (built / name).stat().st_size > 1000
        assert f"]({name})" in md           # the Markdown embeds the same plots
    for needle in ("0.776", "0.572", "0.567", "0.617", "0.710", "0.656", "0.711"):
        assert needle in page and needle in md   # the paper's published numbers


def test_the_conversation_sections_count_acts_and_points(built):
    md = (built / "report.md").read_text()
    assert "## Turns by dialogue act" in md and "| greeting | 1 | answer 1 |" in md
    assert "## Conversation suites: pass rate per point" in md and "| p6 |" in md


@pytest.mark.skipif(not CHROMIUM.exists(),
                    reason="/usr/bin/chromium is absent (apt-get install chromium)")
def test_every_image_loads_in_chromium(built, tmp_path):
    page = (built / "index.html").read_text().replace("</body>", PROBE + "</body>")
    probe = built / "probe.html"
    probe.write_text(page)
    profile = tmp_path / "chromium-profile"
    proc = subprocess.run([str(CHROMIUM), *FLAGS, f"--user-data-dir={profile}", "--dump-dom",
                           probe.as_uri()], capture_output=True, text=True, timeout=50)
    found = re.search(r"PROBE(\[.*?\])EBORP", proc.stdout, re.S)
    assert found, f"no probe output from Chromium (rc {proc.returncode}): {proc.stderr[-800:]}"
    images = json.loads(found.group(1).replace("&quot;", '"'))
    assert len(images) >= 6
    broken = [i["src"] for i in images if not (i["ok"] and i["w"] > 0 and i["h"] > 0)]
    assert not broken, f"images that did not load: {broken}"


def test_missing_corpus_is_an_input_error(tmp_path):
    args = _parser().parse_args(["report", "--corpus", str(tmp_path / "nope.jsonl"),
                                 "--out", str(tmp_path / "o"), "--quiet"])
    with pytest.raises(InputError, match="no such file"):
        args.handler(args)


def test_bad_corpus_is_an_input_error(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"id": "x", "text": "hi"}\nnot json\n')
    args = _parser().parse_args(["report", "--corpus", str(bad), "--out", str(tmp_path / "o"),
                                 "--quiet"])
    with pytest.raises(InputError, match=r"bad.jsonl:2: not valid JSON"):
        args.handler(args)


def test_bad_episodes_is_an_input_error(tmp_path):
    corpus = _slice(tmp_path, "c.jsonl", CORPORA_DIR / "dev" / "dev.jsonl", 3)
    episodes = tmp_path / "e.jsonl"
    episodes.write_text('{"id": "e1", "scene": ["cup"], "opening": "hi", "goal": "sofa"}\n')
    args = _parser().parse_args(["report", "--corpus", str(corpus), "--episodes", str(episodes),
                                 "--out", str(tmp_path / "o"), "--quiet"])
    with pytest.raises(InputError, match="e.jsonl:1"):
        args.handler(args)


def test_simulation_results_file_is_accepted(tmp_path):
    results = tmp_path / "sim.jsonl"
    results.write_text('{"id": "e1", "success": true, "proposals": 2, "questions": 0, '
                       '"turns": [{"user": "a"}, {"user": "b"}, {"user": "yes"}]}\n')
    episodes, records = report.read_episodes(results)
    assert not episodes and records[0]["turns"] == 3
