# broken: tau given for the kinematic model (the default)
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
dynamics:
  tau: 0.05
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: upper}
