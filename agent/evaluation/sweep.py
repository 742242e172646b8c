"""Sweeps over independent cases (eval lines, episodes, dialogues, handovers), in this process or
on joblib workers: `--jobs N` on this machine (loky), or on a cluster (`--backend ray|dask`, the
`cluster` extra; RAY_ADDRESS or DASK_SCHEDULER_ADDRESS names it, else a local one is started).

A worker loads its models once (they are lru_cached per process) and is given contiguous chunks;
the results come back in the cases' order. Workers only read the model cache: the parent builds
what is missing before any worker starts (`warm`), as two processes must never build one file."""
from __future__ import annotations

import argparse
import contextlib
import importlib
import logging
from typing import Callable, Iterable, Iterator, Sequence

from agent.evaluation.cases import InputError

BACKENDS = ("loky", "ray", "dask")
CHUNKS_PER_JOB = 8  # enough for an even share and a moving progress bar, big enough to batch


def add_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--jobs", type=_positive, default=1, metavar="N",
                        help="run on N worker processes (default 1: in this process)")
    parser.add_argument("--backend", choices=BACKENDS, default="loky",
                        help="where --jobs runs: loky (this machine, default), ray or dask "
                             "(RAY_ADDRESS / DASK_SCHEDULER_ADDRESS, or a local cluster)")


def _positive(text: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, got {text!r}")
    return int(text)


def grounding_caches() -> None:
    """What the evaluation's workers read from .cache beyond `trained()`: the object index and
    the GloVe vectors (whose one-time conversion writes a fixed temporary name)."""
    from grounding.embeddings import word_vectors
    from grounding.object_index import object_index
    object_index()
    word_vectors()


def sweep(work: Callable[..., Iterable], items: Sequence, jobs: int = 1, backend: str = "loky",
          progress=None, warm: Callable[[], None] | None = grounding_caches) -> Iterator:
    """Yield `work(chunk, progress)`'s results, one per item, in the items' order. With one job,
    `work` gets every item and this process's progress bar; else the chunks go to `jobs` workers
    (their `progress` is None) and a bar here advances as each chunk comes back."""
    items = list(items)
    if jobs == 1:
        yield from work(items, progress)
        return
    from joblib import Parallel, delayed
    if warm is not None:
        warm()
    size = -(-len(items) // (jobs * CHUNKS_PER_JOB)) or 1
    chunks = [items[i:i + size] for i in range(0, len(items), size)]
    task = progress.add_task(f"{jobs} workers ({backend})", total=len(items)) if progress else None
    # Ray's joblib backend cannot hand results back as they come: there the bar fills at the end
    streamed = "list" if backend == "ray" else "generator"
    with _backend(backend, jobs):
        for results in Parallel(n_jobs=jobs, return_as=streamed)(
                delayed(_listed)(work, chunk) for chunk in chunks):
            if task is not None:
                progress.advance(task, len(results))
            yield from results


def each(fn: Callable, items: list, progress=None, description: str = "working") -> Iterator:
    """`work` for sweep() that calls fn(item) one item at a time (wrap it in functools.partial)."""
    task = progress.add_task(description, total=len(items)) if progress else None
    for item in items:
        yield fn(item)
        if task is not None:
            progress.advance(task)


def scored(cases: list, progress=None, *, grounding) -> list:
    """`handover eval`'s work: the cases understood and embedded in batches, then ranked."""
    from agent.evaluation import requests as evaluate
    return [evaluate.score(a, grounding) for a in evaluate.analyse(cases, grounding.words, progress)]


def _listed(work: Callable[..., Iterable], chunk: list) -> list:
    return list(work(chunk, None))


@contextlib.contextmanager
def _backend(name: str, jobs: int):
    """joblib on `name`: for ray and dask, the caller's cluster, the one the environment names,
    or a local one started (and stopped) here."""
    import joblib
    if name == "loky":
        yield
        return
    try:
        cluster = importlib.import_module("ray" if name == "ray" else "distributed")
    except ImportError:
        raise InputError(f"--backend {name} needs the cluster extra: "
                         ".venv/bin/pip install -e '.[cluster]'") from None
    with contextlib.ExitStack() as stack:
        if name == "ray":
            from ray.util.joblib import register_ray
            if not cluster.is_initialized():
                cluster.init()  # RAY_ADDRESS, or a local Ray on this machine's cores
                stack.callback(cluster.shutdown)
            register_ray()
        elif not _has_dask_client(cluster.Client):
            stack.enter_context(_dask_client(cluster, jobs))
        stack.enter_context(joblib.parallel_config(backend=name))
        yield


def _has_dask_client(Client) -> bool:
    try:
        return bool(Client.current())
    except ValueError:
        return False


@contextlib.contextmanager
def _dask_client(cluster, jobs: int):
    import dask
    logging.getLogger("distributed").setLevel(logging.WARNING)  # not a line per worker and connection
    if dask.config.get("scheduler-address", None):  # DASK_SCHEDULER_ADDRESS: connect, start nothing
        with cluster.Client():
            yield
        return
    with cluster.LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                              dashboard_address=None) as local, cluster.Client(local):
        yield
