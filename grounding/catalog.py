"""The object catalog (corpora/objects.yaml): names, aliases, knowledge and physical proxies."""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations
from pathlib import Path

import yaml

from grounding.store import CORPORA_DIR

CATALOG_PATH = CORPORA_DIR / "objects.yaml"


@dataclass(frozen=True)
class Item:
    name: str
    category: str
    aliases: tuple[str, ...]
    hypernyms: tuple[str, ...]
    uses: tuple[str, ...]
    needs: tuple[str, ...]
    description: str
    colour: str
    rgb: tuple[float, float, float]
    shape: str
    size: tuple[float, float, float]


@dataclass(frozen=True)
class Catalog:
    items: tuple[Item, ...]
    categories: tuple[str, ...]
    users: tuple[str, ...]
    speaker: str

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(item.name for item in self.items)

    def item(self, name: str) -> Item:
        for item in self.items:
            if item.name == name:
                return item
        raise KeyError(name)

    def in_category(self, category: str) -> tuple[str, ...]:
        return tuple(item.name for item in self.items if item.category == category)

    def scenarios(self) -> list[tuple[str, str, str]]:
        """Every choice of 3 of the 7 categories (35), in a fixed order."""
        return list(combinations(self.categories, 3))

    def scene_of(self, categories: tuple[str, ...]) -> tuple[str, ...]:
        return tuple(name for category in categories for name in self.in_category(category))

    def unknown(self, names: list[str]) -> list[str]:
        known = set(self.names)
        return [name for name in names if name not in known]


def _item(record: dict) -> Item:
    return Item(
        name=record["name"],
        category=record["category"],
        aliases=tuple(record.get("aliases", ())),
        hypernyms=tuple(record.get("hypernyms", ())),
        uses=tuple(record.get("uses", ())),
        needs=tuple(record.get("needs", ())),
        description=record["description"],
        colour=record["colour"]["name"],
        rgb=tuple(record["colour"]["rgb"]),
        shape=record["shape"],
        size=tuple(record["size"]),
    )


@lru_cache(maxsize=4)
def load_catalog(path: Path = CATALOG_PATH) -> Catalog:
    data = yaml.safe_load(Path(path).read_text())
    return Catalog(
        items=tuple(_item(record) for record in data["items"]),
        categories=tuple(data["categories"]),
        users=tuple(data["users"]),
        speaker=data["speaker"],
    )
