"""Shared test set-up: the real models, built once by `make` (or on first use)."""
from pathlib import Path

import pytest

PROJECT = Path(__file__).resolve().parent.parent
HANDOVER = str(PROJECT / ".venv" / "bin" / "handover")


@pytest.fixture(autouse=True)
def _sessions_in_tmp(tmp_path, monkeypatch):
    """Tests never write into the user's sessions directory."""
    monkeypatch.setenv("HANDOVER_SESSIONS", str(tmp_path / "sessions"))


@pytest.fixture(scope="session")
def ranker_model():
    from agent.learning.artefacts import ranker
    return ranker()
