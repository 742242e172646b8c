"""Open questions that narrow a large candidate set: the facet of catalog knowledge whose answer
is expected to tell the candidates apart best (information gain over the ranking's beliefs)."""
from __future__ import annotations

import math

from agent.dialogue.decision import Facet, OpenQuestion
from grounding.catalog import Catalog, Item


def facet_values(item: Item, facet: Facet) -> tuple[str, ...]:
    """What a person who wants `item` may answer to a question about `facet`."""
    if facet is Facet.USE:
        return item.uses
    if facet is Facet.KIND:
        return item.hypernyms
    return (item.colour,) if item.colour else ()


def _entropy(weights) -> float:
    total = sum(weights)
    return -sum(w / total * math.log2(w / total) for w in weights if w > 0) if total > 0 else 0.0


def information_gain(beliefs: dict[str, float], catalog: Catalog, facet: Facet) -> float:
    """I(object; answer) in bits, with the answer one of the wanted object's values, each
    equally likely (an object with none answers "I don't know", which tells nothing)."""
    total = sum(beliefs.values())
    joint: dict[str, dict[str, float]] = {}  # answer -> object -> P(object, answer)
    for name, p in beliefs.items():
        values = set(facet_values(catalog.item(name), facet)) or {""}
        for value in values:
            joint.setdefault(value, {})[name] = p / total / len(values)
    remaining = sum(sum(row.values()) * _entropy(list(row.values())) for row in joint.values())
    return _entropy(list(beliefs.values())) - remaining


def open_question(candidates: tuple[str, ...], probabilities: tuple[float, ...], catalog: Catalog) -> OpenQuestion:
    """The facet with the largest expected information gain (the first facet on a tie)."""
    beliefs = dict(zip(candidates, probabilities))
    gains = {facet: information_gain(beliefs, catalog, facet) for facet in Facet}
    best = max(Facet, key=lambda facet: gains[facet])
    return OpenQuestion(best, candidates, gains[best])

