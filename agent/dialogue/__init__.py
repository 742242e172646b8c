"""The dialogue core: the manager, its state, decisions, policy, replies and session log.
It imports nothing from learning/, evaluation/ or cli/."""
