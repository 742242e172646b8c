"""One turn, one ranking: eval and the chat's manager rank through the same stages, spaCy parses
an utterance once, and the package graph has no import cycle."""
import ast
from pathlib import Path

import pytest

from agent.dialogue.world_view import seen_layout
from agent.evaluation import requests as evaluate
from agent.evaluation.cases import eval_cases
from agent.learning.artefacts import trained

PROJECT = Path(__file__).resolve().parent.parent
PACKAGES = ("agent", "nlu", "grounding", "sim")


@pytest.mark.parametrize("corpus", ["dev/dev.jsonl", "dev/unseen.jsonl"])
def test_eval_ranks_as_a_one_turn_dialogue(corpus):
    learned = trained()
    cases = eval_cases(PROJECT / "corpora" / corpus)
    results = [evaluate.score(a, learned.grounding) for a in evaluate.analyse(cases, learned.grounding.words)]
    compared = 0
    for case, result in zip(cases, results):
        manager = learned.manager(case.scene, case.users, case.speaker,
                                  look=lambda c=case: seen_layout(c.scene, c.users, c.seed))
        turn = manager.turn(case.text)
        if turn.ranking is None:  # not a request to the manager: nothing was ranked
            continue
        assert turn.ranking.items == result.ranking[:len(turn.ranking.items)], case.id
        compared += 1
    assert compared >= 0.95 * len(cases)  # the rest the NLU did not take as requests


def test_one_parse_per_turn(monkeypatch):
    from nlu import parse as parse_module

    manager = trained().manager(("bottle", "apple", "book", "cup", "banana"), ("host", "Furong"), "host")
    manager.turn("I want some fruit")  # models loaded, caches warm
    nlp = parse_module.nlp()
    calls = []
    monkeypatch.setattr(parse_module, "nlp", lambda: (lambda text: calls.append(text) or nlp(text)))
    for text in ("no, the one on the left", "the red one next to the book", "yes"):
        calls.clear()
        manager.turn(text)
        assert len(calls) == 1, (text, calls)


def _imports(path: Path, modules: set[str]) -> set[str]:
    """The project modules a module imports, at top level or inside functions ("from nlu import
    model" imports nlu.model, not the package's __init__ alone)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            submodules = {f"{node.module}.{a.name}" for a in node.names} & modules
            found |= submodules if len(submodules) == len(node.names) else submodules | {node.module}
    return found & modules


def _graph() -> dict[str, set[str]]:
    modules = {}
    for package in PACKAGES:
        for path in (PROJECT / package).rglob("*.py"):
            name = ".".join(path.relative_to(PROJECT).with_suffix("").parts).removesuffix(".__init__")
            modules[name] = path
    return {name: _imports(path, set(modules)) - {name} for name, path in modules.items()}


def test_no_import_cycle():
    graph, state, cycles = _graph(), {}, []

    def visit(node, stack):
        state[node] = "open"
        for child in graph[node]:
            if state.get(child) == "open":
                cycles.append(stack[stack.index(child):] + [child])
            elif child not in state:
                visit(child, stack + [child])
        state[node] = "done"

    for node in graph:
        if node not in state:
            visit(node, [node])
    assert not cycles, cycles


def test_the_dialogue_core_imports_nothing_above_it():
    graph = _graph()
    above = ("agent.learning", "agent.evaluation", "agent.cli", "agent.robots")
    for name, imported in graph.items():
        if name.startswith("agent.dialogue"):
            assert not [m for m in imported if m.startswith(above)], name
        if name.startswith("grounding"):
            assert not [m for m in imported if m.startswith(("agent", "nlu"))], name
