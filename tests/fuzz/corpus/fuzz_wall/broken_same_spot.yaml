# broken: two holds 0.5 mm apart
name: crowded
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 4, x: 0.0, y: 0.0, stability: 0.8}
  - {id: 5, x: 0.3, y: 0.0, stability: 0.8}
  - {id: 9, x: 0.0005, y: 0.0, stability: 0.5}
