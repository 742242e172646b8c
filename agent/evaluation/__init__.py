"""Measuring the agent: evaluation corpora, simulated users, dialogue suites, the report."""
