# broken: a misspelt route key
name: bad_route
route:
  problem_id: 19215
  grdae: 6B+
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
