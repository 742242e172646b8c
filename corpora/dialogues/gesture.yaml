# Pointing with language (Matuszek et al.; Kulecki et al.): the speaker points while speaking.
# `point_at: ITEM` aims at the item's centre, `point_to: [x, y]` at a spot on the table (metres,
# robot base frame); `noise_deg` adds seeded angular error. The layout is the seeded one the
# simulator builds (seed 0); for this scene: apple (0.52, 0.34), banana (0.50, 0.22),
# cup (0.32, 0.25), bottle (0.45, -0.06), book (0.50, -0.22), orange (0.40, -0.45).
# Seen from host's side, apple and banana, and bottle and book, are nearly in line: pointing
# leaves them close, and the calibrated policy may ask "Which one?". Dialogues about the
# proposal flow set choice_gap: 0.0 (never ask) to test the gesture, not the policy; one
# dialogue sets 1.0 to show the question.
- name: give-me-this
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: give me this
      point_at: cup
      expect: {proposes: cup, to: host}
    - user: yes
      expect: {hands_over: cup, to: host}

- name: this-one-with-noise
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: this one
      point_at: book
      noise_deg: 3
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book}

- name: fruit-over-there-between-two-fruits
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: the fruit over there
      point_to: [0.51, 0.28]
      expect: {proposes: [apple, banana]}
    - user: no, the other one
      expect: {proposes: [apple, banana]}
    - user: yes
      expect: {action: hand_over}

- name: pointing-then-the-other-one
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: give me that one
      point_to: [0.51, 0.28]
      expect: {proposes: [apple, banana]}
    - user: no, the other one
      expect: {proposes: [apple, banana]}

- name: fruit-then-no-that-one
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: I want to eat fruit
      expect: {proposes: [apple, banana, orange]}
    - user: no, that one
      point_at: orange
      expect: {proposes: orange}
    - user: yes
      expect: {hands_over: orange}

- name: choice-answered-by-pointing
  choice_gap: 1.0
  scene: [apple, banana, book, cup]
  turns:
    - user: Can I have some fruit?
      expect: {asks: true, offers: [apple, banana]}
    - user: this one
      point_at: banana
      expect: {hands_over: banana}

- name: yes-this-one-at-the-offer
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: give me that
      point_at: bottle
      expect: {proposes: bottle}
    - user: yes, this one
      point_at: bottle
      expect: {hands_over: bottle}

- name: pointing-for-someone-else
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: can Furong have this one?
      point_at: apple
      expect: {proposes: apple, to: Furong}

- name: the-other-speaker-points-from-her-side
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  speaker: Furong
  turns:
    - user: can I have that one?
      point_at: orange
      expect: {proposes: orange, to: Furong}

- name: pointing-at-a-spot-next-to-an-object
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: I'd like this
      point_to: [0.33, 0.26]
      expect: {proposes: cup}

- name: category-words-with-pointing
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: that drink over there
      point_at: bottle
      noise_deg: 5
      expect: {proposes: bottle}

- name: language-alone-still-works
  choice_gap: 0.0
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: I am thirsty
      expect: {proposes: [bottle, cup]}

- name: pointing-between-two-fruits-asks-which
  # the pointed pair leads the third fruit by about 1.0: a gap of 1.0 sat on that edge
  choice_gap: 0.5
  scene: [apple, banana, orange, cup, bottle, book]
  turns:
    - user: the fruit over there
      point_to: [0.51, 0.28]
      expect: {asks: true, offers: [apple, banana]}
    - user: this one
      point_at: banana
      expect: {hands_over: banana}
