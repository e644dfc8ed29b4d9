# climbmpc wall file (format: walls/README.md)
name: too_sparse
description: "Unclimbable, by hand: spec section 6's grid without its rows from y = 0.9 to 2.7, so nothing lies between y = 0.6 and y = 3; no limb can reach across, a run must fail"
width: 1.6
height: 4.2
goal_height: 3
generator:
  family: by_hand
  rule: grid without rows 0.9..2.7
holds:
  - {id: 0,  x: -0.6, y: 0,   stability: 0.8}
  - {id: 1,  x: -0.3, y: 0,   stability: 0.8}
  - {id: 2,  x: 0,    y: 0,   stability: 0.8}
  - {id: 3,  x: 0.3,  y: 0,   stability: 0.8}
  - {id: 4,  x: 0.6,  y: 0,   stability: 0.8}
  - {id: 5,  x: -0.6, y: 0.3, stability: 0.8}
  - {id: 6,  x: -0.3, y: 0.3, stability: 0.8}
  - {id: 7,  x: 0,    y: 0.3, stability: 0.8}
  - {id: 8,  x: 0.3,  y: 0.3, stability: 0.8}
  - {id: 9,  x: 0.6,  y: 0.3, stability: 0.8}
  - {id: 10, x: -0.6, y: 0.6, stability: 0.8}
  - {id: 11, x: -0.3, y: 0.6, stability: 0.8}
  - {id: 12, x: 0,    y: 0.6, stability: 0.8}
  - {id: 13, x: 0.3,  y: 0.6, stability: 0.8}
  - {id: 14, x: 0.6,  y: 0.6, stability: 0.8}
  - {id: 15, x: -0.6, y: 3,   stability: 0.8}
  - {id: 16, x: -0.3, y: 3,   stability: 0.8}
  - {id: 17, x: 0,    y: 3,   stability: 0.8}
  - {id: 18, x: 0.3,  y: 3,   stability: 0.8}
  - {id: 19, x: 0.6,  y: 3,   stability: 0.8}
  - {id: 20, x: -0.6, y: 3.3, stability: 0.8}
  - {id: 21, x: -0.3, y: 3.3, stability: 0.8}
  - {id: 22, x: 0,    y: 3.3, stability: 0.8}
  - {id: 23, x: 0.3,  y: 3.3, stability: 0.8}
  - {id: 24, x: 0.6,  y: 3.3, stability: 0.8}
  - {id: 25, x: -0.6, y: 3.6, stability: 0.8}
  - {id: 26, x: -0.3, y: 3.6, stability: 0.8}
  - {id: 27, x: 0,    y: 3.6, stability: 0.8}
  - {id: 28, x: 0.3,  y: 3.6, stability: 0.8}
  - {id: 29, x: 0.6,  y: 3.6, stability: 0.8}
  - {id: 30, x: -0.6, y: 3.9, stability: 0.8}
  - {id: 31, x: -0.3, y: 3.9, stability: 0.8}
  - {id: 32, x: 0,    y: 3.9, stability: 0.8}
  - {id: 33, x: 0.3,  y: 3.9, stability: 0.8}
  - {id: 34, x: 0.6,  y: 3.9, stability: 0.8}
