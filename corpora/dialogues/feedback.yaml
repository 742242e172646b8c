# Feedback (Li et al. 2021, section 2.4): positive, plain negative (next candidate),
# negative with new information (re-rank with every description so far), "the other one",
# and giving up once six offers have been turned down.
- name: paper-fruit-then-sour
  scene: [apple, orange, banana, bottle, book]
  users: [host, Furong]
  speaker: host
  turns:
    - user: I fancy some fruit
      expect: {to: host}        # a proposal, or "apple or banana?" (they are close)
    - user: No, something tart and sour
      expect: {proposes: orange, to: host}
    - user: yes
      expect: {hands_over: orange, to: host}

- name: plain-no-moves-to-another-drink
  scene: [cup, bottle, wine glass, fork, spoon, bowl]
  turns:
    - user: I'm dying of thirst
      expect: {proposes: [bottle, cup, wine glass]}
    - user: no
      expect: {proposes: [bottle, cup, wine glass]}
    - user: no
      expect: {proposes: [bottle, cup, wine glass]}
    - user: yes
      expect: {action: hand_over}

- name: plain-no-never-repeats
  scene: [apple, banana, orange]
  turns:
    - user: Pass me a piece of fruit
      expect: {to: host}
    - user: nope
      expect: {to: host}        # another fruit, or "orange or banana?"
    - user: the banana
      expect: {says: banana}

- name: no-then-hot-drink
  choice_gap: 0.0     # pinned: this dialogue tests feedback after a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [bottle, cup, wine glass, spoon, bowl, remote]
  turns:
    - user: Something to drink, please
      expect: {asks: false}
    - user: no, I want something hot like tea
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup}

- name: no-with-info-sweet
  choice_gap: 0.0     # pinned: this dialogue tests feedback after a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [broccoli, carrot, donut, sandwich, fork, book]
  turns:
    - user: I could eat something
      expect: {action: propose}
    - user: no, something sugary
      expect: {proposes: donut}
    - user: yes
      expect: {hands_over: donut}

- name: no-with-info-yellow
  scene: [apple, banana, orange, bowl, cup]
  turns:
    - user: Can I have some fruit?
      expect: {to: host}
    - user: no, the long yellow one
      expect: {says: banana}    # "Do you mean the banana?" or handing it over: both right

- name: no-with-info-pet-that-sings
  choice_gap: 0.0     # pinned: this dialogue tests feedback after a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [bird, cat, dog, book, cup]
  turns:
    - user: I'd like to play with a pet
      expect: {to: host}
    - user: no, I mean the one that sings
      expect: {proposes: bird}
    - user: yes
      expect: {hands_over: bird}

- name: no-with-info-name-the-item
  choice_gap: 0.0     # pinned: this dialogue tests feedback after a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [fork, spoon, bowl, cup, book]
  turns:
    - user: I need something to eat my cereal with
      expect: {asks: false}
    - user: no, a spoon please
      expect: {proposes: spoon}
    - user: yes
      expect: {hands_over: spoon}

- name: other-one-after-proposal
  scene: [apple, banana, book]
  turns:
    - user: I want the banana
      expect: {proposes: banana}
    - user: the other one
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}

- name: other-one-is-not-the-first
  scene: [bottle, cup, book, sports ball]
  turns:
    - user: Grab me a cold drink of water
      expect: {proposes: bottle}
    - user: nah, the other one please
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup}

- name: give-up-after-six-rejections
  choice_gap: 0.0     # pinned: this dialogue tests feedback after a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [apple, banana, orange, sandwich, pizza, donut, cake, carrot]
  turns:
    - user: I'm so hungry
      expect: {to: host}        # a proposal or a choice question: both count as offers
    - user: no
      expect: {to: host}
    - user: no
      expect: {to: host}
    - user: no
      expect: {to: host}
    - user: no
      expect: {to: host}
    - user: no
      expect: {to: host}
    - user: no
      expect: {action: give_up, says: run out of ideas}

- name: after-give-up-a-new-request-works
  scene: [bottle, cup, wine glass, book, clock, vase, scissors]
  turns:
    - user: Something to read, please
      expect: {proposes: book}
    - user: no
    - user: no
    - user: no
    - user: no
    - user: no
    - user: no
      expect: {action: give_up}
    - user: Then pass me the scissors
      expect: {hands_over: scissors}

- name: two-rounds-of-information
  choice_gap: 0.0     # pinned: this dialogue tests feedback after a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [cup, bottle, wine glass, bowl, spoon]
  turns:
    - user: I'd like a hot drink
      expect: {proposes: cup}
    - user: no, something with alcohol
      expect: {proposes: wine glass}
    - user: no, plain cold water
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}

- name: confirm-with-sure
  scene: [laptop, mouse, keyboard, book]
  turns:
    - user: Could I have the mouse for my computer?
      expect: {proposes: mouse}
    - user: sure
      expect: {hands_over: mouse}

- name: confirm-with-exactly
  scene: [vase, clock, book, scissors]
  turns:
    - user: I want to put these flowers in water
      expect: {proposes: vase}
    - user: exactly
      expect: {hands_over: vase}

- name: no-that-names-the-offer
  # the correction names the object just offered, but it is a "no": that object is turned down
  scene: [sports ball, baseball glove, kite, book]
  turns:
    - user: Can I have the ball?
      expect: {hands_over: sports ball}
    - user: no, something to catch the ball with
      expect: {proposes: baseball glove}
    - user: yes
      expect: {hands_over: baseball glove}
