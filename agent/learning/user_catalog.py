"""A user's catalog in use: `--catalog FILE.yaml [--only-catalog]` on chat, eval, simulate and
dialogues, and the chat's /add and /remove. The learned models are built on the built-in
catalog (loaded before the user's takes its place); every cache derived from the catalog in
use is dropped when it changes.

The command line imports this module for its options, so spaCy, MiniLM and the dialogue
manager are imported only when a catalog is put in use."""
from __future__ import annotations

import argparse
import logging
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from grounding.catalog import SIZES, Catalog, UserObject, catalog_replaced, colour_rgb, load_catalog, use_catalog
from grounding.store import InputError

if TYPE_CHECKING:
    from agent.dialogue.manager import DialogueManager

log = logging.getLogger(__name__)


def add_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--catalog", metavar="FILE.yaml",
                        help="add this file's objects to the built-in ones (a YAML list of '- name: keys')")
    parser.add_argument("--only-catalog", action="store_true", help="with --catalog: its objects alone")


def apply(args: argparse.Namespace, models: bool = True) -> Catalog | None:
    """The catalog the arguments ask for, put in use (None: no --catalog, the built-in one);
    with `models`, the learned models are loaded (or built) on the built-in catalog first."""
    path = getattr(args, "catalog", None)
    if path is None:
        if getattr(args, "only_catalog", False):
            raise InputError("--only-catalog goes with --catalog FILE.yaml")
        if catalog_replaced():  # an earlier command in this process (main() called in-process)
            use(None)
        return None
    if getattr(args, "jobs", 1) > 1:  # a worker process would start with the built-in catalog
        raise InputError("--catalog runs in one process: leave out --jobs")
    from grounding.knowledge import user_catalog

    catalog = user_catalog(Path(path), getattr(args, "only_catalog", False))
    for item in catalog.items:
        if item.description == f"a {item.name}":
            log.warning("WordNet knows nothing of %r: it is ranked by its name alone", item.name)
    if models:
        from agent.learning.artefacts import trained
        trained()
    use(catalog)
    return catalog


def use(catalog: Catalog | None) -> None:
    """Put the catalog in use (None: the built-in one) and drop what was derived from the last."""
    from agent.dialogue import spelling, world_view
    from grounding import ranking
    from nlu import model as nlu_model
    from nlu import references

    use_catalog(catalog)
    for cache in (ranking.catalog_evidence, nlu_model.load, references._object_words, references._object_names,
                  spelling._catalog_words, spelling.vocabulary, world_view._layout_view):
        cache.cache_clear()


def _entry(words: list[str]) -> UserObject:
    """`NAME [colour] [size]`, e.g. "reading glasses red small"."""
    size = words.pop() if len(words) > 1 and words[-1].lower() in SIZES else None
    colour = words.pop() if len(words) > 1 and colour_rgb(words[-1]) is not None else None
    return UserObject(name=" ".join(words), colour=colour, size=size)


def add_to_table(manager: DialogueManager, words: list[str]) -> tuple[DialogueManager, str]:
    """/add NAME [colour] [size]: the object on the table (a new name gets derived knowledge);
    the manager to go on with (the same session) and what to tell the person."""
    from pydantic import ValidationError

    from agent.dialogue.manager import DialogueManager, Learned
    from grounding.knowledge import with_objects

    if not words:
        return manager, "usage: /add NAME [colour] [size], e.g. /add reading glasses red small"
    try:
        entry = _entry(list(words))
    except ValidationError as error:
        first = error.errors()[0]
        return manager, f"can't add that: '{first['loc'][0]}': {first['msg']}"
    session = manager.session
    if any(name.lower() == entry.name.lower() for name in session.world.table):
        return manager, f"the {entry.name} is on the table already (see /scene)"
    try:
        use(with_objects(load_catalog(), (entry,)))
    except InputError as error:  # WordNet not set up
        return manager, str(error)
    name = next(item.name for item in load_catalog().items if item.name.lower() == entry.name.lower())
    session.scene = (*session.scene, name)
    session.world = replace(session.world, scene=(*session.world.scene, name), table=(*session.world.table, name))
    item = load_catalog().item(name)
    known = f"{item.category}: {item.description}" if item.description != f"a {name}" else \
        f"WordNet knows nothing of it: ranked by its name alone; {item.category}"
    fresh = DialogueManager(session, Learned(manager.grounding, manager.policy, manager.acts), manager.robot,
                            manager.look)
    return fresh, f"put a {item.colour} {name} on the table ({known})"


def remove_from_table(manager: DialogueManager, words: list[str]) -> str:
    """/remove NAME: the object leaves the table (and any open offer of it)."""
    session = manager.session
    by_lower = {name.lower(): name for name in session.world.table}
    name = by_lower.get(" ".join(words).lower())
    if name is None:
        return f"there is no {' '.join(words) or 'such object'} on the table (see /scene)"
    session.scene = tuple(n for n in session.scene if n != name)
    session.world = replace(session.world, scene=tuple(n for n in session.world.scene if n != name),
                            table=tuple(n for n in session.world.table if n != name))
    if session.request is not None:
        session.request = session.request.rejecting((name,))
    return f"took the {name} off the table"
