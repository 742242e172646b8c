# Hand-written phrase pools for corpora/tools/grow_training.py (TRAINING data only).
# The templates in grow_training.py combine these with the catalog's aliases/hypernyms/uses/needs.
# Nothing here is copied from corpora/tools/dev_pool.yaml (the held-out dev/unseen/episode pool).

# Feeling adjectives for "Subject + copula + adjective" (Table 1, feeling). adjective -> acceptable items.
feeling_adjectives:
  thirsty: [bottle, cup, wine glass]
  dehydrated: [bottle, cup]
  parched: [bottle, cup]
  hungry: [banana, apple, sandwich, orange, hot dog, pizza, donut, cake]
  starving: [sandwich, hot dog, pizza, banana, apple]
  famished: [sandwich, hot dog, pizza, banana, apple]
  peckish: [banana, apple, orange, donut, carrot]
  sleepy: [cup]
  tired: [cup]
  exhausted: [cup]
  drowsy: [cup]
  cold: [cup]
  chilly: [cup]
  bored: [book, frisbee, sports ball, remote, cell phone, skateboard, kite]
  lonely: [bird, cat, dog, teddy bear, cell phone]
  sad: [teddy bear, cat, dog]
  scared: [teddy bear]
  frightened: [teddy bear]
  upset: [teddy bear, cake]
  sick: [orange, cup]
  feverish: [orange, bottle]
  late: [clock, cell phone]
  busy: [laptop, cell phone]
  sweaty: [bottle]
  restless: [sports ball, frisbee, skateboard]
  energetic: [sports ball, frisbee, skateboard, kite]
  curious: [book]
  nervous: [teddy bear, tie]
  homesick: [cell phone]
  full of energy: [sports ball, frisbee, skateboard]
  on a diet: [broccoli, carrot, apple]
  in the mood to celebrate: [wine glass, cake]
  in the mood for something sweet: [donut, cake]

# "It (weather) + verb past tense / present progressive" (Table 1, feeling).
weather:
  # verb form -> items, and the phrase used in the sentence
  raining: {items: [umbrella], forms: ["It is raining", "It's raining", "It has been raining", "It is raining again"]}
  rained: {items: [umbrella], forms: ["It rained", "It rained a lot", "It just rained"]}
  pouring: {items: [umbrella], forms: ["It is pouring", "It's pouring", "It's pouring outside", "It has been pouring"]}
  drizzling: {items: [umbrella], forms: ["It is drizzling", "It's drizzling", "It has started drizzling"]}
  storming: {items: [umbrella], forms: ["It is storming", "It's storming outside"]}
  snowing: {items: [umbrella], forms: ["It is snowing", "It's snowing"]}
  showering: {items: [umbrella], forms: ["It is showering"]}
  blowing: {items: [kite], forms: ["It is blowing hard", "It's blowing outside", "It has been blowing all day"]}
  gusting: {items: [kite], forms: ["It is gusting", "It's gusting outside"]}
  sunny: {items: [umbrella], forms: ["It is sunny", "It's really sunny", "It is getting sunny"]}
  windy: {items: [kite], forms: ["It is windy", "It's windy", "It is getting windy", "It's windy outside"]}
weather_tails: ["", " outside", " right now", " today", " this afternoon", " again"]

# "Predicate + something + indirect object + adjective" (Table 1, vague). adjective -> items.
something_adjectives:
  sweet: [donut, cake, banana, apple]
  sour: [orange]
  juicy: [orange, apple]
  crunchy: [apple, carrot]
  cold: [bottle]
  hot: [cup, hot dog, pizza]
  warm: [cup]
  healthy: [broccoli, carrot, apple, orange, banana]
  green: [broccoli]
  soft: [teddy bear, cat]
  furry: [cat, dog, teddy bear]
  fluffy: [teddy bear, cat]
  cuddly: [teddy bear, cat, dog]
  savoury: [sandwich, hot dog, pizza]
  filling: [sandwich, pizza, hot dog]
  sugary: [donut, cake]
  fruity: [banana, apple, orange]
  fun: [frisbee, sports ball, kite, skateboard]
  round: [sports ball, orange, apple]
  sharp: [scissors]
  formal: [tie]
  waterproof: [umbrella]
  fresh: [apple, orange, broccoli, carrot]

# "Predicate + something + indirect object + infinitive" (Table 1, vague). infinitive -> items.
something_infinitives:
  to drink: [bottle, cup, wine glass]
  to drink from: [cup, wine glass, bottle]
  to eat: [banana, apple, sandwich, orange, hot dog, pizza, donut, cake, broccoli, carrot]
  to snack on: [banana, apple, donut, carrot, orange]
  to read: [book]
  to cut with: [scissors]
  to play with: [frisbee, sports ball, kite, skateboard, bird, cat, dog, teddy bear]
  to cuddle: [teddy bear, cat, dog]
  to hug: [teddy bear]
  to type with: [keyboard]
  to carry things in: [backpack, handbag]
  to eat with: [fork, spoon]
  to wear: [tie, baseball glove]
  to ride: [skateboard]
  to throw: [frisbee, sports ball]
  to hit the ball with: [baseball bat, tennis racket]
  to put flowers in: [vase]
  to tell the time: [clock]
  to call with: [cell phone]
  to work on: [laptop]

# Determiners for aliases that are plural or mass nouns (default: a/an).
determiners:
  bananas: some
  apples: some
  oranges: some
  broccolis: some
  carrots: some
  donuts: some
  doughnuts: some
  greens: some
  water: some
  soda: some
  cola: some
  broccoli: some
  scissors: the
  shears: the
  clippers: the
  pizza: some

# Verbs that fit a category in "I want to <verb> the <noun>".
category_verbs:
  food: [eat, have, try]
  kitchen: [use, have]
  animal: [hold, play with, pet]
  sports: [play with, use, borrow]
  electronic: [use, borrow, check]
  indoor: [use, have, borrow]
  accessory: [take, wear, borrow]

# Short redundant lead-ins for the hand-written "longer sentence" frames.
lead_ins:
  - "I just got home from a long day at work and"
  - "After all that running around this morning"
  - "Sorry to bother you, but"
  - "While you are over there,"
  - "Before we start the meeting,"
  - "Now that everyone is here,"
  - "Since you are standing next to the table,"
  - "I have been sitting here for an hour and"
  - "Honestly,"
  - "To be honest with you,"

# Fixed hand-written training requests.
# type | text | goal items | item words (as in text) | target word (or -) | target (h/F)
handwritten_requests: |
  clear | I'm so thirsty that I need a large cup of cola. | bottle, cup | cup, cola | I | h
  clear | Could you pass me the scissors? | scissors | scissors | me | h
  clear | Not the fork, the spoon. | spoon | spoon | - | h
  clear | I don't want the fork. Give me the spoon. | spoon | spoon | me | h
  clear | Give Furong the apple. | apple | apple | Furong | F
  clear | My friend Furong would like the mug, please hand it to her. | cup | mug | her | F
  clear | Furong asked for a banana, could you give him one? | banana | banana | him | F
  clear | I'd really love a slice of pizza with extra cheese right now. | pizza | pizza | I | h
  clear | Hey robot, bring me the remote control please. | remote | remote, control | me | h
  clear | Would you mind passing the book to Furong? | book | book | Furong | F
  clear | Can you hand me the laptop, not the phone? | laptop | laptop | me | h
  clear | I want the umbrella, not the handbag. | umbrella | umbrella | I | h
  clear | I'm so hungry that I could finish a whole sandwich. | sandwich | sandwich | I | h
  clear | Furong left her phone on the table; please give it to her. | cell phone | phone | her | F
  clear | I need my toothbrush before bed tonight. | toothbrush | toothbrush | I | h
  clear | Please hand the teddy bear to Furong, he wants to hug it. | teddy bear | teddy, bear | Furong | F
  vague | I want to go hiking. | backpack | go, hiking | I | h
  vague | I need to control the TV in the living room. | remote | control, TV | I | h
  vague | Give me something to drink. | bottle, cup, wine glass | drink | me | h
  vague | Bring Furong something sweet. | donut, cake, banana, apple | sweet | Furong | F
  vague | My friend Furong wants to read. | book | read | Furong | F
  vague | I want to eat fruit. | banana, apple, orange | eat, fruit | I | h
  vague | I don't want to eat, I want to drink something. | bottle, cup, wine glass | drink | I | h
  vague | Furong wants to feed the rabbit, could you help her? | carrot | feed, rabbit | her | F
  vague | I need to send a message to my mother before she leaves. | cell phone | send, message | I | h
  vague | My hands are full, so please give me something to carry my books in. | backpack | carry, books | me | h
  vague | Furong would like to watch a film on the TV. | remote | watch, TV | Furong | F
  vague | I need to cut the ribbon on this present. | scissors | cut, ribbon | I | h
  vague | I want to stir my coffee. | spoon | stir, coffee | I | h
  vague | I'd like to put these roses somewhere nice. | vase | roses | I | h
  feeling | I am thirsty after running that far on such a hot day. | bottle, cup | thirsty | I | h
  feeling | Furong is hungry. | banana, apple, sandwich, orange, hot dog, pizza, donut, cake | hungry | Furong | F
  feeling | It's pouring outside. | umbrella | pouring | - | h
  feeling | I'm so tired that I can't keep my head up. | cup | tired | I | h
  feeling | Furong is sleepy, she stayed up all night. | cup | sleepy | Furong | F
  feeling | I have a cold and a runny nose. | orange, cup | cold | I | h
  feeling | It is windy today, perfect weather to go out. | kite | windy | - | h
  feeling | I am feeling really lonely these days. | bird, cat, dog, teddy bear, cell phone | lonely | I | h
  feeling | Furong is bored and has nothing to do. | book, frisbee, sports ball, remote, cell phone, skateboard, kite | bored | Furong | F
  feeling | I'm freezing cold after walking home. | cup | cold | I | h
  feeling | It has been raining since this morning. | umbrella | raining | - | h
  feeling | My friend Furong is thirsty. | bottle, cup, wine glass | thirsty | Furong | F

# Feedback pools (yes / no / no_info / other_one / never_mind)
feedback_yes: ["yes", "yeah", "yep", "yup", "sure", "yes please", "yes, that's it", "yeah that's it", "that's right",
  "correct", "exactly", "perfect", "great", "sure, go ahead", "go ahead", "yes, that one", "that's the one",
  "right", "ok", "okay", "alright", "uh huh", "absolutely", "of course", "definitely", "you got it",
  "spot on", "that's what I wanted", "yes, thank you", "yes, give it to me", "yeah, hand it over", "please do",
  "affirmative", "indeed", "good job", "nice, that's it", "yes, exactly that", "sounds good", "why not", "fine"]
# Confirmations said to a proposal or a plan in other words (2026-12-20), used as written: no variants
feedback_yes_as_written: ["do it", "yes, do it", "go right ahead", "proceed", "please proceed", "carry on",
  "fire away", "let's do it", "yes, all of them", "yes, both of them", "yep, the lot", "sounds like a plan",
  "that plan works", "yes, that works", "works for me", "fine by me", "ok, do that", "alright, go on",
  "go on then", "yes, hand them over", "sure thing", "by all means", "make it so", "yes, do all three",
  "good plan, go", "yeah, get on with it", "yes, start", "that's fine, go", "all good, go ahead",
  "yes, that's the plan"]
feedback_no: ["no", "nope", "nah", "no thanks", "not that one", "wrong", "wrong one", "that's wrong",
  "incorrect", "no, that's not it", "not quite", "no way", "negative", "that's not what I meant",
  "not this one", "no, try again", "no, guess again", "that's not right", "hmm, no", "no, sorry",
  "definitely not", "no, not that", "that isn't it", "no, no", "not really", "I don't think so",
  "no, I didn't mean that", "nope, wrong item", "no, that's the wrong thing", "uh, no",
  "neither", "neither of them", "none of them", "neither, sorry", "none of those", "not those"]
feedback_other: ["the other one", "no, the other one", "the other one, please", "not this, the other",
  "other one", "the other", "I meant the other one", "no, the other thing", "the other one instead",
  "try the other one", "give me the other one", "nope, the other one"]
feedback_never: ["never mind", "forget it", "cancel", "cancel that", "stop, I changed my mind",
  "I don't need it anymore", "nevermind", "forget about it", "no need", "skip it", "actually, never mind",
  "cancel the request", "I changed my mind", "leave it", "don't bother", "nothing, thanks",
  "abort", "let's forget it", "I'm fine now", "never mind, I'll get it myself"]
feedback_no_prefixes: ["No,", "Nope,", "Not that,", "No no,", "Hmm, no,", "Wrong one,", "Not quite,", "No, sorry,"]
feedback_item_frames:
  - "I want something {adj}"
  - "something {adj}"
  - "I'd like something {adj}"
  - "something {adj}, please"
  - "give me something {adj}"
feedback_use_frames:
  - "something {inf}"
  - "I need something {inf}"
  - "I want something {inf}"
feedback_alias_frames:
  - "the {alias}"
  - "I meant the {alias}"
  - "I want the {alias}"
  - "give me the {alias}"
  - "the {alias}, please"
# "The one that ..." replies: what an object does, as a third-person verb phrase -> items.
# Kept apart from the dev and episode hints, so the tagger must learn the relative clause, not words.
object_behaviours:
  barks: [dog]
  chirps: [bird]
  tweets: [bird]
  meows: [cat]
  wags its tail: [dog]
  flies in the wind: [kite]
  bounces: [sports ball]
  rolls: [sports ball, orange, apple]
  ticks: [clock]
  tells the time: [clock]
  rings: [cell phone]
  cuts paper: [scissors]
  keeps the rain off: [umbrella]
  holds water: [bottle, cup, vase]
  holds flowers: [vase]
  plays music: [cell phone, laptop]
  clicks: [mouse, keyboard]
  changes the channel: [remote]
  grows in the garden: [broccoli, carrot]
  melts in your mouth: [cake, donut]
feedback_behaviour_frames:
  - "the one that {b}"
  - "something that {b}"
  - "I mean the one that {b}"
  - "the thing that {b}"
  - "I want the one which {b}"
# "The one I ..." replies, made from the something_infinitives ("to eat with" -> "the one I eat with").
feedback_relative_frames:
  - "the one I {vp}"
  - "the one you {vp}"
  - "the thing I {vp}"
  - "something I can {vp}"
# "For ..." replies: the purpose as a gerund ("to type with" -> "for typing").
feedback_purpose_frames:
  - "for {g}"
  - "it's for {g}"
  - "something for {g}"
  - "I need it for {g}"
  - "the one for {g}"
feedback_colour_frames:
  - "the {colour} one"
  - "I want the {colour} one"
  - "the {colour} one, please"
# target changes: text | target word | target (h/F)
feedback_target: |
  give it to Furong | Furong | F
  not for me, for Furong | Furong | F
  it's for her | her | F
  it's for him | him | F
  it's for Furong | Furong | F
  hand it to Furong | Furong | F
  Furong wants it | Furong | F
  not me, Furong | Furong | F
  that's for Furong | Furong | F
  give it to her | her | F
  give it to him | him | F
  pass it to Furong instead | Furong | F
  it's for me | me | h
  give it to me | me | h
  not Furong, me | me | h
  I want it, not Furong | I | h
  bring it to me instead | me | h
  it's mine | mine | h
  for me, please | me | h
  me, not Furong | me | h

# Commands: command -> phrases ({a} = item alias; {t} = target phrase)
commands:
  grasp: ["grasp the {a}", "pick up the {a}", "grab the {a}", "take the {a}", "lift the {a}", "get hold of the {a}", "pick the {a} up", "hold the {a}"]
  give_item: ["give the {a} to {t}", "hand the {a} to {t}", "pass the {a} to {t}", "bring the {a} to {t}", "deliver the {a} to {t}"]
  give: ["give it to {t}", "hand it to {t}", "pass it to {t}", "bring it to {t}", "hand it over to {t}"]
  give_hand: ["put it in my hand", "place it in my hand", "drop it in my hand", "hand it over", "give it here"]
  put_down: ["put it down", "set it down", "put it back", "place it on the table", "put it back on the table", "lower it", "set it back down", "put the object down", "release it on the table"]
  go_home: ["go home", "go back home", "return home", "go to the home position", "back to the home position", "return to the start position", "go back to your starting pose", "reset your arm"]
  open_gripper: ["open the gripper", "open your hand", "open the claw", "open the fingers", "let go", "release the gripper", "open gripper"]
  close_gripper: ["close the gripper", "close your hand", "close the claw", "close the fingers", "close gripper", "grip tight", "squeeze the gripper shut"]
  stop: ["stop", "halt", "freeze", "stop moving", "stop right there", "emergency stop", "stop now", "wait, stop", "hold it"]
  save_position: ["save this position", "remember this position", "save the current pose", "store this position", "record this position", "save position", "memorize this pose"]
  record_program: ["start recording a program", "record a program", "begin recording", "start a new program", "start recording", "record a new sequence", "begin a new program"]
  execute_program: ["run the program", "execute the program", "play the program", "run the recorded program", "replay the program", "start the program", "execute the recorded sequence"]
  clear_program: ["clear the program", "delete the program", "erase the program", "clear the recorded program", "wipe the program", "reset the program", "delete the recorded sequence"]
command_prefixes: ["", "", "please ", "robot, ", "now ", "okay, ", "could you ", "can you "]
command_suffixes: ["", "", "", " please", " now", ", thanks"]
# Other people at the table: some training sentences name one of these instead of Furong (with
# that person in the sentence's "users"), so the tagger learns what a user's name is rather than
# the one name Furong.
other_people: [Ana, Tom, Priya, Kenji, Maria, Olu, Sven, Mei, Diego, Aisha, Lukas, Zara, Noor, Ivan]
