# broken: a scalar where a sequence is wanted
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links: upper
tips:
  - {name: hand, link: upper}
