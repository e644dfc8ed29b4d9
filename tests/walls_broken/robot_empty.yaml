# broken: an empty robot name
name: bad_robot
robot: ""
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
