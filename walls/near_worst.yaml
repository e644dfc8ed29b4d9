# climbmpc wall file (format: walls/README.md)
name: near_worst
description: "Mixed stability, by hand: every site of a grid (x in {-0.45, -0.15, 0.15, 0.45}, y = 0, 0.3, ..., 3.9) is a pair: a poor hold (s = 0.2) on the site and a good one (s = 0.95) 0.1 m further out and 0.1 m higher, so the hold nearest a limb is always the worse one of its pair"
width: 1.6
height: 4.2
goal_height: 3
generator:
  family: by_hand
  rule: pairs
  bad_s: 0.2
  good_s: 0.95
  offset: [0.1, 0.1]
holds:
  - {id: 0,   x: -0.45, y: 0,   stability: 0.2}
  - {id: 1,   x: -0.55, y: 0.1, stability: 0.95}
  - {id: 2,   x: -0.15, y: 0,   stability: 0.2}
  - {id: 3,   x: -0.25, y: 0.1, stability: 0.95}
  - {id: 4,   x: 0.15,  y: 0,   stability: 0.2}
  - {id: 5,   x: 0.25,  y: 0.1, stability: 0.95}
  - {id: 6,   x: 0.45,  y: 0,   stability: 0.2}
  - {id: 7,   x: 0.55,  y: 0.1, stability: 0.95}
  - {id: 8,   x: -0.45, y: 0.3, stability: 0.2}
  - {id: 9,   x: -0.55, y: 0.4, stability: 0.95}
  - {id: 10,  x: -0.15, y: 0.3, stability: 0.2}
  - {id: 11,  x: -0.25, y: 0.4, stability: 0.95}
  - {id: 12,  x: 0.15,  y: 0.3, stability: 0.2}
  - {id: 13,  x: 0.25,  y: 0.4, stability: 0.95}
  - {id: 14,  x: 0.45,  y: 0.3, stability: 0.2}
  - {id: 15,  x: 0.55,  y: 0.4, stability: 0.95}
  - {id: 16,  x: -0.45, y: 0.6, stability: 0.2}
  - {id: 17,  x: -0.55, y: 0.7, stability: 0.95}
  - {id: 18,  x: -0.15, y: 0.6, stability: 0.2}
  - {id: 19,  x: -0.25, y: 0.7, stability: 0.95}
  - {id: 20,  x: 0.15,  y: 0.6, stability: 0.2}
  - {id: 21,  x: 0.25,  y: 0.7, stability: 0.95}
  - {id: 22,  x: 0.45,  y: 0.6, stability: 0.2}
  - {id: 23,  x: 0.55,  y: 0.7, stability: 0.95}
  - {id: 24,  x: -0.45, y: 0.9, stability: 0.2}
  - {id: 25,  x: -0.55, y: 1,   stability: 0.95}
  - {id: 26,  x: -0.15, y: 0.9, stability: 0.2}
  - {id: 27,  x: -0.25, y: 1,   stability: 0.95}
  - {id: 28,  x: 0.15,  y: 0.9, stability: 0.2}
  - {id: 29,  x: 0.25,  y: 1,   stability: 0.95}
  - {id: 30,  x: 0.45,  y: 0.9, stability: 0.2}
  - {id: 31,  x: 0.55,  y: 1,   stability: 0.95}
  - {id: 32,  x: -0.45, y: 1.2, stability: 0.2}
  - {id: 33,  x: -0.55, y: 1.3, stability: 0.95}
  - {id: 34,  x: -0.15, y: 1.2, stability: 0.2}
  - {id: 35,  x: -0.25, y: 1.3, stability: 0.95}
  - {id: 36,  x: 0.15,  y: 1.2, stability: 0.2}
  - {id: 37,  x: 0.25,  y: 1.3, stability: 0.95}
  - {id: 38,  x: 0.45,  y: 1.2, stability: 0.2}
  - {id: 39,  x: 0.55,  y: 1.3, stability: 0.95}
  - {id: 40,  x: -0.45, y: 1.5, stability: 0.2}
  - {id: 41,  x: -0.55, y: 1.6, stability: 0.95}
  - {id: 42,  x: -0.15, y: 1.5, stability: 0.2}
  - {id: 43,  x: -0.25, y: 1.6, stability: 0.95}
  - {id: 44,  x: 0.15,  y: 1.5, stability: 0.2}
  - {id: 45,  x: 0.25,  y: 1.6, stability: 0.95}
  - {id: 46,  x: 0.45,  y: 1.5, stability: 0.2}
  - {id: 47,  x: 0.55,  y: 1.6, stability: 0.95}
  - {id: 48,  x: -0.45, y: 1.8, stability: 0.2}
  - {id: 49,  x: -0.55, y: 1.9, stability: 0.95}
  - {id: 50,  x: -0.15, y: 1.8, stability: 0.2}
  - {id: 51,  x: -0.25, y: 1.9, stability: 0.95}
  - {id: 52,  x: 0.15,  y: 1.8, stability: 0.2}
  - {id: 53,  x: 0.25,  y: 1.9, stability: 0.95}
  - {id: 54,  x: 0.45,  y: 1.8, stability: 0.2}
  - {id: 55,  x: 0.55,  y: 1.9, stability: 0.95}
  - {id: 56,  x: -0.45, y: 2.1, stability: 0.2}
  - {id: 57,  x: -0.55, y: 2.2, stability: 0.95}
  - {id: 58,  x: -0.15, y: 2.1, stability: 0.2}
  - {id: 59,  x: -0.25, y: 2.2, stability: 0.95}
  - {id: 60,  x: 0.15,  y: 2.1, stability: 0.2}
  - {id: 61,  x: 0.25,  y: 2.2, stability: 0.95}
  - {id: 62,  x: 0.45,  y: 2.1, stability: 0.2}
  - {id: 63,  x: 0.55,  y: 2.2, stability: 0.95}
  - {id: 64,  x: -0.45, y: 2.4, stability: 0.2}
  - {id: 65,  x: -0.55, y: 2.5, stability: 0.95}
  - {id: 66,  x: -0.15, y: 2.4, stability: 0.2}
  - {id: 67,  x: -0.25, y: 2.5, stability: 0.95}
  - {id: 68,  x: 0.15,  y: 2.4, stability: 0.2}
  - {id: 69,  x: 0.25,  y: 2.5, stability: 0.95}
  - {id: 70,  x: 0.45,  y: 2.4, stability: 0.2}
  - {id: 71,  x: 0.55,  y: 2.5, stability: 0.95}
  - {id: 72,  x: -0.45, y: 2.7, stability: 0.2}
  - {id: 73,  x: -0.55, y: 2.8, stability: 0.95}
  - {id: 74,  x: -0.15, y: 2.7, stability: 0.2}
  - {id: 75,  x: -0.25, y: 2.8, stability: 0.95}
  - {id: 76,  x: 0.15,  y: 2.7, stability: 0.2}
  - {id: 77,  x: 0.25,  y: 2.8, stability: 0.95}
  - {id: 78,  x: 0.45,  y: 2.7, stability: 0.2}
  - {id: 79,  x: 0.55,  y: 2.8, stability: 0.95}
  - {id: 80,  x: -0.45, y: 3,   stability: 0.2}
  - {id: 81,  x: -0.55, y: 3.1, stability: 0.95}
  - {id: 82,  x: -0.15, y: 3,   stability: 0.2}
  - {id: 83,  x: -0.25, y: 3.1, stability: 0.95}
  - {id: 84,  x: 0.15,  y: 3,   stability: 0.2}
  - {id: 85,  x: 0.25,  y: 3.1, stability: 0.95}
  - {id: 86,  x: 0.45,  y: 3,   stability: 0.2}
  - {id: 87,  x: 0.55,  y: 3.1, stability: 0.95}
  - {id: 88,  x: -0.45, y: 3.3, stability: 0.2}
  - {id: 89,  x: -0.55, y: 3.4, stability: 0.95}
  - {id: 90,  x: -0.15, y: 3.3, stability: 0.2}
  - {id: 91,  x: -0.25, y: 3.4, stability: 0.95}
  - {id: 92,  x: 0.15,  y: 3.3, stability: 0.2}
  - {id: 93,  x: 0.25,  y: 3.4, stability: 0.95}
  - {id: 94,  x: 0.45,  y: 3.3, stability: 0.2}
  - {id: 95,  x: 0.55,  y: 3.4, stability: 0.95}
  - {id: 96,  x: -0.45, y: 3.6, stability: 0.2}
  - {id: 97,  x: -0.55, y: 3.7, stability: 0.95}
  - {id: 98,  x: -0.15, y: 3.6, stability: 0.2}
  - {id: 99,  x: -0.25, y: 3.7, stability: 0.95}
  - {id: 100, x: 0.15,  y: 3.6, stability: 0.2}
  - {id: 101, x: 0.25,  y: 3.7, stability: 0.95}
  - {id: 102, x: 0.45,  y: 3.6, stability: 0.2}
  - {id: 103, x: 0.55,  y: 3.7, stability: 0.95}
  - {id: 104, x: -0.45, y: 3.9, stability: 0.2}
  - {id: 105, x: -0.55, y: 4,   stability: 0.95}
  - {id: 106, x: -0.15, y: 3.9, stability: 0.2}
  - {id: 107, x: -0.25, y: 4,   stability: 0.95}
  - {id: 108, x: 0.15,  y: 3.9, stability: 0.2}
  - {id: 109, x: 0.25,  y: 4,   stability: 0.95}
  - {id: 110, x: 0.45,  y: 3.9, stability: 0.2}
  - {id: 111, x: 0.55,  y: 4,   stability: 0.95}
