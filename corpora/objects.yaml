# The object catalog: the 41 COCO household classes Li et al. (2021) kept, in 7 categories.
# Written by hand for this project. Each item carries:
#   category     one of the 7 categories (a scenario is 3 of them; its scene is all their items)
#   aliases      common names and synonyms a person uses for it ("mug" for cup)
#   hypernyms    broader words it falls under ("fruit", "container")
#   uses         what a person does with it, as short verb phrases (drives vague requests)
#   needs        feelings or situations it helps with (drives feeling requests)
#   description  one plain sentence of common knowledge, embedded for ranking
#   colour       a colour name and RGB in 0..1 for the simulator proxy
#   shape        box | cylinder | sphere | capsule: the simulator's physical proxy
#   size         [length, width, height] in metres. Proxies are table-top (toy) scale so that
#                every item has one horizontal side a parallel gripper (8 cm) can close on.
users: [host, Furong]
speaker: host
categories: [animal, accessory, kitchen, sports, electronic, indoor, food]
items:
  - name: bird
    category: animal
    aliases: [parrot, budgie, canary, birdie, toy bird]
    hypernyms: [animal, pet, toy]
    uses: [feed the bird, listen to it sing, watch it fly, play with a toy bird]
    needs: [lonely, want a pet that sings]
    description: A small toy bird with feathers and wings that chirps and sings.
    colour: {name: blue, rgb: [0.15, 0.35, 0.85]}
    shape: capsule
    size: [0.08, 0.04, 0.04]
  - name: cat
    category: animal
    aliases: [kitty, kitten, toy cat, pussycat]
    hypernyms: [animal, pet, toy]
    uses: [stroke the cat, pet it, cuddle something furry, play with a kitten]
    needs: [lonely, want something soft that purrs]
    description: A small furry toy cat that meows, purrs and chases mice.
    colour: {name: orange, rgb: [0.95, 0.55, 0.15]}
    shape: box
    size: [0.09, 0.045, 0.06]
  - name: dog
    category: animal
    aliases: [puppy, doggy, toy dog, pooch]
    hypernyms: [animal, pet, toy]
    uses: [walk the dog, play fetch, pet a puppy]
    needs: [lonely, want a loyal companion]
    description: A small toy dog, a loyal pet that barks, wags its tail and fetches.
    colour: {name: brown, rgb: [0.5, 0.32, 0.16]}
    shape: box
    size: [0.1, 0.045, 0.06]
  - name: backpack
    category: accessory
    aliases: [rucksack, schoolbag, knapsack, daypack]
    hypernyms: [bag, luggage, accessory]
    uses: [carry my books, pack for a hike, go to school, travel]
    needs: [going hiking, off to school, have too much to carry]
    description: A bag with shoulder straps worn on the back to carry books and things to school or on a hike.
    colour: {name: green, rgb: [0.2, 0.55, 0.25]}
    shape: box
    size: [0.1, 0.05, 0.11]
  - name: umbrella
    category: accessory
    aliases: [brolly, parasol]
    hypernyms: [accessory, rain gear]
    uses: [stay dry, keep the rain off, shelter from the sun]
    needs: [it is raining, it is pouring, it will rain, rainy weather outside]
    description: An umbrella keeps you dry when it rains and shades you from the sun.
    colour: {name: black, rgb: [0.08, 0.08, 0.1]}
    shape: cylinder
    size: [0.035, 0.035, 0.2]
  - name: handbag
    category: accessory
    aliases: [purse, bag, clutch, pocketbook]
    hypernyms: [bag, accessory]
    uses: [carry my wallet and keys, go shopping, hold my makeup]
    needs: [going out, going shopping]
    description: A small bag for a wallet, keys and makeup, carried when going out or shopping.
    colour: {name: red, rgb: [0.8, 0.1, 0.15]}
    shape: box
    size: [0.12, 0.05, 0.09]
  - name: tie
    category: accessory
    aliases: [necktie, bow tie, cravat]
    hypernyms: [clothing, accessory]
    uses: [dress up, dress formally, wear with a suit]
    needs: [have a job interview, going to a wedding, formal meeting]
    description: A necktie worn with a shirt and suit to dress formally for work or a wedding.
    colour: {name: purple, rgb: [0.45, 0.15, 0.6]}
    shape: box
    size: [0.2, 0.04, 0.015]
  - name: bottle
    category: kitchen
    aliases: [water bottle, flask, water, soda, cola]
    hypernyms: [container, drink, beverage]
    uses: [drink water, quench my thirst, have a drink, pour a drink]
    needs: [thirsty, dehydrated, throat is dry, after running]
    description: A bottle of cold water or soda to drink when you are thirsty.
    colour: {name: cyan, rgb: [0.2, 0.75, 0.85]}
    shape: cylinder
    size: [0.03, 0.03, 0.18]
  - name: wine glass
    category: kitchen
    aliases: [wineglass, goblet, glass, stemware, glass of wine, wine]
    hypernyms: [glass, container, glassware, alcoholic drink]
    uses: [drink wine, have a toast, celebrate]
    needs: [want to celebrate, relax in the evening]
    description: A stemmed glass for wine, champagne or another alcoholic drink at dinner or for a toast.
    colour: {name: white, rgb: [0.85, 0.9, 0.95]}
    shape: cylinder
    size: [0.03, 0.03, 0.14]
  - name: cup
    category: kitchen
    aliases: [mug, teacup, coffee cup, cup of tea, cup of coffee]
    hypernyms: [container, tableware]
    uses: [drink tea, drink coffee, have a hot drink]
    needs: [sleepy, cold, thirsty, need caffeine]
    description: A cup or mug for a hot drink such as tea or coffee.
    colour: {name: white, rgb: [0.95, 0.95, 0.92]}
    shape: cylinder
    size: [0.035, 0.035, 0.09]
  - name: fork
    category: kitchen
    aliases: [table fork, dinner fork]
    hypernyms: [cutlery, utensil, silverware]
    uses: [eat my salad, eat pasta, spear food]
    needs: [dinner is served, want to eat noodles]
    description: A fork with prongs for eating salad, pasta and meat.
    colour: {name: silver, rgb: [0.75, 0.75, 0.78]}
    shape: box
    size: [0.18, 0.025, 0.015]
  - name: spoon
    category: kitchen
    aliases: [teaspoon, tablespoon, soup spoon]
    hypernyms: [cutlery, utensil, silverware]
    uses: [eat soup, stir my tea, eat cereal, eat ice cream]
    needs: [soup is ready, want some yogurt]
    description: A spoon for eating soup, cereal or yogurt and for stirring tea.
    colour: {name: silver, rgb: [0.78, 0.78, 0.8]}
    shape: box
    size: [0.16, 0.03, 0.015]
  - name: bowl
    category: kitchen
    aliases: [dish, basin, cereal bowl]
    hypernyms: [container, tableware, dish]
    uses: [eat cereal, serve soup, mix a salad, hold rice]
    needs: [want breakfast cereal, soup to serve]
    description: A round deep dish for soup, cereal, rice or salad.
    colour: {name: white, rgb: [0.9, 0.88, 0.82]}
    shape: cylinder
    size: [0.05, 0.05, 0.05]
  - name: frisbee
    category: sports
    aliases: [flying disc, disc]
    hypernyms: [toy, sports equipment]
    uses: [throw and catch, play at the beach, play in the park]
    needs: [bored, want to play outside]
    description: A flying plastic disc thrown and caught for fun in the park or at the beach.
    colour: {name: yellow, rgb: [0.95, 0.85, 0.1]}
    shape: cylinder
    size: [0.06, 0.06, 0.02]
  - name: sports ball
    category: sports
    aliases: [ball, football, soccer ball, basketball, volleyball]
    hypernyms: [toy, sports equipment]
    uses: [play football, kick a ball, shoot hoops, play a game]
    needs: [bored, want to play a game, want exercise]
    description: A ball for playing football, soccer, basketball or volleyball.
    colour: {name: white, rgb: [0.95, 0.95, 0.95]}
    shape: sphere
    size: [0.055, 0.055, 0.055]
  - name: kite
    category: sports
    aliases: [paper kite]
    hypernyms: [toy]
    uses: [fly it in the wind, play on a windy day]
    needs: [it is windy, there is a strong breeze]
    description: A kite on a string that flies high in the sky on a windy day.
    colour: {name: red, rgb: [0.9, 0.15, 0.2]}
    shape: box
    size: [0.12, 0.05, 0.015]
  - name: baseball bat
    category: sports
    aliases: [bat, slugger]
    hypernyms: [sports equipment, club]
    uses: [hit a home run, play baseball, swing at the ball]
    needs: [baseball practice, want to hit something]
    description: A wooden bat used to hit the ball in a baseball game.
    colour: {name: brown, rgb: [0.6, 0.42, 0.22]}
    shape: capsule
    size: [0.2, 0.03, 0.03]
  - name: baseball glove
    category: sports
    aliases: [mitt, glove, catcher's mitt, baseball mitt]
    hypernyms: [sports equipment, glove]
    uses: [catch a baseball, play catch]
    needs: [baseball practice, want to catch]
    description: A leather mitt worn on the hand to catch the ball in baseball.
    colour: {name: brown, rgb: [0.45, 0.28, 0.14]}
    shape: box
    size: [0.09, 0.05, 0.04]
  - name: skateboard
    category: sports
    aliases: [board, skate deck, longboard]
    hypernyms: [sports equipment, toy, vehicle]
    uses: [skate in the park, ride down the street, do tricks]
    needs: [want to ride, going to the skate park]
    description: A board on four wheels to ride and do tricks at the skate park.
    colour: {name: orange, rgb: [0.95, 0.45, 0.1]}
    shape: box
    size: [0.2, 0.05, 0.025]
  - name: tennis racket
    category: sports
    aliases: [racket, racquet, tennis racquet]
    hypernyms: [sports equipment]
    uses: [play tennis, hit a tennis ball, play badminton]
    needs: [tennis match, going to the court]
    description: A racket with strings used to hit the ball in a tennis match.
    colour: {name: green, rgb: [0.3, 0.8, 0.2]}
    shape: box
    size: [0.2, 0.05, 0.02]
  - name: laptop
    category: electronic
    aliases: [notebook computer, computer, notebook, macbook]
    hypernyms: [computer, electronic device]
    uses: [do my homework, write an email, browse the internet, work on a report]
    needs: [have work to do, need to check my email, deadline tomorrow]
    description: A portable computer for work, email, writing and browsing the internet.
    colour: {name: grey, rgb: [0.5, 0.5, 0.55]}
    shape: box
    size: [0.16, 0.05, 0.02]
  - name: mouse
    category: electronic
    aliases: [computer mouse, wireless mouse]
    hypernyms: [electronic device, computer accessory]
    uses: [click on the screen, move the cursor, use the computer]
    needs: [the touchpad is annoying]
    description: A computer mouse to move the cursor and click on the screen.
    colour: {name: black, rgb: [0.1, 0.1, 0.12]}
    shape: capsule
    size: [0.09, 0.05, 0.035]
  - name: remote
    category: electronic
    aliases: [remote control, controller, tv remote, clicker]
    hypernyms: [electronic device]
    uses: [control the tv, change the channel, turn up the volume, watch television]
    needs: [bored of this channel, the show is starting]
    description: A remote control to change the TV channel and the volume.
    colour: {name: black, rgb: [0.12, 0.12, 0.14]}
    shape: box
    size: [0.14, 0.04, 0.02]
  - name: keyboard
    category: electronic
    aliases: [computer keyboard, keypad]
    hypernyms: [electronic device, computer accessory]
    uses: [type a letter, type faster, enter text]
    needs: [have a lot to type]
    description: A computer keyboard with keys for typing text.
    colour: {name: black, rgb: [0.15, 0.15, 0.18]}
    shape: box
    size: [0.2, 0.055, 0.02]
  - name: cell phone
    category: electronic
    aliases: [phone, mobile, mobile phone, smartphone, cellphone, iphone]
    hypernyms: [electronic device, telephone]
    uses: [call my mother, send a text, check messages, take a photo]
    needs: [need to call someone, waiting for a message]
    description: A mobile phone to make calls, send text messages and take photos.
    colour: {name: black, rgb: [0.1, 0.1, 0.1]}
    shape: box
    size: [0.14, 0.05, 0.012]
  - name: book
    category: indoor
    aliases: [novel, textbook, paperback, storybook]
    hypernyms: [reading material, publication]
    uses: [read a story, study for the exam, read before bed, read on a train or a plane, pass the time on a trip]
    needs: [bored, have an exam tomorrow, want to learn]
    description: A book with pages to read a story or to study, at home or on a journey.
    colour: {name: blue, rgb: [0.2, 0.25, 0.7]}
    shape: box
    size: [0.15, 0.055, 0.03]
  - name: clock
    category: indoor
    aliases: [alarm clock, timepiece, watch]
    hypernyms: [timepiece, device]
    uses: [check the time, set an alarm, wake up on time]
    needs: [am I late, what time is it, must wake up early]
    description: A clock that tells the time and rings an alarm to wake you up.
    colour: {name: white, rgb: [0.92, 0.92, 0.9]}
    shape: cylinder
    size: [0.045, 0.045, 0.05]
  - name: vase
    category: indoor
    aliases: [flower vase, urn, jar]
    hypernyms: [container, decoration]
    uses: [put flowers in, arrange the roses, decorate the room]
    needs: [got a bunch of flowers, the room looks bare]
    description: A vase to hold flowers and water as a decoration.
    colour: {name: blue, rgb: [0.25, 0.45, 0.8]}
    shape: cylinder
    size: [0.035, 0.035, 0.13]
  - name: scissors
    category: indoor
    aliases: [shears, pair of scissors, clippers]
    hypernyms: [tool, cutting tool]
    uses: [cut paper, cut this string, trim the ribbon, open the package]
    needs: [need to cut something]
    description: A pair of scissors with two blades to cut paper, string or cloth.
    colour: {name: red, rgb: [0.85, 0.2, 0.2]}
    shape: box
    size: [0.14, 0.05, 0.012]
  - name: teddy bear
    category: indoor
    aliases: [teddy, stuffed animal, plush bear, soft toy, stuffed bear]
    hypernyms: [toy, stuffed toy]
    uses: [hug something soft, cuddle in bed, comfort the baby]
    needs: [lonely, scared, sad, cannot sleep, the baby is crying]
    description: A soft stuffed toy bear to hug and cuddle for comfort at bedtime.
    colour: {name: brown, rgb: [0.65, 0.45, 0.25]}
    shape: box
    size: [0.08, 0.05, 0.09]
  - name: toothbrush
    category: indoor
    aliases: [tooth brush, electric toothbrush]
    hypernyms: [hygiene product, brush]
    uses: [brush my teeth, clean my teeth]
    needs: [bad breath, going to bed, just ate candy]
    description: A small brush for cleaning your teeth in the morning and before bed.
    colour: {name: green, rgb: [0.3, 0.85, 0.6]}
    shape: box
    size: [0.18, 0.02, 0.02]
  - name: banana
    category: food
    aliases: [bananas, plantain]
    hypernyms: [fruit, food, snack]
    uses: [feed the monkey, make a smoothie, eat a fruit, peel something]
    needs: [hungry, need energy, low on potassium]
    description: A long yellow sweet fruit that you peel, loved by monkeys.
    colour: {name: yellow, rgb: [0.98, 0.85, 0.2]}
    shape: capsule
    size: [0.16, 0.035, 0.035]
  - name: apple
    category: food
    aliases: [apples, red apple, green apple]
    hypernyms: [fruit, food, snack]
    uses: [eat a fruit, bake a pie, have a healthy snack]
    needs: [hungry, want something crunchy and sweet]
    description: A round crunchy sweet fruit, red or green, a healthy snack.
    colour: {name: red, rgb: [0.8, 0.1, 0.1]}
    shape: sphere
    size: [0.06, 0.06, 0.06]
  - name: sandwich
    category: food
    aliases: [sub, burger, toast, sarnie]
    hypernyms: [food, meal, snack]
    uses: [have lunch, eat a quick meal, take lunch to work]
    needs: [hungry, starving, lunchtime]
    description: A sandwich of bread with ham and cheese for a quick lunch.
    colour: {name: beige, rgb: [0.9, 0.78, 0.55]}
    shape: box
    size: [0.1, 0.05, 0.04]
  - name: orange
    category: food
    aliases: [oranges, tangerine, mandarin, clementine]
    hypernyms: [fruit, citrus, food]
    uses: [make juice, squeeze fresh juice, eat a fruit]
    needs: [want something sour, need vitamin c, have a cold]
    description: A round sour and juicy citrus fruit full of vitamin C.
    colour: {name: orange, rgb: [1.0, 0.55, 0.0]}
    shape: sphere
    size: [0.06, 0.06, 0.06]
  - name: broccoli
    category: food
    aliases: [broccolis, greens]
    hypernyms: [vegetable, food]
    uses: [make a salad, cook vegetables, eat healthy]
    needs: [on a diet, want to eat healthy]
    description: A green vegetable with a thick stalk, healthy to cook or steam.
    colour: {name: green, rgb: [0.15, 0.55, 0.15]}
    shape: box
    size: [0.08, 0.05, 0.07]
  - name: carrot
    category: food
    aliases: [carrots]
    hypernyms: [vegetable, food, root]
    uses: [feed the rabbit, feed my bunny, make a salad, cook vegetables]
    needs: [rabbit is hungry, want good eyesight]
    description: A long orange root vegetable that rabbits love to eat.
    colour: {name: orange, rgb: [0.95, 0.45, 0.05]}
    shape: capsule
    size: [0.15, 0.03, 0.03]
  - name: hot dog
    category: food
    aliases: [hotdog, sausage, frankfurter, wiener]
    hypernyms: [food, fast food, snack]
    uses: [have a quick bite, eat at the ball game, grab fast food]
    needs: [hungry, starving]
    description: A hot sausage in a bun with mustard and ketchup, fast food.
    colour: {name: red, rgb: [0.75, 0.3, 0.2]}
    shape: capsule
    size: [0.14, 0.035, 0.035]
  - name: pizza
    category: food
    aliases: [pizza slice, slice of pizza]
    hypernyms: [food, fast food, meal]
    uses: [have dinner, share a meal with friends, eat italian food]
    needs: [hungry, starving, party time]
    description: A slice of pizza with cheese and tomato, Italian fast food.
    colour: {name: yellow, rgb: [0.95, 0.75, 0.3]}
    shape: box
    size: [0.12, 0.05, 0.015]
  - name: donut
    category: food
    aliases: [doughnut, donuts, doughnuts]
    hypernyms: [food, pastry, dessert, snack]
    uses: [have something sweet, eat a pastry with coffee]
    needs: [craving sugar, want something sweet]
    description: A sweet fried ring of dough with sugar glaze, a pastry treat.
    colour: {name: pink, rgb: [0.95, 0.55, 0.7]}
    shape: cylinder
    size: [0.045, 0.045, 0.03]
  - name: cake
    category: food
    aliases: [cupcake, cheesecake, birthday cake, piece of cake]
    hypernyms: [food, dessert, pastry]
    uses: [celebrate a birthday, have dessert, blow out the candles]
    needs: [it is my birthday, want something sweet, craving dessert]
    description: A sweet cake with cream and candles for a birthday or dessert.
    colour: {name: pink, rgb: [0.98, 0.8, 0.85]}
    shape: box
    size: [0.08, 0.05, 0.06]
