"""What an utterance says to describe the wanted object: its attribute words and its relations
to landmarks. nlu/references.py reads them off the parse; grounding/attributes.py learns what
they mean. A plain result, here so that grounding never imports nlu."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Relation:
    words: tuple[str, ...]      # the relation's words, lower-case ("next", "to")
    landmark: tuple[str, ...]   # what names the landmark ("laptop"; "me"; "furong")
    person: bool = False        # the landmark is a person or the robot


@dataclass(frozen=True)
class Reference:
    """The describing part of an utterance (nlu/references.py); empty when it describes nothing."""
    words: tuple[str, ...] = ()     # lower-case, as said ("crimson", "parcel"; "on", "left")
    lemmas: tuple[str, ...] = ()    # the same words' lemmas ("biggest" -> "big")
    head: str | None = None         # the catalog name or kind it is said to be ("fruit", "hot dog")
    relations: tuple[Relation, ...] = ()
    head_kind: str = "none"         # what the head is: tells "the long one" from "a long week"

    def __bool__(self) -> bool:
        return bool(self.words or self.relations)
