# broken: NaN height
name: nan_height
width: 1.6
height: .nan
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
