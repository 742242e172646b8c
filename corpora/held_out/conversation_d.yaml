# Fourth untuned set for issue 14 ("a real conversation"), written on 2026-12-20 before the code
# that handles it and never tuned on: no sentence, threshold or word list is changed to make a
# dialogue here pass. It was written from the issue's wording of the desired behaviour, not from how
# the agent behaves, and its pass rate per point is reported as it comes out. (The first three sets,
# conversation.yaml, conversation_b.yaml and conversation_c.yaml, were looked at while building and
# count as seen.)
# Names start with the issue's point: p1 dialogue acts, p2 the world the agent keeps, p3 a new
# request while a question is open, p4 several requests at once (a plan confirmed once), p5 objects
# not on the table and misspelt object words, p6 people (who a pronoun means, someone not at the
# table, lost or missing objects), p7 a clear confident request handed over without asking.
# Expectations state only what the issue demands: where the agent may either propose or hand over
# a named object, only `says` (the object's name in the reply) is checked; `says: "?"` means the
# agent asks (a proposal or a choice question) rather than acting; a turn without `expect` is
# left to the agent.
# Written as different people talk: casual, clipped, polite, rambling, typos, with and without
# punctuation.

# -- p1: dialogue acts ----------------------------------------------------------------------------
- name: p1-hiya-then-a-coffee
  scene: [cup, clock, book]
  turns:
    - user: hiya there!
      expect: {act: greeting}
    - user: could murder a coffee right now
      expect: {says: cup}

- name: p1-good-afternoon-what-can-you-manage
  scene: [vase, remote, apple]
  turns:
    - user: alright robot, afternoon
      expect: {act: greeting}
    - user: what sort of things are you able to do for me
      expect: {act: capabilities}

- name: p1-what-are-you-for-then-station
  scene: [laptop, cup, book]
  turns:
    - user: so what's your deal, what jobs do you do?
      expect: {act: capabilities}
    - user: can you book me a train ticket to Leeds
      expect: {act: out_of_scope}

- name: p1-washing-up
  scene: [bowl, fork, spoon]
  turns:
    - user: would you mind washing up the dishes after dinner
      expect: {act: out_of_scope}

- name: p1-teeth-cheers-night
  scene: [toothbrush, cup, book]
  turns:
    - user: my teeth feel gross, I should clean them before bed
      expect: {proposes: toothbrush}
    - user: yep
      expect: {hands_over: toothbrush}
    - user: cheers mate, that's champion
      expect: {act: thanks}
    - user: right, bedtime for me. sleep well
      expect: {act: goodbye}

- name: p1-bucketing-down-star
  scene: [umbrella, book, clock]
  turns:
    - user: it's bucketing down outside and I have to nip to the shop
      expect: {proposes: umbrella}
    - user: yes, please do
      expect: {hands_over: umbrella}
    - user: oh you're a gem, thanks a lot
      expect: {act: thanks}

- name: p1-desk-whats-around-where-mouse
  scene: [mouse, keyboard, laptop, cup]
  turns:
    - user: remind me what's lying around on the table
      expect: {act: ask_table, says: keyboard}
    - user: is the mouse to my left or my right?
      expect: {act: ask_where, says: mouse}

- name: p1-banana-what-else
  scene: [banana, teddy bear, bottle]
  turns:
    - user: a banana would be nice
      expect: {says: banana}
    - user: what other stuff is over there?
      expect: {act: ask_table, says: teddy bear}

- name: p1-where-would-i-find-pizza
  scene: [hot dog, cup, book]
  turns:
    - user: where on the table would I find the pizza
      expect: {act: ask_where, says: pizza}

- name: p1-who-else-then-leave
  scene: [cup, vase, apple]
  users: [host, Furong]
  turns:
    - user: who else is about at the moment?
      expect: {act: ask_people, says: Furong}
    - user: ok that's everything, see ya
      expect: {act: goodbye}

- name: p1-anybody-with-me
  scene: [clock, bowl, book]
  users: [Priya, Tom]
  turns:
    - user: hey is anybody else sitting here with me
      expect: {act: ask_people, says: Tom}

- name: p1-room-for-sweet-history
  scene: [cake, spoon, book, clock]
  turns:
    - user: I've saved room for something sweet after dinner
      expect: {proposes: cake}
    - user: yes go on
      expect: {hands_over: cake}
    - user: what have I had from you today
      expect: {act: ask_history, says: cake}

- name: p1-ring-mum-what-did-you-do
  scene: [cell phone, book, bowl]
  users: [host, Furong]
  turns:
    - user: Furong wants to ring her mum
      expect: {proposes: cell phone, to: Furong}
    - user: yes
      expect: {hands_over: cell phone, to: Furong}
    - user: sorry, I missed that, what was it you did?
      expect: {act: ask_history, says: phone}

- name: p1-gale-take-that-back
  scene: [kite, frisbee, book]
  turns:
    - user: it's blowing a gale, perfect weather for flying something
      expect: {proposes: kite}
    - user: yes
      expect: {hands_over: kite}
    - user: ugh, can you have that back off me please
      expect: {act: undo}
    - user: so what's up for grabs on the table now?
      expect: {act: ask_table, says: kite}

- name: p1-cuddly-put-it-back
  scene: [teddy bear, cup, clock]
  turns:
    - user: the little one needs something cuddly to fall asleep with
      expect: {proposes: teddy bear, to: host}
    - user: yes
      expect: {hands_over: teddy bear}
    - user: hm, reverse that please
      expect: {act: undo}

- name: p1-parched-no-thanks
  scene: [bottle, cup, wine glass]
  turns:
    - user: my throat's dry as anything
      expect: {says: "?"}
    - user: on second thoughts I'm alright, leave it
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p1-peckish-dont-bother
  scene: [sandwich, apple, book]
  turns:
    - user: bit peckish
      expect: {says: "?"}
    - user: ah don't bother, I'll wait for dinner
      expect: {act: decline}

# -- p2: the world the agent keeps ----------------------------------------------------------------
- name: p2-orange-gone-fruit-for-furong
  scene: [orange, apple, cup, book]
  users: [host, Furong]
  turns:
    - user: I'll have that orange
      expect: {says: orange}
    - user: yes
    - user: Furong fancies a piece of fruit as well
      expect: {says: apple, to: Furong}

- name: p2-long-flight-let-furong-have-it
  scene: [book, remote, clock]
  users: [host, Furong]
  turns:
    - user: I've got a long flight tomorrow and nothing to do on it
      expect: {proposes: book, to: host}
    - user: yes
      expect: {hands_over: book, to: host, holds: null}
    - user: hmm no, let Furong have it instead
      expect: {hands_over: book, to: Furong}

- name: p2-sim-hot-drink-to-furong
  scene: [cup, book, vase]
  users: [host, Furong]
  sim: true
  turns:
    - user: I could go for a hot drink
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup, to: host}
    - user: give that to Furong instead, she's cold
      expect: {hands_over: cup, to: Furong}
    - user: and what's Furong got from you?
      expect: {act: ask_history, says: cup}

- name: p2-coupons-back-on-table
  scene: [scissors, vase, apple]
  turns:
    - user: gotta clip a few coupons from the newspaper
      expect: {proposes: scissors}
    - user: sure
      expect: {hands_over: scissors}
    - user: no no, put them back on the table
      expect: {act: undo}
    - user: which things are back on the table, then?
      expect: {act: ask_table, says: scissors}

- name: p2-emails-not-yet-then-ready
  scene: [laptop, mouse, book]
  turns:
    - user: I should answer my emails
      expect: {proposes: laptop}
    - user: ok
      expect: {hands_over: laptop}
    - user: hmm, too early for that, take it back
      expect: {act: undo}
    - user: right, now I'm ready to do the emails
      expect: {proposes: laptop}

- name: p2-clock-in-hand
  scene: [clock, cup, bowl]
  turns:
    - user: could you pick the clock up for a sec
      expect: {holds: clock}
    - user: what's in your hand right now?
      expect: {says: clock}

- name: p2-sandwich-then-food-for-furong
  scene: [sandwich, pizza, book, clock]
  users: [host, Furong]
  turns:
    - user: the sandwich for me
      expect: {says: sandwich}
    - user: yes
    - user: and Furong needs something to eat too
      expect: {says: pizza, to: Furong}
    - user: yes
    - user: what did each of us get in the end
      expect: {act: ask_history, says: pizza}

- name: p2-shopping-handbag-remind-me
  scene: [tie, handbag, book]
  users: [host, Furong]
  turns:
    - user: Furong is off shopping in town this afternoon
      expect: {proposes: handbag, to: Furong}
    - user: yes
      expect: {hands_over: handbag, to: Furong}
    - user: which thing went to Furong again?
      expect: {act: ask_history, says: handbag}
    - user: and me? did I get anything
      expect: {act: ask_history}

# -- p3: a new request while a question is open ---------------------------------------------------
- name: p3-football-then-shivering
  scene: [remote, umbrella, cup, book]
  turns:
    - user: I want to catch the football on tv tonight
      expect: {proposes: remote}
    - user: wait, first I need something warm to drink, I'm shivering
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup}

- name: p3-cutlery-choice-then-thread
  scene: [fork, spoon, scissors, cup]
  choice_gap: 10
  turns:
    - user: need cutlery for my lunch
      expect: {asks: true}
    - user: hang on, first I have to snip a loose thread off my shirt
      expect: {proposes: scissors}

- name: p3-sugary-where-apple
  scene: [donut, cup, apple]
  turns:
    - user: I'd love a sugary treat
      expect: {proposes: donut}
    - user: and whereabouts is the apple?
      expect: {act: ask_where, says: apple}
    - user: ok fine, yes the donut
      expect: {says: donut}

- name: p3-beach-who-is-joining
  scene: [frisbee, book, clock]
  users: [host, Furong]
  turns:
    - user: let's play catch down on the beach
      expect: {proposes: frisbee}
    - user: who's joining us, by the way?
      expect: {act: ask_people, says: Furong}

- name: p3-bedtime-read-then-furong-fruit
  scene: [teddy bear, banana, book]
  users: [host, Furong]
  turns:
    - user: I fancy a chapter or two before lights out
      expect: {proposes: book, to: host}
    - user: before that, Furong said she wants some fruit
      expect: {says: banana, to: Furong}

- name: p3-notes-no-thirsty
  scene: [keyboard, cup, bottle, book]
  turns:
    - user: my lecture notes are all handwritten, I want to get them typed
      expect: {proposes: keyboard}
    - user: nope, what I really want is something to drink
      expect: {proposes: [bottle, cup]}

- name: p3-rabbit-cake-question
  scene: [carrot, cake, book, vase]
  turns:
    - user: time to feed my rabbit
      expect: {proposes: carrot}
    - user: hmm, is the cake still on the table?
      expect: {says: cake}
    - user: ok yes, the carrot
      expect: {says: carrot}

- name: p3-pet-choice-then-furong-tea
  scene: [cat, dog, book, cup]
  users: [host, Furong]
  choice_gap: 10
  turns:
    - user: I'd like a furry pet to cuddle
      expect: {asks: true}
    - user: one sec, Furong's asking for a cup of tea
      expect: {says: cup, to: Furong}

# -- p4: several requests in one utterance --------------------------------------------------------
- name: p4-cereal-spoon-and-bowl
  scene: [spoon, bowl, fork, book]
  turns:
    - user: could I have the spoon and a bowl, I'm having cereal
      expect: {action: propose_plan, says: bowl}
    - user: yes
      expect: {action: hand_over}
    - user: run me through what I got off you
      expect: {act: ask_history, says: spoon}

- name: p4-furong-desk-setup
  scene: [laptop, mouse, keyboard, cup]
  users: [host, Furong]
  turns:
    - user: Furong needs the laptop, the mouse and the keyboard
      expect: {action: propose_plan, says: keyboard}
    - user: yep all three
      expect: {action: hand_over}
    - user: so which bits has Furong got now
      expect: {act: ask_history, says: mouse}

- name: p4-book-furong-remote-me
  scene: [book, clock, remote, vase]
  users: [host, Furong]
  turns:
    - user: book for Furong, remote for me
      expect: {action: propose_plan, says: remote}
    - user: go on then
      expect: {action: hand_over}
    - user: so who ended up with the book?
      expect: {act: ask_history, says: Furong}

- name: p4-cup-banana-make-it-apple
  scene: [cup, bottle, apple, banana]
  turns:
    - user: I'll take the cup and a banana
      expect: {action: propose_plan, says: banana}
    - user: not the banana, make it the apple
      expect: {action: propose_plan, says: apple}
    - user: yes
      expect: {action: hand_over}
    - user: what did I end up with
      expect: {act: ask_history, says: apple}

- name: p4-cake-goes-to-furong
  scene: [scissors, book, cake]
  users: [host, Furong]
  turns:
    - user: scissors and cake for me please
      expect: {action: propose_plan, says: cake}
    - user: no, the cake should go to Furong
      expect: {action: propose_plan, says: Furong}
    - user: perfect, yes
      expect: {action: hand_over}
    - user: what's Furong ended up with?
      expect: {act: ask_history, says: cake}

- name: p4-comma-list-clipped
  scene: [fork, spoon, bowl, cup, clock]
  turns:
    - user: fork,spoon and bowl pls
      expect: {action: propose_plan, says: spoon}
    - user: yes
      expect: {action: hand_over}
    - user: whats still there
      expect: {act: ask_table, says: clock}

- name: p4-furong-reads-i-drink
  scene: [umbrella, bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong wants to read and I need a drink of water
      expect: {action: propose_plan, says: bottle}
    - user: yes
      expect: {action: hand_over}

- name: p4-baseball-none-of-it
  scene: [baseball bat, baseball glove, sports ball, cup]
  turns:
    - user: the bat and the glove please, we're playing baseball
      expect: {action: propose_plan, says: glove}
    - user: no thanks, I don't want any of that anymore
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p4-sim-banana-then-apple
  scene: [apple, banana, cup]
  sim: true
  turns:
    - user: give me the banana and then the apple
      expect: {action: propose_plan, says: apple}
    - user: yes
      expect: {action: hand_over}
    - user: what's been handed to me so far
      expect: {act: ask_history, says: banana, holds: null}

# -- p5: objects not on the table, misspelt object words ------------------------------------------
- name: p5-hammer
  scene: [cake, teddy bear, vase]
  turns:
    - user: I need a hammer for this nail
      expect: {says: hammer}

- name: p5-reading-glasses
  scene: [book, clock, remote]
  turns:
    - user: bring me my reading glasses please
      expect: {says: glasses}

- name: p5-steak-knife-fork
  scene: [fork, bowl, book]
  turns:
    - user: I need a knife to eat my steak
      expect: {says: knife, proposes: fork}

- name: p5-pillow-for-nap
  scene: [scissors, book, clock]
  turns:
    - user: I want a pillow for a quick nap
      expect: {says: pillow}

- name: p5-sun-hat-umbrella
  scene: [umbrella, cup, keyboard]
  turns:
    - user: I need a sun hat, it's blazing out there
      expect: {says: hat, proposes: umbrella}

- name: p5-scizzors
  scene: [scissors, cup, book]
  turns:
    - user: can you pass the scizzors
      expect: {says: scissors}

- name: p5-umbrlla
  scene: [umbrella, handbag, clock]
  turns:
    - user: umbrlla please its raining
      expect: {says: umbrella}

- name: p5-lapptop
  scene: [laptop, remote, cup]
  turns:
    - user: I need my lapptop for a meeting
      expect: {says: laptop}

- name: p5-tootbrush
  scene: [toothbrush, cup, bowl]
  turns:
    - user: giv me the tootbrush
      expect: {says: toothbrush}

- name: p5-brocolli
  scene: [broccoli, pizza, book]
  turns:
    - user: Some brocolli on the side would be good.
      expect: {says: broccoli}

# -- p6: people -------------------------------------------------------------------------------------
- name: p6-furong-hands-freezing-tea
  scene: [cup, book, vase]
  users: [host, Furong]
  turns:
    - user: Furong says her hands are freezing, she'd love a hot tea
      expect: {says: cup, to: Furong}

- name: p6-furong-walking-home-rain
  scene: [umbrella, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong is walking home in the rain, can you give her something for it
      expect: {proposes: umbrella, to: Furong}

- name: p6-furong-reckons-i-watch-telly
  scene: [book, remote, cup]
  users: [host, Furong]
  turns:
    - user: Furong reckons I watch too much telly but pass me the remote anyway
      expect: {says: remote, to: host}

- name: p6-daughter-garden
  scene: [frisbee, teddy bear, cup]
  users: [host, Furong]
  turns:
    - user: my daughter is desperate for something she can toss around outside
      expect: {proposes: frisbee, to: host}

- name: p6-friend-turning-thirty
  scene: [cake, vase, book]
  users: [host, Furong]
  turns:
    - user: a friend of mine turns thirty today and I want to celebrate with him
      expect: {proposes: cake, to: host}

- name: p6-cant-find-my-phone
  scene: [cell phone, remote, book]
  turns:
    - user: ugh, my mobile's gone missing again, I had it a minute ago
      expect: {says: phone}

- name: p6-furong-dropped-spoon
  scene: [spoon, fork, bowl]
  users: [host, Furong]
  turns:
    - user: Furong dropped her spoon on the floor
      expect: {says: spoon, to: Furong}

- name: p6-kenji-left-racket
  scene: [tennis racket, sports ball, book]
  users: [host, Furong, Kenji]
  turns:
    - user: Kenji's got tennis in an hour and he left his racket at home
      expect: {says: racket, to: Kenji}

- name: p6-brother-reader-then-furong-bus
  scene: [book, clock, bottle]
  users: [host, Furong]
  turns:
    - user: my brother is visiting and he's a big reader
      expect: {proposes: book, to: host}
    - user: yes
      expect: {hands_over: book, to: host}
    - user: Furong keeps missing her bus, she should keep an eye on the time
      expect: {says: clock, to: Furong}

# -- p7: clear confident requests -----------------------------------------------------------------
- name: p7-pass-the-scissors
  scene: [scissors, cup, apple]
  turns:
    - user: pass the scissors
      expect: {hands_over: scissors}

- name: p7-take-the-teddy-bear
  scene: [teddy bear, clock, book]
  turns:
    - user: I'll take the teddy bear please
      expect: {hands_over: teddy bear}

- name: p7-toothbrush-to-furong
  scene: [toothbrush, cup, vase]
  users: [host, Furong]
  turns:
    - user: the toothbrush to Furong please
      expect: {hands_over: toothbrush, to: Furong}

- name: p7-pizza-then-lovely
  scene: [pizza, bowl, book]
  turns:
    - user: pizza over here please
      expect: {hands_over: pizza}
    - user: lovely stuff, ta
      expect: {act: thanks}

- name: p7-could-i-get-a-mug
  scene: [cup, fork, book]
  turns:
    - user: any chance of a mug
      expect: {says: cup}

- name: p7-something-to-drink-asks
  scene: [cup, bottle, wine glass, book]
  turns:
    - user: some liquid refreshment wouldn't go amiss
      expect: {says: "?"}

- name: p7-the-bag-two-fit
  scene: [backpack, handbag, clock]
  turns:
    - user: hand me the bag
      expect: {says: "?"}

- name: p7-so-bored-asks
  scene: [book, remote, kite, clock]
  turns:
    - user: nothing to do and it's only noon, ugh
      expect: {says: "?"}
