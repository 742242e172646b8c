"""Building and loading everything learned: the NLU model, ranker weights, policy thresholds.

Each artefact is cached under .cache with a fingerprint of what it was built from; a missing,
corrupt or stale one is rebuilt with a one-line notice.
"""
from __future__ import annotations

import hashlib
import json
import logging
from dataclasses import asdict, dataclass, replace
from functools import lru_cache
from pathlib import Path

import numpy as np
from rich.progress import Progress

from agent.dialogue import manager, questions, world_view
from agent.dialogue import policy as policy_module
from agent.dialogue.manager import Learned
from agent.dialogue.policy import Policy
from agent.dialogue.world_view import layout_view
from agent.evaluation import requests as evaluate
from agent.evaluation import simulated_user
from agent.evaluation.cases import eval_cases
from agent.evaluation.simulated_user import read_episodes
from agent.learning import fitting
from grounding import attributes, ground, ranking
from grounding import object_index as object_index_module
from grounding.catalog import CATALOG_PATH
from grounding.ground import GroundingModel
from grounding.ranking import FEATURES
from grounding.store import CORPORA_DIR, cache_dir, code_digest, seal, unseal, write_atomic
from nlu import acts
from nlu import model as nlu_model
from nlu import references, understand
from nlu.corpus import load_training
from nlu.parse import parse_many
from nlu.references import references as references_of

FIT_CORPUS = CORPORA_DIR / "dev" / "dev.jsonl"  # unseen.jsonl stays out: it is held out
FIT_EPISODES = CORPORA_DIR / "episodes" / "dev.jsonl"  # calibrates the choice-question gap
ATTRIBUTE_CORPUS = CORPORA_DIR / "attributes" / "train.jsonl"  # dev/attributes.jsonl is held out
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RankerModel:
    weights: np.ndarray
    policy: Policy
    cv_mrr: dict[str, float]
    nothing_fits_caught: float  # share of dev requests, all acceptable objects removed, caught


def _digest(parent: str, data: tuple[Path, ...], code: tuple) -> str:
    """A hash of what a model is built from: the data files and the code that computes it (its
    syntax tree, so comments and docstrings do not count)."""
    digest = hashlib.sha256(parent.encode())
    for path in data:
        digest.update(path.read_bytes())
    digest.update(code_digest(code).encode())
    return digest.hexdigest()[:16]


def _fingerprint() -> str:
    return _digest(nlu_model.fingerprint(), (FIT_CORPUS, CATALOG_PATH),
                   (ranking, fitting, evaluate, object_index_module, understand, references))


def ranker_path() -> Path:
    return cache_dir() / "ranker.json"


def build_ranker(progress: Progress | None = None) -> RankerModel:
    analyses = evaluate.analyse(eval_cases(FIT_CORPUS), progress=progress)
    weights = fitting.fit_weights(analyses)
    policy = Policy(nothing_fits_below=fitting.nothing_fits_floor(analyses, weights))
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
              "policy": asdict(model.policy), "cross_validated_mrr": model.cv_mrr,
              "nothing_fits_caught": model.nothing_fits_caught}
    write_atomic(ranker_path(), json.dumps(record, indent=2).encode())


def _read(fingerprint: str) -> RankerModel | None:
    try:
        record = json.loads(ranker_path().read_text())
        if record["fingerprint"] != fingerprint or record["features"] != list(FEATURES):
            return None
        return RankerModel(np.array(record["weights"]), Policy.of(record["policy"]),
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
        log.warning("the ranker weights are %s; fitting them now", state)
        with Progress(transient=True) as progress:
            model = build_ranker(progress)
        _save(model, fingerprint)
    else:
        log.info("ranker weights from %s", ranker_path())
    return model


def _attribute_fingerprint() -> str:
    return _digest(_fingerprint(), (ATTRIBUTE_CORPUS,), (attributes, references, world_view))


def build_attributes(weights: np.ndarray, progress: Progress) -> attributes.WordModel:
    """The word x attribute model from corpora/attributes/train.jsonl, over the layouts the
    simulator's sampler gives each case's scene and seed."""
    cases = eval_cases(ATTRIBUTE_CORPUS)
    task = progress.add_task("learning attribute words", total=len(cases))
    docs = parse_many([case.text for case in cases])
    views = [layout_view(case.scene, case.users, case.seed) for case in cases]
    requests = [s for s in load_training() if s.intent == "request" or s.intent.startswith("command")]
    plain = [references_of(doc, s.users) for s, doc in zip(requests, parse_many([s.text for s in requests]))]
    return attributes.fit(
        ((references_of(doc, case.users), view.objects, {n: s[:2] for n, s in view.shoulders}, case.speaker,
          case.expected[0]) for case, doc, view in zip(cases, docs, views)),
        plain, weights, _attribute_fingerprint(), lambda: progress.advance(task))


@lru_cache(maxsize=1)
def attribute_model() -> attributes.WordModel:
    path = cache_dir() / "attributes.pkl"
    fingerprint = _attribute_fingerprint()
    model = attributes.loads(path.read_bytes()) if path.is_file() else None
    if model is None or model.fingerprint != fingerprint:
        state = "missing" if not path.exists() else "out of date or unreadable"
        log.warning("the attribute word model is %s; learning it now", state)
        with Progress(transient=True) as progress:
            model = build_attributes(ranker().weights, progress)
        write_atomic(path, attributes.dumps(model))
    else:
        log.info("attribute word model from %s", path)
    return model


def _act_fingerprint() -> str:
    return _digest(nlu_model.fingerprint(), (acts.ACTS_CORPUS,), (acts,))


def _read_acts(path: Path) -> acts.ActModel | None:
    try:
        return unseal(path.read_bytes(), acts.ActModel)
    except FileNotFoundError:
        return None


@lru_cache(maxsize=1)
def act_model() -> acts.ActModel:
    """The dialogue-act classifier (nlu/acts.py), trained on corpora/train/acts.yaml."""
    path = cache_dir() / "acts.pkl"
    fingerprint = _act_fingerprint()
    model = _read_acts(path)
    if model is None or model.fingerprint != fingerprint:
        log.warning("the dialogue-act classifier is %s; training it now",
                    "missing" if not path.exists() else "out of date or unreadable")
        model = acts.train(fingerprint)
        write_atomic(path, seal(model))
    else:
        log.info("dialogue-act classifier from %s", path)
    return model


def train_all(jobs: int = 1) -> tuple[nlu_model.NluModel, RankerModel]:
    """`handover train`: rebuild everything, with progress bars (the CRF grid on `jobs` processes)."""
    with Progress() as progress:
        nlu = nlu_model.train(progress, jobs=jobs)
        nlu_model.save(nlu)
        nlu_model.load.cache_clear()
        model = build_ranker(progress)
        _save(model, _fingerprint())
        ranker.cache_clear()
        write_atomic(cache_dir() / "attributes.pkl", attributes.dumps(build_attributes(model.weights, progress)))
        attribute_model.cache_clear()
        write_atomic(cache_dir() / "acts.pkl", seal(acts.train(_act_fingerprint())))
        act_model.cache_clear()
        trained.cache_clear()
    return nlu, model


def _policy_fingerprint() -> str:
    # the simulated dialogues' outcomes also hang on how the manager decides and grounds
    return _digest(_attribute_fingerprint() + _act_fingerprint(), (FIT_EPISODES,),
                   (fitting, simulated_user, evaluate, manager, policy_module, questions, understand, ground))


@dataclass(frozen=True)
class Calibration:
    policy: Policy
    levels: tuple[fitting.LevelTradeOff, ...]     # the simulated dev dialogues at each level tried
    hand_over: tuple[fitting.HandOverPoint, ...]  # the confident hand-over rule at each lead tried


def _calibration_record(record: dict) -> Calibration:
    return Calibration(Policy.of(record["policy"]), tuple(fitting.LevelTradeOff(**t) for t in record["levels"]),
                       tuple(fitting.HandOverPoint.of(p) for p in record["hand_over"]))


@lru_cache(maxsize=1)
def dialogue_calibration(jobs: int = 1, backend: str = "loky") -> Calibration:
    """The ranker's policy with its conformal candidate sets calibrated on the dev requests, the
    default level chosen on the simulated dev dialogues (on `jobs` workers when it must be) and
    the confident hand-over's lead on both; those dialogues' trade-off at each level tried, and
    the hand-over rule's at each lead."""
    path = cache_dir() / "policy.json"
    fingerprint = _policy_fingerprint()
    try:
        record = json.loads(path.read_text())
        if record["fingerprint"] == fingerprint:
            log.info("dialogue policy from %s", path)
            return _calibration_record(record)
    except (OSError, ValueError, KeyError, TypeError):
        pass
    state = "missing" if not path.exists() else "out of date or unreadable"
    log.warning("the dialogue policy is %s; calibrating it on the dev requests and simulated dialogues", state)
    model = ranker()
    learned = Learned(GroundingModel(model.weights, attribute_model()), model.policy, act_model())
    with Progress(transient=True) as progress:
        analyses = evaluate.analyse(eval_cases(FIT_CORPUS), learned.grounding.words, progress)
        results = [evaluate.score(a, learned.grounding) for a in analyses]
        learned = fitting.with_nonconformity(learned, tuple(r.opening(learned.policy.nothing_fits_below).nonconformity for r in results))
        chosen = fitting.calibrate_confidence(read_episodes(FIT_EPISODES), learned, progress, jobs, backend)
    policy = learned.policy.at_confidence(chosen.level)
    requests = fitting.request_proposals(results, policy)
    policy = replace(policy, hand_over_lead=fitting.hand_over_lead(requests, chosen.first_proposals))
    record = {"fingerprint": fingerprint, "policy": asdict(policy), "levels": [asdict(t) for t in chosen.table],
              "hand_over": [asdict(p) for p in fitting.hand_over_curve(requests, chosen.first_proposals)]}
    write_atomic(path, json.dumps(record, indent=2).encode())
    return _calibration_record(record)


def dialogue_policy() -> Policy:
    return dialogue_calibration().policy


@lru_cache(maxsize=1)
def trained() -> Learned:
    """Everything the dialogue manager is given, built or loaded from the cache."""
    model = ranker()
    return Learned(GroundingModel(model.weights, attribute_model()), dialogue_policy(), act_model())
