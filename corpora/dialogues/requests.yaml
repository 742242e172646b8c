# Opening requests of the three kinds in Li et al. (2021) Table 2 — clear, vague, feeling —
# each confirmed with "yes". Expectations are what a reasonable person would accept.
- name: clear-mug-of-coffee
  scene: [cup, bottle, wine glass, fork, spoon, book]
  turns:
    - user: Could you pass me a mug for my coffee?
      expect: {hands_over: cup, to: host}

- name: clear-red-wine
  scene: [cup, bottle, wine glass, fork, spoon, bowl, book, clock]
  turns:
    - user: I'd love a glass of red tonight
      expect: {hands_over: wine glass, to: host, says: wine glass}

- name: clear-teddy
  scene: [book, clock, vase, scissors, teddy bear, toothbrush]
  turns:
    - user: Pass the teddy bear over here
      expect: {hands_over: teddy bear}

- name: clear-racket
  scene: [frisbee, sports ball, kite, baseball bat, baseball glove, skateboard, tennis racket]
  turns:
    - user: I'd like the tennis racket for my match
      expect: {hands_over: tennis racket}

- name: clear-phone
  scene: [laptop, mouse, remote, keyboard, cell phone, book]
  turns:
    - user: Where's my phone? Bring it over please
      expect: {hands_over: cell phone}

- name: vague-channels
  scene: [laptop, mouse, remote, keyboard, cell phone, book]
  turns:
    - user: I'd like to switch channels on the TV
      expect: {proposes: remote, asks: false}
    - user: yes
      expect: {hands_over: remote}

- name: vague-rain-coming
  scene: [umbrella, backpack, handbag, tie, book]
  turns:
    - user: Looks like it's going to pour outside
      expect: {proposes: umbrella}
    - user: yes
      expect: {hands_over: umbrella, to: host}

- name: vague-cut-ribbon
  scene: [scissors, book, vase, clock, fork, spoon]
  turns:
    - user: I have to cut this ribbon in two
      expect: {proposes: scissors}
    - user: yes
      expect: {hands_over: scissors}

- name: vague-brush-teeth
  scene: [toothbrush, cup, bowl, book, teddy bear, vase]
  turns:
    - user: Time to brush before bed
      expect: {proposes: toothbrush}
    - user: yes
      expect: {hands_over: toothbrush}

- name: vague-fly-on-the-beach
  scene: [kite, frisbee, skateboard, book, bottle]
  turns:
    - user: It's windy at the beach, I want something that flies on a string
      expect: {proposes: kite}
    - user: yes
      expect: {hands_over: kite}

- name: vague-type-an-essay
  scene: [keyboard, remote, clock, book, sports ball]
  turns:
    - user: I need to type up my essay
      expect: {proposes: [keyboard]}
    - user: yes
      expect: {hands_over: keyboard}

- name: feeling-parched
  choice_gap: 0.0     # pinned: this dialogue tests the first proposal's ranking, not when to ask (a choice here is the calibrated policy's)
  scene: [cup, bottle, wine glass, book, sports ball, laptop]
  turns:
    - user: I'm parched after jogging
      expect: {proposes: [bottle, cup, wine glass]}
    - user: yes
      expect: {to: host}

- name: feeling-starving
  choice_gap: 0.0     # pinned: this dialogue tests the first proposal's ranking, not when to ask (a choice here is the calibrated policy's)
  scene: [sandwich, pizza, laptop, book, umbrella, tie]
  turns:
    - user: I'm absolutely starving
      expect: {proposes: [sandwich, pizza]}
    - user: yes
      expect: {action: hand_over}

- name: feeling-sweet-tooth
  choice_gap: 0.0     # pinned: this dialogue tests the first proposal's ranking, not when to ask (a choice here is the calibrated policy's)
  scene: [donut, cake, broccoli, carrot, fork, book]
  turns:
    - user: I'm craving something sweet
      expect: {proposes: [donut, cake]}
    - user: yes
      expect: {action: hand_over}

- name: feeling-read-on-the-train
  # "bored" fits the book and the frisbee alike; the journey tips it to the book only a little,
  # so the book is offered (alone, or in a choice with the frisbee)
  scene: [book, frisbee, bottle, fork, tie]
  turns:
    - user: The train ride is long and I'll be bored
      expect: {says: book}
    - user: the book
      expect: {hands_over: book}

- name: feeling-lonely-pet
  scene: [cat, laptop, fork, umbrella, bottle]
  turns:
    - user: I feel a bit lonely this evening
      expect: {proposes: [cat]}
    - user: yes
      expect: {hands_over: cat}

- name: clear-polite-long-lead-in
  scene: [apple, banana, orange, sandwich, book, cup]
  turns:
    - user: After all that gardening I think I deserve an orange
      expect: {proposes: orange}
    - user: yes
      expect: {hands_over: orange}
