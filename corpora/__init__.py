"""Data the agent ships with: the object catalog, training sentences, dev sets, episodes,
dialogue suites (read through grounding.store.CORPORA_DIR; this file makes them package data)."""
