"""Resolving the person a word refers to among the scene's users."""
from __future__ import annotations

from difflib import get_close_matches

# Words for people: "you" is the robot and "it" is never a person.
SPEAKER_WORDS = frozenset({"i", "me", "myself", "my", "mine", "we", "us"})
# "they"/"them" are left out: on a table they are nearly always things ("pass them here").
OTHER_PERSON_WORDS = frozenset({"he", "him", "she", "her", "himself", "herself"})


def resolve_person(word: str, users: tuple[str, ...], speaker: str) -> str | None:
    """"me" -> the speaker; a name (or a near spelling) -> that user; "him"/"her" -> the other
    user when there is exactly one; otherwise None."""
    lowered = word.lower()
    by_name = {u.lower(): u for u in users}
    if lowered in by_name:
        return by_name[lowered]
    if lowered in SPEAKER_WORDS:
        return speaker
    others = [u for u in users if u != speaker]
    if lowered in OTHER_PERSON_WORDS and len(others) == 1:
        return others[0]
    close = get_close_matches(lowered, list(by_name), n=1, cutoff=0.8) if len(lowered) > 3 else []
    return by_name[close[0]] if close else None
