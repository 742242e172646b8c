"""`handover generalise`: how the ranking does on objects nobody wrote knowledge for (issue 15).

Leave one category out: its items lose their hand-written aliases, hypernyms, uses, needs and
description and get what grounding/knowledge.py derives from WordNet for their names, as a
user's object would; the ranker's weights are fitted on the dev lines of the scenarios without
that category; the dev lines that want one of its items are ranked (their scenes mix it with
two hand-written categories). Then the same with derived knowledge for all 41 items against
the hand-written catalog, both cross-validated by sentence as `handover train` reports.

Ranking here is by language alone (no attribute re-ranking: it needs table layouts, and does
not read the knowledge). The NLU (tagger, classifiers) stays the one trained on the full
catalog's corpus: only the ranker and the knowledge are held out.

And the tagger on object names it never saw: the clear lines with their object words replaced
by everyday WordNet nouns that share no word with the catalog, item slot as `handover eval`'s.
"""
from __future__ import annotations

import random
import re
import time
from dataclasses import dataclass, replace

from agent.evaluation import requests as evaluate
from agent.evaluation.cases import EvalCase
from agent.evaluation.requests import Analysis, TypeSummary, summarise
from agent.learning import fitting
from agent.learning.user_catalog import use
from grounding.catalog import CATALOG_PATH, Catalog, read_catalog
from grounding.ground import GroundingModel
from grounding.knowledge import derive
from grounding.wordnet import wordnet

# what a new name is drawn from: WordNet's everyday nouns under these senses (things one can
# hold or eat), none of whose words names or describes a catalog object
NEW_NAME_KINDS = frozenset({"instrumentality", "covering", "food", "foodstuff"})


@dataclass(frozen=True)
class HeldOut:
    category: str
    fitted_on: int                    # dev lines the weights were fitted on
    rows: tuple[TypeSummary, ...]     # per request type, and all


@dataclass(frozen=True)
class Generalisation:
    held_out: tuple[HeldOut, ...]
    pooled: tuple[TypeSummary, ...]        # every held-out line, per type and all
    hand_written: tuple[TypeSummary, ...]  # the 41 items' hand-written knowledge, cross-validated
    derived: tuple[TypeSummary, ...]       # derived knowledge for all 41, cross-validated
    new_names: NewNames
    seconds: float


def derived_catalog(base: Catalog, categories: tuple[str, ...]) -> Catalog:
    """The catalog with these categories' items known by name only: their knowledge derived."""
    def stripped(item):
        knowledge = derive(item.name)
        taken = {label.lower() for other in base.items if other.category not in categories
                 for label in (other.name, *other.aliases)}
        return replace(item, aliases=tuple(a for a in knowledge.aliases if a.lower() not in taken),
                       hypernyms=knowledge.hypernyms, uses=knowledge.uses, needs=(),
                       description=knowledge.description)
    return replace(base, items=tuple(stripped(i) if i.category in categories else i for i in base.items))


def _analysed(catalog: Catalog, cases: list[EvalCase], progress=None) -> list[Analysis]:
    use(catalog)
    try:
        return evaluate.analyse(cases, progress=progress)
    finally:
        use(None)


def generalise(cases: list[EvalCase], progress=None) -> Generalisation:
    started = time.perf_counter()
    base = read_catalog(CATALOG_PATH)
    held, pooled = [], []
    for category in base.categories:
        members = set(base.in_category(category))
        train = [c for c in cases if not members & set(c.scene)]
        test = [c for c in cases if members & set(c.expected)]
        analyses = _analysed(derived_catalog(base, (category,)), train + test, progress)
        weights = fitting.fit_weights(analyses[:len(train)])
        results = [evaluate.score(a, GroundingModel(weights)) for a in analyses[len(train):]]
        held.append(HeldOut(category, len(train), tuple(summarise(results))))
        pooled += results
    comparison, models = [], []
    for catalog in (base, derived_catalog(base, base.categories)):
        analyses = _analysed(catalog, cases, progress)
        models.append(GroundingModel(fitting.fit_weights(analyses)))
        rrs = fitting.cross_validated_rr(analyses)  # the RR of weights fitted without the sentence
        comparison.append(tuple(summarise([replace(evaluate.score(a, models[-1]), rr=rr)
                                           for a, rr in zip(analyses, rrs)])))
    return Generalisation(tuple(held), tuple(summarise(pooled)), comparison[0], comparison[1],
                          new_name_slots(cases, models[0]), time.perf_counter() - started)


@dataclass(frozen=True)
class NewNames:
    """The tagger on names it never saw: clear dev lines with their object words replaced."""
    n: int
    item_accuracy: float        # the new name is among the item words extracted
    original_accuracy: float    # the same lines as written
    examples: tuple[str, ...]


def renamed(cases: list[EvalCase], seed: int = 0) -> list[tuple[EvalCase, EvalCase]]:
    """(line, the line with its object words replaced by a new name) for every clear line whose
    object words stand together in its text."""
    catalog = read_catalog(CATALOG_PATH)
    known = {w for item in catalog.items for phrase in (item.name, *item.aliases, *item.hypernyms)
             for w in phrase.lower().split()}
    names = [n for n in wordnet().common_nouns(NEW_NAME_KINDS) if not known & set(n.split())]
    rng = random.Random(seed)
    pairs = []
    for case in cases:
        if case.type != "clear" or not case.item_words:
            continue
        span = re.compile(r"\b" + r"\W+".join(map(re.escape, case.item_words)) + r"\b", re.IGNORECASE)
        name = rng.choice(names)
        text, found = span.subn(name, case.text, count=1)
        if found:
            pairs.append((case, replace(case, text=text, item_words=tuple(name.split()))))
    return pairs


def new_name_slots(cases: list[EvalCase], model: GroundingModel, seed: int = 0) -> NewNames:
    pairs = renamed(cases, seed)
    accuracy = []
    for side in (1, 0):
        analyses = evaluate.analyse([pair[side] for pair in pairs])
        accuracy.append(sum(evaluate.score(a, model).item_ok for a in analyses) / len(analyses))
    return NewNames(len(pairs), accuracy[0], accuracy[1], tuple(pair[1].text for pair in pairs[:5]))
