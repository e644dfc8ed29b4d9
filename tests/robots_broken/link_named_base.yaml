# broken: a link named like the base
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - {name: waist, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: waist}
