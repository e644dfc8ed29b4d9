# climbmpc wall file (format: walls/README.md)
name: moonboard_34383
description: "MoonBoard 2016 problem 34383 'Warm me up' by David Carmona, Font 6B+ (Original School Holds;Hold Set A;Hold Set B): start F5, mid G8 E10 D12 B7 B13 F14 E15 H16, finish I18; bolt-hole positions, kickboard footholds for the feet, stability from the ease scores, done when a hand holds a finish hold (walls/README.md, MoonBoard walls)"
route:
  board: MoonBoard 2016
  problem_id: 34383
  name: Warm me up
  setter: David Carmona
  grade: 6B+
  grade_index: 4
robot: patent10_board
width: 2.44
height: 3.9
goal_height: 3.37
start: {0: 12, 1: 12, 2: 3, 3: 2}
finish: [21]
generator:
  family: moonboard
  holds: holds_moonboard2016.csv
  problems: problems_moonboard2016.csv
  x_shift: -1.2
  y_shift: 0.27
  kickboard_stability: 0.5
  command: climb walls import moonboard --holds holds_moonboard2016.csv --problems problems_moonboard2016.csv --out DIR
holds:
  - {id: 0,  x: -1,   y: 0,    stability: 0.5 , limbs: [2, 3], label: kickboard A1}
  - {id: 1,  x: -0.6, y: 0,    stability: 0.5 , limbs: [2, 3], label: kickboard C1}
  - {id: 2,  x: -0.2, y: 0,    stability: 0.5 , limbs: [2, 3], label: kickboard E1}
  - {id: 3,  x: 0.2,  y: 0,    stability: 0.5 , limbs: [2, 3], label: kickboard G1}
  - {id: 4,  x: 0.6,  y: 0,    stability: 0.5 , limbs: [2, 3], label: kickboard I1}
  - {id: 5,  x: 1,    y: 0,    stability: 0.5 , limbs: [2, 3], label: kickboard K1}
  - {id: 6,  x: -1,   y: 0.2,  stability: 0.5 , limbs: [2, 3], label: kickboard A2}
  - {id: 7,  x: -0.6, y: 0.2,  stability: 0.5 , limbs: [2, 3], label: kickboard C2}
  - {id: 8,  x: -0.2, y: 0.2,  stability: 0.5 , limbs: [2, 3], label: kickboard E2}
  - {id: 9,  x: 0.2,  y: 0.2,  stability: 0.5 , limbs: [2, 3], label: kickboard G2}
  - {id: 10, x: 0.6,  y: 0.2,  stability: 0.5 , limbs: [2, 3], label: kickboard I2}
  - {id: 11, x: 1,    y: 0.2,  stability: 0.5 , limbs: [2, 3], label: kickboard K2}
  - {id: 12, x: 0,    y: 1.17, stability: 0.85,                label: F5}
  - {id: 13, x: 0.2,  y: 1.77, stability: 0.6,                 label: G8}
  - {id: 14, x: -0.2, y: 2.17, stability: 0.6,                 label: E10}
  - {id: 15, x: -0.4, y: 2.57, stability: 0.75,                label: D12}
  - {id: 16, x: -0.8, y: 1.57, stability: 0.4,                 label: B7}
  - {id: 17, x: -0.8, y: 2.77, stability: 0.5,                 label: B13}
  - {id: 18, x: 0,    y: 2.97, stability: 0.65,                label: F14}
  - {id: 19, x: -0.2, y: 3.17, stability: 0.7,                 label: E15}
  - {id: 20, x: 0.4,  y: 3.37, stability: 0.5,                 label: H16}
  - {id: 21, x: 0.6,  y: 3.77, stability: 0.7,                 label: I18}
