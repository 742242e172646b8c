"""The agent, in rooms that follow a turn: dialogue/ (the core: understand -> rank -> decide ->
act over one session), robots/ (who carries the decision out), learning/ (building what the core
is given), evaluation/ (corpora, simulated users, suites, report) and cli/ (the front-ends)."""
