"""Knowledge of an object nobody wrote anything about, from WordNet (grounding/wordnet.py) and the
embeddings: what the ranker reads of a catalog item (aliases, hypernyms, uses, a description)
and a category, for an object a user only names. Derived once per name and cached.

The sense: among the name's first senses that are things (artifact, food, object, substance,
animal, plant), the one whose definition MiniLM puts nearest the name, less a little per rank
("charger": the battery charger, not the war horse). A name WordNet lacks ("phone charger")
falls back to its last word, the modifier kept in the description.
"""
from __future__ import annotations

import hashlib
import json
import re
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from grounding.catalog import (CATALOG_PATH, DEFAULT_COLOUR, DEFAULT_SHAPE, DEFAULT_SIZE, SIZES, Catalog,
                               Item, UserObject, colour_rgb, read_catalog, read_user_catalog)
from grounding.embeddings import encode_batch
from grounding.store import cache_dir, write_atomic
from grounding.wordnet import PLANT, Synset, WordNet, wordnet

KNOWLEDGE_VERSION = "1"
SENSES = 5            # senses looked at, most frequent first
RANK_PENALTY = 0.05   # a later sense must be this much nearer the name per rank to win
HYPERNYM_LEVELS = 3
MIN_DEPTH = 5         # "device" and below; "artifact", "whole", "object" say nothing
MAX_ALIASES, MAX_USES = 4, 6
# "used for storing drinks", "for holding papers", "to fasten them", "that inserts staples"
USE_PATTERNS = (r"\bused (?:for|to|in|as|when) ([^;,.()]+)", r"\bfor (\w+ing\b[^;,.()]*)",
                r"\bto (\w+ [^;,.()]+)", r"\bthat (\w+s [^;,.()]+)")


@dataclass(frozen=True)
class Knowledge:
    name: str
    sense: str                      # "stapler 04303497": the WordNet synset; "" when it has none
    aliases: tuple[str, ...]
    hypernyms: tuple[str, ...]
    uses: tuple[str, ...]
    description: str


def _cache_path(name: str) -> Path:
    key = hashlib.sha256(f"{KNOWLEDGE_VERSION}\0{name}".encode()).hexdigest()[:16]
    slug = re.sub(r"[^a-z0-9]+", "-", name)[:30]
    return cache_dir() / "knowledge" / f"{slug}-{key}.json"


def derive(name: str) -> Knowledge:
    """What WordNet and the embeddings say of an object called `name` (cached by the name);
    WordNetMissing when WordNet was never set up."""
    name = " ".join(name.lower().split())
    path = _cache_path(name)
    try:
        record = json.loads(path.read_text())
        return Knowledge(**{k: tuple(v) if isinstance(v, list) else v for k, v in record.items()})
    except (OSError, ValueError, TypeError):
        pass
    knowledge = _derive(wordnet(), name)
    write_atomic(path, json.dumps(asdict(knowledge)).encode())
    return knowledge


def _derive(wn: WordNet, name: str) -> Knowledge:
    words = name.split()
    head = name if wn.lemma(name) else words[-1]
    senses = wn.synsets(head)[:SENSES]
    things = [s for s in senses if s.physical] or list(senses[:1])
    things = [s for s in things if s.lexfile != PLANT] or things  # the banana on a table is the fruit
    if not things:
        return Knowledge(name, "", (), (), (), f"a {name}")
    sense = _nearest(name, things)
    gloss = sense.gloss
    aliases = [w for w in sense.words if w != name and w != head and not any(c.isdigit() for c in w)]
    if head != name:  # "phone charger": "charger" names it too
        aliases.insert(0, head)
    return Knowledge(
        name=name, sense=f"{sense.words[0]} {sense.offset:08d}",
        aliases=tuple(dict.fromkeys(aliases))[:MAX_ALIASES],
        hypernyms=_hypernyms(wn, sense),
        uses=_uses(wn, sense)[:MAX_USES],
        description=f"{name}: {gloss}")


def _nearest(name: str, senses: list[Synset]) -> Synset:
    if len(senses) == 1:
        return senses[0]
    vectors = encode_batch([name, *(f"{s.words[0]}: {s.gloss}" for s in senses)])
    scores = vectors[1:] @ vectors[0] - RANK_PENALTY * np.arange(len(senses))
    return senses[int(np.argmax(scores))]


def _depth(wn: WordNet, sense: Synset) -> int:
    depth = 0
    while sense.hypernyms and depth < 30:
        sense, depth = wn.synset(sense.hypernyms[0], "n"), depth + 1
    return depth


def _hypernyms(wn: WordNet, sense: Synset) -> tuple[str, ...]:
    """The words of the nearest broader senses ("vessel", "container"), up to the vague ones."""
    found = []
    for _ in range(HYPERNYM_LEVELS):
        if not sense.hypernyms:
            break
        sense = wn.synset(sense.hypernyms[0], "n")
        if _depth(wn, sense) < MIN_DEPTH:
            break
        found.append(sense.words[0])
    return tuple(found)


def _uses(wn: WordNet, sense: Synset) -> tuple[str, ...]:
    """What one does with it: the purpose its definition states, the definitions of the verbs
    made from its name ("staple": fasten with a staple) and of the verbs whose definition names
    it ("with a key", "using a candle")."""
    uses = []
    for pattern in USE_PATTERNS:
        for phrase in re.findall(pattern, sense.gloss):
            first = phrase.split()[0]
            if wn.lemma(first, "v") and first not in {"a", "an", "the", "be", "make"}:
                uses.append(phrase.strip())
    made = [wn.synset(offset, "v") for symbol, offset, pos in sense.pointers if symbol == "+" and pos == "v"]
    uses += [verb.gloss for verb in made]
    words = [w for w in sense.words if " " not in w]
    if words:
        named = re.compile(r"\b(?:a|an|the|with|using|of) (?:" + "|".join(map(re.escape, words)) + r")s?\b")
        mentions = sorted((v for v in wn.verb_glosses() if named.search(v.gloss) and v not in made),
                          key=lambda v: len(v.gloss))
        uses += [f"{v.words[0]}: {v.gloss}" for v in mentions[:3]]
    return tuple(dict.fromkeys(u for u in uses if len(u) <= 120))


# -- a catalog with a user's objects ----------------------------------------------------------------
def nearest_category(description: str, catalog: Catalog) -> str:
    """The built-in category whose items' descriptions MiniLM puts nearest this one."""
    vectors = encode_batch([description, *(item.description for item in catalog.items)])
    best, score = catalog.categories[0], -np.inf
    for category in catalog.categories:
        rows = [1 + i for i, item in enumerate(catalog.items) if item.category == category]
        centroid = vectors[rows].mean(axis=0)
        similarity = float(vectors[0] @ centroid / (np.linalg.norm(centroid) or 1.0))
        if similarity > score:
            best, score = category, similarity
    return best


def item_of(entry: UserObject, base: Catalog) -> Item:
    """The catalog item for a user's entry: a built-in name keeps the built-in knowledge and
    takes what the entry gives; a new name gets derived knowledge and default proxies."""
    size = SIZES[entry.size] if isinstance(entry.size, str) else entry.size
    colour = entry.colour.lower() if entry.colour else None
    by_lower = {item.name.lower(): item for item in base.items}
    known = by_lower.get(entry.name.lower())
    if known is not None:
        return replace(known, aliases=entry.aliases or known.aliases, category=entry.category or known.category,
                       description=entry.description or known.description, shape=entry.shape or known.shape,
                       size=size or known.size, colour=colour or known.colour,
                       rgb=colour_rgb(colour) if colour else known.rgb)
    knowledge = derive(entry.name)
    description = entry.description or knowledge.description
    colour = colour or DEFAULT_COLOUR
    # a derived synonym another object goes by ("phone" of the earphone) would name that one too
    taken = {label.lower() for item in base.items for label in (item.name, *item.aliases)}
    derived = tuple(a for a in knowledge.aliases if a.lower() not in taken)
    return Item(name=entry.name, category=entry.category or nearest_category(description, base),
                aliases=tuple(dict.fromkeys((*entry.aliases, *derived))),
                hypernyms=knowledge.hypernyms, uses=knowledge.uses, needs=(), description=description,
                colour=colour, rgb=colour_rgb(colour), shape=entry.shape or DEFAULT_SHAPE,
                size=size or SIZES[DEFAULT_SIZE])


def with_objects(base: Catalog, entries: tuple[UserObject, ...], only: bool = False) -> Catalog:
    """`base` with the entries added (one with a base name replaces that item), or (only) the
    entries alone."""
    built = tuple(item_of(entry, base) for entry in entries)
    items = built
    if not only:
        by_name = {item.name.lower(): item for item in built}
        kept = tuple(by_name.pop(item.name.lower(), item) for item in base.items)
        items = (*kept, *by_name.values())
    categories = tuple(dict.fromkeys((*(() if only else base.categories), *(item.category for item in items))))
    return Catalog(items=items, categories=categories, users=base.users, speaker=base.speaker)


def without(catalog: Catalog, name: str) -> Catalog:
    items = tuple(item for item in catalog.items if item.name != name)
    categories = tuple(c for c in catalog.categories if any(i.category == c for i in items))
    return replace(catalog, items=items, categories=categories)


def user_catalog(path: Path, only: bool = False) -> Catalog:
    """The built-in catalog with the objects of a user's file (`--catalog`), or those alone."""
    return with_objects(read_catalog(CATALOG_PATH), read_user_catalog(path), only)
