# Direct robot commands (kulecki 3.2, adapted), run on the SAPIEN simulation (`sim: true`):
# every command, the impossible ones, and recording / executing / clearing a program.
# `holds` checks what the simulated hand holds after the turn (null: nothing).

- name: grasp-then-put-back
  sim: true
  scene: [cup, apple, book, banana, bottle]
  turns:
    - user: grasp the cup
      expect: {action: arm, holds: cup, says: "got the cup"}
    - user: put it down
      expect: {action: arm, holds: null, says: "back where it was"}

- name: grab-by-alias-then-give-it-to-me
  sim: true
  scene: [cup, apple, book, banana, bottle]
  turns:
    - user: grab the mug
      expect: {action: arm, holds: cup}
    - user: give it to me
      expect: {action: arm, to: host, holds: null, says: "gave the cup to you"}

- name: pick-up-and-give-to-furong
  sim: true
  scene: [cup, apple, book, banana, bottle]
  turns:
    - user: pick up the book
      expect: {action: arm, holds: book}
    - user: give it to Furong
      expect: {action: arm, to: Furong, holds: null, says: "to Furong"}

- name: put-it-in-my-hand
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: take the apple
      expect: {action: arm, holds: apple}
    - user: put it in my hand
      expect: {action: arm, to: host, holds: null, says: "onto host's palm"}

- name: put-it-down-where-i-point
  sim: true
  scene: [cup, apple, book, banana, bottle]
  turns:
    - user: grasp the apple
      expect: {action: arm, holds: apple}
    - user: put it down there
      point_to: [0.42, 0.0]
      expect: {action: arm, holds: null, says: "down at (0.4"}

- name: empty-hand-cannot-put-down-or-give
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: put it down
      expect: {action: refuse, holds: null, says: "not holding anything"}
    - user: give it to me
      expect: {action: refuse, says: "not holding anything"}
    - user: give it to Furong
      expect: {action: refuse, says: "not holding anything"}

- name: full-hand-cannot-grasp-another
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: grasp the book
      expect: {action: arm, holds: book}
    - user: now pick up the apple
      expect: {action: refuse, holds: book, says: "already holding the book"}
    - user: set it down
      expect: {action: arm, holds: null}

- name: arm-motions-and-gripper
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: close the gripper
      expect: {action: arm, says: "gripper is closed"}
    - user: open the gripper
      expect: {action: arm, says: "gripper is open"}
    - user: go home
      expect: {action: arm, says: "home position"}
    - user: save this position
      expect: {action: arm, says: "saved this position"}
    - user: stop
      expect: {action: stop, says: "nothing is moving"}

- name: open-the-gripper-lets-go
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: pick up the book
      expect: {action: arm, holds: book}
    - user: open the gripper
      expect: {action: arm, holds: null, says: "dropped onto the table"}
    - user: put it down
      expect: {action: refuse, says: "not holding anything"}

- name: go-home-holding-then-put-back
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: lift the cup
      expect: {action: arm, holds: cup}
    - user: go back home
      expect: {action: arm, holds: cup, says: "home position"}
    - user: put it back on the table
      expect: {action: arm, holds: null, says: "back where it was"}

- name: no-program-to-run-or-clear
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: execute the program
      expect: {action: refuse, says: "no program recorded"}
    - user: clear the program
      expect: {action: refuse, says: "no program recorded"}

- name: record-execute-clear
  sim: true
  scene: [cup, apple, book, banana, bottle]
  turns:
    - user: record a program
      expect: {action: record, says: "recording"}
    - user: record a program
      expect: {action: refuse, says: "already recording"}
    - user: grasp the book
      expect: {action: arm, holds: book}
    - user: save this position
      expect: {action: arm}
    - user: give it to Furong
      expect: {action: arm, holds: null}
    - user: go home
      expect: {action: arm}
    - user: execute the program
      expect: {action: execute, holds: null, says: "ran the program (4 steps"}
    - user: run the program again
      expect: {action: execute, says: "ran the program"}
    - user: clear the program
      expect: {action: clear, says: "cleared the program (4 steps)"}
    - user: execute the program
      expect: {action: refuse, says: "no program recorded"}

- name: stop-ends-a-recording
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: start recording a program
      expect: {action: record}
    - user: pick up the apple
      expect: {action: arm, holds: apple}
    - user: put it down
      expect: {action: arm, holds: null}
    - user: stop
      expect: {action: stop, says: "stopped recording; the program has 2 steps"}
    - user: grasp the cup
      expect: {action: arm, holds: cup}
    - user: put it back
      expect: {action: arm, holds: null}
    - user: replay the program
      expect: {action: execute, holds: null, says: "(2 steps"}

- name: a-request-while-holding-puts-it-back-first
  choice_gap: 0.0     # pinned: this dialogue tests putting back what the hand holds, not when to ask (a choice here is the calibrated policy's)
  sim: true
  scene: [cup, apple, book, banana, bottle]
  turns:
    - user: pick up the apple
      expect: {action: arm, holds: apple}
    - user: I'm thirsty
      expect: {proposes: [bottle, cup]}
    - user: yes
      expect: {action: hand_over, holds: null, says: "handed the"}

- name: give-the-held-object-by-name
  sim: true
  scene: [cup, apple, book]
  turns:
    - user: grasp the book
      expect: {action: arm, holds: book}
    - user: give the book to Furong
      expect: {action: arm, to: Furong, holds: null, says: "gave the book to Furong"}
