# Maes' robot (P. Maes, "How to do the right thing", 1989) with two hands: have the board
# sanded and yourself painted; painting leaves you no longer operational, so sand first.
# Maes' parameters. Run it with: triune bn run examples/networks/maes_robot.yaml --simulate
# (src/triune/bn/maes_robot.py builds it, and with one hand; `triune reproduce maes-robot`
# runs both in every mode).
name: Maes' robot, two hands
mode: maes
parameters: {phi: 20, gamma: 70, delta: 50, pi: 20, theta: 45}
behaviors:
  - {name: PICK-UP-SPRAYER-LEFT, preconditions: [sprayer-somewhere, left-empty], add: [sprayer-in-left], delete: [sprayer-somewhere, left-empty]}
  - {name: PUT-DOWN-SPRAYER-LEFT, preconditions: [sprayer-in-left], add: [sprayer-somewhere, left-empty], delete: [sprayer-in-left]}
  - {name: PICK-UP-SANDER-LEFT, preconditions: [sander-somewhere, left-empty], add: [sander-in-left], delete: [sander-somewhere, left-empty]}
  - {name: PUT-DOWN-SANDER-LEFT, preconditions: [sander-in-left], add: [sander-somewhere, left-empty], delete: [sander-in-left]}
  - {name: PICK-UP-BOARD-LEFT, preconditions: [board-somewhere, left-empty], add: [board-in-left], delete: [board-somewhere, left-empty]}
  - {name: PUT-DOWN-BOARD-LEFT, preconditions: [board-in-left], add: [board-somewhere, left-empty], delete: [board-in-left]}
  - {name: PICK-UP-SPRAYER-RIGHT, preconditions: [sprayer-somewhere, right-empty], add: [sprayer-in-right], delete: [sprayer-somewhere, right-empty]}
  - {name: PUT-DOWN-SPRAYER-RIGHT, preconditions: [sprayer-in-right], add: [sprayer-somewhere, right-empty], delete: [sprayer-in-right]}
  - {name: PICK-UP-SANDER-RIGHT, preconditions: [sander-somewhere, right-empty], add: [sander-in-right], delete: [sander-somewhere, right-empty]}
  - {name: PUT-DOWN-SANDER-RIGHT, preconditions: [sander-in-right], add: [sander-somewhere, right-empty], delete: [sander-in-right]}
  - {name: PICK-UP-BOARD-RIGHT, preconditions: [board-somewhere, right-empty], add: [board-in-right], delete: [board-somewhere, right-empty]}
  - {name: PUT-DOWN-BOARD-RIGHT, preconditions: [board-in-right], add: [board-somewhere, right-empty], delete: [board-in-right]}
  - {name: SAND-BOARD-IN-HAND-LEFT, preconditions: [operational, board-in-left, sander-in-right], add: [board-sanded]}
  - {name: SAND-BOARD-IN-VISE-LEFT, preconditions: [operational, board-in-vise, sander-in-left], add: [board-sanded]}
  - {name: SPRAY-PAINT-SELF-LEFT, preconditions: [operational, sprayer-in-left], add: [self-painted], delete: [operational]}
  - {name: PLACE-BOARD-IN-VISE-LEFT, preconditions: [board-in-left], add: [left-empty, board-in-vise], delete: [board-in-left]}
  - {name: SAND-BOARD-IN-HAND-RIGHT, preconditions: [operational, board-in-right, sander-in-left], add: [board-sanded]}
  - {name: SAND-BOARD-IN-VISE-RIGHT, preconditions: [operational, board-in-vise, sander-in-right], add: [board-sanded]}
  - {name: SPRAY-PAINT-SELF-RIGHT, preconditions: [operational, sprayer-in-right], add: [self-painted], delete: [operational]}
  - {name: PLACE-BOARD-IN-VISE-RIGHT, preconditions: [board-in-right], add: [right-empty, board-in-vise], delete: [board-in-right]}
state: [sprayer-somewhere, sander-somewhere, board-somewhere, operational, left-empty, right-empty]
goals: {once_only: [board-sanded, self-painted]}
