# Fifth untuned set for issue 14 ("a real conversation"), written on 2026-12-20 before the code
# that handles it and never tuned on: no sentence, threshold or word list is changed to make a
# dialogue here pass. It was written from the issue's wording of the desired behaviour, not from how
# the agent behaves, and its pass rate per point is reported as it comes out. (The first four sets,
# conversation.yaml, conversation_b.yaml, conversation_c.yaml and conversation_d.yaml, were looked
# at while building and count as seen.)
# Names start with the issue's point: p1 dialogue acts, p2 the world the agent keeps, p3 a new
# request while a question is open, p4 several requests at once (a plan confirmed once), p5 objects
# not on the table and misspelt object words, p6 people (who a pronoun means, someone not at the
# table, lost or missing objects), p7 a clear confident request handed over without asking.
# Expectations state only what the issue demands: where the agent may either propose or hand over
# a named object, only `says` (the object's name in the reply) is checked, and a following "yes"
# carries no expectation (it confirms a proposal, or finds nothing open after a hand-over at once);
# `says: "?"` means the agent asks (a proposal or a choice question) rather than acting; a turn
# without `expect` is left to the agent.
# Written as different people talk: casual, clipped, polite, rambling, typos, with and without
# punctuation.

# -- p1: dialogue acts ----------------------------------------------------------------------------
- name: p1-yo-morning-tags-then-obliged
  scene: [scissors, cup, remote]
  turns:
    - user: yo robot, top of the morning
      expect: {act: greeting}
    - user: gotta snip the tags off my new jumper
      expect: {proposes: scissors}
    - user: yes
      expect: {hands_over: scissors}
    - user: brilliant, much obliged
      expect: {act: thanks}

- name: p1-hello-what-are-you-for-who-else
  scene: [book, bowl, clock]
  users: [Priya, Ben]
  turns:
    - user: oh hi, didn't see you there
      expect: {act: greeting}
    - user: And what's your role here, robot?
      expect: {act: capabilities}
    - user: and who am I sharing the table with
      expect: {act: ask_people, says: Ben}

- name: p1-make-yourself-useful
  scene: [laptop, apple, vase]
  turns:
    - user: before I start, how can you make yourself useful round here?
      expect: {act: capabilities}

- name: p1-paperback-cheers-bye
  scene: [book, cup, bowl]
  turns:
    - user: I'm after something to read on the bus home
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book}
    - user: nice one, appreciate it
      expect: {act: thanks}
    - user: that's me done for today, bye for now
      expect: {act: goodbye}

- name: p1-quick-q-table-and-remote
  scene: [remote, book, cup, clock]
  turns:
    - user: quick q, what's actually sitting on the table right now
      expect: {act: ask_table, says: clock}
    - user: which end of the table is the remote at?
      expect: {act: ask_where, says: remote}

- name: p1-workout-slice-whats-left
  scene: [cake, fork, cup]
  turns:
    - user: I've earned a slice of something sweet after that workout
      expect: {proposes: cake}
    - user: yep
      expect: {hands_over: cake}
    - user: which bits are still sitting there
      expect: {act: ask_table, says: fork}

- name: p1-wine-glass-whereabouts
  scene: [wine glass, bottle, vase]
  turns:
    - user: Could you tell me where the wine glass is, please?
      expect: {act: ask_where, says: glass}

- name: p1-names-of-everyone
  scene: [cup, apple, book]
  users: [host, Furong]
  turns:
    - user: tell me the names of everyone here
      expect: {act: ask_people, says: Furong}

- name: p1-munch-remind-me
  scene: [banana, book, cup]
  turns:
    - user: peckish, want something quick to munch
      expect: {proposes: banana}
    - user: yes
      expect: {hands_over: banana}
    - user: remind me what you've given me
      expect: {act: ask_history, says: banana}

- name: p1-furong-misses-her-cat
  scene: [teddy bear, clock, bottle]
  users: [host, Furong]
  turns:
    - user: Furong misses her cat, she could use something to hug
      expect: {proposes: teddy bear, to: Furong}
    - user: yes
      expect: {hands_over: teddy bear, to: Furong}
    - user: has Furong had anything off you yet
      expect: {act: ask_history, says: teddy}
    - user: aw that's sweet of you, thank you
      expect: {act: thanks}

- name: p1-what-time-is-it-what-did-you-do
  scene: [clock, book, cup]
  turns:
    - user: I have to know what time it is
      expect: {proposes: clock}
    - user: ok
      expect: {hands_over: clock}
    - user: hang on, I blinked - what did you pass me?
      expect: {act: ask_history, says: clock}

- name: p1-dentist-put-back
  scene: [toothbrush, cup, book]
  turns:
    - user: need to brush before my dentist appointment
      expect: {proposes: toothbrush}
    - user: yes
      expect: {hands_over: toothbrush}
    - user: changed my mind, put that back would you
      expect: {act: undo}
    - user: whats on the table now
      expect: {act: ask_table, says: toothbrush}

- name: p1-porridge-take-it-back
  scene: [bowl, spoon, clock]
  turns:
    - user: making porridge, need something to pour it into
      expect: {proposes: bowl}
    - user: yep
      expect: {hands_over: bowl}
    - user: oops, didn't mean that, have it back
      expect: {act: undo}

- name: p1-vitamin-c-no-thanks
  scene: [orange, book, clock]
  turns:
    - user: I could do with some vitamin c
      expect: {proposes: orange}
    - user: nah, not in the mood for that now
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p1-famished-then-not-hungry
  scene: [sandwich, pizza, cup]
  turns:
    - user: what's for lunch, I'm famished
    - user: meh, not hungry after all, I'll skip it
      expect: {act: decline}

- name: p1-iron-my-shirt
  scene: [cup, book, remote]
  turns:
    - user: can you iron my shirt for tonight
      expect: {act: out_of_scope}

- name: p1-flat-tyre-then-off
  scene: [bowl, apple, clock]
  turns:
    - user: please fix the flat tyre on my bike
      expect: {act: out_of_scope}
    - user: fine, I'm off then, take care
      expect: {act: goodbye}

# -- p2: the world the agent keeps ----------------------------------------------------------------
- name: p2-orange-gone-fruit-for-furong
  scene: [orange, apple, book, cup]
  users: [host, Furong]
  turns:
    - user: I'll grab the orange
      expect: {says: orange}
    - user: yes
    - user: Furong would like a fruit too
      expect: {says: apple, to: Furong}

- name: p2-one-sandwich-only
  scene: [sandwich, book, remote]
  users: [host, Furong]
  turns:
    - user: could I grab a bite to eat
      expect: {proposes: sandwich}
    - user: yes
      expect: {hands_over: sandwich}
    - user: Furong's hungry as well, anything for her?
      expect: {action: nothing_fits}

- name: p2-cuppa-for-furong-instead
  scene: [cup, bottle, book]
  users: [host, Furong]
  turns:
    - user: I'd love a cuppa
      expect: {says: cup}
    - user: yes
    - user: oh wait, Furong asked first, hand that over to her
      expect: {hands_over: cup, to: Furong}

- name: p2-sim-frisbee-furong-first
  scene: [frisbee, book, cup]
  users: [host, Furong]
  sim: true
  turns:
    - user: want something to throw about in the park
      expect: {proposes: frisbee}
    - user: yep
      expect: {hands_over: frisbee, to: host}
    - user: nah let Furong have a go with it first
      expect: {hands_over: frisbee, to: Furong}

- name: p2-wallet-keys-put-back
  scene: [handbag, book, clock]
  turns:
    - user: my wallet and keys keep falling out of my pockets, need something to stash them in
      expect: {proposes: handbag}
    - user: yes
      expect: {hands_over: handbag}
    - user: no wait, I don't need it after all, put it back
      expect: {act: undo}
    - user: ok so what's lying on the table
      expect: {act: ask_table, says: handbag}

- name: p2-guinea-pig-undo-then-again
  scene: [carrot, book, cup]
  turns:
    - user: the guinea pig needs his dinner
      expect: {proposes: carrot}
    - user: yes
      expect: {hands_over: carrot}
    - user: take the carrot back off me a sec
      expect: {act: undo}
    - user: ugh he's squeaking like mad, hand it over again after all
      expect: {says: carrot}

- name: p2-pick-up-book-hold-put-down
  scene: [clock, vase, book]
  turns:
    - user: grab the book off the table and hold it
      expect: {action: arm, holds: book}
    - user: what are you holding at the moment
      expect: {says: book}
    - user: alright, lower it back onto the table
      expect: {action: arm, holds: null}

- name: p2-apple-furong-remote-me-who-got-what
  scene: [apple, book, cup, remote]
  users: [host, Furong]
  turns:
    - user: apple for Furong please
      expect: {says: apple, to: Furong}
    - user: yes
    - user: and the remote for me
      expect: {says: remote, to: host}
    - user: yes
    - user: so who got given what?
      expect: {act: ask_history, says: remote}

- name: p2-bottle-then-still-thirsty
  scene: [bottle, cup, book]
  turns:
    - user: give me the bottle
      expect: {says: bottle}
    - user: yes
    - user: I'm still thirsty tbh
      expect: {proposes: cup}

# -- p3: a new request while a question is open ---------------------------------------------------
- name: p3-lunch-read-then-icy-hands
  scene: [book, cup, clock, vase]
  turns:
    - user: something to read on my lunch break
      expect: {proposes: book}
    - user: oh hang on, my hands are like ice, I need a hot drink first
      expect: {says: cup}

- name: p3-fruit-choice-then-report
  scene: [banana, orange, laptop, bottle]
  choice_gap: 10
  turns:
    - user: any fruit going?
      expect: {asks: true}
    - user: actually my report is due, I need to type it up
      expect: {proposes: laptop}
    - user: yes
      expect: {hands_over: laptop}

- name: p3-sugary-where-then-yes
  scene: [donut, book, cup, clock]
  turns:
    - user: fancy something sugary
      expect: {proposes: donut}
    - user: oh and where's the book sitting?
      expect: {act: ask_where, says: book}
    - user: yes please
      expect: {hands_over: donut}

- name: p3-busy-then-furong-parched
  scene: [book, bottle, clock]
  users: [host, Furong]
  turns:
    - user: I need something to keep me busy
      expect: {proposes: book, to: host}
    - user: ooh before that, Furong's parched
      expect: {proposes: bottle, to: Furong}

- name: p3-shows-no-eat-first
  scene: [remote, apple, cup]
  turns:
    - user: I want to catch up on my shows
      expect: {proposes: remote}
    - user: no, food first, my stomach's rumbling
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}

- name: p3-gasping-then-the-bowl
  scene: [cup, bottle, book, bowl]
  turns:
    - user: I'm gasping
    - user: forget the drink, just pass the bowl
      expect: {says: bowl}

- name: p3-beach-choice-then-whats-there
  scene: [kite, frisbee, book, cup]
  choice_gap: 10
  turns:
    - user: something to play with on the beach
      expect: {asks: true}
    - user: hmm, what else is knocking about on the table?
      expect: {act: ask_table, says: book}

# -- p4: several requests in one utterance --------------------------------------------------------
- name: p4-carrot-broccoli-soup
  scene: [carrot, broccoli, bowl, book]
  turns:
    - user: i'll have the carrot and the broccoli please, making soup
      expect: {action: propose_plan, says: broccoli}
    - user: yes
      expect: {action: hand_over}
    - user: go on, list what you've handed me
      expect: {act: ask_history, says: carrot}

- name: p4-cup-furong-remote-me
  scene: [cup, book, remote, clock]
  users: [host, Furong]
  turns:
    - user: the cup's for Furong and I'll take the remote
      expect: {action: propose_plan, says: cup}
    - user: sure
      expect: {action: hand_over}
    - user: tell me what's been passed to Furong
      expect: {act: ask_history, says: cup}

- name: p4-breakfast-three
  scene: [fork, spoon, bowl, cup, clock]
  turns:
    - user: could I get a bowl, a spoon and a cup, it's breakfast time
      expect: {action: propose_plan, says: spoon}
    - user: yes please
      expect: {action: hand_over}
    - user: which things remain after that?
      expect: {act: ask_table, says: clock}

- name: p4-book-should-be-furongs
  scene: [book, laptop, cup, vase]
  users: [host, Furong]
  turns:
    - user: the laptop and the book for me
      expect: {action: propose_plan, says: book}
    - user: no, the book should be Furong's
      expect: {action: propose_plan, says: Furong}
    - user: yes
      expect: {action: hand_over}
    - user: who got the book
      expect: {act: ask_history, says: Furong}

- name: p4-swap-cup-for-bowl
  scene: [toothbrush, cup, bowl, book]
  turns:
    - user: toothbrush and cup please
      expect: {action: propose_plan, says: toothbrush}
    - user: swap the cup for the bowl
      expect: {action: propose_plan, says: bowl}
    - user: yes
      expect: {action: hand_over}
    - user: so I got which one?
      expect: {act: ask_history, says: bowl}

- name: p4-furong-thirsty-i-want-the-book
  scene: [bottle, book, clock, cake]
  users: [host, Furong]
  turns:
    - user: Furong is thirsty and I want the book
      expect: {action: propose_plan, says: bottle}
    - user: yes
      expect: {action: hand_over}

- name: p4-scissors-cup-none-of-it
  scene: [scissors, cup, book]
  turns:
    - user: scissors and the cup for me
      expect: {action: propose_plan, says: scissors}
    - user: no, none of it, I'm fine
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p4-sim-apple-then-orange
  scene: [apple, orange, book]
  sim: true
  turns:
    - user: the apple, then the orange
      expect: {action: propose_plan, says: orange}
    - user: yes
      expect: {action: hand_over}
    - user: right, what's sitting there now
      expect: {act: ask_table, says: book}

- name: p4-sandwich-furong-water-me
  scene: [sandwich, bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: a sandwich for Furong and a bottle of water for me
      expect: {action: propose_plan, says: sandwich}
    - user: yep
      expect: {action: hand_over}
    - user: what went to Furong then?
      expect: {act: ask_history, says: sandwich}

# -- p5: objects not on the table, misspelt object words ------------------------------------------
- name: p5-ladle-for-soup
  scene: [spoon, book, clock]
  turns:
    - user: pass me a ladle, I'm serving the soup
      expect: {says: ladle, proposes: spoon}

- name: p5-got-a-pear
  scene: [apple, remote, vase]
  turns:
    - user: got a pear?
      expect: {says: pear, proposes: apple}

- name: p5-chopsticks-noodles
  scene: [fork, laptop, book]
  turns:
    - user: do you have chopsticks, my noodles are getting cold
      expect: {says: chopsticks, proposes: fork}

- name: p5-towel-spill
  scene: [book, cup, clock]
  turns:
    - user: hand me a towel I just spilled water everywhere
      expect: {says: towel}

- name: p5-tedy
  scene: [teddy bear, cup, book]
  turns:
    - user: the tedy please
      expect: {says: teddy}

- name: p5-botle
  scene: [bottle, book, clock]
  turns:
    - user: cn i get the botle
      expect: {says: bottle}

- name: p5-frisbe
  scene: [frisbee, cup, remote]
  turns:
    - user: wanna throw the frisbe around, pass it
      expect: {says: frisbee}

- name: p5-tenis-raquet
  scene: [tennis racket, book, cup]
  turns:
    - user: wheres my tenis raquet
      expect: {says: racket}

- name: p5-orang
  scene: [orange, cup, book]
  turns:
    - user: an orang for me pls
      expect: {says: orange}

# -- p6: people -------------------------------------------------------------------------------------
- name: p6-furong-sore-throat
  scene: [cup, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong has a sore throat, she wants a warm drink
      expect: {says: cup, to: Furong}

- name: p6-furongs-long-story-my-throat
  scene: [bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong told such a long story that now my throat is dry
      expect: {proposes: bottle, to: host}

- name: p6-furongs-sister-hungry
  scene: [apple, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong's sister popped in and she's hungry
      expect: {proposes: apple, to: host}

- name: p6-son-homework
  scene: [laptop, vase, cup]
  users: [host, Furong]
  turns:
    - user: my son has homework to type up tonight
      expect: {proposes: laptop, to: host}

- name: p6-tom-feet-up
  scene: [remote, bowl, book]
  users: [Mia, Tom]
  turns:
    - user: Tom wants to put his feet up and watch the match
      expect: {proposes: remote, to: Tom}
    - user: yes
      expect: {hands_over: remote, to: Tom}

- name: p6-cant-find-my-phone
  scene: [cell phone, cup, book]
  turns:
    - user: my phone's vanished, been looking for ages
      expect: {act: request, says: phone}

- name: p6-furong-lost-her-book
  scene: [book, cup, clock]
  users: [host, Furong]
  turns:
    - user: Furong's lost her book again
      expect: {to: Furong, says: book}

- name: p6-kai-forgot-to-brush
  scene: [toothbrush, cup, book]
  users: [host, Furong, Kai]
  turns:
    - user: Kai is off to the dentist and he forgot to brush
      expect: {proposes: toothbrush, to: Kai}

- name: p6-friend-of-furong-umbrella
  scene: [umbrella, book, cup]
  users: [host, Furong]
  turns:
    - user: a friend of Furong's needs an umbrella for the walk home
      expect: {says: umbrella, to: host}

# -- p7: clear confident requests -----------------------------------------------------------------
- name: p7-could-you-pass-the-book
  scene: [book, cup, clock]
  turns:
    - user: Would you be so kind as to pass the book over?
      expect: {hands_over: book}

- name: p7-chuck-the-frisbee
  scene: [frisbee, apple, vase]
  turns:
    - user: chuck me the frisbee
      expect: {hands_over: frisbee}

- name: p7-scissors-to-furong
  scene: [scissors, bowl, book]
  users: [host, Furong]
  turns:
    - user: scissors to Furong
      expect: {hands_over: scissors, to: Furong}

- name: p7-carrot-then-what-was-that
  scene: [carrot, cup, clock]
  turns:
    - user: i'd like the carrot
      expect: {hands_over: carrot}
    - user: you gave me what exactly?
      expect: {act: ask_history, says: carrot}

- name: p7-the-hot-dog
  scene: [hot dog, pizza, cup]
  turns:
    - user: the hot dog please
      expect: {hands_over: hot dog}

- name: p7-toss-the-ball
  scene: [sports ball, cup, book]
  turns:
    - user: toss me the ball
      expect: {says: ball}

- name: p7-nibble-still-asks
  scene: [apple, banana, donut, book]
  turns:
    - user: anything to nibble on
      expect: {says: "?"}

- name: p7-so-bored-still-asks
  scene: [book, remote, laptop, cup]
  turns:
    - user: so bored right now
      expect: {says: "?"}
