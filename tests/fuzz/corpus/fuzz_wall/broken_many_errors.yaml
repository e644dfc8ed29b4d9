# broken: several problems, every one of them reported
name: many
width: 1.6
height: 4.2
goal_height: 5
sigma: -1
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
  - {id: 0, x: 0.9, y: 0.3, stability: 2}
  - {id: 2, x: .nan, y: 0.6, stability: 0.8, grip: 1}
