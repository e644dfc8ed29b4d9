# broken: a top-level key the format does not know
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: upper}
gravity: 9.81
