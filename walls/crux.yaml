# climbmpc wall file (format: walls/README.md)
name: crux
description: "Crux: spec section 6's grid (s in [0.6, 0.8]) without its row y = 1.8; inside the band 1.6 < y < 2.0 there is exactly one hold, a good one (s = 0.95) at x = 0.15: every limb either uses it or reaches 0.6 m"
width: 1.6
height: 4.2
goal_height: 3
generator:
  family: crux
  seed: 3
  params: {width: 1.6, height: 4.2, goal: 3, s_min: 0.6, s_max: 0.8, columns: 5, rows: 14, dx: 0.3, dy: 0.3, band_low: 1.6, band_high: 2, crux_x: 0.15, crux_stability: 0.95}
  command: "climb walls generate crux --seed 3 --s_min 0.6 --s_max 0.8 --name crux --description 'Crux: spec section 6'\\''s grid (s in [0.6, 0.8]) without its row y = 1.8; inside the band 1.6 < y < 2.0 there is exactly one hold, a good one (s = 0.95) at x = 0.15: every limb either uses it or reaches 0.6 m'"
holds:
  - {id: 0,  x: -0.6, y: 0,   stability: 0.712}
  - {id: 1,  x: -0.3, y: 0,   stability: 0.639}
  - {id: 2,  x: 0,    y: 0,   stability: 0.718}
  - {id: 3,  x: 0.3,  y: 0,   stability: 0.669}
  - {id: 4,  x: 0.6,  y: 0,   stability: 0.712}
  - {id: 5,  x: -0.6, y: 0.3, stability: 0.672}
  - {id: 6,  x: -0.3, y: 0.3, stability: 0.747}
  - {id: 7,  x: 0,    y: 0.3, stability: 0.685}
  - {id: 8,  x: 0.3,  y: 0.3, stability: 0.741}
  - {id: 9,  x: 0.6,  y: 0.3, stability: 0.633}
  - {id: 10, x: -0.6, y: 0.6, stability: 0.623}
  - {id: 11, x: -0.3, y: 0.6, stability: 0.718}
  - {id: 12, x: 0,    y: 0.6, stability: 0.714}
  - {id: 13, x: 0.3,  y: 0.6, stability: 0.783}
  - {id: 14, x: 0.6,  y: 0.6, stability: 0.652}
  - {id: 15, x: -0.6, y: 0.9, stability: 0.604}
  - {id: 16, x: -0.3, y: 0.9, stability: 0.657}
  - {id: 17, x: 0,    y: 0.9, stability: 0.758}
  - {id: 18, x: 0.3,  y: 0.9, stability: 0.796}
  - {id: 19, x: 0.6,  y: 0.9, stability: 0.699}
  - {id: 20, x: -0.6, y: 1.2, stability: 0.676}
  - {id: 21, x: -0.3, y: 1.2, stability: 0.643}
  - {id: 22, x: 0,    y: 1.2, stability: 0.606}
  - {id: 23, x: 0.3,  y: 1.2, stability: 0.616}
  - {id: 24, x: 0.6,  y: 1.2, stability: 0.763}
  - {id: 25, x: -0.6, y: 1.5, stability: 0.651}
  - {id: 26, x: -0.3, y: 1.5, stability: 0.67}
  - {id: 27, x: 0,    y: 1.5, stability: 0.673}
  - {id: 28, x: 0.3,  y: 1.5, stability: 0.73}
  - {id: 29, x: 0.6,  y: 1.5, stability: 0.709}
  - {id: 30, x: 0.15, y: 1.8, stability: 0.95}
  - {id: 31, x: -0.6, y: 2.1, stability: 0.778}
  - {id: 32, x: -0.3, y: 2.1, stability: 0.749}
  - {id: 33, x: 0,    y: 2.1, stability: 0.618}
  - {id: 34, x: 0.3,  y: 2.1, stability: 0.78}
  - {id: 35, x: 0.6,  y: 2.1, stability: 0.687}
  - {id: 36, x: -0.6, y: 2.4, stability: 0.794}
  - {id: 37, x: -0.3, y: 2.4, stability: 0.728}
  - {id: 38, x: 0,    y: 2.4, stability: 0.73}
  - {id: 39, x: 0.3,  y: 2.4, stability: 0.729}
  - {id: 40, x: 0.6,  y: 2.4, stability: 0.679}
  - {id: 41, x: -0.6, y: 2.7, stability: 0.717}
  - {id: 42, x: -0.3, y: 2.7, stability: 0.787}
  - {id: 43, x: 0,    y: 2.7, stability: 0.722}
  - {id: 44, x: 0.3,  y: 2.7, stability: 0.757}
  - {id: 45, x: 0.6,  y: 2.7, stability: 0.798}
  - {id: 46, x: -0.6, y: 3,   stability: 0.667}
  - {id: 47, x: -0.3, y: 3,   stability: 0.773}
  - {id: 48, x: 0,    y: 3,   stability: 0.62}
  - {id: 49, x: 0.3,  y: 3,   stability: 0.782}
  - {id: 50, x: 0.6,  y: 3,   stability: 0.691}
  - {id: 51, x: -0.6, y: 3.3, stability: 0.62}
  - {id: 52, x: -0.3, y: 3.3, stability: 0.682}
  - {id: 53, x: 0,    y: 3.3, stability: 0.701}
  - {id: 54, x: 0.3,  y: 3.3, stability: 0.692}
  - {id: 55, x: 0.6,  y: 3.3, stability: 0.686}
  - {id: 56, x: -0.6, y: 3.6, stability: 0.792}
  - {id: 57, x: -0.3, y: 3.6, stability: 0.78}
  - {id: 58, x: 0,    y: 3.6, stability: 0.754}
  - {id: 59, x: 0.3,  y: 3.6, stability: 0.636}
  - {id: 60, x: 0.6,  y: 3.6, stability: 0.696}
  - {id: 61, x: -0.6, y: 3.9, stability: 0.755}
  - {id: 62, x: -0.3, y: 3.9, stability: 0.68}
  - {id: 63, x: 0,    y: 3.9, stability: 0.716}
  - {id: 64, x: 0.3,  y: 3.9, stability: 0.685}
  - {id: 65, x: 0.6,  y: 3.9, stability: 0.798}
