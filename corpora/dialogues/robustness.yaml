# Never mind, a new request mid-dialogue, input the agent cannot understand, "yes" with
# nothing pending, and negation.
- name: never-mind-cancels
  scene: [apple, banana, cup, book]
  turns:
    - user: Pass me a banana
      expect: {proposes: banana}
    - user: never mind
      expect: {action: cancel, says: never mind}
    - user: yes
      expect: {action: nothing_pending}

- name: forget-it-cancels
  scene: [apple, banana, cup, book]
  turns:
    - user: Bring me the cup
      expect: {hands_over: cup}
    - user: forget it
      expect: {action: cancel}

- name: never-mind-then-new-request
  scene: [apple, banana, cup, book]
  turns:
    - user: I want the apple
      expect: {proposes: apple}
    - user: never mind
      expect: {action: cancel}
    - user: Actually, I'd like to read the book
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book}

- name: new-request-mid-dialogue
  scene: [apple, banana, cup, book, umbrella]
  turns:
    - user: Can I have the apple
      expect: {proposes: apple}
    - user: Actually, get me the umbrella instead
      expect: {hands_over: umbrella}

- name: new-feeling-request-mid-dialogue
  scene: [apple, banana, bottle, book, umbrella]
  turns:
    - user: I'd like the book
      expect: {hands_over: book}
    - user: I'm thirsty now
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}

- name: gibberish-then-recovery
  scene: [apple, banana, cup, book]
  turns:
    - user: blorp zzkt
      expect: {action: not_understood, says: sorry}
    - user: I'd like the banana
      expect: {proposes: banana}
    - user: yes
      expect: {hands_over: banana}

- name: gibberish-keeps-the-question-open
  scene: [apple, banana, cup, book]
  turns:
    - user: I'm bored
      expect: {proposes: book}
    - user: qwxz plonk
      expect: {action: not_understood, says: book}
    - user: yes
      expect: {hands_over: book}

- name: yes-with-nothing-pending
  scene: [apple, banana, cup, book]
  turns:
    - user: yes
      expect: {action: nothing_pending, says: nothing to confirm}
    - user: Give me the apple
      expect: {proposes: apple}

- name: no-with-nothing-pending
  scene: [apple, banana, cup, book]
  turns:
    - user: no
      expect: {action: nothing_pending}

- name: yes-after-hand-over
  scene: [apple, banana, cup, book]
  turns:
    - user: I want the cup
      expect: {hands_over: cup}
    - user: yes
      expect: {action: nothing_pending}

- name: negation-not-the-fork
  scene: [fork, spoon, bowl, cup]
  turns:
    - user: Not the fork, I need the spoon
      expect: {proposes: spoon}
    - user: yes
      expect: {hands_over: spoon}

- name: negation-rules-out-item
  choice_gap: 0.0     # pinned: this dialogue tests negation, not when to ask (a choice here is the calibrated policy's)
  scene: [fork, spoon, bowl, cup]
  turns:
    - user: Something to eat with, but not the fork
      expect: {proposes: spoon}
    - user: yes
      expect: {hands_over: spoon}

- name: negation-in-feedback
  choice_gap: 0.0     # pinned: this dialogue tests negation, not when to ask (a choice here is the calibrated policy's)
  scene: [fork, spoon, bowl, cup, book]
  turns:
    - user: Hand me some cutlery please
      expect: {proposes: [fork, spoon]}
    - user: no, not that, the other piece of cutlery
      expect: {proposes: [fork, spoon]}

- name: negation-dont-want-x-want-y
  scene: [apple, cake, bottle, book]
  turns:
    - user: I don't want the cake, I want the apple
      expect: {hands_over: apple}

- name: command-between-requests
  scene: [apple, cup, book]
  turns:
    - user: go back to your home position
      expect: {action: arm, says: "home position"}
    - user: give me the cup
      expect: {hands_over: cup}

- name: mid-dialogue-never-mind-after-no
  scene: [cup, bottle, wine glass, book]
  turns:
    - user: I need a drink
      expect: {action: propose}
    - user: no
      expect: {to: host}     # the next offer: a proposal or a choice question
    - user: oh never mind
      expect: {action: cancel}
