# broken: model actuator_lag needs tau
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
dynamics:
  model: actuator_lag
  substeps: 2
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: upper}
