# broken: an unclosed flow map
name: syntax
width: 1.6
height: 4.2
goal_height: 3.0
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8
  - {id: 1, x: 0.3, y: 0.0, stability: 0.8}
