"""The object catalog (corpora/objects.yaml): names, aliases, knowledge and physical proxies."""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from grounding.store import CORPORA_DIR, InputError, read_yaml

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


Words = tuple[str, ...]
Share = Annotated[float, Field(strict=True, ge=0, le=1)]  # strict: true/"0.5" are not numbers
Metres = Annotated[float, Field(strict=True, gt=0)]


class _Entry(BaseModel):
    model_config = ConfigDict(extra="forbid")  # a misspelt key is an error, not a missing field


class _Colour(_Entry):
    name: str
    rgb: tuple[Share, Share, Share]


class _Item(_Entry):
    name: str = Field(min_length=1)
    category: str
    aliases: Words = ()
    hypernyms: Words = ()
    uses: Words = ()
    needs: Words = ()
    description: str = Field(min_length=1)
    colour: _Colour
    shape: Literal["box", "cylinder", "sphere", "capsule"]  # the simulator's proxies
    size: tuple[Metres, Metres, Metres]


class _File(_Entry):
    users: Words = Field(min_length=1)
    speaker: str
    categories: Words = Field(min_length=1)
    items: tuple[_Item, ...] = Field(min_length=1)


def _entry(data, index) -> str:
    name = data["items"][index].get("name") if isinstance(data["items"][index], dict) else None
    return f"item {index + 1}" + (f" ({name!r})" if isinstance(name, str) else "")


def _problem(error: ValidationError, data) -> str:
    """Pydantic's first complaint in one line: the entry, the field, what is wrong."""
    first = error.errors()[0]
    where = first["loc"]
    in_item = len(where) > 1 and where[0] == "items"
    entry = _entry(data, where[1]) if in_item else ""
    field = ".".join(map(str, where[2:] if in_item else where))
    said = first["msg"].replace("a valid tuple", "a list").split(" or instance of")[0]  # in YAML's words
    return ", ".join(filter(None, [entry, f"'{field}'" if field else ""])) + f": {said}"


def _checked(data, path: Path) -> _File:
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a mapping with users, speaker, categories and items")
    try:
        file = _File.model_validate(data)
    except ValidationError as error:
        raise InputError(f"{path}: {_problem(error, data)}") from None
    if file.speaker not in file.users:
        raise InputError(f"{path}: 'speaker' {file.speaker!r} is not one of the users {list(file.users)}")
    seen: set[str] = set()
    for index, item in enumerate(file.items):
        if item.name in seen:
            raise InputError(f"{path}: {_entry(data, index)}: the name is already used by another item")
        seen.add(item.name)
        if item.category not in file.categories:
            raise InputError(f"{path}: {_entry(data, index)}: 'category' {item.category!r} is not one "
                             f"of the categories {list(file.categories)}")
    return file


@lru_cache(maxsize=4)
def load_catalog(path: Path | None = None) -> Catalog:
    """The catalog in `path` (default CATALOG_PATH); InputError, naming the entry and field,
    for anything malformed."""
    path = path or CATALOG_PATH
    file = _checked(read_yaml(path), path)
    return Catalog(
        items=tuple(Item(name=i.name, category=i.category, aliases=i.aliases, hypernyms=i.hypernyms,
                         uses=i.uses, needs=i.needs, description=i.description, colour=i.colour.name,
                         rgb=i.colour.rgb, shape=i.shape, size=i.size) for i in file.items),
        categories=file.categories,
        users=file.users,
        speaker=file.speaker,
    )
