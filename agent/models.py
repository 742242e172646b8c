"""Building and loading everything learned: the NLU model, ranker weights, policy thresholds.

Each artefact is cached under .cache with a fingerprint of what it was built from; a missing,
corrupt or stale one is rebuilt with a one-line notice.
"""
from __future__ import annotations

import hashlib
import json
import sys
from dataclasses import dataclass
from functools import lru_cache
from importlib import import_module
from pathlib import Path

import numpy as np
from rich.progress import Progress

from agent import evaluate, fitting
from agent.cases import eval_cases
from agent.policy import Policy
from grounding import object_index as object_index_module, ranking
from grounding.catalog import CATALOG_PATH
from grounding.ranking import FEATURES
from grounding.store import CORPORA_DIR, cache_dir, write_atomic
from nlu import model as nlu_model

FIT_CORPUS = CORPORA_DIR / "dev" / "dev.jsonl"  # unseen.jsonl stays out: it is held out


@dataclass(frozen=True)
class RankerModel:
    weights: np.ndarray
    policy: Policy
    cv_mrr: dict[str, float]
    nothing_fits_caught: float  # share of dev requests, all acceptable objects removed, caught


def _fingerprint() -> str:
    digest = hashlib.sha256(nlu_model.fingerprint().encode())
    for path in (FIT_CORPUS, CATALOG_PATH, Path(ranking.__file__), Path(fitting.__file__),
                 Path(evaluate.__file__), Path(object_index_module.__file__), Path(import_module("nlu.understand").__file__)):
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def ranker_path() -> Path:
    return cache_dir() / "ranker.json"


def build_ranker(progress: Progress | None = None) -> RankerModel:
    analyses = evaluate.analyse(eval_cases(FIT_CORPUS), progress)
    weights = fitting.fit_weights(analyses)
    policy, _ = fitting.calibrate(analyses, weights)
    rrs = fitting.cross_validated_rr(analyses)
    by_type: dict[str, list[float]] = {}
    for analysis, rr in zip(analyses, rrs):
        by_type.setdefault(analysis.case.type or "untyped", []).append(rr)
    cv = {t: sum(v) / len(v) for t, v in by_type.items()}
    caught = fitting.floor_detection(analyses, weights, policy.nothing_fits_below)
    return RankerModel(weights, policy, cv, caught)


def _save(model: RankerModel, fingerprint: str) -> None:
    record = {"fingerprint": fingerprint, "features": list(FEATURES),
              "weights": [float(w) for w in model.weights],
              "policy": model.policy.__dict__, "cross_validated_mrr": model.cv_mrr,
              "nothing_fits_caught": model.nothing_fits_caught}
    write_atomic(ranker_path(), json.dumps(record, indent=2).encode())


def _read(fingerprint: str) -> RankerModel | None:
    try:
        record = json.loads(ranker_path().read_text())
        if record["fingerprint"] != fingerprint or record["features"] != list(FEATURES):
            return None
        return RankerModel(np.array(record["weights"]), Policy(**record["policy"]),
                           record["cross_validated_mrr"], record["nothing_fits_caught"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


@lru_cache(maxsize=1)
def ranker() -> RankerModel:
    nlu_model.load()
    fingerprint = _fingerprint()
    model = _read(fingerprint)
    if model is None:
        state = "missing" if not ranker_path().exists() else "out of date or unreadable"
        print(f"notice: the ranker weights are {state}; fitting them now", file=sys.stderr)
        with Progress(transient=True) as progress:
            model = build_ranker(progress)
        _save(model, fingerprint)
    return model


def train_all() -> tuple[nlu_model.NluModel, RankerModel]:
    """`handover train`: rebuild everything, with progress bars."""
    with Progress() as progress:
        nlu = nlu_model.train(progress)
        nlu_model.save(nlu)
        nlu_model.load.cache_clear()
        model = build_ranker(progress)
    _save(model, _fingerprint())
    ranker.cache_clear()
    return nlu, model
