"""The agent: dialogue manager, session state and log, CLI and REPL."""
