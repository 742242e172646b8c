# Held-out conversations for issue 14 ("a real conversation"), written on 2026-12-15 BEFORE any
# of the code that handles them, and never tuned on: the pass rate per point is reported from
# here, while corpora/dialogues/conversation.yaml is the set to develop against.
# Names start with the issue's point: p1 dialogue acts, p2 the world the agent keeps, p3 a new
# request while a question is open, p4 several requests at once, p5 objects not on the table,
# p6 people, p7 confident requests handed over without asking.
# `act` is the dialogue act the agent understood: greeting, thanks, goodbye, capabilities,
# ask_table (what is on it / left), ask_where, ask_people, ask_history, undo, decline,
# out_of_scope (something it cannot do: an honest sentence, never an offer), request.
# Only a clear request may be handed over without a question (p7); the others propose first.

- name: p1-greeting-then-request
  scene: [bottle, apple, book, cup, banana]
  turns:
    - user: Good morning!
      expect: {act: greeting}
    - user: I'd like something to read
      expect: {proposes: book}

- name: p1-hey-there
  scene: [bottle, apple, book]
  turns:
    - user: hey there robot
      expect: {act: greeting}

- name: p1-thanks-after-handover
  scene: [bottle, apple, book]
  turns:
    - user: I'm hungry
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}
    - user: thanks a lot
      expect: {act: thanks}

- name: p1-cheers-mate
  scene: [cup, spoon, bowl]
  turns:
    - user: cheers, that's great
      expect: {act: thanks}

- name: p1-goodbye
  scene: [cup, spoon, bowl]
  turns:
    - user: ok that's all for today, bye
      expect: {act: goodbye}

- name: p1-see-you-later
  scene: [cup, spoon, bowl]
  turns:
    - user: See you later!
      expect: {act: goodbye}

- name: p1-what-can-you-do
  scene: [laptop, mouse, book]
  turns:
    - user: what can you do?
      expect: {act: capabilities}

- name: p1-how-do-i-use-you
  scene: [laptop, mouse, book]
  turns:
    - user: How does this work, what am I supposed to say to you?
      expect: {act: capabilities}

- name: p1-whats-on-the-table
  scene: [scissors, vase, clock]
  turns:
    - user: What is on the table?
      expect: {act: ask_table, says: scissors}

- name: p1-what-do-you-have
  scene: [pizza, donut, cake]
  turns:
    - user: what have you got there
      expect: {act: ask_table, says: donut}

- name: p1-where-is-the-remote
  scene: [remote, laptop, keyboard, book]
  turns:
    - user: where is the remote?
      expect: {act: ask_where, says: remote}

- name: p1-who-is-here
  scene: [bottle, cup]
  users: [host, Furong]
  turns:
    - user: who else is here?
      expect: {act: ask_people, says: Furong}

- name: p1-what-did-i-get
  scene: [bottle, apple, book]
  turns:
    - user: I'm thirsty
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}
    - user: what have I got so far?
      expect: {act: ask_history, says: bottle}

- name: p1-what-did-furong-get
  scene: [bottle, apple, book]
  users: [host, Furong]
  turns:
    - user: Furong wants something to read
      expect: {proposes: book, to: Furong}
    - user: yes
      expect: {hands_over: book, to: Furong}
    - user: what did Furong receive?
      expect: {act: ask_history, says: book}

- name: p1-what-did-you-just-do
  scene: [cup, banana, book]
  turns:
    - user: I'd like some fruit
      expect: {proposes: banana}
    - user: yes
      expect: {hands_over: banana}
    - user: what did you just do?
      expect: {act: ask_history, says: banana}

- name: p1-cannot-fly
  scene: [cup, banana, book]
  turns:
    - user: can you make me a sandwich from scratch and fly to the shop
      expect: {act: out_of_scope}

- name: p1-decline-ends-request
  scene: [bottle, cup, wine glass]
  turns:
    - user: I could drink something
      expect: {action: propose}
    - user: no thanks, I don't want anything after all
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p1-decline-nothing
  scene: [apple, orange, banana]
  turns:
    - user: I'm a bit peckish
      expect: {action: propose}
    - user: no
      expect: {action: propose}
    - user: forget it, nothing for me
      expect: {act: decline}

- name: p2-delivered-leaves-the-table
  scene: [apple, book, cup]
  turns:
    - user: I'm hungry
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}
    - user: what's left on the table?
      expect: {act: ask_table, says: book}
    - user: I'm still hungry
      expect: {action: nothing_fits}

- name: p2-no-second-handover
  scene: [book, laptop, cup]
  turns:
    - user: I want something to read
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book}
    - user: Furong would like something to read too
      expect: {action: nothing_fits}

- name: p2-pass-it-on
  scene: [book, laptop, cup]
  users: [host, Furong]
  turns:
    - user: I'm thirsty
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup, to: host}
    - user: actually, that one is for Furong
      expect: {hands_over: cup, to: Furong}

- name: p2-undo
  scene: [book, laptop, cup]
  turns:
    - user: I need to write an email
      expect: {proposes: laptop}
    - user: yes
      expect: {hands_over: laptop}
    - user: please take it back
      expect: {act: undo}
    - user: what's on the table now?
      expect: {act: ask_table, says: laptop}

- name: p3-new-request-during-choice
  scene: [bird, cat, dog, banana, apple]
  choice_gap: 10
  turns:
    - user: I want a pet to play with
      expect: {action: ask_choice}
    - user: actually I need to feed my monkey
      expect: {proposes: banana}

- name: p3-new-request-during-proposal
  scene: [bottle, book, umbrella, cup]
  turns:
    - user: I'm parched
      expect: {action: propose}
    - user: oh wait, it's starting to rain outside
      expect: {proposes: umbrella}

- name: p4-two-for-me
  scene: [apple, book, cup, bottle]
  turns:
    - user: I'd like the apple and the book
      expect: {says: apple}
    - user: yes
      expect: {says: book}

- name: p4-one-each
  scene: [apple, book, cup, bottle]
  users: [host, Furong]
  turns:
    - user: give me the cup and give Furong the book
      expect: {says: book}
    - user: yes
      expect: {says: Furong}

- name: p4-correct-one-part
  scene: [apple, banana, book, cup]
  users: [host, Furong]
  turns:
    - user: the banana for me and the book for Furong
      expect: {says: banana}
    - user: no, the apple for me
      expect: {says: apple}

- name: p5-knife-not-here
  scene: [scissors, fork, spoon, bowl]
  turns:
    - user: could you hand me a knife
      expect: {says: "no knife"}

- name: p5-glasses-not-here
  scene: [book, laptop, cup]
  turns:
    - user: where are my reading glasses?
      expect: {says: glasses}

- name: p5-misspelt-banana
  scene: [apple, banana, orange]
  turns:
    - user: can I have the bananna
      expect: {says: banana}

- name: p5-misspelt-scissors
  scene: [scissors, book, cup]
  turns:
    - user: I need the sissors
      expect: {says: scissors}

- name: p6-child-is-not-at-the-table
  scene: [teddy bear, book, cup]
  users: [host, Furong]
  turns:
    - user: my daughter wants something to cuddle, she's sad
      expect: {proposes: teddy bear, to: host}

- name: p6-her-is-furong
  scene: [teddy bear, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong looks bored, give her something to read
      expect: {proposes: book, to: Furong}

- name: p6-lost-object-is-asked-for
  scene: [cell phone, book, cup]
  turns:
    - user: I can't find my phone anywhere
      expect: {proposes: cell phone}

- name: p6-friend-lost-keys
  scene: [remote, book, backpack]
  turns:
    - user: my friend lost his backpack
      expect: {proposes: backpack, to: host}

- name: p7-confident-clear-request
  scene: [scissors, apple, book, cup]
  turns:
    - user: Please give me the scissors.
      expect: {hands_over: scissors}

- name: p7-vague-still-asks
  scene: [apple, orange, banana, cup]
  turns:
    - user: I'm hungry
      expect: {action: propose}
