# broken: a goal the waist cannot reach on this wall
name: high_goal
width: 1.6
height: 4.2
goal_height: 4.5
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
