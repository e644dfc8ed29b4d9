# The bundled default sweep: what `climb sweep --out DIR` runs with no sweep file
# (the README's main job). Format: README "Sweep files". Paths are relative to this file.
name: default
description: >-
  Every bundled wall with the four solvers that run in real time or near it; nlopt
  (L-BFGS: its default SLSQP takes ~0.5 s per update) and the patent's own release
  rule on the two reference walls; three start perturbations on the grid.
parameters:
  dt_ctrl: 0.01        # the reference scenario (docs/method.md §6)
sweeps:
  - walls: ../walls/*.yaml
    solvers: [rti, sqp, cgmres, ipopt]
  - walls: [../walls/grid.yaml, ../walls/random60.yaml]
    solvers: nlopt
    parameters: {nlopt_algorithm: lbfgs}
  - walls: [../walls/grid.yaml, ../walls/random60.yaml]
    solvers: rti
    parameters: {release: patent}
  - walls: ../walls/grid.yaml
    solvers: rti
    parameters: {start_perturbation: 0.001}
    seeds: [1, 2, 3]
  - walls: [../walls/grid.yaml, ../walls/random60.yaml]
    solvers: rti
    integrators: [cvodes]      # SUNDIALS prediction (README "Prediction integrators")
