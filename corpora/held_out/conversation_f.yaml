# Sixth untuned set for issue 14 ("a real conversation"), written on 2026-12-20 before the code
# that handles it and never tuned on: no sentence, threshold or word list is changed to make a
# dialogue here pass. It was written from the issue's wording of the desired behaviour, not from how
# the agent behaves, and its pass rate per point is reported as it comes out. (The first five sets,
# conversation.yaml, conversation_b.yaml, conversation_c.yaml, conversation_d.yaml and
# conversation_e.yaml, were looked at while building and count as seen.)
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
- name: p1-hello-anyone-home-then-sweet-tooth
  scene: [donut, book, remote]
  turns:
    - user: hello hello, anybody home?
      expect: {act: greeting}
    - user: my sweet tooth is acting up something awful
      expect: {proposes: donut}
    - user: yes
      expect: {hands_over: donut}
    - user: thank u so so much, ur a star!!
      expect: {act: thanks}

- name: p1-formal-afternoon-what-tasks
  scene: [clock, vase, cup]
  turns:
    - user: Good afternoon. I trust you are keeping well.
      expect: {act: greeting}
    - user: What sorts of tasks were you built for, may I ask?
      expect: {act: capabilities}

- name: p1-good-for-then-ironing
  scene: [tie, handbag, umbrella]
  turns:
    - user: so what are u actually good for, robot
      expect: {act: capabilities}
    - user: could you iron my shirts for the wedding tomorrow
      expect: {act: out_of_scope}

- name: p1-night-night
  scene: [book, cup, teddy bear]
  turns:
    - user: that's me off to sleep, see you in the morning
      expect: {act: goodbye}

- name: p1-sandwich-appreciate-laters
  scene: [sandwich, apple, cup]
  turns:
    - user: gimme that sandwich would ya
      expect: {says: sandwich}
    - user: yes
    - user: lovely jubbly, much appreciated
      expect: {act: thanks}
    - user: right that's me done for the day, laters
      expect: {act: goodbye}

- name: p1-laid-out-there
  scene: [kite, frisbee, skateboard, bottle]
  turns:
    - user: tell me what you've got laid out over there
      expect: {act: ask_table, says: kite}

- name: p1-cake-then-what-remains
  scene: [cake, fork, wine glass]
  turns:
    - user: slice of that cake for me if I may
      expect: {says: cake}
    - user: yes
    - user: right, and which bits are still sat there?
      expect: {act: ask_table, says: fork}

- name: p1-where-keyboard-sitting
  scene: [mouse, keyboard, laptop, cup]
  turns:
    - user: whereabouts have you got the keyboard
      expect: {act: ask_where, says: keyboard}

- name: p1-where-toothbrush-not-there
  scene: [cup, bowl, spoon]
  turns:
    - user: wheres the toothbrush on the table
      expect: {act: ask_where, says: toothbrush}

- name: p1-just-you-and-me
  scene: [bottle, clock, book]
  users: [host, Furong]
  turns:
    - user: is it just you and me or is somebody else around
      expect: {act: ask_people, says: Furong}

- name: p1-priya-who-sits-with-me
  scene: [apple, cup, vase]
  users: [Priya, Ben]
  turns:
    - user: tell me who else has sat down here
      expect: {act: ask_people, says: Ben}

- name: p1-remote-then-given-so-far
  scene: [remote, cup, book]
  turns:
    - user: I'll take the remote
      expect: {says: remote}
    - user: yes
    - user: hmm what have you given me up to now
      expect: {act: ask_history, says: remote}

- name: p1-furong-peckish-did-she-get
  scene: [banana, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong is a bit peckish
      expect: {proposes: banana, to: Furong}
    - user: yes
      expect: {hands_over: banana, to: Furong}
    - user: did Furong get anything off you yet?
      expect: {act: ask_history, says: banana}

- name: p1-scissors-what-did-you-do-put-back
  scene: [scissors, bowl, book]
  turns:
    - user: scissors please
      expect: {says: scissors}
    - user: yes
    - user: hold on, I blinked - what was that you did?
      expect: {act: ask_history, says: scissors}
    - user: ok put them back then
      expect: {act: undo}

- name: p1-parched-have-it-back
  scene: [bottle, book, clock]
  turns:
    - user: my throat is parched
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}
    - user: nope changed my mind, you can have it back
      expect: {act: undo}

- name: p1-fruit-skip-it-then-yes
  scene: [apple, orange, bowl]
  turns:
    - user: I could eat some fruit
      expect: {says: "?"}
    - user: honestly I'll skip it, no need
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p1-look-up-not-bothered-weather
  scene: [laptop, book, cup]
  turns:
    - user: need to look something up online
      expect: {proposes: laptop}
    - user: eh never mind, not bothered anymore
      expect: {act: decline}
    - user: will it rain tomorrow do you reckon
      expect: {act: out_of_scope}

# -- p2: the world the agent keeps ----------------------------------------------------------------
- name: p2-pizza-gone-furong-hungry
  scene: [pizza, hot dog, book, cup]
  users: [host, Furong]
  turns:
    - user: the pizza for me
      expect: {says: pizza}
    - user: yes
    - user: and Furong's hungry too
      expect: {says: hot dog, to: Furong}

- name: p2-one-bottle-furong-too
  scene: [bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: I'm gasping for a drink
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}
    - user: Furong could use a drink as well
      expect: {action: nothing_fits}

- name: p2-skateboard-thats-for-furong
  scene: [skateboard, kite, cup]
  users: [host, Furong]
  turns:
    - user: hand me the skateboard
      expect: {says: skateboard}
    - user: yes
    - user: oh hang on, that's meant for Furong really, she's the skater
      expect: {hands_over: skateboard, to: Furong}

- name: p2-sim-bus-read-furong-instead
  scene: [book, clock, vase]
  users: [host, Furong]
  sim: true
  turns:
    - user: anything to read while I wait for the bus
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book, to: host}
    - user: hmm give it to Furong, I've read it already
      expect: {hands_over: book, to: Furong}
    - user: so where has the book ended up
      expect: {says: Furong}

- name: p2-teddy-back-then-table
  scene: [teddy bear, book, cup]
  turns:
    - user: can the teddy come to me pls
      expect: {says: teddy}
    - user: yes
    - user: hmm no, take the teddy back
      expect: {act: undo}
    - user: so what's over there for the taking now
      expect: {act: ask_table, says: teddy}

- name: p2-hot-chocolate-scratch-then-again
  scene: [cup, bottle, book]
  turns:
    - user: I fancy a hot chocolate
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup}
    - user: scratch that, take the cup back off me
      expect: {act: undo}
    - user: ok no I do want it, the cup please
      expect: {says: cup}

- name: p2-wine-glass-holding-anything
  scene: [wine glass, bottle, book]
  turns:
    - user: grab hold of the wine glass and keep it
      expect: {action: arm, holds: wine glass}
    - user: got anything in that claw of yours?
      expect: {says: wine glass}
    - user: place it back down where you found it
      expect: {action: arm, holds: null}

- name: p2-apple-then-another-fruit
  scene: [apple, banana, book]
  turns:
    - user: the apple, if you would
      expect: {says: apple}
    - user: yes
    - user: still hungry, any more fruit going?
      expect: {proposes: banana}

- name: p2-cake-furong-remote-me-her-lot
  scene: [remote, cake, cup]
  users: [host, Furong]
  turns:
    - user: Furong's having the cake
      expect: {says: cake, to: Furong}
    - user: yes
    - user: me, I'll have the remote
      expect: {says: remote, to: host}
    - user: yes
    - user: what's Furong been handed so far?
      expect: {act: ask_history, says: cake}

# -- p3: a new request while a question is open ---------------------------------------------------
- name: p3-pass-time-then-starving
  scene: [book, sandwich, bowl, vase]
  turns:
    - user: I need something to pass the time
      expect: {proposes: book}
    - user: forget that, I'm starving actually
      expect: {proposes: sandwich}
    - user: yes
      expect: {hands_over: sandwich}

- name: p3-fruit-choice-then-just-the-cup
  scene: [apple, orange, cup, book]
  choice_gap: 10
  turns:
    - user: fruit would be nice
      expect: {asks: true}
    - user: hang on, can I just have the cup
      expect: {says: cup}

- name: p3-sweet-where-is-cake
  scene: [cake, donut, book]
  turns:
    - user: something sweet please
      expect: {says: "?"}
    - user: where's the cake on the table?
      expect: {act: ask_where, says: cake}
    - user: ok the cake then
      expect: {says: cake}

- name: p3-emails-but-furong-drink-first
  scene: [laptop, bottle, book]
  users: [host, Furong]
  turns:
    - user: I have to check my emails
      expect: {proposes: laptop, to: host}
    - user: oh but Furong needs a drink first
      expect: {proposes: bottle, to: Furong}
    - user: yes
      expect: {hands_over: bottle, to: Furong}

- name: p3-hike-no-rain
  scene: [umbrella, backpack, book]
  turns:
    - user: going on a hike this weekend and need to carry my lunch
      expect: {proposes: backpack}
    - user: no, what I need is something for the rain
      expect: {proposes: umbrella}

- name: p3-teeth-what-can-you-do-then-yes
  scene: [toothbrush, cup, book]
  turns:
    - user: my teeth could do with a scrub
      expect: {proposes: toothbrush}
    - user: remind me what you're able to help with
      expect: {act: capabilities}
    - user: ok yes the toothbrush
      expect: {says: toothbrush}

- name: p3-sport-choice-then-furong-birthday
  scene: [baseball bat, tennis racket, cake, cup]
  users: [host, Furong]
  choice_gap: 10
  turns:
    - user: I feel like doing some sport
      expect: {asks: true}
    - user: before that, it's Furong's birthday, she needs something to celebrate with
      expect: {proposes: cake, to: Furong}

# -- p4: several requests in one utterance --------------------------------------------------------
- name: p4-apple-and-banana-for-me
  scene: [apple, banana, orange, cup]
  turns:
    - user: an apple and a banana for me
      expect: {action: propose_plan, says: banana}
    - user: yes
      expect: {action: hand_over}
    - user: what's come my way so far
      expect: {act: ask_history, says: apple}

- name: p4-laptop-mouse-keyboard-commas
  scene: [keyboard, mouse, laptop, book]
  turns:
    - user: laptop, mouse and keyboard pls
      expect: {action: propose_plan, says: keyboard}
    - user: ok
      expect: {action: hand_over}
    - user: which things haven't gone yet
      expect: {act: ask_table, says: book}

- name: p4-bottle-furong-cup-me
  scene: [bottle, cup, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong gets the bottle, I get the cup
      expect: {action: propose_plan, says: bottle}
    - user: yep
      expect: {action: hand_over}
    - user: and Furong, which bit did she end up taking?
      expect: {act: ask_history, says: bottle}

- name: p4-furong-hungry-me-rain
  scene: [umbrella, sandwich, book, vase]
  users: [host, Furong]
  turns:
    - user: Furong's hungry and I'm about to go out in the rain
      expect: {action: propose_plan, says: sandwich}
    - user: yes
      expect: {action: hand_over}

- name: p4-pizza-fork-make-it-spoon
  scene: [fork, spoon, bowl, pizza]
  turns:
    - user: the pizza and a fork please
      expect: {action: propose_plan, says: fork}
    - user: swap the fork for the spoon
      expect: {action: propose_plan, says: spoon}
    - user: yes
      expect: {action: hand_over}
    - user: list what I got please
      expect: {act: ask_history, says: spoon}

- name: p4-teddy-book-book-to-furong
  scene: [teddy bear, book, cup, clock]
  users: [host, Furong]
  turns:
    - user: teddy bear and the book for me
      expect: {action: propose_plan, says: teddy}
    - user: no wait, the book goes to Furong
      expect: {action: propose_plan, says: book}
    - user: yes
      expect: {action: hand_over}
    - user: tell me what Furong got out of that
      expect: {act: ask_history, says: book}

- name: p4-donut-cake-scrap-all
  scene: [donut, cake, cup]
  turns:
    - user: donut and cake please, I'm celebrating
      expect: {action: propose_plan, says: donut}
    - user: nah scrap all that
      expect: {action: cancel}

- name: p4-bowl-then-carrot-then-broccoli
  scene: [carrot, broccoli, bowl, book]
  turns:
    - user: first the bowl, then the carrot, then the broccoli
      expect: {action: propose_plan, says: broccoli}
    - user: yes
      expect: {action: hand_over}
    - user: anything left on the table now or is it bare
      expect: {act: ask_table, says: book}

# -- p5: objects not on the table, misspelt object words ------------------------------------------
- name: p5-phone-charger
  scene: [cell phone, laptop, cup]
  turns:
    - user: can you pass my phone charger
      expect: {says: charger}

- name: p5-towel
  scene: [book, clock, bowl]
  turns:
    - user: chuck me a towel, just got out the shower
      expect: {says: towel}

- name: p5-glass-for-juice-cup
  scene: [cup, book, clock]
  turns:
    - user: I need a glass for my orange juice
      expect: {says: glass, proposes: cup}

- name: p5-suitcase-backpack
  scene: [backpack, book, cup]
  turns:
    - user: I need a suitcase to pack my things for the weekend
      expect: {says: suitcase, proposes: backpack}

- name: p5-chopsticks-fork
  scene: [fork, book, clock]
  turns:
    - user: pass me some chopsticks for my noodles
      expect: {says: chopsticks, proposes: fork}

- name: p5-bananna
  scene: [banana, apple, book]
  turns:
    - user: can i get the bnana
      expect: {says: banana}

- name: p5-frisbe
  scene: [frisbee, kite, cup]
  turns:
    - user: frisbe please
      expect: {says: frisbee}

- name: p5-remot-match
  scene: [remote, book, cup]
  turns:
    - user: pass the remot, the match is on
      expect: {says: remote}

- name: p5-tenis-racket
  scene: [tennis racket, sports ball, cup]
  turns:
    - user: could I have the tenis racket
      expect: {says: racket}

# -- p6: people -------------------------------------------------------------------------------------
- name: p6-furong-read-in-garden
  scene: [book, cup, clock]
  users: [host, Furong]
  turns:
    - user: Furong wants to read out in the garden
      expect: {says: book, to: Furong}

- name: p6-furong-not-eaten-give-her
  scene: [cake, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong skipped lunch, sort her out with something
      expect: {says: cake, to: Furong}

- name: p6-told-furong-about-film
  scene: [remote, book, clock]
  users: [host, Furong]
  turns:
    - user: I told Furong about my favourite film and now I want to watch it
      expect: {says: remote, to: host}

- name: p6-kid-kick-about
  scene: [sports ball, book, cup]
  users: [host, Furong]
  turns:
    - user: my kid's bored and wants to kick something about in the garden
      expect: {says: ball, to: host}

- name: p6-friend-glass-of-wine
  scene: [wine glass, book, clock]
  users: [host, Furong]
  turns:
    - user: a friend's coming over tonight for a glass of wine
      expect: {says: glass, to: host}

- name: p6-boss-wants-report
  scene: [laptop, book, cup]
  users: [host, Furong]
  turns:
    - user: my boss rang, he wants me to send him the report tonight
      expect: {says: laptop, to: host}

- name: p6-cant-find-toothbrush
  scene: [toothbrush, cup, book]
  turns:
    - user: I've looked everywhere for my toothbrush
      expect: {act: request, says: toothbrush}

- name: p6-furong-lost-her-mouse
  scene: [mouse, laptop, cup]
  users: [host, Furong]
  turns:
    - user: Furong lost her mouse, it was right here a second ago
      expect: {to: Furong, says: mouse}

- name: p6-dev-battery-died
  scene: [laptop, bottle, book]
  users: [Lucia, Dev]
  turns:
    - user: Dev has a presentation to finish but his computer died
      expect: {says: laptop, to: Dev}

# -- p7: clear confident requests -----------------------------------------------------------------
- name: p7-hand-me-the-vase
  scene: [vase, book, cup]
  turns:
    - user: pop the vase over to me
      expect: {hands_over: vase}

- name: p7-may-i-have-the-orange
  scene: [orange, bowl, clock]
  turns:
    - user: could you pass me the orange, please?
      expect: {hands_over: orange}

- name: p7-pass-furong-the-mouse
  scene: [mouse, book, cup]
  users: [host, Furong]
  turns:
    - user: pass Furong the mouse
      expect: {hands_over: mouse, to: Furong}

- name: p7-kite-please-then-whats-there
  scene: [kite, cup, remote]
  turns:
    - user: kite please
      expect: {hands_over: kite}
    - user: and what else is left on there?
      expect: {act: ask_table, says: remote}

- name: p7-a-mug
  scene: [cup, book, clock]
  turns:
    - user: a mug please
      expect: {says: cup}

- name: p7-snack-still-asks
  scene: [cake, donut, apple, cup]
  turns:
    - user: I fancy a snack
      expect: {says: "?"}

- name: p7-carry-my-stuff-still-asks
  scene: [backpack, handbag, book]
  turns:
    - user: need something to carry my stuff in
      expect: {says: "?"}
