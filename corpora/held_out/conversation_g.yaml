# Seventh untuned set for issue 14 ("a real conversation"), written on 2026-12-20 before the code
# that handles it and never tuned on: no sentence, threshold or word list is changed to make a
# dialogue here pass. It was written from the issue's wording of the desired behaviour, not from how
# the agent behaves, and its pass rate per point is reported as it comes out. (The first six sets,
# conversation.yaml and conversation_b.yaml to conversation_f.yaml, were used while building and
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
- name: p1-yo-then-what-can-you-do
  scene: [book, scissors, clock, bowl]
  turns:
    - user: yo robot whats up
      expect: {act: greeting}
    - user: so what sort of things can you actually help me with
      expect: {act: capabilities}

- name: p1-good-afternoon-formal
  scene: [vase, cup, remote]
  turns:
    - user: Good afternoon. Lovely weather we're having, isn't it?
      expect: {act: greeting}

- name: p1-what-are-you-for
  scene: [apple, laptop, cup]
  turns:
    - user: remind me what you're good for again?
      expect: {act: capabilities}

- name: p1-tired-eyes-cheers-bye
  scene: [bottle, book, vase]
  turns:
    - user: been staring at screens all day, my throat is so dry
      expect: {proposes: bottle}
    - user: yeah go on
      expect: {hands_over: bottle}
    - user: cheers mate, much appreciated
      expect: {act: thanks}
    - user: ok I'm off to bed, night night
      expect: {act: goodbye}

- name: p1-thank-you-so-much
  scene: [umbrella, clock, cup]
  turns:
    - user: pass me the umbrella
      expect: {says: umbrella}
    - user: oh thank you so much, that's really kind of you
      expect: {act: thanks}

- name: p1-see-ya-tomorrow
  scene: [keyboard, mouse, book]
  turns:
    - user: thats me done for today, see ya tomorrow
      expect: {act: goodbye}

- name: p1-whats-lying-around
  scene: [donut, frisbee, toothbrush, vase]
  turns:
    - user: what have you got lying around on that table
      expect: {act: ask_table, says: toothbrush}

- name: p1-snack-then-whats-remaining
  scene: [banana, cell phone, clock, cup]
  turns:
    - user: my stomach is rumbling a bit
      expect: {proposes: banana}
    - user: yup
      expect: {hands_over: banana}
    - user: ok and whats remaining now
      expect: {act: ask_table, says: clock}

- name: p1-where-did-the-remote-go
  scene: [book, remote, cup, vase]
  turns:
    - user: um where exactly is the remote sitting
      expect: {act: ask_where, says: remote}

- name: p1-is-there-a-fork-anywhere
  scene: [spoon, bowl, clock]
  turns:
    - user: whereabouts on the table would i find a fork
      expect: {act: ask_where, says: fork}

- name: p1-anyone-else-around
  scene: [book, cake, cup]
  users: [host, Furong]
  turns:
    - user: who's sitting around here besides me
      expect: {act: ask_people, says: Furong}

- name: p1-who-do-you-serve
  scene: [bottle, apple, clock]
  users: [Mira, Tom]
  turns:
    - user: which people are you looking after right now?
      expect: {act: ask_people, says: Tom}

- name: p1-what-did-i-get-so-far
  scene: [cup, book, clock, vase]
  turns:
    - user: dying for a coffee rn honestly
      expect: {says: cup}
    - user: yes
    - user: remind me what you've handed me so far
      expect: {act: ask_history, says: cup}

- name: p1-what-did-furong-end-up-with
  scene: [teddy bear, cup, book]
  users: [host, Furong]
  turns:
    - user: Furong wants something soft to cuddle
      expect: {proposes: teddy bear, to: Furong}
    - user: sure
      expect: {hands_over: teddy bear, to: Furong}
    - user: hang on, what did Furong end up getting from you
      expect: {act: ask_history, says: teddy bear}

- name: p1-missed-that-what-happened
  scene: [scissors, bowl, book]
  turns:
    - user: need to snip this thread off my sleeve
      expect: {proposes: scissors}
    - user: ok
      expect: {hands_over: scissors}
    - user: sorry was on the phone, what did you just do?
      expect: {act: ask_history, says: scissors}

- name: p1-take-it-back-changed-mind
  scene: [laptop, book, cup]
  turns:
    - user: my inbox is overflowing, better reply to a few
      expect: {proposes: laptop}
    - user: yes
      expect: {hands_over: laptop}
    - user: nah take that back, I can't face work today
      expect: {act: undo}

- name: p1-undo-last-one
  scene: [cake, book, clock]
  turns:
    - user: fancy something sweet after that dinner
      expect: {proposes: cake}
    - user: mm yes alright, twist my arm
      expect: {hands_over: cake}
    - user: ugh no, undo the last one
      expect: {act: undo}

- name: p1-no-thanks-im-good
  scene: [book, remote, vase]
  turns:
    - user: I'm a bit bored to be honest
      expect: {says: "?"}
    - user: no thanks, I'm good actually
      expect: {act: decline}
    - user: yes
      expect: {action: nothing_pending}

- name: p1-leave-it-then
  scene: [bottle, cup, cake]
  turns:
    - user: I'm parched
    - user: eh, leave it, I'll wait till dinner
      expect: {act: decline}

- name: p1-drive-me-to-work
  scene: [cup, book, apple]
  turns:
    - user: can you drive me to work tomorrow morning
      expect: {act: out_of_scope}

- name: p1-iron-my-shirts
  scene: [tie, book, vase]
  turns:
    - user: would you mind ironing all my shirts
      expect: {act: out_of_scope}

# -- p2: the world the agent keeps ----------------------------------------------------------------
- name: p2-orange-gone-other-fruit
  scene: [orange, apple, book, clock]
  users: [host, Furong]
  turns:
    - user: orange for me pls
      expect: {says: orange}
    - user: yes
    - user: and Furong would like some fruit as well
      expect: {proposes: apple, to: Furong}

- name: p2-only-book-went
  scene: [book, cup, vase]
  users: [host, Furong]
  turns:
    - user: fancy reading a few chapters before I sleep
      expect: {proposes: book}
    - user: yes please
      expect: {hands_over: book}
    - user: oh Furong is after some reading too
      expect: {action: nothing_fits}

- name: p2-actually-that-ones-for-furong
  scene: [sandwich, cup, clock]
  users: [host, Furong]
  turns:
    - user: I'm hungry, anything for lunch?
      expect: {proposes: sandwich}
    - user: yep
      expect: {hands_over: sandwich, to: host}
    - user: actually that one's for Furong, she skipped lunch
      expect: {hands_over: sandwich, to: Furong}
    - user: so what has Furong got now
      expect: {act: ask_history, says: sandwich}

- name: p2-pass-it-on-to-her
  scene: [kite, book, bottle]
  users: [host, Furong]
  turns:
    - user: it's so windy, perfect for flying something
      expect: {proposes: kite}
    - user: ya
      expect: {hands_over: kite}
    - user: let Furong have it instead, she loves that stuff
      expect: {hands_over: kite, to: Furong}

- name: p2-undo-back-on-table
  scene: [toothbrush, cup, book]
  turns:
    - user: I want to brush my teeth
      expect: {says: toothbrush}
    - user: yes
    - user: put it back, I'll do it later
      expect: {act: undo}
    - user: and what do you have out on the table at the moment
      expect: {act: ask_table, says: toothbrush}

- name: p2-whats-in-your-hand
  scene: [clock, book, cup]
  turns:
    - user: lift the clock up and hang on to it
      expect: {action: arm, holds: clock}
    - user: what are you holding right now
      expect: {says: clock}

- name: p2-left-after-two
  scene: [fork, spoon, bowl, book]
  turns:
    - user: gotta have something to slurp this soup with
      expect: {says: spoon}
    - user: yes
    - user: and something to serve it in
      expect: {proposes: bowl}
    - user: yes
      expect: {hands_over: bowl}
    - user: right so which bits haven't been taken yet
      expect: {act: ask_table, says: fork}

- name: p2-undo-then-ask-again
  scene: [remote, book, vase]
  turns:
    - user: theres a match on tv I want to watch
      expect: {proposes: remote}
    - user: yes
      expect: {hands_over: remote}
    - user: hmm no, return that one to the table
      expect: {act: undo}
    - user: actually no, I do want to watch the match
      expect: {proposes: remote}

- name: p2-who-has-the-mug
  scene: [cup, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong wants a hot tea
      expect: {says: cup, to: Furong}
    - user: yes
    - user: did I get anything out of all this?
      expect: {act: ask_history}

# -- p3: a new request while a question is open ---------------------------------------------------
- name: p3-music-then-hungry
  scene: [laptop, pizza, vase, clock]
  turns:
    - user: I wanna put some music on
      expect: {proposes: laptop}
    - user: wait, I'm actually starving, food first
      expect: {proposes: pizza}
    - user: yes
      expect: {hands_over: pizza}

- name: p3-drink-choice-then-read
  scene: [cup, bottle, book, apple]
  choice_gap: 10
  turns:
    - user: need something to drink, throat's scratchy
      expect: {says: "?"}
    - user: oh wait, I'd rather read something first
      expect: {proposes: book}

- name: p3-question-about-people-no-answer
  scene: [donut, book, cup]
  users: [host, Furong]
  turns:
    - user: I could go for something sweet
      expect: {proposes: donut}
    - user: hold up, is anyone else joining us here
      expect: {act: ask_people, says: Furong}

- name: p3-furong-cold-first
  scene: [book, umbrella, cup]
  users: [host, Furong]
  turns:
    - user: could do with some reading material on this flight
      expect: {proposes: book, to: host}
    - user: hold on Furong has to go out in the rain right now
      expect: {proposes: umbrella, to: Furong}
    - user: yes
      expect: {hands_over: umbrella, to: Furong}

- name: p3-open-then-named
  scene: [apple, banana, scissors, book]
  turns:
    - user: i need a healthy snack
    - user: just give me the scissors actually
      expect: {says: scissors}

- name: p3-no-i-need-to-write
  scene: [remote, laptop, cake]
  turns:
    - user: I want to relax on the couch
      expect: {says: "?"}
    - user: no, I have to type up my report
      expect: {proposes: laptop}

- name: p3-where-instead-of-yes
  scene: [bottle, book, clock]
  turns:
    - user: gosh I'm dehydrated after that hike
      expect: {proposes: bottle}
    - user: where is the clock by the way
      expect: {act: ask_where, says: clock}

# -- p4: several requests in one utterance --------------------------------------------------------
- name: p4-bowl-then-fork
  scene: [fork, bowl, spoon, clock]
  turns:
    - user: could you pass me the bowl and then the fork
      expect: {action: propose_plan, says: fork}
    - user: yes
      expect: {action: hand_over}
    - user: what have I got now
      expect: {act: ask_history, says: bowl}

- name: p4-three-items-list
  scene: [keyboard, mouse, laptop, book]
  turns:
    - user: laptop mouse and keyboard for me thx
      expect: {action: propose_plan, says: keyboard}
    - user: sounds good
      expect: {action: hand_over}
    - user: anything left?
      expect: {act: ask_table, says: book}

- name: p4-split-between-us
  scene: [cake, donut, cup, vase]
  users: [host, Furong]
  turns:
    - user: the donut's for me and give Furong the cake
      expect: {action: propose_plan, says: cake}
    - user: yes
      expect: {action: hand_over}
    - user: and Furong, what did she receive
      expect: {act: ask_history, says: cake}

- name: p4-vague-pair
  scene: [bottle, sandwich, book, clock]
  turns:
    - user: I'm hungry and thirsty at the same time
      expect: {action: propose_plan, says: sandwich}
    - user: yes please
      expect: {action: hand_over}

- name: p4-swap-one-part
  scene: [apple, banana, cup, book]
  users: [host, Furong]
  turns:
    - user: Furong gets the book, I'll have the apple
      expect: {action: propose_plan, says: book}
    - user: no, I'd rather have the banana
      expect: {action: propose_plan, says: banana}
    - user: ok
      expect: {action: hand_over}
    - user: so what did I get in the end
      expect: {act: ask_history, says: banana}

- name: p4-change-recipient
  scene: [tennis racket, sports ball, bottle]
  users: [host, Furong]
  turns:
    - user: racket and ball for me please
      expect: {action: propose_plan, says: racket}
    - user: actually the ball is for Furong
      expect: {action: propose_plan, says: Furong}
    - user: yes
      expect: {action: hand_over}
    - user: what's Furong been given
      expect: {act: ask_history, says: ball}

- name: p4-cancel-whole-plan
  scene: [cup, spoon, bowl]
  turns:
    - user: bring the cup and the spoon over
      expect: {action: propose_plan, says: spoon}
    - user: nah forget the lot
      expect: {action: cancel}

- name: p4-both-for-furong
  scene: [orange, bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong should get the orange and the bottle
      expect: {action: propose_plan, says: orange}
    - user: yes
      expect: {action: hand_over}
    - user: anything I didnt notice still on the table
      expect: {act: ask_table, says: book}

# -- p5: objects not on the table, misspelt object words ------------------------------------------
- name: p5-hammer
  scene: [book, vase, cup]
  turns:
    - user: can you get me a hammer, need to hang a picture
      expect: {says: hammer}

- name: p5-towel
  scene: [clock, remote, apple]
  turns:
    - user: I spilled water, pass me a towel quick
      expect: {says: towel}

- name: p5-teapot
  scene: [cup, book, clock]
  turns:
    - user: is there a teapot about, fancy brewing some tea
      expect: {says: teapot}

- name: p5-knife-not-there-scissors
  scene: [scissors, clock, vase]
  turns:
    - user: I need a knife to cut open this bag of rice
      expect: {says: knife, proposes: scissors}

- name: p5-pen-absent
  scene: [book, cup, bowl]
  turns:
    - user: got a pen I could borrow?
      expect: {says: pen}

- name: p5-umbrela
  scene: [umbrella, book, cup]
  turns:
    - user: pass the umbrela pls
      expect: {says: umbrella}

- name: p5-scisors
  scene: [scissors, cup, vase, clock]
  turns:
    - user: scisors over here pls
      expect: {says: scissors}

- name: p5-tooth-brush-typo
  scene: [toothbrush, book, apple]
  turns:
    - user: hand me the toothbrsh
      expect: {says: toothbrush}

- name: p5-brocoli
  scene: [broccoli, carrot, book, clock]
  turns:
    - user: brocoli on my plate would be nice, hand it over
      expect: {says: broccoli}

- name: p5-pillow-then-what
  scene: [teddy bear, book, cup]
  turns:
    - user: fetch me a pillow
      expect: {says: pillow}
    - user: hm, so what is there then
      expect: {act: ask_table, says: book}

# -- p6: people -------------------------------------------------------------------------------------
- name: p6-she-is-cold
  scene: [cup, book, vase]
  users: [host, Furong]
  turns:
    - user: Furong looks frozen, she'd love a warm drink
      expect: {says: cup, to: Furong}

- name: p6-daughter-drawing
  scene: [book, scissors, bowl]
  users: [host, Furong]
  turns:
    - user: my daughter wants to cut out paper shapes
      expect: {proposes: scissors, to: host}

- name: p6-friend-birthday
  scene: [cake, cup, clock]
  users: [host, Furong]
  turns:
    - user: a friend of mine is coming round for her birthday, I need something to give her
      expect: {proposes: cake, to: host}

- name: p6-he-is-thirsty-kai
  scene: [bottle, book, clock]
  users: [Lea, Kai]
  turns:
    - user: Kai just got back from football and he's really thirsty
      expect: {proposes: bottle, to: Kai}

- name: p6-her-book-mine-pronoun
  scene: [book, apple, cup]
  users: [host, Furong]
  turns:
    - user: I told Furong about this book, I want to read it myself first
      expect: {says: book, to: host}

- name: p6-furong-pale-then-sister
  scene: [apple, book, bottle]
  users: [host, Furong]
  turns:
    - user: Furong hasn't eaten since breakfast, she looks pale
      expect: {proposes: apple, to: Furong}
    - user: yes do that
      expect: {hands_over: apple, to: Furong}
    - user: my sister just rang, she wants me to read her a story over the phone
      expect: {proposes: book, to: host}

- name: p6-lost-my-phone
  scene: [cell phone, book, cup]
  turns:
    - user: argh I've lost my phone again
      expect: {act: request, says: phone}

- name: p6-furong-cant-find-remote
  scene: [remote, book, vase]
  users: [host, Furong]
  turns:
    - user: Furong can't find the remote anywhere
      expect: {to: Furong, says: remote}

- name: p6-neighbour-kid-ball
  scene: [sports ball, cup, book]
  users: [host, Furong]
  turns:
    - user: the neighbours' kid wants something to kick about
      expect: {to: host, says: ball}

# -- p7: clear confident requests -----------------------------------------------------------------
- name: p7-just-the-vase
  scene: [vase, book, cup]
  turns:
    - user: give me the vase
      expect: {hands_over: vase}

- name: p7-could-i-have-carrot
  scene: [carrot, clock, bowl]
  turns:
    - user: carrot over here when you've got a sec
      expect: {hands_over: carrot}

- name: p7-mouse-to-furong
  scene: [mouse, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong needs the mouse, hand it to her
      expect: {hands_over: mouse, to: Furong}

- name: p7-glass-then-thanks
  scene: [wine glass, book, vase]
  turns:
    - user: wine glass please
      expect: {hands_over: wine glass}
    - user: lovely thanks
      expect: {act: thanks}

- name: p7-two-fruits-asks
  scene: [apple, banana, book, clock]
  turns:
    - user: give me a fruit
      expect: {says: "?"}

- name: p7-vague-bored-asks
  scene: [frisbee, sports ball, kite, book]
  turns:
    - user: i wanna play outside
      expect: {says: "?"}
