# broken: zero RK4 substeps
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
dynamics:
  model: kinematic
  substeps: 0
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: upper}
