"""The object catalog (corpora/objects.yaml): names, aliases, knowledge and physical proxies; and
a user's own catalog file (objects by name, knowledge derived: grounding/knowledge.py)."""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StringConstraints, ValidationError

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
def read_catalog(path: Path) -> Catalog:
    """The catalog in the file; InputError, naming the entry and field, for anything malformed."""
    file = _checked(read_yaml(path), path)
    return Catalog(
        items=tuple(Item(name=i.name, category=i.category, aliases=i.aliases, hypernyms=i.hypernyms,
                         uses=i.uses, needs=i.needs, description=i.description, colour=i.colour.name,
                         rgb=i.colour.rgb, shape=i.shape, size=i.size) for i in file.items),
        categories=file.categories,
        users=file.users,
        speaker=file.speaker,
    )


_ACTIVE: list[Catalog] = []  # the table's catalog while a user's catalog is in use (use_catalog)


def load_catalog(path: Path | None = None) -> Catalog:
    """The catalog in `path`; without one, the catalog in use: CATALOG_PATH's, or the one
    use_catalog() put in its place."""
    if path is None and _ACTIVE:
        return _ACTIVE[0]
    return read_catalog(path or CATALOG_PATH)


# load_catalog was the cached file reader: what its callers (the tests) still ask of it
load_catalog.cache_clear = read_catalog.cache_clear  # type: ignore[attr-defined]
load_catalog.__wrapped__ = read_catalog.__wrapped__  # type: ignore[attr-defined]


def catalog_replaced() -> bool:
    """Whether use_catalog() put another catalog in the built-in one's place."""
    return bool(_ACTIVE)


def use_catalog(catalog: Catalog | None) -> None:
    """Make `catalog` the one load_catalog() gives (None: the built-in one again). The callers
    that cache what they derive from it clear those caches (agent/learning/user_catalog.py)."""
    _ACTIVE[:] = [catalog] if catalog is not None else []


# -- a user's catalog file --------------------------------------------------------------------------
Name = Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=40,
                                        pattern=r"^[A-Za-z][A-Za-z0-9' -]*$")]
SIZES = {"small": (0.06, 0.04, 0.04), "medium": (0.1, 0.05, 0.06), "large": (0.14, 0.07, 0.1)}
Grip = Annotated[float, Field(strict=True, gt=0, le=0.3)]
DEFAULT_SHAPE, DEFAULT_SIZE, DEFAULT_COLOUR = "box", "medium", "grey"


class UserObject(_Entry):
    """One object of a user's catalog: only the name is needed."""
    name: Name
    aliases: tuple[Name, ...] = ()
    category: Name | None = None
    colour: Name | None = None
    size: Literal["small", "medium", "large"] | tuple[Grip, Grip, Grip] | None = None
    shape: Literal["box", "cylinder", "sphere", "capsule"] | None = None
    description: Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=300)] | None = None


def _user_entry(data, index: int) -> str:
    name = data[index].get("name") if isinstance(data[index], dict) else None
    return f"entry {index + 1}" + (f" ({name!r})" if isinstance(name, str) else "")


def read_user_catalog(path: Path) -> tuple[UserObject, ...]:
    """A user's catalog file: a YAML list of objects (`- name: keys`); InputError naming the
    file, the entry and the field for anything malformed, and for a name given twice."""
    data = read_yaml(path)
    if not isinstance(data, list) or not data:
        raise InputError(f"{path}: expected a list of objects, e.g. '- name: keys'")
    objects, seen = [], set()
    for index, raw in enumerate(data):
        if not isinstance(raw, dict):
            raise InputError(f"{path}: {_user_entry(data, index)}: expected a mapping such as 'name: keys'")
        try:
            entry = UserObject.model_validate(raw)
        except ValidationError as error:
            first = error.errors()[0]
            field = ".".join(map(str, first["loc"][:1]))
            said = first["msg"].replace("a valid tuple", "a list").split(" or instance of")[0]
            said = said.replace("String should match pattern", "a name has letters, digits, spaces, ' or - only; "
                                "pattern").replace("'small','medium','large'", "small, medium or large")
            raise InputError(f"{path}: {_user_entry(data, index)}, '{field}': {said}") from None
        if entry.name.lower() in seen:
            raise InputError(f"{path}: {_user_entry(data, index)}: the name is already used by another entry")
        seen.add(entry.name.lower())
        if entry.size is not None and not isinstance(entry.size, str) and min(entry.size[:2]) > 0.08:
            raise InputError(f"{path}: {_user_entry(data, index)}, 'size': one horizontal side must be at "
                             f"most 0.08 m, for the gripper to close on it")
        if entry.colour is not None and colour_rgb(entry.colour) is None:
            raise InputError(f"{path}: {_user_entry(data, index)}, 'colour': unknown colour {entry.colour!r} "
                             f"(a colour name such as red, dark blue, beige)")
        objects.append(entry)
    return tuple(objects)


def colour_rgb(name: str) -> tuple[float, float, float] | None:
    """A colour name's RGB: as the built-in catalog paints it, else the CSS colour of that name."""
    from matplotlib.colors import CSS4_COLORS, to_rgb

    for item in read_catalog(CATALOG_PATH).items:
        if item.colour == name.lower():
            return item.rgb
    css = CSS4_COLORS.get(name.lower().replace(" ", ""))
    return tuple(round(v, 3) for v in to_rgb(css)) if css else None
