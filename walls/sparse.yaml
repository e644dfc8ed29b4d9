# climbmpc wall file (format: walls/README.md)
name: sparse
description: "Sparse but climbable: a grid 0.5 m across (x = -0.75, -0.25, 0.25, 0.75) and 0.45 m up (y = 0..3.6), s = 0.8: every move is a long reach"
width: 1.6
height: 4.2
goal_height: 3
generator:
  family: grid
  seed: 0
  params: {width: 1.6, height: 4.2, goal: 3, s_min: 0.8, s_max: 0.8, columns: 4, rows: 9, dx: 0.5, dy: 0.45}
  command: "climb walls generate grid --seed 0 --s_min 0.8 --s_max 0.8 --columns 4 --rows 9 --dx 0.5 --dy 0.45 --name sparse --description 'Sparse but climbable: a grid 0.5 m across (x = -0.75, -0.25, 0.25, 0.75) and 0.45 m up (y = 0..3.6), s = 0.8: every move is a long reach'"
holds:
  - {id: 0,  x: -0.75, y: 0,    stability: 0.8}
  - {id: 1,  x: -0.25, y: 0,    stability: 0.8}
  - {id: 2,  x: 0.25,  y: 0,    stability: 0.8}
  - {id: 3,  x: 0.75,  y: 0,    stability: 0.8}
  - {id: 4,  x: -0.75, y: 0.45, stability: 0.8}
  - {id: 5,  x: -0.25, y: 0.45, stability: 0.8}
  - {id: 6,  x: 0.25,  y: 0.45, stability: 0.8}
  - {id: 7,  x: 0.75,  y: 0.45, stability: 0.8}
  - {id: 8,  x: -0.75, y: 0.9,  stability: 0.8}
  - {id: 9,  x: -0.25, y: 0.9,  stability: 0.8}
  - {id: 10, x: 0.25,  y: 0.9,  stability: 0.8}
  - {id: 11, x: 0.75,  y: 0.9,  stability: 0.8}
  - {id: 12, x: -0.75, y: 1.35, stability: 0.8}
  - {id: 13, x: -0.25, y: 1.35, stability: 0.8}
  - {id: 14, x: 0.25,  y: 1.35, stability: 0.8}
  - {id: 15, x: 0.75,  y: 1.35, stability: 0.8}
  - {id: 16, x: -0.75, y: 1.8,  stability: 0.8}
  - {id: 17, x: -0.25, y: 1.8,  stability: 0.8}
  - {id: 18, x: 0.25,  y: 1.8,  stability: 0.8}
  - {id: 19, x: 0.75,  y: 1.8,  stability: 0.8}
  - {id: 20, x: -0.75, y: 2.25, stability: 0.8}
  - {id: 21, x: -0.25, y: 2.25, stability: 0.8}
  - {id: 22, x: 0.25,  y: 2.25, stability: 0.8}
  - {id: 23, x: 0.75,  y: 2.25, stability: 0.8}
  - {id: 24, x: -0.75, y: 2.7,  stability: 0.8}
  - {id: 25, x: -0.25, y: 2.7,  stability: 0.8}
  - {id: 26, x: 0.25,  y: 2.7,  stability: 0.8}
  - {id: 27, x: 0.75,  y: 2.7,  stability: 0.8}
  - {id: 28, x: -0.75, y: 3.15, stability: 0.8}
  - {id: 29, x: -0.25, y: 3.15, stability: 0.8}
  - {id: 30, x: 0.25,  y: 3.15, stability: 0.8}
  - {id: 31, x: 0.75,  y: 3.15, stability: 0.8}
  - {id: 32, x: -0.75, y: 3.6,  stability: 0.8}
  - {id: 33, x: -0.25, y: 3.6,  stability: 0.8}
  - {id: 34, x: 0.25,  y: 3.6,  stability: 0.8}
  - {id: 35, x: 0.75,  y: 3.6,  stability: 0.8}
