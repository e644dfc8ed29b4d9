# broken: two holds with id 3
name: twins
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 3, x: 0.0, y: 0.0, stability: 0.8}
  - {id: 1, x: 0.3, y: 0.0, stability: 0.8}
  - {id: 3, x: 0.0, y: 0.3, stability: 0.8}
