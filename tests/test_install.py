"""An installed copy (`pip install .`, not editable) runs from any directory and writes nothing
into the source tree: corpora ship as package data, caches and sessions go to per-user dirs."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from grounding.store import cache_dir, config_dir

PROJECT = Path(__file__).resolve().parent.parent


def _tracked_files() -> list[str]:
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=PROJECT, capture_output=True, check=True)
    return [name for name in listed.stdout.decode().split("\0") if name]


def _tree_state() -> str:
    return subprocess.run(["git", "status", "--porcelain", "--ignored"], cwd=PROJECT,
                          capture_output=True, text=True, check=True).stdout


def test_installed_copy_runs_from_an_empty_directory(tmp_path):
    source, target = tmp_path / "source", tmp_path / "installed"
    for name in _tracked_files():  # a copy, so that building writes nothing into the checkout
        (source / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(PROJECT / name, source / name)
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation",
                    "--target", str(target), str(source)], check=True, capture_output=True)
    corpus = tmp_path / "three.jsonl"
    corpus.write_text("".join((PROJECT / "corpora/dev/dev.jsonl").read_text().splitlines(True)[:3]))
    empty, home = tmp_path / "empty", tmp_path / "home"
    empty.mkdir()
    # a fresh HOME, but the models this machine built and the key that signed them (building
    # them again takes minutes)
    env = {**os.environ, "PYTHONPATH": str(target), "HOME": str(home), "HANDOVER_CACHE": str(cache_dir()),
           "HANDOVER_CONFIG": str(config_dir())}
    for variable in ("HANDOVER_SESSIONS", "HANDOVER_DATA", "XDG_DATA_HOME"):  # sessions follow HOME
        env.pop(variable, None)
    before = _tree_state()
    where = subprocess.run([sys.executable, "-c", "import agent, corpora; print(agent.__file__, corpora.__file__)"],
                           cwd=empty, env=env, capture_output=True, text=True, check=True).stdout
    assert where.split() == [str(target / "agent" / "__init__.py"), str(target / "corpora" / "__init__.py")]
    handover = [sys.executable, str(target / "bin" / "handover")]
    evaluated = subprocess.run(handover + ["eval", str(corpus), "--quiet"], cwd=empty, env=env,
                               capture_output=True, text=True, timeout=600)
    assert evaluated.returncode == 0, evaluated.stderr
    assert "MRR" in evaluated.stdout
    chatted = subprocess.run(handover + ["chat", "--no-sim", "--items", "bottle,apple,book"], input="I am thirsty\n",
                             cwd=empty, env=env, capture_output=True, text=True, timeout=600)
    assert chatted.returncode == 0, chatted.stderr
    assert "bottle" in chatted.stdout
    assert list((home / ".local" / "share" / "handover" / "sessions").glob("*.jsonl"))
    assert not list(empty.iterdir())
    assert _tree_state() == before
