# climbmpc wall file (format: walls/README.md)
name: ladder
description: "Ladder: two rails at x = -0.3 and 0.3, a hold every 0.25 m on each at the same heights, s in [0.7, 0.9]: holds only on two lines, hands and feet share them"
width: 1.6
height: 4.2
goal_height: 3
generator:
  family: ladder
  seed: 5
  params: {width: 1.6, height: 4.2, goal: 3, s_min: 0.7, s_max: 0.9, rail_gap: 0.6, spacing: 0.25, stagger: 0, margin: 0.1}
  command: "climb walls generate ladder --seed 5 --s_min 0.7 --s_max 0.9 --rail_gap 0.6 --spacing 0.25 --name ladder --description 'Ladder: two rails at x = -0.3 and 0.3, a hold every 0.25 m on each at the same heights, s in [0.7, 0.9]: holds only on two lines, hands and feet share them'"
holds:
  - {id: 0,  x: -0.3, y: 0,    stability: 0.835}
  - {id: 1,  x: 0.3,  y: 0,    stability: 0.789}
  - {id: 2,  x: -0.3, y: 0.25, stability: 0.708}
  - {id: 3,  x: 0.3,  y: 0.25, stability: 0.893}
  - {id: 4,  x: -0.3, y: 0.5,  stability: 0.745}
  - {id: 5,  x: 0.3,  y: 0.5,  stability: 0.869}
  - {id: 6,  x: -0.3, y: 0.75, stability: 0.835}
  - {id: 7,  x: 0.3,  y: 0.75, stability: 0.785}
  - {id: 8,  x: -0.3, y: 1,    stability: 0.718}
  - {id: 9,  x: 0.3,  y: 1,    stability: 0.857}
  - {id: 10, x: -0.3, y: 1.25, stability: 0.719}
  - {id: 11, x: 0.3,  y: 1.25, stability: 0.717}
  - {id: 12, x: -0.3, y: 1.5,  stability: 0.726}
  - {id: 13, x: 0.3,  y: 1.5,  stability: 0.8}
  - {id: 14, x: -0.3, y: 1.75, stability: 0.838}
  - {id: 15, x: 0.3,  y: 1.75, stability: 0.753}
  - {id: 16, x: -0.3, y: 2,    stability: 0.859}
  - {id: 17, x: 0.3,  y: 2,    stability: 0.847}
  - {id: 18, x: -0.3, y: 2.25, stability: 0.744}
  - {id: 19, x: 0.3,  y: 2.25, stability: 0.742}
  - {id: 20, x: -0.3, y: 2.5,  stability: 0.71}
  - {id: 21, x: 0.3,  y: 2.5,  stability: 0.798}
  - {id: 22, x: -0.3, y: 2.75, stability: 0.814}
  - {id: 23, x: 0.3,  y: 2.75, stability: 0.709}
  - {id: 24, x: -0.3, y: 3,    stability: 0.756}
  - {id: 25, x: 0.3,  y: 3,    stability: 0.838}
  - {id: 26, x: -0.3, y: 3.25, stability: 0.885}
  - {id: 27, x: 0.3,  y: 3.25, stability: 0.871}
  - {id: 28, x: -0.3, y: 3.5,  stability: 0.757}
  - {id: 29, x: 0.3,  y: 3.5,  stability: 0.716}
  - {id: 30, x: -0.3, y: 3.75, stability: 0.76}
  - {id: 31, x: 0.3,  y: 3.75, stability: 0.711}
  - {id: 32, x: -0.3, y: 4,    stability: 0.729}
  - {id: 33, x: 0.3,  y: 4,    stability: 0.761}
