# broken: a scalar where a map is wanted
name: tiny
base: waist
links:
  - {name: upper, parent: waist, length: 0.3, limits: [-3.0, 3.0], nominal: 0.5}
tips:
  - {name: hand, link: upper}
