# broken: no links
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links: []
tips:
  - {name: hand, link: upper}
