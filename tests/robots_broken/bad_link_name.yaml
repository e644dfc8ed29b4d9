# broken: a link name that is not a C identifier
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - {name: 2nd_arm, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: 2nd_arm}
