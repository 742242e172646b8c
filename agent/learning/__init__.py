"""Building and caching what the dialogue core is given: the NLU model, ranker weights,
the attribute word model and the calibrated policy."""
