# Second untuned set for issue 14 ("a real conversation"), written on 2026-12-19 BEFORE the code
# that handles it (point 6, the spelling and plural fixes, the report section) and never tuned on:
# no sentence, threshold or word list is changed to make a dialogue here pass. Its pass rate per
# point is reported as it comes out. (corpora/held_out/conversation.yaml, the first set, was looked
# at while building and counts as seen.)
# Names start with the issue's point: p1 dialogue acts, p2 the world the agent keeps, p3 a new
# request while a question is open, p4 several requests at once (a plan confirmed once), p5 objects
# not on the table and misspelt or plural object words, p6 people (who a pronoun means, someone not
# at the table, lost or missing objects), p7 a clear confident request handed over without asking.
# Written as different people talk: casual, clipped, polite, rambling, with and without punctuation.

# -- p1: dialogue acts ----------------------------------------------------------------------------
- name: p1-evening-then-typing
  scene: [laptop, apple, vase]
  turns:
    - user: evening! how's it going?
      expect: {act: greeting}
    - user: I have to type up a report for work
      expect: {proposes: laptop}

- name: p1-hiya
  scene: [cup, book, clock]
  turns:
    - user: hiya, nice to meet you
      expect: {act: greeting}

- name: p1-brushing-then-thanks
  scene: [toothbrush, cup, book]
  turns:
    - user: I still need to brush my teeth before bed
      expect: {proposes: toothbrush}
    - user: sure
      expect: {hands_over: toothbrush}
    - user: brilliant, much appreciated
      expect: {act: thanks}

- name: p1-off-to-bed
  scene: [cup, book, clock]
  turns:
    - user: alright, I'm off to bed now. night night
      expect: {act: goodbye}

- name: p1-what-help
  scene: [laptop, mouse, remote]
  turns:
    - user: what kind of help can I get from you?
      expect: {act: capabilities}

- name: p1-what-are-you-for
  scene: [laptop, mouse, remote]
  turns:
    - user: so what exactly are you for
      expect: {act: capabilities}

- name: p1-in-front-of-you
  scene: [vase, clock, kite]
  turns:
    - user: tell me what's in front of you
      expect: {act: ask_table, says: kite}

- name: p1-where-would-i-find
  scene: [toothbrush, cup, bowl, book]
  turns:
    - user: where would I find the bowl?
      expect: {act: ask_where, says: bowl}

- name: p1-who-am-i-with
  scene: [bottle, cup]
  users: [host, Furong]
  turns:
    - user: who am I sitting with today?
      expect: {act: ask_people, says: Furong}

- name: p1-remind-me
  scene: [carrot, book, remote]
  turns:
    - user: I need some veg for the soup
      expect: {proposes: carrot}
    - user: yep
      expect: {hands_over: carrot}
    - user: remind me, what did I get from you?
      expect: {act: ask_history, says: carrot}

- name: p1-laundry
  scene: [cup, banana, book]
  turns:
    - user: please do the laundry for me while I'm at work
      expect: {act: out_of_scope}

- name: p1-repaint
  scene: [scissors, vase, clock]
  turns:
    - user: could you repaint the kitchen walls this weekend?
      expect: {act: out_of_scope}

- name: p1-nah-never-mind
  scene: [donut, cake, bottle]
  turns:
    - user: I fancy something to nibble on
      expect: {action: propose}
    - user: nah, I'm fine actually, never mind
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p1-wrong-one-back
  scene: [remote, book, cup]
  turns:
    - user: I want to change the channel
      expect: {proposes: remote}
    - user: yes please
      expect: {hands_over: remote}
    - user: oh no, wrong idea, return it to the table
      expect: {act: undo}
    - user: and what's lying on the table at the moment?
      expect: {act: ask_table, says: remote}

# -- p2: the world the agent keeps ----------------------------------------------------------------
- name: p2-no-more-fruit
  scene: [banana, cup, book]
  turns:
    - user: some fruit please
      expect: {proposes: banana}
    - user: ok
      expect: {hands_over: banana}
    - user: I'd like another piece of fruit
      expect: {action: nothing_fits}

- name: p2-whats-still-there
  scene: [cup, book, clock]
  turns:
    - user: I'm dying for a cup of tea
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup}
    - user: what's still sitting there?
      expect: {act: ask_table, says: clock}

- name: p2-scissors-to-furong
  scene: [scissors, vase, book]
  users: [host, Furong]
  turns:
    - user: I need to cut some paper
      expect: {proposes: scissors}
    - user: yes
      expect: {hands_over: scissors, to: host}
    - user: could you give those to Furong instead?
      expect: {hands_over: scissors, to: Furong}

- name: p2-my-turn-with-the-book
  scene: [book, apple, cup]
  users: [host, Furong]
  turns:
    - user: Furong wants something to read
      expect: {proposes: book, to: Furong}
    - user: yes
      expect: {hands_over: book, to: Furong}
    - user: Furong has finished with the book, can I have it now?
      expect: {hands_over: book, to: host}

- name: p2-undo-then-thirsty
  scene: [bottle, apple, clock]
  turns:
    - user: I'd like something to drink
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}
    - user: actually undo that
      expect: {act: undo}
    - user: hmm no, I'm thirsty after all
      expect: {proposes: bottle}

- name: p2-laptop-already-gone
  scene: [laptop, banana, vase]
  users: [host, Furong]
  turns:
    - user: I have to answer some emails
      expect: {proposes: laptop}
    - user: go ahead
      expect: {hands_over: laptop}
    - user: Furong wants to get some work done on a computer too
      expect: {action: nothing_fits}

- name: p2-sim-pass-on
  scene: [cup, book, apple]
  users: [host, Furong]
  sim: true
  turns:
    - user: I could murder a coffee
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup, to: host}
    - user: actually Furong should have that one
      expect: {hands_over: cup, to: Furong}

# -- p3: a new request while a question is open ---------------------------------------------------
- name: p3-stomach-rumbling
  scene: [book, pizza, umbrella, clock]
  turns:
    - user: I'm bored out of my mind
      expect: {action: propose}
    - user: hang on, my stomach is rumbling, I need food
      expect: {proposes: pizza}

- name: p3-play-outside-then-email
  scene: [frisbee, kite, sports ball, cup, laptop]
  choice_gap: 10
  turns:
    - user: I want something to play with outside
      expect: {action: ask_choice}
    - user: oh actually I need to send an email first
      expect: {proposes: laptop}

- name: p3-sweet-then-teeth
  scene: [cake, donut, toothbrush, book]
  choice_gap: 10
  turns:
    - user: I want something sweet
      expect: {action: ask_choice}
    - user: no wait, forget the sweets, I have to brush my teeth
      expect: {proposes: toothbrush}

- name: p3-drink-then-remote
  scene: [bottle, book, remote, apple]
  turns:
    - user: I could use a drink
      expect: {action: propose}
    - user: give me the remote instead
      expect: {says: remote}

- name: p3-furong-hungry-first
  scene: [book, cup, umbrella, apple]
  users: [host, Furong]
  turns:
    - user: something to read would be nice
      expect: {proposes: book}
    - user: wait, first Furong wants a bite to eat
      expect: {proposes: apple, to: Furong}

# -- p4: several requests in one utterance --------------------------------------------------------
- name: p4-scissors-and-vase
  scene: [scissors, vase, book, cup]
  turns:
    - user: could you pass me the scissors and the vase
      expect: {action: propose_plan, says: scissors}
    - user: sure, go on
      expect: {action: hand_over, says: vase}

- name: p4-three-things
  scene: [apple, cup, book, clock]
  turns:
    - user: the apple, the cup and the book for me please
      expect: {action: propose_plan, says: book}
    - user: yes
      expect: {action: hand_over}
    - user: what's left on the table?
      expect: {act: ask_table, says: clock}

- name: p4-needs-for-both
  scene: [bottle, book, laptop, vase]
  users: [host, Furong]
  turns:
    - user: I'm thirsty and Furong wants something to read
      expect: {action: propose_plan, says: Furong}
    - user: yes
      expect: {action: hand_over}

- name: p4-swap-my-part
  scene: [cup, banana, orange, book]
  users: [host, Furong]
  turns:
    - user: the cup for Furong and the banana for me
      expect: {action: propose_plan, says: banana}
    - user: no, the orange for me
      expect: {action: propose_plan, says: orange}

- name: p4-not-now
  scene: [clock, kite, cup, book]
  turns:
    - user: I'd like the clock and the kite
      expect: {action: propose_plan}
    - user: no
      expect: {action: cancel}

# -- p5: objects not on the table, misspelt and plural object words -------------------------------
- name: p5-no-hammer
  scene: [scissors, book, cup]
  turns:
    - user: pass me the hammer please
      expect: {says: hammer}

- name: p5-no-pillow
  scene: [fork, spoon, bowl]
  turns:
    - user: can I have a pillow?
      expect: {says: "no pillow"}

- name: p5-no-pen-then-book
  scene: [book, cup, apple]
  turns:
    - user: I need a pen
      expect: {says: "no pen"}
    - user: ok then something to read
      expect: {proposes: book}

- name: p5-misspelt-toothbrush
  scene: [toothbrush, cup, bowl]
  turns:
    - user: hand me the toothbruhs
      expect: {proposes: toothbrush}

- name: p5-misspelt-broccoli
  scene: [broccoli, carrot, apple]
  turns:
    - user: I'd like the brocoli please
      expect: {proposes: broccoli}

- name: p5-misspelt-laptop
  scene: [laptop, book, mouse]
  turns:
    - user: could you get me the labtop
      expect: {proposes: laptop}

- name: p5-misspelt-teddy
  scene: [teddy bear, kite, cup]
  turns:
    - user: can I have the tedy bear
      expect: {proposes: teddy bear}

- name: p5-plural-apples
  scene: [apple, book, cup]
  turns:
    - user: are there any apples for me?
      expect: {proposes: apple}

- name: p5-plural-forks
  scene: [fork, book, vase]
  turns:
    - user: I need one of the forks
      expect: {proposes: fork}

- name: p5-misspelt-not-here
  scene: [apple, cup, book]
  turns:
    - user: pass me the umberella
      expect: {says: "no umbrella"}

# -- p6: people -------------------------------------------------------------------------------------
- name: p6-son-wants-to-play
  scene: [kite, book, cup]
  users: [host, Furong]
  turns:
    - user: my son wants something to play with
      expect: {proposes: kite, to: host}

- name: p6-friend-of-mine-thirsty
  scene: [bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: a friend of mine is coming over and she'll be thirsty
      expect: {proposes: bottle, to: host}

- name: p6-her-sweet-tooth
  scene: [cake, book, scissors]
  users: [host, Furong]
  turns:
    - user: Furong has a sweet tooth, get her something nice
      expect: {proposes: cake, to: Furong}

- name: p6-she-at-the-table
  scene: [book, cup, apple]
  users: [host, Furong]
  turns:
    - user: she wants something to read
      expect: {proposes: book, to: Furong}

- name: p6-he-is-tom
  scene: [scissors, book, cup]
  users: [Mia, Tom]
  turns:
    - user: he needs to cut a piece of string
      expect: {proposes: scissors, to: Tom}

- name: p6-mum-loves-flowers
  scene: [vase, book, cup]
  users: [host, Furong]
  turns:
    - user: my mum is visiting later and she loves flowers
      expect: {proposes: vase, to: host}

- name: p6-little-girl-snack
  scene: [banana, book, clock]
  users: [host, Furong]
  turns:
    - user: my little girl is hungry, she needs a snack
      expect: {proposes: banana, to: host}

- name: p6-lost-the-remote
  scene: [remote, cup, book]
  turns:
    - user: I've lost the remote again
      expect: {proposes: remote}

- name: p6-cannot-find-toothbrush
  scene: [toothbrush, cup, bowl]
  turns:
    - user: ugh, I cannot find my toothbrush
      expect: {proposes: toothbrush}

- name: p6-furong-lost-umbrella
  scene: [umbrella, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong lost her umbrella
      expect: {proposes: umbrella, to: Furong}

- name: p6-neighbours-kid-ball
  scene: [sports ball, book, cup]
  users: [host, Furong]
  turns:
    - user: my neighbour's kid can't find his ball
      expect: {proposes: sports ball, to: host}

- name: p6-missing-phone-then-thanks
  scene: [cell phone, laptop, cup]
  turns:
    - user: my phone has gone missing, where on earth is it
      expect: {says: phone}
    - user: thank you so much
      expect: {act: thanks}

- name: p6-sim-daughter-bored
  scene: [teddy bear, cup, book]
  users: [host, Furong]
  sim: true
  turns:
    - user: my daughter is bored, could you find her something to cuddle
      expect: {proposes: teddy bear, to: host}
    - user: yes
      expect: {hands_over: teddy bear, to: host}

# -- p7: clear confident requests -----------------------------------------------------------------
- name: p7-hand-me-the-cup
  scene: [cup, book, apple]
  turns:
    - user: Hand me the cup, please.
      expect: {hands_over: cup}

- name: p7-give-furong-the-laptop
  scene: [laptop, book, mouse]
  users: [host, Furong]
  turns:
    - user: can you give Furong the laptop
      expect: {hands_over: laptop, to: Furong}

- name: p7-pass-the-fork
  scene: [fork, bowl, vase]
  turns:
    - user: pass me the fork
      expect: {hands_over: fork}

- name: p7-vague-proposes
  scene: [apple, orange, pizza, cup]
  turns:
    - user: something to eat, please
      expect: {action: propose}
