# broken: a link without a length (reported on the line where its map starts)
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - name: upper
    parent: waist
    limits: [-3.0, 3.0]
  - {name: lower, parent: upper, length: 0.3, limits: [-2.5, 2.5]}
tips:
  - {name: hand, link: lower}
