"""When to ask instead of guess, and when to say nothing fits: thresholds calibrated on data."""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

from grounding.store import write_atomic

MAX_OFFERS = 6


@dataclass(frozen=True)
class Policy:
    # Scores are standardised over the catalog (see grounding.ranking.standardise).
    # Ask "The A or the B?" when the best object is ahead of the runner-up by less than this.
    choice_gap: float = 0.1
    # Say nothing fits (and offer the closest anyway) when the best object scores below this.
    nothing_fits_below: float = float("-inf")
    max_offers: int = MAX_OFFERS

    def save(self, path: Path) -> None:
        write_atomic(path, json.dumps(asdict(self), indent=2).encode())

    @classmethod
    def load(cls, path: Path) -> "Policy":
        return cls(**json.loads(path.read_text()))
