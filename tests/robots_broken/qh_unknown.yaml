# broken: an unknown way of treating the speed-lag weights Qh
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
dynamics:
  qh: integrated
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: upper}
