# broken: a finish hold that does not exist
name: bad_finish
width: 1.6
height: 4.2
goal_height: 3.0
finish: [1, 7]
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
  - {id: 1, x: 0.3, y: 3.9, stability: 0.8}
