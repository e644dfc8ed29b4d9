# broken: a hold below the wall (y < 0)
name: below
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: -0.1, stability: 0.8}
