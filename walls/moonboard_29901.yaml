# MoonBoard 2016 problem converted once by a script (python3, csv module); hold labels as comments
name: moonboard_29901
description: "MoonBoard 2016 benchmark problem 29901 'RUSTY MORNING' by Brendan Leader, Font 6C (Hold Set B; start C5;E6, mid E8;I10;H12;I14;E14;E16, finish A18). Bolt-hole positions from holds_moonboard2016.csv, x shifted so column F is x = 0, y shifted by +0.27 m so the lower kickboard row is y = 0; stability = (mean of the two ease scores + 1) / 10; plus kickboard footholds for the feet only (limbs 2, 3) at columns A, C, E, G, I, K, y = 0 and 0.2, s = 0.5; hands start on the start holds, feet on the kickboard; goal = finish row height - 0.4 m (the reference robot's hands ride about 0.4 m above its waist)"
width: 2.44
height: 3.9
goal_height: 3.37
start: {0: 13, 1: 12, 2: 3, 3: 2}
generator: {family: moonboard2016, problem_id: 29901, source: shared/datasets/moonboard, x_shift: -1.2, y_shift: 0.27, kickboard_stability: 0.5}
holds:
  - {id: 0, x: -1.0, y: 0.0, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 1, x: -0.6, y: 0.0, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 2, x: -0.2, y: 0.0, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 3, x: 0.2, y: 0.0, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 4, x: 0.6, y: 0.0, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 5, x: 1.0, y: 0.0, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 6, x: -1.0, y: 0.2, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 7, x: -0.6, y: 0.2, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 8, x: -0.2, y: 0.2, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 9, x: 0.2, y: 0.2, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 10, x: 0.6, y: 0.2, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 11, x: 1.0, y: 0.2, stability: 0.5, limbs: [2, 3]}  # kickboard
  - {id: 12, x: -0.6, y: 1.17, stability: 0.6}  # C5
  - {id: 13, x: -0.2, y: 1.37, stability: 0.5}  # E6
  - {id: 14, x: -0.2, y: 1.77, stability: 0.9}  # E8
  - {id: 15, x: 0.6, y: 2.17, stability: 0.7}  # I10
  - {id: 16, x: 0.4, y: 2.57, stability: 0.5}  # H12
  - {id: 17, x: 0.6, y: 2.97, stability: 0.6}  # I14
  - {id: 18, x: -0.2, y: 2.97, stability: 0.5}  # E14
  - {id: 19, x: -0.2, y: 3.37, stability: 0.5}  # E16
  - {id: 20, x: -1.0, y: 3.77, stability: 0.6}  # A18
