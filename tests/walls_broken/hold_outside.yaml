# broken: a hold right of the wall (x > width / 2)
name: outside
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
  - {id: 1, x: 0.81, y: 0.0, stability: 0.8}
