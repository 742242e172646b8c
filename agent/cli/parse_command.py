"""`handover parse`: what the NLU understood of each text (its dialogue act first), as a table or as one JSON document.

    handover parse "I am thirsty" "no, the red one" [--json] [--users host,Furong] [--speaker NAME]
    printf 'I am thirsty\\nnot for me\\n' | handover parse --json     # one text a line
"""
from __future__ import annotations

import json
import sys
from collections.abc import Iterable, Iterator
from dataclasses import asdict

from rich.console import Console
from rich.markup import escape
from rich.table import Table


def understood(texts: Iterable[str], users: tuple[str, ...], speaker: str) -> Iterator:
    """Each text's Understanding, with the trained attribute word model and dialogue-act
    classifier (as the chat has them)."""
    from agent.learning.artefacts import act_model, attribute_model
    from nlu import understand

    words, acts = attribute_model(), act_model()
    for text in texts:
        yield understand(text, users, speaker, words, acts)


def _words(values) -> str:
    return ", ".join(values) or "-"


def table(u) -> Table:
    t = Table(title=escape(u.text) or "(empty)", show_header=False, title_justify="left")
    t.add_column(style="bold")
    t.add_column()
    relations = "; ".join(f"{' '.join(r.words)} -> {' '.join(r.landmark)}" for r in u.reference.relations)
    for name, value in (
            ("act", u.act.value), ("kind", u.kind.value),
            ("request type", u.request_type.value if u.request_type else "-"),
            ("item words", _words(u.item.words)), ("phrase", u.item.phrase or "-"),
            ("head", u.item.head or "-"), ("verb", u.item.verb or "-"), ("target", u.target or "-"),
            ("negated", _words(u.negated)), ("command", u.command.value if u.command else "-"),
            ("reference words", _words(u.reference.words)), ("reference head", u.reference.head or "-"),
            ("relations", relations or "-"),
            ("deictic", "yes" if u.deictic else "no"), ("negative", "yes" if u.negative else "no"),
            ("confidence", f"{u.confidence:.2f}"), ("reason", u.reason or "-")):
        t.add_row(name, escape(value))
    return t


def run(args) -> int:
    from agent.cli.chat import scene_and_people

    _, users, speaker = scene_and_people(args)  # InputError for an unknown speaker or bad users
    # without TEXT, stdin one text a line (blank lines skipped), each answered as it is read
    texts = args.texts or (line.rstrip("\n") for line in sys.stdin if line.strip())
    results = understood(texts, users, speaker)
    if args.json:
        # the enums are str subclasses: JSON gets their values
        print(json.dumps([asdict(u) for u in results], ensure_ascii=False, indent=2))
        return 0
    console = Console()
    for u in results:
        console.print(table(u))
    return 0


def register(subparsers) -> None:
    """Add `parse` to an argparse subparsers (agent/cli/main.py calls args.handler(args))."""
    p = subparsers.add_parser("parse", help="what the NLU understood of a text (act, kind, item words, target, ...)")
    p.add_argument("texts", nargs="*", metavar="TEXT", help="texts to parse (default: one a line from stdin)")
    p.add_argument("--json", action="store_true", help="one JSON document: a list, one object per text")
    p.add_argument("--users", default="host,Furong", help="people at the table (default host,Furong)")
    p.add_argument("--speaker", help="who is speaking (default: the first user)")
    p.set_defaults(handler=run)
