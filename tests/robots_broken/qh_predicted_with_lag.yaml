# broken: Qh predicted as states with the actuator lag (only kinematic dynamics support it)
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
dynamics:
  model: actuator_lag
  tau: 0.05
  qh: predicted
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: upper}
