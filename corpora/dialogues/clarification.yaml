# Choice questions over the candidate set, their answers, and "nothing fits".
# choice_gap is the candidate set's width (standardised score units): the calibrated width is a
# conformal quantile, and a set of two or three is offered as a choice, a wider one asked openly.
# The choice dialogues set the width by hand to exercise the question-and-answer branch on purpose,
# most to offer exactly two objects.
- name: choice-fruit-answer-by-name
  choice_gap: 1.0
  scene: [apple, banana, book, cup]
  turns:
    - user: Can I have some fruit?
      expect: {asks: true, offers: [apple, banana], says: which one}
    - user: the banana
      expect: {hands_over: banana, to: host}

- name: choice-fruit-answer-first
  choice_gap: 1.0
  scene: [apple, banana, book, cup]
  turns:
    - user: Can I have some fruit?
      expect: {asks: true}
    - user: the apple one, please
      expect: {hands_over: apple}

- name: choice-answer-names-a-third-item
  choice_gap: 0.1     # two offers: apple and banana lead orange by 0.15
  scene: [apple, banana, orange, book]
  turns:
    - user: Can I have some fruit?
      expect: {asks: true, offers: [apple, banana]}
    - user: the orange
      expect: {asks: false, says: orange}

- name: choice-answer-names-unoffered-item-in-big-scene
  choice_gap: 0.35    # three offers: sandwich, pizza and hot dog (the apple trails by 0.74)
  scene: [banana, apple, sandwich, orange, broccoli, carrot, hot dog, pizza, donut, cake]
  turns:
    - user: I'm starving
      expect: {asks: true}
    - user: I'd rather have the broccoli
      expect: {asks: false, says: broccoli}

- name: choice-pets-answer-dog
  choice_gap: 1.0
  scene: [cat, dog, book, fork]
  turns:
    - user: I want a pet
      expect: {asks: true, offers: [cat, dog]}
    - user: the dog
      expect: {hands_over: dog}

- name: choice-pets-neither
  choice_gap: 0.5     # two offers: dog and cat (the bird trails by 0.75)
  scene: [bird, cat, dog, book, fork]
  turns:
    - user: I want a pet
      expect: {asks: true}
    - user: neither
      expect: {proposes: bird}
    - user: yes
      expect: {hands_over: bird}

- name: choice-answer-yes-is-not-a-choice
  choice_gap: 1.0
  scene: [apple, banana, book, cup]
  turns:
    - user: Can I have some fruit?
      expect: {asks: true}
    - user: yes
      expect: {asks: true}
    - user: the banana
      expect: {hands_over: banana}

- name: choice-answer-plain-no
  choice_gap: 0.1     # two offers: apple and banana
  scene: [apple, banana, orange, book]
  turns:
    - user: Can I have some fruit?
      expect: {asks: true}
    - user: no
      expect: {proposes: orange}

- name: choice-answer-no-with-info
  choice_gap: 0.1     # two offers: apple and banana
  scene: [apple, banana, orange, book]
  turns:
    - user: I fancy some fruit
      expect: {asks: true}
    - user: No, I want something sour
      expect: {proposes: orange}
    - user: yes
      expect: {hands_over: orange}

- name: choice-answer-for-someone-else
  choice_gap: 1.0
  scene: [cat, dog, book, fork]
  users: [host, Furong]
  turns:
    - user: I want a pet
      expect: {asks: true}
    - user: the dog, for Furong
      expect: {to: Furong, says: dog}

- name: no-choice-when-clear
  scene: [banana, apple, sandwich, orange, broccoli, carrot, hot dog, pizza, donut, cake]
  turns:
    - user: I'd like the broccoli please
      expect: {proposes: broccoli, asks: false}

- name: nothing-fits-tired
  scene: [fork, spoon, bowl, scissors]
  turns:
    - user: I'm so tired I can barely keep my eyes open
      expect: {action: nothing_fits, says: don't see anything}

- name: nothing-fits-then-new-request
  scene: [fork, spoon, bowl, scissors]
  turns:
    - user: I'm worn out after work
      expect: {action: nothing_fits}
    - user: fine, just give me the bowl
      expect: {proposes: bowl}
    - user: yes
      expect: {hands_over: bowl}

- name: nothing-fits-rain-without-umbrella
  scene: [apple, banana, orange, cake]
  turns:
    - user: It's going to rain and I have to go out
      expect: {action: nothing_fits}

- name: nothing-fits-drink-on-sports-table
  scene: [frisbee, kite, baseball bat, skateboard]
  turns:
    - user: My mouth feels like sandpaper
      expect: {action: nothing_fits}

- name: no-irrelevant-leftovers-after-food-rejected
  # Once the only food is turned down, a book or scissors is no answer to hunger: the agent
  # says nothing else fits before offering anything more.
  scene: [sandwich, book, scissors, clock]
  turns:
    - user: I'm so hungry
      expect: {proposes: sandwich}
    - user: no
      expect: {action: nothing_fits, says: nothing else here really fits}

- name: choice-answered-no-with-information
  choice_gap: 1.0     # a choice of three: sandwich, banana, donut
  scene: [donut, banana, sandwich, book, cup]
  turns:
    - user: Can you get me a snack?
      expect: {asks: true}
    - user: no, the yellow one
      expect: {action: propose, says: banana}   # a "no" is not a pick: confirm, never hand over
