# broken: a misspelt key at the top level
name: typo
width: 1.6
height: 4.2
goal_height: 3.0
goal_hieght: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
