# climbmpc wall file (format: walls/README.md)
name: poisson
description: "Poisson disc: holds at least 0.3 m apart (Bridson), evenly spread but irregular, s in [0.5, 1]"
width: 1.6
height: 4.2
goal_height: 3
generator:
  family: poisson
  seed: 1
  params: {width: 1.6, height: 4.2, goal: 3, s_min: 0.5, s_max: 1, min_distance: 0.3, attempts: 30, margin: 0.1}
  command: "climb walls generate poisson --seed 1 --s_min 0.5 --s_max 1 --min_distance 0.3 --name poisson --description 'Poisson disc: holds at least 0.3 m apart (Bridson), evenly spread but irregular, s in [0.5, 1]'"
holds:
  - {id: 0,  x: 0.6393,  y: 0.0504, stability: 0.822}
  - {id: 1,  x: 0.1639,  y: 0.1301, stability: 0.852}
  - {id: 2,  x: -0.1614, y: 0.2149, stability: 0.709}
  - {id: 3,  x: -0.4923, y: 0.2212, stability: 0.641}
  - {id: 4,  x: 0.298,   y: 0.4048, stability: 0.861}
  - {id: 5,  x: -0.1542, y: 0.5421, stability: 0.775}
  - {id: 6,  x: -0.509,  y: 0.5489, stability: 0.726}
  - {id: 7,  x: 0.6751,  y: 0.6485, stability: 0.96}
  - {id: 8,  x: 0.231,   y: 0.805,  stability: 0.774}
  - {id: 9,  x: -0.0634, y: 0.9105, stability: 0.958}
  - {id: 10, x: 0.6792,  y: 1.0271, stability: 0.527}
  - {id: 11, x: -0.6879, y: 1.0425, stability: 0.735}
  - {id: 12, x: -0.3786, y: 1.0653, stability: 0.936}
  - {id: 13, x: 0.1149,  y: 1.157,  stability: 0.962}
  - {id: 14, x: -0.6719, y: 1.3645, stability: 0.588}
  - {id: 15, x: 0.4554,  y: 1.403,  stability: 0.735}
  - {id: 16, x: -0.2206, y: 1.4093, stability: 0.892}
  - {id: 17, x: -0.4895, y: 1.607,  stability: 0.943}
  - {id: 18, x: 0.1884,  y: 1.7393, stability: 0.747}
  - {id: 19, x: 0.5621,  y: 1.9322, stability: 0.933}
  - {id: 20, x: -0.2883, y: 1.9679, stability: 0.744}
  - {id: 21, x: 0.0134,  y: 1.9927, stability: 0.934}
  - {id: 22, x: -0.5931, y: 2.0864, stability: 0.589}
  - {id: 23, x: 0.4123,  y: 2.2306, stability: 0.757}
  - {id: 24, x: -0.0471, y: 2.3417, stability: 0.654}
  - {id: 25, x: -0.6885, y: 2.4016, stability: 0.646}
  - {id: 26, x: 0.6684,  y: 2.4022, stability: 0.628}
  - {id: 27, x: -0.3329, y: 2.4925, stability: 0.936}
  - {id: 28, x: 0.3826,  y: 2.6103, stability: 0.976}
  - {id: 29, x: 0.0217,  y: 2.6958, stability: 0.554}
  - {id: 30, x: 0.6638,  y: 2.7197, stability: 0.932}
  - {id: 31, x: -0.5976, y: 2.9598, stability: 0.606}
  - {id: 32, x: -0.2536, y: 3.0083, stability: 0.773}
  - {id: 33, x: 0.4911,  y: 3.0564, stability: 0.736}
  - {id: 34, x: 0.087,   y: 3.0762, stability: 0.908}
  - {id: 35, x: -0.462,  y: 3.29,   stability: 0.929}
  - {id: 36, x: -0.1468, y: 3.3569, stability: 0.578}
  - {id: 37, x: 0.1993,  y: 3.4025, stability: 0.533}
  - {id: 38, x: 0.6086,  y: 3.4885, stability: 0.946}
  - {id: 39, x: -0.6945, y: 3.548,  stability: 0.677}
  - {id: 40, x: -0.4364, y: 3.7105, stability: 0.551}
  - {id: 41, x: 0.2229,  y: 3.7486, stability: 0.744}
  - {id: 42, x: -0.1036, y: 3.814,  stability: 0.827}
  - {id: 43, x: -0.6203, y: 3.9676, stability: 0.624}
  - {id: 44, x: 0.5164,  y: 3.9768, stability: 0.568}
  - {id: 45, x: 0.2118,  y: 4.0603, stability: 0.909}
  - {id: 46, x: -0.2761, y: 4.0607, stability: 0.714}
