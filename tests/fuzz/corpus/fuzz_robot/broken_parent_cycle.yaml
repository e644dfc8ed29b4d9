# broken: middle and lower are each other's parent
name: tiny
base:
  name: waist
  nominal: [0.0, 0.9]
links:
  - {name: upper,  parent: waist,  length: 0.3, limits: [-3.0, 3.0]}
  - {name: middle, parent: lower,  length: 0.3, limits: [-2.5, 2.5]}
  - {name: lower,  parent: middle, length: 0.3, limits: [-2.5, 2.5]}
tips:
  - {name: hand, link: lower}
