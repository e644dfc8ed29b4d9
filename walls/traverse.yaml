# climbmpc wall file (format: walls/README.md)
name: traverse
description: "Wide traverse, by hand: a 4 m wide wall; holds on a 0.3 m grid (x = -1.8..1.8, y = 0..3.9), s = 0.8, kept only within 0.6 m of the line x = 0.5 y, so the climb leads up and to the right: about 1.5 m sideways by the goal"
width: 4
height: 4.2
goal_height: 3
generator:
  family: by_hand
  rule: diagonal band
  line: x = 0.5 y
  half_width: 0.6
  spacing: 0.3
  s: 0.8
holds:
  - {id: 0,  x: -0.6, y: 0,   stability: 0.8}
  - {id: 1,  x: -0.3, y: 0,   stability: 0.8}
  - {id: 2,  x: 0,    y: 0,   stability: 0.8}
  - {id: 3,  x: 0.3,  y: 0,   stability: 0.8}
  - {id: 4,  x: 0.6,  y: 0,   stability: 0.8}
  - {id: 5,  x: -0.3, y: 0.3, stability: 0.8}
  - {id: 6,  x: 0,    y: 0.3, stability: 0.8}
  - {id: 7,  x: 0.3,  y: 0.3, stability: 0.8}
  - {id: 8,  x: 0.6,  y: 0.3, stability: 0.8}
  - {id: 9,  x: -0.3, y: 0.6, stability: 0.8}
  - {id: 10, x: 0,    y: 0.6, stability: 0.8}
  - {id: 11, x: 0.3,  y: 0.6, stability: 0.8}
  - {id: 12, x: 0.6,  y: 0.6, stability: 0.8}
  - {id: 13, x: 0.9,  y: 0.6, stability: 0.8}
  - {id: 14, x: 0,    y: 0.9, stability: 0.8}
  - {id: 15, x: 0.3,  y: 0.9, stability: 0.8}
  - {id: 16, x: 0.6,  y: 0.9, stability: 0.8}
  - {id: 17, x: 0.9,  y: 0.9, stability: 0.8}
  - {id: 18, x: 0,    y: 1.2, stability: 0.8}
  - {id: 19, x: 0.3,  y: 1.2, stability: 0.8}
  - {id: 20, x: 0.6,  y: 1.2, stability: 0.8}
  - {id: 21, x: 0.9,  y: 1.2, stability: 0.8}
  - {id: 22, x: 1.2,  y: 1.2, stability: 0.8}
  - {id: 23, x: 0.3,  y: 1.5, stability: 0.8}
  - {id: 24, x: 0.6,  y: 1.5, stability: 0.8}
  - {id: 25, x: 0.9,  y: 1.5, stability: 0.8}
  - {id: 26, x: 1.2,  y: 1.5, stability: 0.8}
  - {id: 27, x: 0.3,  y: 1.8, stability: 0.8}
  - {id: 28, x: 0.6,  y: 1.8, stability: 0.8}
  - {id: 29, x: 0.9,  y: 1.8, stability: 0.8}
  - {id: 30, x: 1.2,  y: 1.8, stability: 0.8}
  - {id: 31, x: 1.5,  y: 1.8, stability: 0.8}
  - {id: 32, x: 0.6,  y: 2.1, stability: 0.8}
  - {id: 33, x: 0.9,  y: 2.1, stability: 0.8}
  - {id: 34, x: 1.2,  y: 2.1, stability: 0.8}
  - {id: 35, x: 1.5,  y: 2.1, stability: 0.8}
  - {id: 36, x: 0.6,  y: 2.4, stability: 0.8}
  - {id: 37, x: 0.9,  y: 2.4, stability: 0.8}
  - {id: 38, x: 1.2,  y: 2.4, stability: 0.8}
  - {id: 39, x: 1.5,  y: 2.4, stability: 0.8}
  - {id: 40, x: 1.8,  y: 2.4, stability: 0.8}
  - {id: 41, x: 0.9,  y: 2.7, stability: 0.8}
  - {id: 42, x: 1.2,  y: 2.7, stability: 0.8}
  - {id: 43, x: 1.5,  y: 2.7, stability: 0.8}
  - {id: 44, x: 1.8,  y: 2.7, stability: 0.8}
  - {id: 45, x: 0.9,  y: 3,   stability: 0.8}
  - {id: 46, x: 1.2,  y: 3,   stability: 0.8}
  - {id: 47, x: 1.5,  y: 3,   stability: 0.8}
  - {id: 48, x: 1.8,  y: 3,   stability: 0.8}
  - {id: 49, x: 1.2,  y: 3.3, stability: 0.8}
  - {id: 50, x: 1.5,  y: 3.3, stability: 0.8}
  - {id: 51, x: 1.8,  y: 3.3, stability: 0.8}
  - {id: 52, x: 1.2,  y: 3.6, stability: 0.8}
  - {id: 53, x: 1.5,  y: 3.6, stability: 0.8}
  - {id: 54, x: 1.8,  y: 3.6, stability: 0.8}
  - {id: 55, x: 1.5,  y: 3.9, stability: 0.8}
  - {id: 56, x: 1.8,  y: 3.9, stability: 0.8}
