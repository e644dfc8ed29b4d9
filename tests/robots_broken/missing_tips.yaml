# broken: no tips (reported on the line where the top-level map starts)
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
