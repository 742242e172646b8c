"""Grounding: what the words refer to in the scene (catalog, embeddings, ranking, perception)."""
