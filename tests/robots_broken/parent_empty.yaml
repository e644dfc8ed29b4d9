# broken: a key without a value (reported on the key's line)
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - name: upper
    parent:
    length: 0.3
    limits: [-3.0, 3.0]
tips:
  - {name: hand, link: upper}
