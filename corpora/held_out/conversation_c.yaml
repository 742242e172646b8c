# Third untuned set for issue 14 ("a real conversation"), written on 2026-12-19 before the code
# that handles it and never tuned on: no sentence, threshold or word list is changed to make a
# dialogue here pass. It was written from the issue's wording of the desired behaviour, not from how
# the agent behaves, and its pass rate per point is reported as it comes out. (The first two sets,
# conversation.yaml and conversation_b.yaml, were looked at while building and count as seen.)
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
- name: p1-heya-then-train-read
  scene: [book, cup, remote]
  turns:
    - user: heya robot, morning
      expect: {act: greeting}
    - user: got anything I could read on the train
      expect: {proposes: book}

- name: p1-evening-whats-your-job
  scene: [remote, apple, book]
  turns:
    - user: evening, mr robot!
      expect: {act: greeting}
    - user: whats your job here exactly
      expect: {act: capabilities}

- name: p1-ribbon-then-ta
  scene: [scissors, book, bowl]
  turns:
    - user: I've got to trim this ribbon for the present
      expect: {proposes: scissors}
    - user: yes please
      expect: {hands_over: scissors}
    - user: ta very much, lifesaver
      expect: {act: thanks}

- name: p1-heading-out
  scene: [cup, book, remote]
  turns:
    - user: right, I'm heading out, catch you later
      expect: {act: goodbye}

- name: p1-pleasant-evening
  scene: [bowl, spoon, clock]
  turns:
    - user: Goodbye, and have a pleasant evening.
      expect: {act: goodbye}

- name: p1-new-here
  scene: [laptop, cup, book]
  turns:
    - user: I'm new here, how do you help people?
      expect: {act: capabilities}

- name: p1-pick-from
  scene: [frisbee, donut, scissors]
  turns:
    - user: so which things are there for me to pick from?
      expect: {act: ask_table, says: donut}

- name: p1-tea-then-leftovers
  scene: [cup, fork, clock]
  turns:
    - user: time for my morning tea
      expect: {proposes: cup}
    - user: yes
      expect: {hands_over: cup}
    - user: anything else still over there?
      expect: {act: ask_table, says: fork}

- name: p1-spoon-where
  scene: [spoon, bowl, cup, book]
  turns:
    - user: spoon - where is it?
      expect: {act: ask_where, says: spoon}

- name: p1-where-kite-not-there
  scene: [book, cup, clock]
  turns:
    - user: kite - which side of the table is it on?
      expect: {act: ask_where, says: kite}

- name: p1-who-at-the-table
  scene: [bottle, book, cup]
  users: [host, Furong]
  turns:
    - user: who have we got at the table today
      expect: {act: ask_people, says: Furong}

- name: p1-on-my-own
  scene: [apple, book, cup]
  users: [Lena, Omar]
  turns:
    - user: am I on my own here or is someone with me?
      expect: {act: ask_people, says: Omar}

- name: p1-furong-no-drink-history
  scene: [bottle, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong hasn't had a thing to drink all afternoon
      expect: {proposes: bottle, to: Furong}
    - user: yes
      expect: {hands_over: bottle, to: Furong}
    - user: what's Furong had from you so far
      expect: {act: ask_history, says: bottle}

- name: p1-news-wasnt-looking
  scene: [remote, laptop, bowl]
  turns:
    - user: I want to watch the news on telly
      expect: {proposes: remote}
    - user: ok
      expect: {hands_over: remote}
    - user: sorry I wasn't looking, what did you do just now
      expect: {act: ask_history, says: remote}

- name: p1-rain-put-it-back
  scene: [umbrella, cup, book]
  turns:
    - user: looks like rain later when I walk home
      expect: {proposes: umbrella}
    - user: yes
      expect: {hands_over: umbrella}
    - user: hmm no, set it back down please
      expect: {act: undo}

- name: p1-treat-diet
  scene: [cake, book, clock]
  turns:
    - user: I fancy a little treat
      expect: {proposes: cake}
    - user: nah, forget it, I'm on a diet
      expect: {act: decline}
    - user: ok
      expect: {action: nothing_pending}

- name: p1-drink-on-reflection
  scene: [bottle, cup, book]
  turns:
    - user: fancy a drink actually
    - user: hmm, on reflection I'll pass
      expect: {act: decline}

- name: p1-cook-dinner
  scene: [pizza, fork, bowl]
  turns:
    - user: can you cook me a three course dinner tonight
      expect: {act: out_of_scope}

- name: p1-mow-the-lawn
  scene: [vase, cup, book]
  turns:
    - user: could you mow the lawn this afternoon
      expect: {act: out_of_scope}

# -- p2: the world the agent keeps ----------------------------------------------------------------
- name: p2-apple-gone-banana-for-furong
  scene: [apple, banana, book, clock]
  users: [host, Furong]
  turns:
    - user: apple for me please
      expect: {hands_over: apple, to: host}
    - user: now some fruit for Furong
      expect: {proposes: banana, to: Furong}

- name: p2-no-second-snack
  scene: [donut, book, cup]
  users: [host, Furong]
  turns:
    - user: I need a sugar fix
      expect: {proposes: donut}
    - user: yes
      expect: {hands_over: donut}
    - user: Furong could do with a sugar fix too
      expect: {action: nothing_fits}

- name: p2-novel-on-to-furong
  scene: [book, vase, cup]
  users: [host, Furong]
  turns:
    - user: I'd quite like a novel to read
      expect: {proposes: book}
    - user: yes
      expect: {hands_over: book, to: host}
    - user: on second thought give it to Furong, she'll enjoy it more
      expect: {hands_over: book, to: Furong}

- name: p2-sim-run-then-furong
  scene: [bottle, book, clock]
  users: [host, Furong]
  sim: true
  turns:
    - user: so thirsty after my run
      expect: {proposes: bottle}
    - user: yep
      expect: {hands_over: bottle, to: host}
    - user: Furong needs it more than me, pass it over to her
      expect: {hands_over: bottle, to: Furong}

- name: p2-slides-scrap-that
  scene: [laptop, book, clock]
  turns:
    - user: I have to finish my slides for tomorrow
      expect: {proposes: laptop}
    - user: yes
      expect: {hands_over: laptop}
    - user: ah scrap that, put the laptop back down
      expect: {act: undo}
    - user: so what's sitting on the table at this point
      expect: {act: ask_table, says: laptop}

- name: p2-parcel-undo-then-tape
  scene: [scissors, book, cup]
  turns:
    - user: need to open this parcel
      expect: {proposes: scissors}
    - user: yes
      expect: {hands_over: scissors}
    - user: undo that, please
      expect: {act: undo}
    - user: oh actually I do need to cut through the tape
      expect: {proposes: scissors}

- name: p2-in-the-gripper
  scene: [vase, book, cup]
  turns:
    - user: lift the vase off the table
      expect: {action: arm, holds: vase}
    - user: so what have you got in your gripper?
      expect: {says: vase}

- name: p2-who-got-the-cake
  scene: [cake, book, cup]
  users: [host, Furong]
  turns:
    - user: it's Furong's birthday, get her something sweet
      expect: {proposes: cake, to: Furong}
    - user: yes
      expect: {hands_over: cake, to: Furong}
    - user: and I'd enjoy a bit of reading myself
      expect: {proposes: book, to: host}
    - user: yes
      expect: {hands_over: book, to: host}
    - user: who got the cake in the end?
      expect: {act: ask_history, says: Furong}

# -- p3: a new request while a question is open ---------------------------------------------------
- name: p3-story-then-thirsty
  scene: [book, bottle, clock, vase]
  turns:
    - user: I want to unwind with a good story
      expect: {proposes: book}
    - user: oh actually I'm really thirsty first
      expect: {proposes: bottle}
    - user: yes
      expect: {hands_over: bottle}

- name: p3-fruit-choice-then-boss
  scene: [apple, banana, laptop, cup]
  choice_gap: 10
  turns:
    - user: I'm after a piece of fruit
      expect: {asks: true}
    - user: hold on, I must write to my boss first
      expect: {proposes: laptop}
    - user: yes
      expect: {hands_over: laptop}

- name: p3-furong-starving-first
  scene: [book, sandwich, clock]
  users: [host, Furong]
  turns:
    - user: got something for me to read?
      expect: {proposes: book, to: host}
    - user: oh and Furong is starving, sort her out first
      expect: {proposes: sandwich, to: Furong}

- name: p3-desert-then-the-book
  scene: [cup, bottle, remote, book]
  turns:
    - user: ugh, my mouth is like a desert
    - user: actually just pass me the book
      expect: {says: book}

- name: p3-question-is-no-answer
  scene: [cake, book, cup]
  turns:
    - user: something sweet would be lovely
      expect: {proposes: cake}
    - user: hmm, what are my other options on the table?
      expect: {act: ask_table, says: book}

- name: p3-no-rather-a-snack
  scene: [book, apple, cup]
  turns:
    - user: I need to kill some time while I wait
      expect: {proposes: book}
    - user: no, I'd rather have a snack
      expect: {proposes: apple}

- name: p3-park-choice-then-furong
  scene: [kite, frisbee, book, bottle]
  users: [host, Furong]
  choice_gap: 10
  turns:
    - user: let's go have some fun outdoors in the park
      expect: {asks: true}
    - user: Furong just told me she's thirsty
      expect: {proposes: bottle, to: Furong}

# -- p4: several requests in one utterance --------------------------------------------------------
- name: p4-fork-and-spoon
  scene: [fork, spoon, bowl, book]
  turns:
    - user: can I get the fork and the spoon
      expect: {action: propose_plan, says: spoon}
    - user: yes
      expect: {action: hand_over}
    - user: tell me what I've been given
      expect: {act: ask_history, says: fork}

- name: p4-three-clipped
  scene: [cup, bowl, spoon, clock]
  turns:
    - user: bowl, spoon, cup - all for me pls
      expect: {action: propose_plan, says: bowl}
    - user: go for it
      expect: {action: hand_over}
    - user: and now, what's left over there
      expect: {act: ask_table, says: clock}

- name: p4-laptop-me-mouse-furong
  scene: [laptop, mouse, book, vase]
  users: [host, Furong]
  turns:
    - user: the laptop for me, and Furong gets the mouse
      expect: {action: propose_plan, says: mouse}
    - user: yes
      expect: {action: hand_over}
    - user: has Furong been handed anything yet?
      expect: {act: ask_history, says: mouse}

- name: p4-rain-and-reading
  scene: [umbrella, book, cake, clock]
  users: [host, Furong]
  turns:
    - user: Furong is off out in the rain and I want something to read
      expect: {action: propose_plan, says: umbrella}
    - user: yes please
      expect: {action: hand_over}
    - user: smashing, thank you kindly
      expect: {act: thanks}

- name: p4-furong-orange-instead
  scene: [apple, orange, book, cup]
  users: [host, Furong]
  turns:
    - user: an apple for Furong and the book for me
      expect: {action: propose_plan, says: apple}
    - user: no, give Furong the orange
      expect: {action: propose_plan, says: orange}
    - user: yes
      expect: {action: hand_over}
    - user: and which fruit went to Furong?
      expect: {act: ask_history, says: orange}

- name: p4-not-the-spoon
  scene: [spoon, fork, bowl, cup]
  turns:
    - user: the bowl and the spoon please
      expect: {action: propose_plan, says: spoon}
    - user: not the spoon, the fork
      expect: {action: propose_plan, says: fork}
    - user: yes
      expect: {action: hand_over}
    - user: so what have you passed me?
      expect: {act: ask_history, says: bowl}

- name: p4-racket-and-ball-forget-it
  scene: [tennis racket, sports ball, cup, book]
  turns:
    - user: I'll take the racket and the ball
      expect: {action: propose_plan, says: racket}
    - user: actually forget both of them
      expect: {action: cancel}

- name: p4-sim-cup-then-bowl
  scene: [cup, bowl, book]
  sim: true
  turns:
    - user: could you pass the cup and after that the bowl
      expect: {action: propose_plan, says: bowl}
    - user: yes
      expect: {action: hand_over}
    - user: after all that, what is there left on the table
      expect: {act: ask_table, says: book}

# -- p5: objects not on the table, misspelt object words ------------------------------------------
- name: p5-screwdriver
  scene: [book, cup, apple]
  turns:
    - user: fetch me a screwdriver would you
      expect: {says: screwdriver}

- name: p5-blanket
  scene: [book, vase, clock]
  turns:
    - user: bring me a blanket, I'm freezing on this sofa
      expect: {says: blanket}

- name: p5-plate-then-bowl
  scene: [bowl, book, remote]
  turns:
    - user: I need a plate to put my food on
      expect: {says: plate, proposes: bowl}

- name: p5-tablet-for-a-film
  scene: [laptop, vase, apple]
  turns:
    - user: do you have a tablet? I want to watch a film
      expect: {says: tablet, proposes: laptop}

- name: p5-fork-missing-spoon-there
  scene: [spoon, bowl, book]
  turns:
    - user: pass me a fork so I can eat my dinner
      expect: {says: fork, proposes: spoon}

- name: p5-skatebord
  scene: [skateboard, kite, book]
  turns:
    - user: hand me the skatebord
      expect: {says: skateboard}

- name: p5-sandwhich
  scene: [sandwich, cup, clock]
  turns:
    - user: can i have the sandwhich
      expect: {says: sandwich}

- name: p5-keybord
  scene: [keyboard, book, cup]
  turns:
    - user: pass the keybord, need to type something
      expect: {says: keyboard}

- name: p5-banan
  scene: [banana, bottle, book]
  turns:
    - user: banan for me pls
      expect: {says: banana}

# -- p6: people -------------------------------------------------------------------------------------
- name: p6-furong-needs-coffee
  scene: [cup, book, clock]
  users: [host, Furong]
  turns:
    - user: Furong's been working all day and she needs a coffee
      expect: {proposes: cup, to: Furong}

- name: p6-nephew-windy-day
  scene: [kite, bowl, cup]
  users: [host, Furong]
  turns:
    - user: my nephew is coming round and he loves flying things on windy days
      expect: {proposes: kite, to: host}

- name: p6-raj-essay
  scene: [laptop, apple, cup]
  users: [Ana, Raj]
  turns:
    - user: Raj has a deadline, he needs to type up his essay
      expect: {proposes: laptop, to: Raj}

- name: p6-colleague-skipped-breakfast
  scene: [apple, book, clock]
  users: [host, Furong]
  turns:
    - user: my colleague said she skipped breakfast
      expect: {proposes: apple, to: host}

- name: p6-misplaced-scissors
  scene: [scissors, book, cup]
  turns:
    - user: I've misplaced my scissors somewhere
      expect: {act: request, says: scissors}

- name: p6-furong-phone-went
  scene: [cell phone, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong has no idea where her phone went
      expect: {to: Furong, says: phone}

- name: p6-cousin-left-umbrella
  scene: [umbrella, book, cup]
  users: [host, Furong]
  turns:
    - user: my cousin left his umbrella somewhere and it's raining
      expect: {to: host, says: umbrella}

- name: p6-sam-wants-the-ball
  scene: [sports ball, book, cup]
  users: [host, Furong, Sam]
  turns:
    - user: Sam's keen on a kickabout, get him the ball
      expect: {to: Sam, says: ball}

- name: p6-furong-feeling-down
  scene: [teddy bear, book, cup]
  users: [host, Furong]
  turns:
    - user: Furong's had a rough day, she needs something soft to squeeze
      expect: {proposes: teddy bear, to: Furong}

# -- p7: clear confident requests -----------------------------------------------------------------
- name: p7-give-me-the-bowl
  scene: [bowl, book, clock]
  turns:
    - user: give me the bowl
      expect: {hands_over: bowl}

- name: p7-polite-umbrella
  scene: [umbrella, apple, cup]
  turns:
    - user: Please may I borrow the umbrella?
      expect: {hands_over: umbrella}

- name: p7-spoon-for-furong
  scene: [spoon, book, vase]
  users: [host, Furong]
  turns:
    - user: the spoon for Furong
      expect: {hands_over: spoon, to: Furong}

- name: p7-remote-pls
  scene: [remote, cup, apple]
  turns:
    - user: remote pls
      expect: {hands_over: remote}

- name: p7-clock-then-what-did-you-do
  scene: [clock, vase, book]
  turns:
    - user: bring the clock over here
      expect: {hands_over: clock}
    - user: which thing was that you gave me just now?
      expect: {act: ask_history, says: clock}

- name: p7-empty-still-asks
  scene: [banana, pizza, sandwich, book]
  turns:
    - user: feeling a bit empty, haven't eaten since noon
      expect: {says: "?"}

- name: p7-cool-down-proposes
  scene: [bottle, book, clock]
  turns:
    - user: it's so hot, I need a drink to cool down
      expect: {proposes: bottle}

- name: p7-the-fruit-two-fit
  scene: [apple, orange, book]
  turns:
    - user: I'll have the fruit
      expect: {says: "?"}
