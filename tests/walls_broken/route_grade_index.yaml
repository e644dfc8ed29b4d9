# broken: a grade index is an ordinal from 0
name: bad_route
route:
  problem_id: 19215
  grade: 6B+
  grade_index: -4
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
