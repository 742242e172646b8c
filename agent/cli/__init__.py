"""The front-ends: the `handover` command, the chat REPL, voice, benches."""
