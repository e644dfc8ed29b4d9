# broken: one key given twice in a map
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], length: 0.4}
tips:
  - {name: hand, link: upper}
