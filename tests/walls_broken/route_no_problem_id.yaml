# broken: a route without its problem id
name: bad_route
route:
  name: Far from the Madding Crowd
  grade: 6B+
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
