# broken: a stability above 1
name: too_stable
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
  - {id: 1, x: 0.3, y: 0.0, stability: 0.8}
  - {id: 2, x: 0.0, y: 0.3, stability: 0.8}
  - {id: 3, x: 0.3, y: 0.3, stability: 1.4}
