# MoonBoard 2016 problem converted once by a script (python3, csv module); hold labels as comments
name: moonboard_34383
description: "MoonBoard 2016 benchmark problem 34383 'Warm me up' by David Carmona, Font 6B+ (Original School Holds;Hold Set A;Hold Set B; start F5, mid G8;E10;D12;B7;B13;F14;E15;H16, finish I18). Bolt-hole positions from holds_moonboard2016.csv, x shifted so column F is x = 0, y shifted by +0.27 m so the lower kickboard row is y = 0; stability = (mean of the two ease scores + 1) / 10; plus kickboard footholds for the feet only (limbs 2, 3) at columns A, C, E, G, I, K, y = 0 and 0.2, s = 0.5; hands start on the start holds, feet on the kickboard; goal = finish row height - 0.4 m (the reference robot's hands ride about 0.4 m above its waist)"
width: 2.44
height: 3.9
goal_height: 3.37
start: {0: 12, 1: 12, 2: 3, 3: 2}
generator: {family: moonboard2016, problem_id: 34383, source: shared/datasets/moonboard, x_shift: -1.2, y_shift: 0.27, kickboard_stability: 0.5}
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
  - {id: 12, x: 0.0, y: 1.17, stability: 0.85}  # F5
  - {id: 13, x: 0.2, y: 1.77, stability: 0.6}  # G8
  - {id: 14, x: -0.2, y: 2.17, stability: 0.6}  # E10
  - {id: 15, x: -0.4, y: 2.57, stability: 0.75}  # D12
  - {id: 16, x: -0.8, y: 1.57, stability: 0.4}  # B7
  - {id: 17, x: -0.8, y: 2.77, stability: 0.5}  # B13
  - {id: 18, x: 0.0, y: 2.97, stability: 0.65}  # F14
  - {id: 19, x: -0.2, y: 3.17, stability: 0.7}  # E15
  - {id: 20, x: 0.4, y: 3.37, stability: 0.5}  # H16
  - {id: 21, x: 0.6, y: 3.77, stability: 0.7}  # I18
