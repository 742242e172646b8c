"""Sweeps on joblib workers (--jobs, --backend) give what a serial run gives, in the same order."""
import json
import subprocess
from functools import partial
from itertools import islice
from pathlib import Path

import pytest

from agent.evaluation.cases import eval_cases
from agent.evaluation.sweep import scored, sweep
from agent.learning.artefacts import trained
from tests.conftest import HANDOVER, PROJECT

DEV = PROJECT / "corpora" / "dev" / "dev.jsonl"
EPISODES = PROJECT / "corpora" / "episodes" / "dev.jsonl"
NO_CLUSTER = "the cluster extra is not installed (.venv/bin/pip install -e '.[cluster]')"


def _head(source: Path, n: int, path: Path) -> Path:
    with source.open() as lines:
        path.write_text("".join(islice(lines, n)))
    return path


def _numbers(records: list[dict]) -> list[dict]:
    """A prediction's numbers and its top three. Lower down, objects that score within ~1e-4 of
    each other can swap places: MiniLM's embedding of a text moves that much with what else is
    in its batch, and each worker batches its own chunk."""
    return [{**r, "ranking": r["ranking"][:3]} for r in records]


def _handover(*args: str) -> str:
    result = subprocess.run([HANDOVER, *args], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_eval_on_two_workers_is_serial_eval(tmp_path):
    corpus = _head(DEV, 6, tmp_path / "six.jsonl")
    tables, predictions = [], []
    for jobs in ("1", "2"):
        out = tmp_path / f"pred-{jobs}.jsonl"
        tables.append(_handover("eval", str(corpus), "--quiet", "--jobs", jobs, "--out", str(out)))
        predictions.append(_numbers([json.loads(line) for line in out.read_text().splitlines()]))
    assert tables[0] == tables[1]
    assert predictions[0] == predictions[1]
    assert [p["id"] for p in predictions[1]] == [json.loads(line)["id"] for line in corpus.read_text().splitlines()]


def test_simulate_on_two_workers_is_serial_simulate(tmp_path):
    episodes = _head(EPISODES, 4, tmp_path / "four.jsonl")
    outs = [tmp_path / "serial.jsonl", tmp_path / "parallel.jsonl"]
    tables = [_handover("simulate", str(episodes), "--jobs", jobs, "--out", str(out))
              for jobs, out in zip(("1", "2"), outs)]
    assert tables[0] == tables[1]
    assert outs[0].read_text() == outs[1].read_text()  # every turn of every episode


def _eval_records(corpus: Path, backend: str, jobs: int) -> list[dict]:
    results = sweep(partial(scored, grounding=trained().grounding), eval_cases(corpus), jobs, backend)
    return _numbers([r.record(trained().policy) for r in results])


def test_eval_on_a_local_dask_cluster(tmp_path):
    distributed = pytest.importorskip("distributed", reason=NO_CLUSTER)
    corpus = _head(DEV, 4, tmp_path / "four.jsonl")
    serial = _eval_records(corpus, "loky", 1)
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                  dashboard_address=None) as cluster, distributed.Client(cluster):
        assert _eval_records(corpus, "dask", 2) == serial


def test_eval_on_a_local_ray(tmp_path):
    ray = pytest.importorskip("ray", reason=NO_CLUSTER)
    corpus = _head(DEV, 4, tmp_path / "four.jsonl")
    serial = _eval_records(corpus, "loky", 1)
    ray.init(num_cpus=2, include_dashboard=False)
    try:
        assert _eval_records(corpus, "ray", 2) == serial
    finally:
        ray.shutdown()
