# broken: provenance must be a map
name: prov
width: 1.6
height: 4.2
goal_height: 3.0
generator: made by hand
holds:
  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}
