# Who the object is for: the speaker, another person named in the request, a pronoun,
# and changing only the person ("not for me, for Furong") while keeping the object.
- name: give-furong-the-apple
  scene: [apple, banana, cup, book]
  users: [host, Furong]
  turns:
    - user: Please give Furong the apple
      expect: {proposes: apple, to: Furong, says: for Furong}
    - user: yes
      expect: {hands_over: apple, to: Furong}

- name: furong-wants-banana-her
  scene: [apple, banana, cup, book]
  users: [host, Furong]
  turns:
    - user: Furong would like a banana, hand it to her
      expect: {proposes: banana, to: Furong}
    - user: yes
      expect: {hands_over: banana, to: Furong}

- name: pronoun-him
  scene: [tie, umbrella, handbag, book]
  users: [host, Ana]
  speaker: Ana
  turns:
    - user: He has a job interview, bring him the tie
      expect: {hands_over: tie, to: host}

- name: target-change-only
  scene: [apple, banana, cup, book]
  users: [host, Furong]
  turns:
    - user: Can I get the apple
      expect: {proposes: apple, to: host}
    - user: not for me, it's for Furong
      expect: {proposes: apple, to: Furong}
    - user: yes
      expect: {hands_over: apple, to: Furong}

- name: target-change-its-for-her
  scene: [cup, bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: Could I have the book?
      expect: {hands_over: book, to: host}
    - user: no, that one goes to Furong
      expect: {hands_over: book, to: Furong}

- name: target-back-to-me
  scene: [cup, bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: Bring Furong the bottle
      expect: {hands_over: bottle, to: Furong}
    - user: no, that's for me
      expect: {hands_over: bottle, to: host}

- name: furong-feels-cold-rain
  scene: [umbrella, backpack, tie, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong is going out and it's raining hard
      expect: {proposes: umbrella, to: Furong}
    - user: yes
      expect: {hands_over: umbrella, to: Furong}

- name: furong-is-hungry
  choice_gap: 0.0     # pinned: this dialogue tests the person it is for, not when to ask (a choice here is the calibrated policy's)
  scene: [sandwich, pizza, laptop, book, umbrella]
  users: [host, Furong]
  turns:
    - user: Furong hasn't eaten all day
      expect: {proposes: [sandwich, pizza], to: Furong}
    - user: yes
      expect: {to: Furong, action: hand_over}

- name: speaker-is-furong
  scene: [cup, bottle, book, remote]
  users: [host, Furong]
  speaker: Furong
  turns:
    - user: I want to watch a different show
      expect: {proposes: remote, to: Furong}
    - user: yes
      expect: {hands_over: remote, to: Furong}

- name: speaker-furong-gives-host
  scene: [cup, bottle, book, remote]
  users: [host, Furong]
  speaker: Furong
  turns:
    - user: Give the host a book to read
      expect: {hands_over: book, to: host}

- name: item-and-person-change-together
  scene: [apple, orange, banana, book]
  users: [host, Furong]
  turns:
    - user: I'd like the apple
      expect: {proposes: apple, to: host}
    - user: no, the orange for Furong
      expect: {proposes: orange, to: Furong}
    - user: yes
      expect: {hands_over: orange, to: Furong}

- name: three-people-by-name
  scene: [cup, book, teddy bear, clock]
  users: [host, Furong, Ana]
  turns:
    - user: Ana wants the teddy bear
      expect: {hands_over: teddy bear, to: Ana}
