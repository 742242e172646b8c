"""What a run comes to for a script: `--json` (one JSON document on stdout) and the thresholds
`--fail-under METRIC=VALUE` / `--fail-over METRIC=VALUE` (exit 1 when one is missed)."""
from __future__ import annotations

import argparse
import logging
import math

log = logging.getLogger(__name__)


def add_json(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true",
                        help="print one JSON document on stdout instead of the tables")


def add_thresholds(parser: argparse.ArgumentParser, under: dict[str, float],
                   over: dict[str, float] | None = None) -> None:
    """`under`/`over`: the metrics each flag takes, with the largest value a threshold can have."""
    parser.add_argument("--fail-under", action="append", default=[], type=_threshold(under),
                        metavar="METRIC=VALUE",
                        help=f"exit 1 if METRIC is below VALUE ({', '.join(under)}; repeatable)")
    if over:
        parser.add_argument("--fail-over", action="append", default=[], type=_threshold(over),
                            metavar="METRIC=VALUE",
                            help=f"exit 1 if METRIC is above VALUE ({', '.join(over)}; repeatable)")


def _threshold(metrics: dict[str, float]):
    def parse(text: str) -> tuple[str, float]:
        name, _, value = text.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if name not in metrics or not 0 <= number <= metrics[name]:  # nan fails both
            raise argparse.ArgumentTypeError(
                f"expected METRIC=VALUE, METRIC one of {', '.join(metrics)} and VALUE from 0 to "
                f"{metrics.get(name, 1):g}, got {text!r}")
        return name, number
    return parse


def verdict(values: dict[str, float], args) -> int:
    """1, saying which on stderr, if a value misses its --fail-under or --fail-over; else 0."""
    missed = [f"{name} is {values[name]:.3f}, under --fail-under {limit:g}"
              for name, limit in args.fail_under if values[name] < limit]
    missed += [f"{name} is {values[name]:.3f}, over --fail-over {limit:g}"
               for name, limit in getattr(args, "fail_over", []) if values[name] > limit]
    for line in missed:
        log.error("%s", line)
    return 1 if missed else 0
