name: anchors
solvers: &s [rti, sqp]
integrators: [discrete, cvodes]
parameters:
  dt_ctrl: [0.01, 0.02]
  time_limit: 30
seeds: [0, 1, 2]
repeats: 2
sweeps:
  - walls: ["../walls/grid.yaml", "../walls/random*.yaml"]
    solvers: *s
  - walls: ../walls/ladder.yaml
    robots: [patent10, quad8]
    parameters: {release: [arbitrated, patent]}
