# References by colour, size, shape, place and relation (grounding/attributes.py), on the seeded
# layout the text-only chat sees (agent.dialogue.world_view.layout_view, seed 0). Left and right are the
# robot's. Layouts used below:
#   fruit table   apple (left, red), frisbee, banana (yellow), cup, book (blue), orange (right)
#   desk          mouse (nearest host), laptop, cup, bowl, book, scissors (nearest Furong)
#   party         cake (pink), sports ball, kite, bottle (tall), handbag (big), apple

- name: yellow-fruit-is-not-the-frisbee
  scene: [apple, banana, orange, frisbee, book, cup]
  turns:
    - user: Give me the yellow fruit
      expect: {hands_over: banana, to: host}

- name: colour-alone
  scene: [apple, banana, orange, frisbee, book, cup]
  turns:
    - user: Can I have the blue one?
      expect: {hands_over: book}

- name: colour-correction
  scene: [apple, banana, orange, frisbee, book, cup]
  turns:
    - user: Pass me the red one
      expect: {hands_over: apple}
    - user: No, the blue one
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book}

- name: left-and-right-are-the-robots
  scene: [apple, banana, orange, frisbee, book, cup]
  turns:
    - user: I want the one on the left
      expect: {proposes: apple}
    - user: no, the one on the right
      expect: {proposes: orange}

- name: a-learned-shape-word
  scene: [apple, banana, orange, frisbee, book, cup]
  turns:
    - user: Hand me the parcel
      expect: {proposes: book}

- name: nearest-the-speaker
  scene: [cup, laptop, bowl, mouse, book, scissors]
  turns:
    - user: Give me the thing nearest to me
      expect: {proposes: mouse, to: host}

- name: a-landmark-person-is-not-the-recipient
  scene: [cup, laptop, bowl, mouse, book, scissors]
  turns:
    - user: I'd like the one closest to Furong
      expect: {proposes: scissors, to: host}
    - user: yes
      expect: {hands_over: scissors, to: host}

- name: colour-and-relation
  scene: [cup, laptop, bowl, mouse, book, scissors]
  turns:
    - user: Can I have the white thing next to the laptop?
      expect: {proposes: cup}

- name: relation-for-someone-else
  scene: [cup, laptop, bowl, mouse, book, scissors]
  turns:
    - user: Bring Furong the one nearest to me
      expect: {proposes: mouse, to: Furong}

- name: biggest
  scene: [apple, handbag, kite, bottle, sports ball, cake]
  turns:
    - user: Give me the big one
      expect: {hands_over: handbag}

- name: tallest
  scene: [apple, handbag, kite, bottle, sports ball, cake]
  turns:
    - user: I want the tall thing
      expect: {hands_over: bottle}

- name: a-synonym-learned-from-the-corpus
  scene: [apple, handbag, kite, bottle, sports ball, cake]
  turns:
    - user: Could you pass me the rosy one
      expect: {proposes: cake}

- name: plain-requests-are-unchanged
  scene: [apple, banana, orange, frisbee, book, cup]
  turns:
    - user: I want something to read
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book}
