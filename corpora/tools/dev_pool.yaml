# HELD-OUT, HAND-WRITTEN instructions for evaluation (dev.jsonl, unseen.jsonl, episodes/dev.jsonl).
# Written by hand, independently of the training templates in train_pools.yaml. NEVER use for training.
# grow_training.py reads this file ONLY as a block list (it drops any generated training sentence whose
# normalised form equals one of these); make_dev.py asserts there is no overlap.
#
# Line format (one instruction per line, fields separated by " | "):
#   text | acceptable items (catalog names, comma separated, catalog-wide) | item words (lemmas) | target
# target: "h" = the speaker (host), "F" = Furong.  Lines starting with # are comments.
# make_dev.py keeps, per scene, only the acceptable items that are in the scene and skips a line whose
# acceptable items are all absent.

clear: |
  # animal
  Could you hand me the little parrot? | bird | parrot | h
  I'd like to hold the toy bird for a minute. | bird | bird | h
  Where's the canary? Pass it over, please. | bird | canary | h
  Furong wants to see the budgie, can you give it to him? | bird | budgie | F
  Bring me that blue bird, please. | bird | bird | h
  Can you pass me the kitty? | cat | kitty | h
  I'd love to have the toy cat over here. | cat | cat | h
  Please give the kitten to Furong. | cat | kitten | F
  Could I get the orange cat? | cat | cat | h
  Hand me the puppy, would you? | dog | puppy | h
  I'm looking for the toy dog, have you seen it? | dog | dog | h
  Can Furong have the little doggy? | dog | doggy | F
  Please fetch me the brown dog. | dog | dog | h
  # accessory
  Can you get me my rucksack? | backpack | rucksack | h
  I need my backpack before I leave. | backpack | backpack | h
  Pass Furong the schoolbag, please. | backpack | schoolbag | F
  Could you grab the green knapsack for me? | backpack | knapsack | h
  Please give me the umbrella. | umbrella | umbrella | h
  Could you hand me my brolly? | umbrella | brolly | h
  Furong forgot her umbrella, can you give her that one? | umbrella | umbrella | F
  I'll take the black umbrella, thanks. | umbrella | umbrella | h
  Can I have my purse back, please? | handbag | purse | h
  Pass me the red handbag. | handbag | handbag | h
  Would you give Furong her handbag? | handbag | handbag | F
  I'd like my clutch bag, please. | handbag | clutch, bag | h
  Could you pass me the necktie? | tie | necktie | h
  I need a tie to go with this shirt. | tie | tie | h
  Give the purple tie to Furong, please. | tie | tie | F
  Where is my bow tie? Bring it here. | tie | tie | h
  # kitchen
  May I have the water bottle? | bottle | bottle | h
  I'd like a bottle of water, please. | bottle | bottle, water | h
  Please pass Furong the cola. | bottle | cola | F
  Grab me that soda, would you? | bottle | soda | h
  Could you get me the flask over there? | bottle | flask | h
  May I have a glass of wine? | wine glass | glass, wine | h
  Please hand me the wine glass. | wine glass | glass | h
  Furong would like the goblet. | wine glass | goblet | F
  Pass me that wineglass, please. | wine glass | wineglass | h
  Can I have a cup of tea? | cup | cup, tea | h
  Could you give me my coffee mug? | cup | mug, coffee | h
  Pass Furong the teacup. | cup | teacup | F
  I'd like the white cup, please. | cup | cup | h
  Can you hand me a fork? | fork | fork | h
  I need a fork to eat this. | fork | fork | h
  Give Furong the dinner fork. | fork | fork | F
  Pass me the fork please, not the spoon. | fork | fork | h
  Could I have a spoon? | spoon | spoon | h
  Please pass me the teaspoon. | spoon | teaspoon | h
  I need a soup spoon for this. | spoon | spoon | h
  Furong needs a spoon too. | spoon | spoon | F
  Can you give me the bowl? | bowl | bowl | h
  I'd like a cereal bowl for breakfast. | bowl | bowl, cereal | h
  Hand Furong the white dish, please. | bowl | dish | F
  Pass me that bowl over there. | bowl | bowl | h
  # sports
  Can you give me the frisbee? | frisbee | frisbee | h
  I want to play with the flying disc. | frisbee | disc | h
  Pass the frisbee to Furong. | frisbee | frisbee | F
  Could I have the yellow frisbee? | frisbee | frisbee | h
  I want to play sports ball. | sports ball | ball | h
  Can you pass me the football? | sports ball | football | h
  Give Furong the basketball. | sports ball | basketball | F
  I'd like the soccer ball, please. | sports ball | ball | h
  Could you get me that kite? | kite | kite | h
  I want to fly the red kite. | kite | kite | h
  Furong would love the kite. | kite | kite | F
  Pass me the paper kite, please. | kite | kite | h
  Would you pass me the baseball bat? | baseball bat | bat | h
  I need a bat for the game. | baseball bat | bat | h
  Hand the bat to Furong. | baseball bat | bat | F
  Can I borrow the wooden bat? | baseball bat | bat | h
  Can you pass me the baseball mitt? | baseball glove | mitt | h
  I need my glove for practice. | baseball glove | glove | h
  Give Furong the catcher's mitt. | baseball glove | mitt | F
  Where's the baseball glove? I want it. | baseball glove | glove | h
  Could you bring me the skateboard? | skateboard | skateboard | h
  I'd like my board, please. | skateboard | board | h
  Pass the skateboard to Furong. | skateboard | skateboard | F
  Get me the longboard. | skateboard | longboard | h
  Can you hand me the tennis racket? | tennis racket | racket | h
  I need a racquet. | tennis racket | racquet | h
  Furong wants the racket. | tennis racket | racket | F
  Please give me the green racket. | tennis racket | racket | h
  # electronic
  Could you pass me my laptop? | laptop | laptop | h
  I need the computer for a second. | laptop | computer | h
  Give Furong the notebook computer, please. | laptop | computer | F
  Bring me the macbook. | laptop | macbook | h
  Pass me the mouse, please. | mouse | mouse | h
  I need a wireless mouse. | mouse | mouse | h
  Give the mouse to Furong. | mouse | mouse | F
  Where's the computer mouse? I'd like it. | mouse | mouse | h
  Hand me the remote. | remote | remote | h
  Can you find the TV remote for me? | remote | remote | h
  Pass Furong the remote control. | remote | remote | F
  I want the clicker, it's my turn. | remote | clicker | h
  Could you pass me the keyboard? | keyboard | keyboard | h
  I need the computer keyboard. | keyboard | keyboard | h
  Furong needs the keyboard. | keyboard | keyboard | F
  Bring the keypad over here. | keyboard | keypad | h
  Can you give me my phone? | cell phone | phone | h
  Pass me the mobile, please. | cell phone | mobile | h
  Hand Furong his smartphone. | cell phone | smartphone | F
  Where's my cellphone? I need it. | cell phone | cellphone | h
  # indoor
  Can you pass me the book? | book | book | h
  I'd like to read that novel. | book | novel | h
  Give Furong the textbook. | book | textbook | F
  Bring me the blue book, please. | book | book | h
  Hand me the clock. | clock | clock | h
  Could you get the alarm clock for me? | clock | clock | h
  Pass Furong the clock, please. | clock | clock | F
  I'd like to look at the white clock. | clock | clock | h
  Could you pass me the vase? | vase | vase | h
  I need the flower vase. | vase | vase | h
  Give the vase to Furong. | vase | vase | F
  Bring me the blue jar. | vase | jar | h
  Can you find me a pair of scissors? | scissors | scissors | h
  I need the scissors. | scissors | scissors | h
  Hand Furong the shears. | scissors | shears | F
  Where are the scissors? Pass them here. | scissors | scissors | h
  May I hug the teddy bear? | teddy bear | teddy, bear | h
  Give me the teddy. | teddy bear | teddy | h
  Pass the stuffed bear to Furong. | teddy bear | bear | F
  I want my soft toy back. | teddy bear | toy | h
  Could you get me my toothbrush? | toothbrush | toothbrush | h
  I need a toothbrush. | toothbrush | toothbrush | h
  Furong wants the toothbrush. | toothbrush | toothbrush | F
  Hand me the electric toothbrush. | toothbrush | toothbrush | h
  # food
  Could I have a banana, please? | banana | banana | h
  I'd like to eat a banana. | banana | banana | h
  Give Furong the banana. | banana | banana | F
  Pass me the yellow banana. | banana | banana | h
  I'll have the apple. | apple | apple | h
  Could you give me the red apple? | apple | apple | h
  Pass Furong an apple, please. | apple | apple | F
  I'd like to eat an apple now. | apple | apple | h
  Can you bring me the sandwich? | sandwich | sandwich | h
  I'd like a ham sandwich. | sandwich | sandwich | h
  Give Furong the sandwich. | sandwich | sandwich | F
  I want to eat the sandwich. | sandwich | sandwich | h
  Could I have an orange? | orange | orange | h
  Pass me the tangerine. | orange | tangerine | h
  Give the orange to Furong. | orange | orange | F
  I'd like a mandarin, please. | orange | mandarin | h
  Hand me the broccoli. | broccoli | broccoli | h
  I want to eat some broccoli. | broccoli | broccoli | h
  Furong asked for the broccoli. | broccoli | broccoli | F
  Can you get me that broccoli? | broccoli | broccoli | h
  Could you pass me a carrot? | carrot | carrot | h
  I need the carrot. | carrot | carrot | h
  Give the carrot to Furong. | carrot | carrot | F
  Bring me the orange carrot. | carrot | carrot | h
  I want a hot dog. | hot dog | hot, dog | h
  Can you pass me the hotdog? | hot dog | hotdog | h
  Give Furong the sausage. | hot dog | sausage | F
  I'd like the frankfurter, please. | hot dog | frankfurter | h
  Can I have a slice of pizza? | pizza | pizza, slice | h
  I really want pizza. | pizza | pizza | h
  Pass the pizza to Furong. | pizza | pizza | F
  Bring me the pizza, please. | pizza | pizza | h
  Could I have a donut? | donut | donut | h
  Pass me the doughnut. | donut | doughnut | h
  Give Furong the pink donut. | donut | donut | F
  I'd like a doughnut with my coffee. | donut | doughnut | h
  Can I have a piece of cake? | cake | cake | h
  I want the birthday cake. | cake | cake | h
  Give Furong a cupcake. | cake | cupcake | F
  Please bring me the cake. | cake | cake | h

vague: |
  # animal
  I'd like to hear something sing. | bird | hear, sing | h
  I want something with feathers. | bird | feather | h
  Give me something that can fly and chirp. | bird | fly, chirp | h
  Furong wants to listen to some birdsong. | bird | listen, birdsong | F
  I want something that purrs. | cat | purr | h
  I'd like to stroke something furry. | cat, dog, teddy bear | stroke, furry | h
  Give me the pet that chases mice. | cat | chase, mouse | h
  Furong wants a pet that meows. | cat | meow | F
  I want to play fetch. | dog | play, fetch | h
  Give me the one that barks. | dog | bark | h
  I'd like to take something for a walk. | dog | walk | h
  Furong wants a pet that wags its tail. | dog | wag, tail | F
  I want to play with a pet. | bird, cat, dog | play, pet | h
  I'd like an animal to play with. | bird, cat, dog | animal | h
  # accessory
  I need something to carry my books to school. | backpack | carry, book, school | h
  I'm packing for a hike. | backpack | pack, hike | h
  Give me something I can wear on my back. | backpack | wear, back | h
  Furong has to carry her books to class. | backpack | carry, book | F
  I need something to keep the rain off. | umbrella | rain | h
  I'd like some shade from the sun. | umbrella | shade, sun | h
  I want to stay dry on my way home. | umbrella | stay, dry | h
  The dark clouds show that it will rain soon. | umbrella | cloud, rain | h
  Furong wants to stay dry on the walk home. | umbrella | stay, dry | F
  I need something to carry my wallet and keys. | handbag | carry, wallet, key | h
  I'm going shopping and need something to hold my things. | handbag, backpack | shopping, hold | h
  Give Furong something to keep her makeup in. | handbag | makeup | F
  Where can I put my lipstick and keys? | handbag | lipstick, key | h
  I need to dress up for work. | tie | dress | h
  I have to look formal today. | tie | formal | h
  Give me something to wear with my suit. | tie | wear, suit | h
  Furong wants to look smart for the wedding. | tie | smart, wedding | F
  # kitchen
  I'd like something cold to drink. | bottle | drink, cold | h
  I want to quench my thirst. | bottle, cup | quench, thirst | h
  Could you get me something to pour a drink from? | bottle | pour, drink | h
  Furong needs something to drink after the gym. | bottle, cup, wine glass | drink | F
  I'd love a beverage. | bottle, cup | beverage | h
  I'd like to drink some wine. | wine glass | drink, wine | h
  Let's make a toast! | wine glass | toast | h
  I want something to celebrate with. | wine glass, cake | celebrate | h
  Furong wants to have a toast with us. | wine glass | toast | F
  I want to drink some coffee. | cup | drink, coffee | h
  I feel like having a hot drink. | cup | hot, drink | h
  I'd like to make some tea. | cup | tea | h
  Furong wants something to drink her coffee from. | cup | coffee | F
  I need something to eat my salad with. | fork | eat, salad | h
  I'm going to eat some pasta. | fork | eat, pasta | h
  Give me something with prongs. | fork | prong | h
  Furong needs something to spear his food. | fork | spear | F
  I want to eat my soup. | spoon, bowl | eat, soup | h
  I need something to stir my tea. | spoon | stir | h
  I'd like to eat some ice cream. | spoon, bowl | ice, cream | h
  Furong wants to eat cereal. | spoon, bowl | cereal | F
  I need something to serve the soup in. | bowl | serve, soup | h
  I want to put my rice in something. | bowl | rice | h
  I'm making a salad and need something to mix it in. | bowl | mix, salad | h
  Furong wants something deep to pour her cereal into. | bowl | cereal | F
  I need some cutlery. | fork, spoon | cutlery | h
  Get me some silverware, please. | fork, spoon | silverware | h
  # sports
  I want to play catch at the beach. | frisbee, sports ball, baseball glove | catch, beach | h
  Give me something I can throw in the park. | frisbee, sports ball | throw, park | h
  I'd like a toy that flies. | frisbee, kite | fly, toy | h
  Furong wants something to throw around outside. | frisbee, sports ball | throw | F
  I want to shoot some hoops. | sports ball | shoot, hoop | h
  I'd like to kick something around. | sports ball | kick | h
  Furong wants to practise his dribbling. | sports ball | dribble | F
  I want something round to bounce. | sports ball | bounce | h
  I want to fly something in the wind. | kite | fly, wind | h
  Give me something to fly on a string. | kite | fly, string | h
  Furong wants something to fly in the sky. | kite | fly, sky | F
  I'd like to play with a toy that goes up high. | kite | high | h
  I want to hit a home run. | baseball bat | hit, home, run | h
  I need something to swing at the ball. | baseball bat, tennis racket | swing | h
  I'm going to play baseball. | baseball bat, baseball glove | baseball | h
  Furong wants to practise hitting. | baseball bat, tennis racket | hit | F
  I need to catch a baseball. | baseball glove | catch, baseball | h
  Give me something to wear on my hand for catching. | baseball glove | catch, hand | h
  Furong wants to play catch. | baseball glove, sports ball, frisbee | catch | F
  I want something made of leather to catch with. | baseball glove | catch, leather | h
  I want to do some tricks at the skate park. | skateboard | trick, skate | h
  Give me something with four wheels to ride. | skateboard | wheel, ride | h
  I'd like to ride down the street. | skateboard | ride | h
  Furong wants to go skating. | skateboard | skate | F
  I want to play tennis. | tennis racket | tennis | h
  I need something to hit a tennis ball with. | tennis racket | hit, tennis | h
  Furong wants to play badminton. | tennis racket | badminton | F
  Give me something with strings for hitting a ball. | tennis racket | string, hit | h
  I need some sports equipment. | frisbee, sports ball, baseball bat, baseball glove, skateboard, tennis racket | sport, equipment | h
  # electronic
  I need to do my homework. | laptop | homework | h
  I want to write an email. | laptop, cell phone | write, email | h
  I'd like to browse the internet. | laptop, cell phone | browse, internet | h
  Furong has to work on her report. | laptop | report | F
  I need something to move the cursor. | mouse | cursor | h
  I want to click on that icon. | mouse | click | h
  Give me something to help me use the computer faster. | mouse, keyboard | computer | h
  Furong wants to click around on the screen. | mouse | click | F
  I need to control TV. | remote | control, tv | h
  I want to change the channel. | remote | change, channel | h
  Can you turn up the volume for me? | remote | volume | h
  Furong wants to watch television. | remote | watch, television | F
  I need to type a letter. | keyboard, laptop | type | h
  I want something with keys for typing. | keyboard | key, type | h
  Furong has a lot of text to enter. | keyboard, laptop | text | F
  I want to type faster. | keyboard | type | h
  I need to call my mother. | cell phone | call | h
  I want to send a text message. | cell phone | text, message | h
  I'd like to take a photo. | cell phone | photo | h
  Furong needs to check his messages. | cell phone | message | F
  # indoor
  I want to read a story. | book | read, story | h
  I need to study for my exam. | book, laptop | study, exam | h
  Give me something to read before bed. | book | read | h
  Furong would like something to read on the train. | book | read | F
  I want to check the time. | clock, cell phone | time | h
  I need to set an alarm. | clock, cell phone | alarm | h
  I have to wake up on time tomorrow. | clock, cell phone | wake | h
  Furong wants to know the time. | clock, cell phone | time | F
  I need something to put these flowers in. | vase | flower | h
  I want to arrange the roses. | vase | arrange, rose | h
  I'd like something to decorate the room. | vase | decorate | h
  Furong wants somewhere to keep her flowers. | vase | flower | F
  I need to cut this paper. | scissors | cut, paper | h
  I want to open the package. | scissors | open, package | h
  Give me something to trim the ribbon. | scissors | trim, ribbon | h
  Furong needs to cut a piece of string. | scissors | cut, string | F
  I want something soft to hug. | teddy bear, cat | hug, soft | h
  I'd like to cuddle something in bed. | teddy bear | cuddle | h
  I need something to comfort the baby. | teddy bear | comfort, baby | h
  Furong wants a stuffed toy to hug. | teddy bear | hug | F
  I need to brush my teeth. | toothbrush | brush, tooth | h
  I want to clean my teeth. | toothbrush | clean, tooth | h
  Furong has to brush his teeth before bed. | toothbrush | brush, tooth | F
  Give me something to keep my teeth clean. | toothbrush | tooth, clean | h
  # food
  I'm going to feed my monkey. | banana | feed, monkey | h
  I'd like to make a smoothie. | banana | smoothie | h
  I want some fruit I can peel. | banana, orange | peel, fruit | h
  Furong wants a long yellow fruit. | banana | fruit, yellow | F
  I want to bake a pie. | apple | bake, pie | h
  I'd like a healthy snack. | apple, banana, orange, carrot | healthy, snack | h
  Give me some crunchy fruit. | apple | crunchy, fruit | h
  Furong wants a piece of fruit. | banana, apple, orange | fruit | F
  I need something for lunch. | sandwich, pizza, hot dog | lunch | h
  I want to take a quick meal to work. | sandwich | meal, work | h
  I'd like some bread with ham and cheese. | sandwich | bread, ham | h
  Furong wants to have lunch. | sandwich, pizza, hot dog | lunch | F
  I'd like to make some fresh juice. | orange | juice | h
  I want something full of vitamin C. | orange | vitamin | h
  Give me a citrus fruit. | orange | citrus | h
  Furong wants to squeeze some juice. | orange | squeeze, juice | F
  I want some green vegetables. | broccoli | green, vegetable | h
  I need to cook vegetables for dinner. | broccoli, carrot | cook, vegetable | h
  I'd like to eat healthy tonight. | broccoli, carrot, apple | healthy | h
  Furong wants something green to steam. | broccoli | steam | F
  I need to feed the rabbit. | carrot | feed, rabbit | h
  My bunny is waiting for her dinner. | carrot | bunny | h
  I want a root vegetable. | carrot | root, vegetable | h
  Furong wants to feed her rabbit. | carrot | feed, rabbit | F
  I want to grab some fast food. | hot dog, pizza | fast, food | h
  I want something with mustard and ketchup. | hot dog | mustard, ketchup | h
  I want the snack people eat at a ball game. | hot dog | ball, game | h
  Furong wants a quick bite. | hot dog, sandwich | bite | F
  I want some Italian food. | pizza | italian | h
  Let's share a meal with friends. | pizza | share, meal | h
  I want something with cheese and tomato. | pizza, sandwich | cheese, tomato | h
  Furong wants to have dinner. | pizza, sandwich, hot dog | dinner | F
  I want something sweet with my coffee. | donut, cake | sweet, coffee | h
  I'd like a pastry. | donut, cake | pastry | h
  Give me something glazed and sweet. | donut | glazed, sweet | h
  Furong wants a sugary treat. | donut, cake | sugary, treat | F
  I want to celebrate a birthday. | cake, wine glass | celebrate, birthday | h
  I'd like some dessert. | cake, donut | dessert | h
  We need something to put candles on. | cake | candle | h
  Furong wants to blow out the candles. | cake | candle | F

feeling: |
  # drinks
  I am thirsty. | bottle, cup, wine glass | thirsty | h
  My throat is so dry. | bottle, cup | dry, throat | h
  I'm parched after that run. | bottle, cup | parched | h
  I just got back from jogging and I'm dehydrated. | bottle, cup | dehydrated | h
  Furong looks really thirsty. | bottle, cup, wine glass | thirsty | F
  It's so hot today, I'm dying of thirst. | bottle, cup | hot, thirst | h
  I'm tired. | cup | tired | h
  I feel sleepy this morning. | cup | sleepy | h
  I'm freezing in here. | cup | freezing | h
  I can barely keep my eyes open. | cup | eye, open | h
  Furong is exhausted after the night shift. | cup | exhausted | F
  We're in the mood to celebrate tonight. | wine glass, cake | celebrate | h
  I want to relax after a long week. | wine glass, book | relax | h
  I just got promoted! | wine glass, cake | promote | h
  Furong feels like celebrating. | wine glass, cake | celebrate | F
  # food
  I am hungry. | banana, apple, sandwich, orange, hot dog, pizza, donut, cake | hungry | h
  I'm starving. | sandwich, hot dog, pizza, banana, apple | starving | h
  My stomach is growling. | banana, apple, sandwich, orange, hot dog, pizza, donut, cake | stomach, growl | h
  Furong hasn't eaten since breakfast and he's starving. | sandwich, hot dog, pizza, banana, apple | starving | F
  It's lunchtime and I haven't eaten. | sandwich, pizza, hot dog | lunchtime | h
  I feel weak and need some energy. | banana, apple | energy | h
  My legs are cramping. | banana | cramp | h
  I'm craving something crunchy. | apple, carrot | crunchy | h
  I've got a cold. | orange, cup | cold | h
  I'm craving something sour. | orange | sour | h
  I feel like I'm coming down with the flu. | orange, cup | flu | h
  Furong has a sore throat. | orange, cup | sore, throat | F
  I have a sweet tooth today. | donut, cake, banana, apple | sweet, tooth | h
  I'm craving sugar. | donut, cake | crave, sugar | h
  Today is my birthday! | cake | birthday | h
  Furong is in the mood for dessert. | cake, donut | dessert | F
  I'm on a diet. | broccoli, apple, carrot | diet | h
  I feel like I've been eating too much junk food. | broccoli, apple, carrot, orange | junk, food | h
  Furong is trying to lose weight. | broccoli, apple, carrot | lose, weight | F
  My rabbit looks hungry. | carrot | rabbit, hungry | h
  My eyesight is getting worse. | carrot | eyesight | h
  Furong's bunny is starving. | carrot | bunny | F
  # weather
  Looks like it's going to pour any minute. | umbrella | pour | h
  I can hear rain on the window. | umbrella | rain | h
  The sky is grey and it started raining. | umbrella | rain | h
  The sun is really strong today. | umbrella | sun | h
  It rained all morning and it's still coming down. | umbrella | rain | h
  Furong is about to walk home in the rain. | umbrella | rain | F
  It's so windy out today. | kite | windy | h
  There's a lovely breeze on the hill. | kite | breeze | h
  The wind has really picked up. | kite | wind | h
  Furong says the wind is perfect today. | kite | wind | F
  # moods
  I'm bored. | book, frisbee, sports ball, remote, cell phone, skateboard | bored | h
  There is nothing to do and I'm so bored. | book, frisbee, sports ball, remote, cell phone, skateboard | bored | h
  Furong is bored out of his mind. | book, frisbee, sports ball, remote, cell phone, skateboard | bored | F
  I feel lonely. | bird, cat, dog, teddy bear, cell phone | lonely | h
  I miss having company. | bird, cat, dog, teddy bear | company | h
  Furong is feeling a bit lonely. | bird, cat, dog, teddy bear, cell phone | lonely | F
  I'm scared of the dark. | teddy bear | scared | h
  I feel sad today. | teddy bear, cat, dog | sad | h
  I can't fall asleep. | teddy bear, book | asleep | h
  The baby won't stop crying. | teddy bear | baby, cry | h
  Furong had a nightmare and is frightened. | teddy bear | frightened | F
  I feel like I need a friend who'll always be there. | dog, cat | friend | h
  It's too quiet in here. | bird | quiet | h
  # outings
  I'm going hiking tomorrow morning. | backpack, bottle | hiking | h
  I have too much stuff to carry. | backpack, handbag | carry | h
  I'm off to school. | backpack | school | h
  Furong is leaving for a trip. | backpack | trip | F
  I'm heading out to the mall. | handbag | mall | h
  I'm going out tonight. | handbag | go, out | h
  Furong is off shopping. | handbag | shopping | F
  I have a job interview this afternoon. | tie | interview | h
  I'm going to a wedding. | tie | wedding | h
  I have a formal meeting with the boss. | tie | meeting | h
  Furong is nervous about his interview. | tie | interview | F
  # work and devices
  I have a deadline tomorrow. | laptop | deadline | h
  I've got so much work to do. | laptop, keyboard | work | h
  My inbox must be full by now. | laptop, cell phone | inbox | h
  Furong is behind on his assignments. | laptop, book | assignment | F
  This touchpad is driving me crazy. | mouse | touchpad | h
  My wrist hurts from using the trackpad. | mouse | trackpad | h
  I have a lot of typing ahead of me. | keyboard, laptop | typing | h
  Typing on this tablet screen is painful. | keyboard | typing | h
  The show is about to start. | remote | show | h
  I'm sick of this channel. | remote | channel | h
  This program is so boring. | remote | program | h
  Furong's favourite show is on now. | remote | show | F
  I'm waiting for an important message. | cell phone | message | h
  I miss my family back home. | cell phone | family | h
  I'm expecting a call from the doctor. | cell phone | call | h
  Furong is worried about his sister. | cell phone | worried | F
  # indoor
  I have an exam tomorrow. | book, laptop | exam | h
  I'm curious about history. | book | curious | h
  Furong has a test on Monday. | book, laptop | test | F
  I'm worried I'm going to be late. | clock, cell phone | late | h
  I wonder what time it is. | clock, cell phone | time | h
  I must get up early tomorrow. | clock, cell phone | early | h
  Furong keeps oversleeping. | clock | oversleep | F
  Someone just gave me a bunch of flowers. | vase | flower | h
  The room looks a bit bare. | vase | bare | h
  Furong picked some tulips from the garden. | vase | tulip | F
  This tape is impossible to tear. | scissors | tape, tear | h
  My nails are far too long. | scissors | nail | h
  The price tag on my shirt is itchy. | scissors | tag | h
  Furong can't get this parcel open. | scissors | parcel | F
  I have bad breath. | toothbrush | breath | h
  I just ate a lot of candy. | toothbrush | candy | h
  I'm getting ready for bed. | toothbrush, teddy bear, book | bed | h
  Furong's mouth tastes awful after the coffee. | toothbrush | mouth | F
  # sports
  I have baseball practice this evening. | baseball bat, baseball glove | baseball | h
  I have a tennis match later. | tennis racket | tennis | h
  I need some exercise. | sports ball, frisbee, tennis racket, skateboard | exercise | h
  I'm restless and want to move around. | sports ball, frisbee, skateboard | restless | h
  I'm heading to the skate park. | skateboard | skate | h
  I'm so full of energy today. | sports ball, frisbee, skateboard, kite | energy | h
  Furong has a big game this weekend. | sports ball, baseball bat, baseball glove | game | F
  I'm going to the court with friends. | tennis racket, sports ball | court | h
  I'm angry and I want to hit something. | baseball bat | hit | h
  The weather is perfect for the beach. | frisbee, sports ball, umbrella | beach | h
  Furong is going to the park. | frisbee, sports ball, kite | park | F

  # more feeling lines
  My soup is getting cold and I have nothing to eat it with. | spoon | soup | h
  The spaghetti is ready and I've got nothing to eat it with. | fork | spaghetti | h
  Furong made pasta for dinner tonight. | fork | pasta | F
  I'm making porridge for breakfast. | bowl, spoon | porridge | h
  My cereal box is open but there's nowhere to pour it. | bowl | cereal | h
  We're having a dinner party with fancy wine tonight. | wine glass | wine | h
  Our anniversary dinner starts in an hour. | wine glass, cake | anniversary | h
  Furong just opened a bottle of red wine. | wine glass | wine | F
  The forecast says storms this afternoon. | umbrella | storm | h
  I got soaked on the way here yesterday. | umbrella | soaked | h
  I miss the sound of birds singing in the morning. | bird | bird, sing | h
  I'm feeling down and could use a furry friend. | cat, dog, teddy bear | furry, friend | h
  Furong has always wanted a puppy to keep him company. | dog | company | F
  My kids are restless on this sunny day at the park. | frisbee, sports ball, kite | restless | h
  Furong is bored at the beach. | frisbee, sports ball | bored | F
  There's a perfect gust of wind on the beach today. | kite | wind | h
  My feet hurt from walking all the way to school. | skateboard | walk | h
  My laptop trackpad stopped working. | mouse | trackpad | h
  My fingers ache from tapping on this tiny screen. | keyboard | finger, screen | h
  My friend brought me roses for my birthday. | vase | rose | h
  I have no idea whether I'm on time for the bus. | clock, cell phone | time | h
  Furong missed the train because he lost track of time. | clock | time | F
  I skipped breakfast and lunch today. | sandwich, banana, apple, hot dog, pizza | skip | h
  I'm in the mood for something greasy. | hot dog, pizza | greasy | h
  Furong is throwing a party tonight. | pizza, cake, wine glass | party | F
  I need a sugar rush before the exam. | donut, cake | sugar | h
  I feel guilty about all the sweets I had. | broccoli, apple | guilty | h
  I'm about to go on a long bike ride. | banana, bottle | ride | h
  Furong's monkey keeps screeching for food. | banana | monkey | F
  I'm so sleepy I could nap on this desk. | cup | sleepy | h
  I'm off to the office for a big presentation. | tie, laptop | presentation | h
  I've got so many books to carry to class. | backpack | book | h

# UNSEEN: sentence structures absent from training. Format: base_type | text | items | item words | target
unseen: |
  feeling | A drink would be much appreciated right now. | bottle, cup, wine glass | drink | h
  vague | What I really need is something to cut this tape. | scissors | cut, tape | h
  vague | If you have something sweet, I'd love it. | donut, cake, banana, apple | sweet | h
  vague | Is there anything to read around here? | book | read | h
  feeling | Furong has been coughing all day. | orange, cup, bottle | cough | F
  feeling | Something for my sore throat, please. | cup, orange, bottle | sore, throat | h
  feeling | What a scorching day! | bottle, umbrella | scorching | h
  feeling | I could eat a horse. | sandwich, pizza, hot dog, banana, apple | eat | h
  vague | Which item can help me use computers more efficiently? | mouse, keyboard | computer | h
  clear | The phone, if you don't mind. | cell phone | phone | h
  clear | It's the mug that I'm after. | cup | mug | h
  clear | Was a banana left on the table for me? | banana | banana | h
  clear | Any chance the remote could be passed over? | remote | remote | h
  clear | My laptop, where has it gone? | laptop | laptop | h
  clear | That kitten would be lovely to hold. | cat | kitten | h
  clear | The scissors are needed by Furong. | scissors | scissors | F
  clear | It is the umbrella that Furong needs. | umbrella | umbrella | F
  clear | Should there be an apple, I'll take it. | apple | apple | h
  clear | Pizza, now, please! | pizza | pizza | h
  clear | What about that teddy bear? | teddy bear | teddy, bear | h
  feeling | I'm feeling under the weather. | cup, orange | weather | h
  feeling | It's raining cats and dogs out there. | umbrella | rain | h
  feeling | My stomach thinks my throat's been cut. | sandwich, pizza, hot dog, banana, apple | stomach | h
  feeling | I'm as dry as a bone. | bottle, cup | dry | h
  feeling | I'm on cloud nine tonight! | wine glass, cake | cloud | h
  feeling | I'm running on empty. | banana, sandwich, cup | empty | h
  feeling | I'm all thumbs with this touchpad. | mouse | touchpad | h
  feeling | Ugh, what a boring evening! | book, remote, cell phone | boring | h
  vague | Anything I could use to stay dry would be great. | umbrella | dry | h
  vague | Is there something I could kick around? | sports ball | kick | h
  vague | Whatever you've got for cutting paper, that's what I need. | scissors | cut, paper | h
  vague | If there's a pet I could stroke, bring it to me. | cat, dog | stroke, pet | h
  vague | Is anything here good for stirring tea? | spoon | stir, tea | h
  vague | What I'd love is something to flip through before bed. | book | flip | h
  vague | Something to change the channel with, please. | remote | channel | h
  vague | A way to call my mum would help a lot. | cell phone | call | h
  vague | Anything with strings that can hit a ball? | tennis racket | string, hit | h
  vague | Furong's monkey is the one who needs feeding. | banana | feed, monkey | F
  vague | Furong's rabbit has not been fed since morning. | carrot | feed, rabbit | F
  vague | Could something be found for Furong to wear to the wedding? | tie | wear, wedding | F
  vague | Furong told me he wanted to shoot some hoops. | sports ball | shoot, hoop | F
  vague | Flowers like these deserve something nice to stand in. | vase | flower | h
  vague | What's good for taking my books to class? | backpack | book, class | h
  vague | Nothing beats a slice of something with cheese on it. | pizza | cheese | h
  vague | Is there a thing for typing around here? | keyboard | typing | h
  vague | The cursor won't move unless I have something to push it with. | mouse | cursor | h
  vague | Were I to play catch, I'd need something for my hand. | baseball glove | catch, hand | h
  vague | How about something for the TV? | remote | tv | h
  vague | Where's that thing you fly on a windy day? | kite | fly, windy | h
  vague | Any fruit that's sour would hit the spot. | orange | sour, fruit | h
  vague | Whichever one makes a good smoothie, please. | banana | smoothie | h
  feeling | Furong has been out in the sun for hours. | bottle, umbrella | sun | F
  feeling | Furong's been yawning since lunch. | cup | yawn | F
  feeling | Poor Furong, his stomach keeps rumbling. | sandwich, pizza, hot dog, banana, apple | stomach, rumble | F
  feeling | Furong just heard the exam is tomorrow. | book | exam | F
  feeling | Furong's tulips are wilting on the counter. | vase | tulip | F
  feeling | Furong is the one with the job interview. | tie | interview | F
  feeling | Furong said the clouds look heavy and dark. | umbrella | cloud | F
  feeling | What a windy afternoon! | kite | windy | h
  feeling | How thirsty I am after that climb! | bottle, cup | thirsty | h
  feeling | Goodness, I'm famished! | sandwich, pizza, hot dog, banana, apple | famished | h
  feeling | Brr, it's chilly in here! | cup | chilly | h
  feeling | Wow, the baby is screaming again! | teddy bear | baby, scream | h
  feeling | Being this sleepy at noon is ridiculous. | cup | sleepy | h
  feeling | Having a cold is the worst. | orange, cup | cold | h
  feeling | Being alone all weekend has been hard. | cat, dog, bird, teddy bear, cell phone | alone | h
  feeling | It being my birthday, I deserve a treat. | cake, donut | birthday | h
  feeling | Unless I eat something soon, I'll faint. | banana, apple, sandwich, hot dog, pizza | eat, faint | h
  feeling | If it starts raining, I'll be soaked. | umbrella | rain | h
  feeling | In case my mum calls, I'd better be ready. | cell phone | call | h
  feeling | Should the alarm not ring, I'll miss my flight. | clock | alarm | h
  feeling | Deadlines like this one keep me up all night. | laptop | deadline | h
  feeling | Is it just me, or is it boiling in here? | bottle, cup | boiling | h
  feeling | Am I the only one who's hungry? | banana, apple, sandwich, orange, hot dog, pizza, donut, cake | hungry | h
  feeling | The sweet tooth strikes again! | donut, cake | sweet, tooth | h
  feeling | Mornings without caffeine are impossible. | cup | caffeine | h
  feeling | Too much candy, and now my teeth feel gross. | toothbrush | candy, teeth | h
  feeling | Lonely, that's how I feel today. | cat, dog, bird, teddy bear | lonely | h
  clear | A slice of cake is what I'm craving. | cake | cake | h
  clear | Is there a fork anywhere? | fork | fork | h
  clear | Do you have a spoon I could use? | spoon | spoon | h
  clear | The bowl, if it's not too much trouble. | bowl | bowl | h
  clear | Furong's racket is the one he wants. | tennis racket | racket | F
  clear | Furong has been asking for the skateboard all morning. | skateboard | skateboard | F
  clear | A puppy! Can I hold it? | dog | puppy | h
  clear | Whose toothbrush is that? Mine? Pass it here. | toothbrush | toothbrush | h
  clear | The vase would look better next to me. | vase | vase | h
  clear | Isn't that my backpack on the table? | backpack | backpack | h
  clear | What I'd like is the baseball glove. | baseball glove | glove | h
  clear | If the remote is there, let me have it. | remote | remote | h
  clear | Is that a hot dog? I'll have it! | hot dog | hot, dog | h
  clear | An orange would be wonderful, thank you. | orange | orange | h
  clear | The kite is what Furong's been dreaming of. | kite | kite | F
  clear | Any chance of a sandwich? | sandwich | sandwich | h
  clear | The clock, is it within reach? | clock | clock | h
  clear | Is the keyboard free? I'll take it. | keyboard | keyboard | h
  clear | Furong's handbag has been left on the table. | handbag | handbag | F
  clear | Oh, a frisbee! Over here, please! | frisbee | frisbee | h
  clear | The wine glass ought to be handed to Furong. | wine glass | glass | F
  clear | Is there a bottle of water I could have? | bottle | bottle, water | h
  clear | It's the donut I was hoping for. | donut | donut | h

# EPISODES for simulated users. Format: opening | goal | target | hints separated by " ; " (0-2 hints)
# The hint is what the simulated person says if the robot proposes something other than the goal.
episodes: |
  I could really use something to drink. | bottle | h | No, something cold ; the water, please
  I could really use something to drink. | cup | h | no, something hot ; the one for tea
  I could really use something to drink. | wine glass | h | No, I'd like some wine ; the glass, please
  I'm feeling peckish. | orange | h | No, something sour ; the citrus one
  I'm feeling peckish. | donut | h | no, something sweet ; the pastry
  I'm feeling peckish. | sandwich | h | no, a proper meal ; something with bread
  I'm feeling peckish. | banana | h | No, a fruit ; the yellow one
  Furong is feeling peckish. | apple | F | no, something crunchy ; the red fruit
  Furong is feeling peckish. | pizza | F | no, something Italian
  Please get Furong something to snack on. | carrot | F | no, a vegetable ; the orange one
  I need cheering up. | teddy bear | h | No, something soft to hug
  I need cheering up. | cake | h | no, something sweet ; dessert, please
  I need cheering up. | cat | h | no, a pet ; one that purrs
  Furong needs cheering up. | dog | F | no, a pet ; the one that barks
  It's going to be a long night of work. | laptop | h | No, I need to write ; the computer
  It's going to be a long night of work. | cup | h | no, I need coffee
  It's going to be a long night of work. | keyboard | h | no, for typing
  Grab me the thing for the telly. | remote | h | no, to change the channel
  Could you pass the utensil over? | fork | h | no, the one with prongs
  Could you pass the utensil over? | spoon | h | no, for my soup
  Could you pass Furong the utensil? | spoon | F | no, for stirring ; no, for Furong
  I want to play outside. | frisbee | h | no, something to throw ; the disc
  I want to play outside. | kite | h | no, something that flies in the wind
  I want to play outside. | sports ball | h | no, something to kick
  I want to play outside. | skateboard | h | no, something to ride
  Furong wants to play outside. | baseball bat | F | no, something to hit with ; the bat
  Furong wants to play outside. | tennis racket | F | no, for tennis
  I'm heading out soon. | umbrella | h | No, it might rain ; the one that keeps me dry
  I'm heading out soon. | handbag | h | no, for my wallet and keys
  I'm heading out soon. | backpack | h | no, the one I wear on my back
  I'm heading out soon. | cell phone | h | no, so I can call people
  Furong is heading out soon. | umbrella | F | no, it's raining ; no, for Furong
  Furong is heading out soon. | tie | F | no, he's going to a wedding
  Please bring me my bag. | handbag | h | no, the red one ; the purse
  Please bring me my bag. | backpack | h | no, the green one ; the rucksack
  Bring Furong his bag. | backpack | F | no, the rucksack ; no, it's for Furong
  Hand me something from the kitchen. | bowl | h | no, something for cereal
  Hand me something from the kitchen. | wine glass | h | no, for wine
  Hand me something from the kitchen. | bottle | h | no, the one with water in it
  Give Furong a pet to play with. | bird | F | no, the one that sings
  Give Furong a pet to play with. | cat | F | no, the one that meows
  Give me a pet to play with. | dog | h | no, the one that fetches
  Something for Furong's desk, please. | mouse | F | no, to move the cursor
  Something for my desk, please. | clock | h | no, to tell the time
  Something for my desk, please. | vase | h | no, for flowers
  My mouth feels gross. | toothbrush | h | no, to brush my teeth
  My mouth feels gross. | bottle | h | no, I just want some water
  I'm getting ready for a trip. | backpack | h | no, to pack my things
  I'm getting ready for a trip. | book | h | no, something to read on the plane
  I'm getting ready for a trip. | cell phone | h | no, to call my family
  Give that to Furong. | apple | F | no, the apple ; no, for Furong
  Give that to Furong. | scissors | F | no, the scissors
  Let me have the fruit. | banana | h | no, the yellow one
  Let me have the fruit. | apple | h | no, the red one
  Let me have the fruit. | orange | h | no, the sour one
  Furong would like some fruit. | banana | F | no, the one you peel ; no, for Furong
  Furong would like some fruit. | orange | F | no, something sour
  I fancy something sweet. | cake | h | no, the birthday one
  I fancy something sweet. | donut | h | no, the glazed one
  I fancy something sweet. | apple | h | no, a fruit
  Can you hand over the ball thing? | sports ball | h | no, the round one
  Can you hand over the ball thing? | baseball glove | h | no, for catching
  It's been a long, cold day. | cup | h | no, something hot to drink
  It's been a long, cold day. | teddy bear | h | no, something to cuddle
  Furong's had a long day. | cup | F | no, some tea ; no, for Furong
  Furong's had a long day. | book | F | no, something to read
  Pass me the green thing. | broccoli | h | no, the vegetable
  Pass me the green thing. | backpack | h | no, the bag
  Pass me the green thing. | tennis racket | h | no, the one for tennis
  Pass me the green thing. | toothbrush | h | no, for my teeth
  Pass Furong the black thing. | remote | F | no, for the TV ; no, for Furong
  Pass Furong the black thing. | keyboard | F | no, for typing
  Pass Furong the black thing. | umbrella | F | no, for the rain
  Could I get the white one? | cup | h | no, the mug
  Could I get the white one? | clock | h | no, the clock
  Could I get the white one? | sports ball | h | no, the ball
  I want the mug. | cup | h |
  Furong needs his phone. | cell phone | F | no, for Furong
  I'd like the tennis racket. | tennis racket | h |
  Hand Furong the scissors. | scissors | F | no, it's for Furong
  Can I have the hot dog? | hot dog | h |
  I'd like the book on the table. | book | h |
# Held-out TEST episodes: written after the choice gap was calibrated on `episodes` above, never used
# to fit or calibrate anything; `handover simulate corpora/episodes/test.jsonl` is the honest check.
test_episodes: |
  My throat is really dry. | bottle | h | no, something cold ; the water bottle
  My throat is really dry. | cup | h | no, a warm drink ; tea, please
  Furong looks parched. | bottle | F | no, some water ; no, for Furong
  I could do with a nightcap. | wine glass | h | no, something alcoholic ; the glass
  We're toasting the bride and groom. | wine glass | h | no, for the champagne
  My tummy is rumbling. | sandwich | h | no, something filling ; the one with bread
  My tummy is rumbling. | pizza | h | no, something cheesy ; the Italian one
  My tummy is rumbling. | hot dog | h | no, a sausage
  Furong skipped lunch. | sandwich | F | no, something with bread ; no, for Furong
  Furong skipped lunch. | banana | F | no, some fruit ; the yellow one
  I want something healthy to nibble. | carrot | h | no, something orange ; the vegetable
  I want something healthy to nibble. | broccoli | h | no, something green
  I want something healthy to nibble. | apple | h | no, a fruit ; the red one
  It's my birthday today! | cake | h | no, something with candles
  I'd love a treat with my coffee. | donut | h | no, the one with a hole
  I'd love a treat with my coffee. | cake | h | no, a slice of something
  I feel a bit down today. | teddy bear | h | no, something soft ; the toy bear
  I feel a bit down today. | dog | h | no, an animal ; the one that wags its tail
  Furong feels a bit down. | cat | F | no, a furry pet ; no, for Furong
  I miss hearing birdsong. | bird | h | no, the animal
  I've got an essay due tomorrow. | laptop | h | no, the computer
  I've got an essay due tomorrow. | book | h | no, for studying ; something to read
  I need to type a long email. | keyboard | h | no, the thing with keys
  I need to type a long email. | laptop | h | no, the whole computer
  The cursor won't move. | mouse | h | no, the computer mouse
  Furong wants to watch the news. | remote | F | no, to switch the TV on ; no, for Furong
  I need to ring my mum. | cell phone | h | no, the phone
  What time is it? | clock | h | no, the one with hands
  I'm running late for my meeting. | clock | h | no, to check the time
  I'm running late for my meeting. | tie | h | no, something to wear ; the neck one
  I've got a job interview. | tie | h | no, to look smart
  Furong is off to a wedding. | tie | F | no, something to wear ; no, for Furong
  The sky is getting dark and cloudy. | umbrella | h | no, for the rain
  We're going on a hike later. | backpack | h | no, to carry my stuff ; the bag
  We're going on a hike later. | bottle | h | no, something to drink
  I'm off to the shops. | handbag | h | no, for my purse ; the red bag
  Furong is going to school. | backpack | F | no, to carry books ; no, for Furong
  These flowers need a home. | vase | h | no, to put them in water
  I have to open this parcel. | scissors | h | no, to cut the tape
  I need to trim this string. | scissors | h | no, something sharp
  I just ate and my teeth feel dirty. | toothbrush | h | no, for my teeth
  Let's have some fun in the garden. | frisbee | h | no, something to throw ; the disc
  Let's have some fun in the garden. | sports ball | h | no, something to kick ; the ball
  Let's have some fun in the garden. | kite | h | no, it's windy today
  Furong wants to play a sport. | tennis racket | F | no, for tennis ; no, for Furong
  Furong wants to play a sport. | baseball bat | F | no, for baseball ; the bat
  Furong wants to play a sport. | baseball glove | F | no, to catch the ball
  I want to go to the skate park. | skateboard | h | no, the board with wheels
  It's breezy at the beach. | kite | h | no, something that flies
  I'll have soup for dinner. | spoon | h | no, to eat the soup
  I'll have soup for dinner. | bowl | h | no, something to pour it into
  I'm eating spaghetti. | fork | h | no, the one with prongs
  I'm stirring my tea. | spoon | h | no, the small one
  Breakfast cereal time. | bowl | h | no, to pour it in
  Breakfast cereal time. | spoon | h | no, to eat it with
  I want to read a story. | book | h | no, the novel
  Hand me that snack. | donut | h | no, the sweet one ; the doughnut
  Hand me that snack. | hot dog | h | no, the savoury one
  Can you give Furong the fruit? | orange | F | no, the citrus one ; no, for Furong
  Could you pass the sports stuff? | sports ball | h | no, the round one
  Could you pass the sports stuff? | baseball glove | h | no, to wear on my hand
  Give me the tableware. | cup | h | no, for a drink
  Give me the tableware. | fork | h | no, to eat with
  I'd like a cup of coffee. | cup | h |
  Pass me a banana. | banana | h |
  Furong needs the laptop for work. | laptop | F | no, for Furong
  Please hand me the kite. | kite | h |
  Could you get me the remote control? | remote | h |
  I'd like the teddy. | teddy bear | h |
  Give Furong the umbrella. | umbrella | F | no, it's for Furong
