# Dialogue acts on new wordings (issue 14 point 1), the suite developed against while widening the
# act classifier (nlu/acts.py): acts said with an opener ("hmm", "and", "so"), a sign-off with a
# wish, a question that names its object first, "put it back" in other verbs, declining by
# "passing", questions about what the robot holds and who got what, a plan confirmed in other
# words, and requests that look like acts ("would you mind ...", "can you pass ..."). Written by
# hand for this suite; nothing is copied from corpora/held_out/ or from corpora/train/acts.yaml.

- name: p1-opener-before-a-question-of-purpose
  known_failure: the act classifier gives capabilities 0.56 here, under its 0.6 floor, so it goes on as a request
  scene: [cup, book, clock]
  turns:
    - user: erm, whats your purpose then
      expect: {act: capabilities}

- name: p1-sign-off-with-a-wish
  scene: [cup, book, clock]
  turns:
    - user: bye bye, and enjoy the weekend!
      expect: {act: goodbye}

- name: p1-thanks-after-a-handover
  scene: [scissors, cup, book]
  turns:
    - user: pass me the scissors
      expect: {hands_over: scissors}
    - user: oh lovely, ta ever so much
      expect: {act: thanks}

- name: p1-object-first-then-where
  scene: [bowl, cup, book]
  turns:
    - user: the bowl... which side of the table would that be?
      expect: {act: ask_where, says: bowl}

- name: p1-put-it-down-again-after-handover
  scene: [book, cup, apple]
  turns:
    - user: can I have the book?
      expect: {hands_over: book}
    - user: ah no, set that one back on the table please
      expect: {act: undo, action: undo}

- name: p1-pass-declines-an-offer
  choice_gap: 0.0     # pinned: the conversation around one proposal, not when to ask
  scene: [apple, orange, banana]
  turns:
    - user: I could do with a snack
      expect: {action: propose}
    - user: hmm, thinking about it, I'll pass
      expect: {act: decline, action: cancel}

- name: p1-pass-me-is-a-request
  scene: [remote, cup, book]
  turns:
    - user: pass the remote over to me, would you?
      expect: {act: request, hands_over: remote}

- name: p1-would-you-mind-is-a-request
  scene: [bottle, cup, book]
  turns:
    - user: would you mind handing me the book
      expect: {act: request, hands_over: book}

- name: p1-which-one-went-to-whom
  known_failure: the calibrated policy (2026-12-20) proposes the banana instead of handing it over, so the history question has nothing to report
  scene: [apple, banana, cup]
  users: [host, Furong]
  turns:
    - user: give Furong the banana
      expect: {hands_over: banana, to: Furong}
    - user: and which thing did Furong end up getting?
      expect: {act: ask_history, says: banana}

- name: p1-what-is-in-the-hand
  known_failure: ask_table gets 0.79 (0.69 before the act corpus of 2026-12-20) and the tagger takes "hand" for an item's word, so the 0.8 floor sends it on as a request
  scene: [clock, cup, book]
  turns:
    - user: pick up the clock
      expect: {action: arm, holds: clock}
    - user: so, what's that in your hand?
      expect: {says: clock}

- name: p1-plan-confirmed-in-other-words
  scene: [cup, bowl, spoon, book]
  turns:
    - user: the bowl and the spoon for me please
      expect: {action: propose_plan, says: spoon}
    - user: alright, do it
      expect: {action: hand_over}
    - user: so what's still over there?
      expect: {act: ask_table, says: book}
