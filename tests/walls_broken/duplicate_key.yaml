# broken: a key given twice (YAML allows it, a wall file does not)
name: twice
width: 1.6
height: 4.2
width: 2.0
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8, x: 0.1}
