# A real conversation (issue 14), the suite developed against: dialogue acts beyond request and
# feedback, the world the agent keeps, a new request while a question is open, several requests
# at once, objects that are not on the table, and people. Written by hand as people talk; none of
# it is copied from corpora/held_out/ (conversation.yaml, seen since 2026-12-19, and
# conversation_b.yaml, untuned) or from the act classifier's training sentences (corpora/train/acts.yaml).
# Names start with the issue's point: p1 acts, p2 world, p3 new request, p4 several requests,
# p5 objects not on the table, p6 people.

# -- p1: greetings, thanks, goodbyes, what the agent can do ---------------------------------------
- name: p1-hello-then-thirsty
  scene: [bottle, apple, book]
  turns:
    - user: heya robot, good to be back
      expect: {act: greeting, action: answer, says: hello}
    - user: I'm really thirsty
      expect: {act: request, proposes: bottle}

- name: p1-hi-mid-question-keeps-the-question
  scene: [bottle, apple, book]
  turns:
    - user: I'm bored
      expect: {proposes: book}
    - user: oh hi there
      expect: {act: greeting, says: "the book"}
    - user: yes
      expect: {hands_over: book}

- name: p1-greeting-with-a-request-is-a-request
  scene: [bottle, apple, book]
  turns:
    - user: hi robot, could I have the apple please?
      expect: {act: request, hands_over: apple}

- name: p1-good-evening
  scene: [cup, book]
  turns:
    - user: good evening to you
      expect: {act: greeting}

- name: p1-thank-you-after-a-handover
  scene: [cup, book, banana]
  known_failure: the tagger finds item words in the thanks, and the act classifier is not sure enough (0.8) to overrule it
  turns:
    - user: could you give me the mug?
      expect: {proposes: cup}
    - user: yes please
      expect: {hands_over: cup}
    - user: oh that's wonderful, thanks loads
      expect: {act: thanks, says: welcome}

- name: p1-thanks-is-not-an-offer
  scene: [cup, book, banana]
  turns:
    - user: thanks robot, that was very helpful
      expect: {act: thanks, action: answer}

- name: p1-bye-now
  scene: [cup, book]
  turns:
    - user: right then, I'm heading home, bye bye
      expect: {act: goodbye, says: goodbye}

- name: p1-good-night-robot
  scene: [cup, book]
  turns:
    - user: good night, see you in the morning
      expect: {act: goodbye}

- name: p1-what-are-you-able-to-do
  scene: [cup, book, laptop]
  turns:
    - user: so what are you actually able to do?
      expect: {act: capabilities, says: hand over}

- name: p1-how-should-i-ask
  scene: [cup, book, laptop]
  turns:
    - user: how am I meant to ask you for things?
      expect: {act: capabilities}

# -- p1: questions about the table, the people and the history -----------------------------------
- name: p1-which-objects-are-there
  scene: [scissors, vase, clock, book]
  turns:
    - user: which objects do you have there?
      expect: {act: ask_table, says: "the vase"}

- name: p1-tell-me-whats-on-it
  scene: [pizza, donut, cake]
  turns:
    - user: could you list what's lying on the table for me
      expect: {act: ask_table, says: "the pizza, the donut and the cake"}

- name: p1-where-is-the-mug
  scene: [cup, laptop, book, keyboard]
  turns:
    - user: where did you put my mug?
      expect: {act: ask_where, says: "cup is on the table"}
    - user: yes please
      expect: {hands_over: cup}

- name: p1-where-is-something-handed-over
  scene: [cup, laptop, book]
  users: [host, Furong]
  turns:
    - user: Furong needs the laptop
      expect: {hands_over: laptop, to: Furong}
    - user: where has the laptop gone?
      expect: {act: ask_where, says: "gave the laptop to Furong"}

- name: p1-who-is-at-the-table
  scene: [cup, book]
  users: [host, Furong]
  turns:
    - user: who's here at the table besides me?
      expect: {act: ask_people, says: Furong}

- name: p1-who-is-here-three-people
  scene: [cup, book]
  users: [host, Furong, Ana]
  turns:
    - user: who else is around right now?
      expect: {act: ask_people, says: Ana}

- name: p1-what-did-you-give-me
  scene: [bottle, apple, book]
  turns:
    - user: I'd love an apple
      expect: {hands_over: apple}
    - user: what have you given me so far?
      expect: {act: ask_history, says: "apple"}

- name: p1-what-has-furong-had
  scene: [bottle, apple, book]
  users: [host, Furong]
  turns:
    - user: give Furong something to drink
      expect: {proposes: bottle, to: Furong}
    - user: yes
      expect: {hands_over: bottle, to: Furong}
    - user: what did Furong end up getting?
      expect: {act: ask_history, says: bottle}

- name: p1-history-before-anything
  scene: [bottle, apple, book]
  turns:
    - user: have I had anything from you yet?
      expect: {act: ask_history, says: "not received anything"}

- name: p1-what-was-the-last-thing
  scene: [cup, banana, book]
  turns:
    - user: I'm starving
      expect: {proposes: banana}
    - user: yes
      expect: {hands_over: banana}
    - user: what did you do last?
      expect: {act: ask_history, says: "handed the banana to you"}

# -- p1: undo, declining, what the agent cannot do ------------------------------------------------
- name: p1-undo-nothing-yet
  scene: [cup, book]
  turns:
    - user: oops, can you undo it?
      expect: {act: undo, says: nothing to take back}

- name: p1-put-it-back-after-handover
  scene: [cup, book, apple]
  turns:
    - user: can I have the book?
      expect: {hands_over: book}
    - user: sorry, I don't want it, put it back
      expect: {act: undo, action: undo, says: "on the table again"}
    - user: which things are on the table now?
      expect: {act: ask_table, says: book}

- name: p1-decline-a-proposal
  choice_gap: 0.0     # pinned: this dialogue tests the conversation around a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [apple, orange, banana]
  turns:
    - user: I feel a bit peckish
      expect: {action: propose}
    - user: no thank you, I'm all right
      expect: {act: decline, action: cancel}
    - user: yes
      expect: {action: nothing_pending}

- name: p1-decline-after-two-offers
  scene: [apple, orange, banana, cake]
  turns:
    - user: I'd like something sweet
      expect: {action: propose}
    - user: no
      expect: {action: propose}
    - user: actually I don't need anything, thanks
      expect: {act: decline, action: cancel}

- name: p1-cannot-cook
  scene: [cup, banana, book]
  turns:
    - user: could you cook us a nice curry tonight?
      expect: {act: out_of_scope, says: "can't do that"}

- name: p1-cannot-open-the-door
  scene: [cup, banana, book]
  turns:
    - user: please go and open the front door
      expect: {act: out_of_scope, action: answer}

- name: p1-cannot-do-homework-keeps-the-question
  scene: [cup, banana, book]
  turns:
    - user: I'm bored
      expect: {proposes: book}
    - user: can you write my essay for me?
      expect: {act: out_of_scope, says: "the book"}
    - user: yes
      expect: {hands_over: book}

# -- p2: the world the agent keeps ---------------------------------------------------------------
- name: p2-handed-over-is-off-the-table
  scene: [apple, banana, book]
  turns:
    - user: I want the banana
      expect: {proposes: banana}
    - user: yes
      expect: {hands_over: banana}
    - user: what's still on the table?
      expect: {act: ask_table, says: "the apple and the book"}

- name: p2-not-offered-twice
  scene: [bottle, book, laptop]
  users: [host, Furong]
  turns:
    - user: I'm so thirsty
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}
    - user: Furong is thirsty as well
      expect: {action: nothing_fits}

- name: p2-asking-again-by-name
  scene: [bottle, book, laptop]
  users: [host, Furong]
  turns:
    - user: can I have the book
      expect: {hands_over: book}
    - user: can Furong have the book?
      expect: {says: "gave it to you"}
    - user: fine, then pass it on to her
      expect: {hands_over: book, to: Furong}

- name: p2-pass-it-on-to-furong
  scene: [apple, book, cup]
  users: [host, Furong]
  turns:
    - user: something to read please
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book, to: host}
    - user: actually, give it to Furong instead
      expect: {hands_over: book, to: Furong}
    - user: what has Furong been given?
      expect: {act: ask_history, says: book}

- name: p2-undo-then-offer-again
  scene: [apple, book, cup]
  turns:
    - user: I'm hungry
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}
    - user: take back the apple please
      expect: {act: undo}
    - user: I'm hungry again
      expect: {proposes: apple}

- name: p2-grasp-takes-it-off-the-table
  scene: [apple, book, cup]
  turns:
    - user: grab the cup
      expect: {action: arm, holds: cup}
    - user: what is on the table?
      expect: {act: ask_table, says: "holding the cup"}

- name: p2-grasp-and-give-is-a-delivery
  scene: [apple, book, cup]
  users: [host, Furong]
  turns:
    - user: pick up the book
      expect: {action: arm, holds: book}
    - user: give it to Furong
      expect: {action: arm, holds: null}
    - user: so what has Furong received?
      expect: {act: ask_history, says: book}

- name: p2-everything-handed-out
  scene: [apple, banana]
  turns:
    - user: I want the apple
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}
    - user: and the banana too
      expect: {hands_over: banana}
    - user: so what have we still got?
      expect: {act: ask_table, says: empty}

# -- p3: a new request while a question is open --------------------------------------------------
- name: p3-choice-then-a-new-need
  scene: [cat, dog, bird, umbrella, apple]
  choice_gap: 1.0     # the three pets are a choice; the umbrella alone fits the new need
  turns:
    - user: I'd like a pet
      expect: {action: ask_choice}
    - user: oh, it just started raining and I have to go out
      expect: {proposes: umbrella, says: "forget my question"}
    - user: the umbrella
      expect: {hands_over: umbrella}

- name: p3-proposal-then-thirsty
  scene: [book, bottle, laptop, apple]
  turns:
    - user: I'm bored
      expect: {proposes: book}
    - user: wait, I'm actually really thirsty
      expect: {proposes: bottle, says: "forget my question about the book"}

- name: p3-answer-by-name-still-answers
  scene: [apple, banana, book, cup]
  choice_gap: 1.0     # a choice of two (a set of more than three is asked openly)
  turns:
    - user: I fancy some fruit
      expect: {action: ask_choice}
    - user: the banana please
      expect: {hands_over: banana}

- name: p3-fragment-refines
  choice_gap: 0.0     # pinned: this dialogue tests the conversation around a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [apple, orange, banana, book]
  turns:
    - user: I'm feeling peckish
      expect: {action: propose}
    - user: no, something sour
      expect: {proposes: orange}

- name: p3-new-request-for-furong
  choice_gap: 0.0     # pinned: this dialogue tests the conversation around a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [book, cup, apple, bottle]
  users: [host, Furong]
  turns:
    - user: I'd like to read
      expect: {proposes: book}
    - user: hold on, Furong needs to drink something first
      expect: {proposes: [bottle, cup], to: Furong}

- name: p3-question-dropped-then-yes
  scene: [book, cup, apple, umbrella]
  turns:
    - user: I want a book
      expect: {hands_over: book}
    - user: I'm so hungry now
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}

# -- p4: several requests in one utterance: one plan, confirmed once ----------------------------
- name: p4-two-things-for-me
  scene: [apple, book, cup, bottle]
  turns:
    - user: could I get the bottle and the book please
      expect: {action: propose_plan, says: "the bottle and then the book to you"}
    - user: yes
      expect: {action: hand_over, says: "the bottle and the book to you"}
    - user: what remains on the table?
      expect: {act: ask_table, says: "the apple and the cup"}

- name: p4-one-for-each-of-us
  scene: [apple, book, cup, bottle]
  users: [host, Furong]
  turns:
    - user: the apple for me and the cup for Furong, please
      expect: {action: propose_plan, says: "the cup to Furong"}
    - user: yes please
      expect: {action: hand_over}
    - user: what did Furong get from you?
      expect: {act: ask_history, says: cup}

- name: p4-change-one-part
  scene: [apple, orange, book, cup]
  users: [host, Furong]
  turns:
    - user: pass Furong the book and give me the orange
      expect: {action: propose_plan, says: "the orange to you"}
    - user: no, the apple for me
      expect: {action: propose_plan, says: "the apple to you"}
    - user: yes
      expect: {says: "the book to Furong and the apple to you"}

- name: p4-no-drops-the-plan
  scene: [apple, orange, book, cup]
  turns:
    - user: I'd like the orange and the cup
      expect: {action: propose_plan}
    - user: no
      expect: {action: cancel}

- name: p4-one-named-thing-is-no-plan
  scene: [apple, orange, book, cup]
  turns:
    - user: a cup of tea and a quiet afternoon, please
      expect: {hands_over: cup}

# -- p5: objects that are not on the table, and misspellings -------------------------------------
- name: p5-no-banana-here
  scene: [apple, orange, book]
  turns:
    - user: can I have a banana?
      expect: {says: "no banana on the table"}

- name: p5-no-spoon-but-fork
  scene: [fork, bowl, book]
  turns:
    - user: could you pass me a spoon
      expect: {says: "no spoon"}

- name: p5-no-paintbrush
  scene: [scissors, book, cup]
  turns:
    - user: can you pass me a paintbrush?
      expect: {says: "no paintbrush"}

- name: p5-not-here-then-asks-again
  scene: [apple, orange, book]
  turns:
    - user: give me the laptop please
      expect: {says: "no laptop"}
    - user: then something to read
      expect: {proposes: book}

- name: p5-given-away-already
  scene: [apple, orange, book]
  users: [host, Furong]
  turns:
    - user: Furong would like the orange
      expect: {proposes: orange, to: Furong}
    - user: yes
      expect: {hands_over: orange}
    - user: can I have the orange?
      expect: {says: "gave it to Furong"}

- name: p5-misspelt-orange
  scene: [apple, orange, banana]
  turns:
    - user: I'd like the ornage
      expect: {hands_over: orange}

- name: p5-misspelt-umbrella
  scene: [umbrella, book, cup]
  turns:
    - user: can I have the umbrela please
      expect: {hands_over: umbrella}

- name: p5-misspelt-keyboard
  scene: [keyboard, laptop, mouse]
  turns:
    - user: pass me the keybaord
      expect: {hands_over: keyboard}

- name: p5-misspelt-and-not-here
  scene: [apple, book, cup]
  turns:
    - user: could I get a bananna
      expect: {says: "no banana"}

- name: p5-where-is-something-missing
  scene: [apple, book, cup]
  turns:
    - user: do you know where the tv remote is?
      expect: {act: ask_where, says: "no remote"}

# -- more of each ---------------------------------------------------------------------------------
- name: p1-hey-while-choice-open
  scene: [apple, banana, book, cup]
  choice_gap: 1.0     # a choice of two (a set of more than three is asked openly)
  turns:
    - user: some fruit for me please
      expect: {action: ask_choice}
    - user: hey, good afternoon by the way
      expect: {act: greeting, says: "Which one"}
    - user: the apple
      expect: {hands_over: apple}

- name: p1-cheers-then-bye
  scene: [cup, book]
  turns:
    - user: I'd like a cup of coffee
      expect: {hands_over: cup}
    - user: cheers, lovely
      expect: {act: thanks}
    - user: okay, see you later then
      expect: {act: goodbye}

- name: p1-who-got-what-two-people
  scene: [apple, book, bottle]
  users: [host, Furong]
  turns:
    - user: I want the apple
      expect: {hands_over: apple}
    - user: and Furong wants the book
      expect: {hands_over: book, to: Furong}
    - user: who has got what so far?
      expect: {act: ask_history, says: "the book to Furong"}

- name: p1-cannot-drive
  scene: [cup, book]
  turns:
    - user: could you drive me into town later?
      expect: {act: out_of_scope, says: "only hand over"}

- name: p1-cannot-clean
  scene: [cup, book]
  turns:
    - user: tidy up the living room for me
      expect: {act: out_of_scope}

- name: p1-decline-nothing-open
  scene: [cup, book]
  turns:
    - user: no, I don't need anything at the moment
      expect: {act: decline, action: cancel}

- name: p1-what-is-there-for-furong
  scene: [cup, book, apple]
  users: [host, Furong]
  turns:
    - user: which things are still there for Furong?
      expect: {act: ask_table, says: "the cup, the book and the apple"}

- name: p2-undo-twice
  scene: [cup, book, apple]
  turns:
    - user: the apple please
      expect: {hands_over: apple}
    - user: hmm, take that away again
      expect: {act: undo, says: apple}
    - user: and undo once more
      expect: {act: undo, says: nothing to take back}

- name: p2-pass-on-then-history
  scene: [cup, book, apple]
  users: [host, Furong]
  turns:
    - user: I'm thirsty
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup, to: host}
    - user: no wait, that one is for Furong
      expect: {hands_over: cup, to: Furong}
    - user: have I been given anything so far?
      expect: {act: ask_history, says: "not received anything"}

- name: p2-put-down-goes-back-on-the-table
  scene: [cup, book, apple]
  turns:
    - user: grab the apple
      expect: {action: arm, holds: apple}
    - user: put it down
      expect: {action: arm, holds: null}
    - user: what's on the table right now?
      expect: {act: ask_table, says: apple}

- name: p3-new-request-names-an-object
  choice_gap: 0.0     # pinned: this dialogue tests the conversation around a proposal, not when to ask (a choice here is the calibrated policy's)
  scene: [cup, book, apple, bottle]
  turns:
    - user: I could do with a drink
      expect: {action: propose}
    - user: actually I'd like the book instead
      expect: {hands_over: book}

- name: p5-glass-is-not-the-bottle
  scene: [apple, book, bottle]
  turns:
    - user: can I have the apple
      expect: {hands_over: apple}
    - user: and now the apple for Furong
      expect: {says: "gave it to you"}

- name: p5-misspelt-scissors-for-furong
  scene: [scissors, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong needs the scisors
      expect: {hands_over: scissors, to: Furong}

# -- p6: people: who "she" / "him" is, someone not at the table, a lost object --------------------
- name: p6-grandson-in-the-garden
  scene: [frisbee, book, cup]
  users: [host, Furong]
  turns:
    - user: my grandson wants something to throw around in the garden, he's bored
      expect: {to: host, says: frisbee}

- name: p6-friend-with-a-cold
  scene: [cup, book, scissors]
  users: [host, Furong]
  turns:
    - user: a friend of mine has a cold and she could do with a hot drink
      expect: {to: host, says: cup}

- name: p6-sister-likes-reading
  scene: [book, cup, apple]
  users: [host, Furong]
  turns:
    - user: my sister is staying with us and she loves reading
      expect: {to: host, says: book}

- name: p6-her-after-furong
  scene: [scissors, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong has to cut a ribbon, pass her something sharp
      expect: {to: Furong, says: scissors}

- name: p6-he-is-the-other-user
  scene: [bottle, book, clock]
  users: [host, Ravi]
  turns:
    - user: he looks really thirsty
      expect: {to: Ravi, says: bottle}

- name: p6-cannot-find-the-umbrella
  scene: [umbrella, book, cup]
  turns:
    - user: it's pouring and I can't find the umbrella
      expect: {to: host, says: umbrella}

- name: p6-could-not-reach-the-remote
  scene: [remote, book, cup]
  turns:
    - user: I couldn't reach the remote from the sofa
      expect: {to: host, says: remote}

- name: p6-furong-lost-her-phone
  scene: [cell phone, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong has lost her phone somewhere
      expect: {to: Furong, says: cell phone}

- name: p6-nephew-on-the-simulator
  scene: [teddy bear, book, cup]
  users: [host, Furong]
  sim: true
  turns:
    - user: my nephew is crying, he needs something to cuddle
      expect: {proposes: teddy bear, to: host}
    - user: yes please
      expect: {hands_over: teddy bear, to: host}
- name: p1-greeting-then-unsure-sentence
  scene: [book, cup, clock]
  turns:
    - user: hey there! hope the day treats you well
      expect: {act: greeting}

- name: p1-chore-with-a-when
  scene: [book, cup, banana]
  turns:
    - user: would you clean out the fridge for me on sunday?
      expect: {act: out_of_scope}

- name: p1-oh-no-put-it-back
  scene: [remote, book, cup]
  turns:
    - user: could I have the remote?
      expect: {hands_over: remote}
    - user: oh dear, wrong one, please set it back down
      expect: {act: undo}

- name: p2-fragment-passes-it-on
  scene: [book, cup, apple]
  users: [host, Furong]
  turns:
    - user: the book for me please
      expect: {hands_over: book}
    - user: maybe that to Furong instead?
      expect: {hands_over: book, to: Furong}

- name: p5-class-word-names-one-object
  scene: [apple, book, clock]
  turns:
    - user: I would love a bit of fruit
      expect: {proposes: apple}
    - user: yes
      expect: {hands_over: apple}

- name: p5-no-screwdriver
  scene: [cup, book, banana]
  turns:
    - user: hand me the screwdriver
      expect: {says: "no screwdriver"}

- name: p4-list-with-commas
  scene: [banana, book, cup, clock]
  turns:
    - user: the banana, the clock and the cup please
      expect: {action: propose_plan, says: clock}
    - user: yes
      expect: {action: hand_over}

- name: p4-who-wants-what
  scene: [bottle, book, clock, vase]
  users: [host, Furong]
  turns:
    - user: I want to read something and Furong is really thirsty
      expect: {action: propose_plan, says: bottle}
    - user: yes
      expect: {action: hand_over}

# -- issue 14, new wordings (kinds: a thing asked for that is not here, its kind's stand-in, a word
# that is a use or an idiom, passing on from whoever has it, two things in one command, a plan part
# replaced by negation, an object told of rather than asked for)
- name: p5-missing-thing-its-kind-offered
  known_failure: the calibrated width (0.68 at level 0.95) leaves the fork out behind the bowl, which the ranker puts first for soup, so the spoon's kind is never among the offers
  scene: [fork, bowl, clock]
  turns:
    - user: hand me a spoon so I can eat my soup
      expect: {says: "no spoon", proposes: fork}

- name: p5-answer-names-a-missing-thing
  scene: [cup, book, clock]
  turns:
    - user: I want to get some exercise
    - user: the tennis racket
      expect: {says: "no tennis racket"}

- name: p5-idiom-is-no-missing-thing
  scene: [cup, book, clock]
  turns:
    - user: I could do with a caffeine fix
      expect: {says: "Do you mean the cup"}

- name: p5-what-is-worked-on-is-no-missing-thing
  scene: [laptop, book, vase]
  turns:
    - user: I still need to finish my essay tonight
      expect: {says: "Do you mean the"}

- name: p2-done-with-it-pass-it-to-me
  scene: [book, cup, apple]
  users: [host, Furong]
  turns:
    - user: the book for Furong
      expect: {hands_over: book, to: Furong}
    - user: Furong is done reading the book, may I have it now?
      expect: {hands_over: book, to: host}

- name: p4-take-two-things
  scene: [fork, bowl, book, clock]
  turns:
    - user: I'll take the fork and the bowl
      expect: {action: propose_plan, says: bowl}

- name: p4-not-that-one-of-two-mine
  scene: [cup, book, clock, vase]
  turns:
    - user: the cup and the book for me
      expect: {action: propose_plan, says: book}
    - user: not the book, the clock
      expect: {action: propose_plan, says: cup}
    - user: yes
      expect: {action: hand_over}
    - user: what have I been given?
      expect: {act: ask_history, says: cup}

- name: p6-told-of-not-asked-for
  scene: [remote, cup, book]
  turns:
    - user: I've mislaid the remote again, typical
      expect: {proposes: remote}
