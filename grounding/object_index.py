"""Embeddings of every catalog object's names and knowledge, computed once per catalog and cached."""
from __future__ import annotations

import hashlib
import sys
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np

from grounding.catalog import Catalog, load_catalog
from grounding.embeddings import encode_batch, word_vector
from grounding.store import cache_dir, seal, unseal, write_atomic

INDEX_VERSION = "3"
GLOVE_DIMENSIONS = 50


@dataclass(frozen=True, eq=False)  # hashed by identity: one index per catalog (ranking caches by it)
class ObjectIndex:
    names: tuple[str, ...]
    name_vectors: np.ndarray          # MiniLM of "a <name>", one row per object
    description_vectors: np.ndarray   # MiniLM of the catalog description
    label_vectors: np.ndarray         # MiniLM of the name and each alias
    label_owner: np.ndarray           # which object each label row belongs to
    knowledge_vectors: np.ndarray     # MiniLM of each use, need and hypernym
    knowledge_owner: np.ndarray
    glove_labels: tuple[tuple[np.ndarray, ...], ...]  # GloVe of the name and each alias
    # the words of the name and of each alias; one names the object when all its words are said
    label_words: tuple[tuple[frozenset[str], ...], ...]

    def is_named(self, position: int, words: set[str]) -> bool:
        """"phone" names the cell phone (an alias); "hot" alone does not name the hot dog."""
        return any(label <= words for label in self.label_words[position])

    def position(self, name: str) -> int:
        return self._positions[name]

    def rows(self, names: tuple[str, ...] | list[str]) -> list[int]:
        """Each object's catalog row: a turn looks its scene up several times."""
        return [self._positions[name] for name in names]

    @cached_property
    def _positions(self) -> dict[str, int]:
        return {name: i for i, name in enumerate(self.names)}


def _build(catalog: Catalog) -> ObjectIndex:
    labels, label_owner, knowledge, knowledge_owner = [], [], [], []
    for i, item in enumerate(catalog.items):
        for label in (item.name, *item.aliases):
            labels.append(label)
            label_owner.append(i)
        # every object needs a row of each kind (the ranker takes each one's best): a name
        # WordNet does not know has its description for knowledge, a zero GloVe vector
        for phrase in (*item.uses, *item.needs, *item.hypernyms) or (item.description,):
            knowledge.append(phrase)
            knowledge_owner.append(i)
    glove = tuple(tuple(v for v in (word_vector(label.lower().split()) for label in (it.name, *it.aliases))
                        if v is not None) or (np.zeros(GLOVE_DIMENSIONS, dtype=np.float32),)
                  for it in catalog.items)
    return ObjectIndex(
        names=catalog.names,
        name_vectors=encode_batch([f"a {item.name}" for item in catalog.items]),
        description_vectors=encode_batch([item.description for item in catalog.items]),
        label_vectors=encode_batch(labels),
        label_owner=np.array(label_owner),
        knowledge_vectors=encode_batch(knowledge),
        knowledge_owner=np.array(knowledge_owner),
        glove_labels=glove,
        label_words=tuple(tuple(frozenset(label.lower().split()) for label in (it.name, *it.aliases))
                          for it in catalog.items),
    )


_LATEST: list[tuple[Catalog, ObjectIndex]] = []  # the latest catalog asked for, and its index


def object_index(catalog: Catalog | None = None) -> ObjectIndex:
    """The index of a catalog (default: the one in use), rebuilt when its content changes.
    The latest catalog is recognised by identity: hashing one for the cache walks every item, and
    a turn asks for the index several times."""
    catalog = catalog or load_catalog()
    if not _LATEST or _LATEST[0][0] is not catalog:
        _LATEST[:] = [(catalog, _index(catalog))]
    return _LATEST[0][1]


@lru_cache(maxsize=4)
def _index(catalog: Catalog) -> ObjectIndex:
    key = hashlib.sha256((repr(catalog) + INDEX_VERSION).encode()).hexdigest()[:16]
    path = cache_dir() / f"object-index-{key}.pkl"
    try:
        index = unseal(path.read_bytes(), ObjectIndex)
        if index is not None:
            return index
        print("notice: the object-embedding cache is unreadable; rebuilding it", file=sys.stderr)
    except FileNotFoundError:
        pass
    index = _build(catalog)
    write_atomic(path, seal(index))
    return index
