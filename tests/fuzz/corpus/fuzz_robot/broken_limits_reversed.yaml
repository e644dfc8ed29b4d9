# broken: lower limit above upper limit
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
  - {name: lower, parent: upper, length: 0.3, limits: [2.5, -2.5]}
tips:
  - {name: hand, link: lower}
