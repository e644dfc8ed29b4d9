# climbmpc wall file (format: walls/README.md)
name: grid_low
description: "The reference grid (grid.yaml) with a start low on it: feet on the floor holds at x = +-0.6 (ids 4, 0), hands on the holds at y = 0.6 (ids 13, 11). Fitted onto those holds alone the body has its knees 0.18 m in the floor; the run lifts the start out of it and must keep every joint above the floor (README: The floor and the wall's edges)"
width: 1.6
height: 4.2
goal_height: 3
start: {0: 13, 1: 11, 2: 4, 3: 0}   # right hand, left hand, right foot, left foot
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
  - {id: 15, x: -0.6, y: 0.9, stability: 0.8}
  - {id: 16, x: -0.3, y: 0.9, stability: 0.8}
  - {id: 17, x: 0,    y: 0.9, stability: 0.8}
  - {id: 18, x: 0.3,  y: 0.9, stability: 0.8}
  - {id: 19, x: 0.6,  y: 0.9, stability: 0.8}
  - {id: 20, x: -0.6, y: 1.2, stability: 0.8}
  - {id: 21, x: -0.3, y: 1.2, stability: 0.8}
  - {id: 22, x: 0,    y: 1.2, stability: 0.8}
  - {id: 23, x: 0.3,  y: 1.2, stability: 0.8}
  - {id: 24, x: 0.6,  y: 1.2, stability: 0.8}
  - {id: 25, x: -0.6, y: 1.5, stability: 0.8}
  - {id: 26, x: -0.3, y: 1.5, stability: 0.8}
  - {id: 27, x: 0,    y: 1.5, stability: 0.8}
  - {id: 28, x: 0.3,  y: 1.5, stability: 0.8}
  - {id: 29, x: 0.6,  y: 1.5, stability: 0.8}
  - {id: 30, x: -0.6, y: 1.8, stability: 0.8}
  - {id: 31, x: -0.3, y: 1.8, stability: 0.8}
  - {id: 32, x: 0,    y: 1.8, stability: 0.8}
  - {id: 33, x: 0.3,  y: 1.8, stability: 0.8}
  - {id: 34, x: 0.6,  y: 1.8, stability: 0.8}
  - {id: 35, x: -0.6, y: 2.1, stability: 0.8}
  - {id: 36, x: -0.3, y: 2.1, stability: 0.8}
  - {id: 37, x: 0,    y: 2.1, stability: 0.8}
  - {id: 38, x: 0.3,  y: 2.1, stability: 0.8}
  - {id: 39, x: 0.6,  y: 2.1, stability: 0.8}
  - {id: 40, x: -0.6, y: 2.4, stability: 0.8}
  - {id: 41, x: -0.3, y: 2.4, stability: 0.8}
  - {id: 42, x: 0,    y: 2.4, stability: 0.8}
  - {id: 43, x: 0.3,  y: 2.4, stability: 0.8}
  - {id: 44, x: 0.6,  y: 2.4, stability: 0.8}
  - {id: 45, x: -0.6, y: 2.7, stability: 0.8}
  - {id: 46, x: -0.3, y: 2.7, stability: 0.8}
  - {id: 47, x: 0,    y: 2.7, stability: 0.8}
  - {id: 48, x: 0.3,  y: 2.7, stability: 0.8}
  - {id: 49, x: 0.6,  y: 2.7, stability: 0.8}
  - {id: 50, x: -0.6, y: 3,   stability: 0.8}
  - {id: 51, x: -0.3, y: 3,   stability: 0.8}
  - {id: 52, x: 0,    y: 3,   stability: 0.8}
  - {id: 53, x: 0.3,  y: 3,   stability: 0.8}
  - {id: 54, x: 0.6,  y: 3,   stability: 0.8}
  - {id: 55, x: -0.6, y: 3.3, stability: 0.8}
  - {id: 56, x: -0.3, y: 3.3, stability: 0.8}
  - {id: 57, x: 0,    y: 3.3, stability: 0.8}
  - {id: 58, x: 0.3,  y: 3.3, stability: 0.8}
  - {id: 59, x: 0.6,  y: 3.3, stability: 0.8}
  - {id: 60, x: -0.6, y: 3.6, stability: 0.8}
  - {id: 61, x: -0.3, y: 3.6, stability: 0.8}
  - {id: 62, x: 0,    y: 3.6, stability: 0.8}
  - {id: 63, x: 0.3,  y: 3.6, stability: 0.8}
  - {id: 64, x: 0.6,  y: 3.6, stability: 0.8}
  - {id: 65, x: -0.6, y: 3.9, stability: 0.8}
  - {id: 66, x: -0.3, y: 3.9, stability: 0.8}
  - {id: 67, x: 0,    y: 3.9, stability: 0.8}
  - {id: 68, x: 0.3,  y: 3.9, stability: 0.8}
  - {id: 69, x: 0.6,  y: 3.9, stability: 0.8}
