# climbmpc wall file (format: walls/README.md)
name: moonboard_29901
description: "MoonBoard 2016 problem 29901 'RUSTY MORNING' by Brendan Leader, Font 6C (Hold Set B): start C5 E6, mid E8 I10 H12 I14 E14 E16, finish A18; bolt-hole positions, kickboard footholds for the feet, stability from the ease scores, done when a hand holds a finish hold (walls/README.md, MoonBoard walls)"
route:
  board: MoonBoard 2016
  problem_id: 29901
  name: RUSTY MORNING
  setter: Brendan Leader
  grade: 6C
  grade_index: 5
robot: patent10_board
width: 2.44
height: 3.9
goal_height: 3.37
start: {0: 13, 1: 12, 2: 3, 3: 2}
finish: [20]
generator:
  family: moonboard
  holds: holds_moonboard2016.csv
  problems: problems_moonboard2016.csv
  x_shift: -1.2
  y_shift: 0.27
  kickboard_stability: 0.5
  command: climb walls import moonboard --holds holds_moonboard2016.csv --problems problems_moonboard2016.csv --out DIR
holds:
  - {id: 0,  x: -1,   y: 0,    stability: 0.5, limbs: [2, 3], label: kickboard A1}
  - {id: 1,  x: -0.6, y: 0,    stability: 0.5, limbs: [2, 3], label: kickboard C1}
  - {id: 2,  x: -0.2, y: 0,    stability: 0.5, limbs: [2, 3], label: kickboard E1}
  - {id: 3,  x: 0.2,  y: 0,    stability: 0.5, limbs: [2, 3], label: kickboard G1}
  - {id: 4,  x: 0.6,  y: 0,    stability: 0.5, limbs: [2, 3], label: kickboard I1}
  - {id: 5,  x: 1,    y: 0,    stability: 0.5, limbs: [2, 3], label: kickboard K1}
  - {id: 6,  x: -1,   y: 0.2,  stability: 0.5, limbs: [2, 3], label: kickboard A2}
  - {id: 7,  x: -0.6, y: 0.2,  stability: 0.5, limbs: [2, 3], label: kickboard C2}
  - {id: 8,  x: -0.2, y: 0.2,  stability: 0.5, limbs: [2, 3], label: kickboard E2}
  - {id: 9,  x: 0.2,  y: 0.2,  stability: 0.5, limbs: [2, 3], label: kickboard G2}
  - {id: 10, x: 0.6,  y: 0.2,  stability: 0.5, limbs: [2, 3], label: kickboard I2}
  - {id: 11, x: 1,    y: 0.2,  stability: 0.5, limbs: [2, 3], label: kickboard K2}
  - {id: 12, x: -0.6, y: 1.17, stability: 0.6,                label: C5}
  - {id: 13, x: -0.2, y: 1.37, stability: 0.5,                label: E6}
  - {id: 14, x: -0.2, y: 1.77, stability: 0.9,                label: E8}
  - {id: 15, x: 0.6,  y: 2.17, stability: 0.7,                label: I10}
  - {id: 16, x: 0.4,  y: 2.57, stability: 0.5,                label: H12}
  - {id: 17, x: 0.6,  y: 2.97, stability: 0.6,                label: I14}
  - {id: 18, x: -0.2, y: 2.97, stability: 0.5,                label: E14}
  - {id: 19, x: -0.2, y: 3.37, stability: 0.5,                label: E16}
  - {id: 20, x: -1,   y: 3.77, stability: 0.6,                label: A18}
