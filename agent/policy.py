"""When to ask instead of guess, and when to say nothing fits: thresholds calibrated on data."""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

MAX_OFFERS = 6


@dataclass(frozen=True)
class Policy:
    # Ask "The A or the B?" when the best object is less than this much more likely than the
    # runner-up (softmax probabilities over the scene).
    choice_margin: float = 0.05
    # Say nothing fits when the best scene object stands out from the median catalog object by
    # less than this (score per utterance).
    nothing_fits_below: float = float("-inf")
    max_offers: int = MAX_OFFERS

    def save(self, path: Path) -> None:
        from grounding.store import write_atomic
        write_atomic(path, json.dumps(asdict(self), indent=2).encode())

    @classmethod
    def load(cls, path: Path) -> "Policy":
        return cls(**json.loads(path.read_text()))
