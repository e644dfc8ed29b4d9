# The README's "How it climbs" table: both release rules on both reference walls
# (docs/method.md §6), at dt_ctrl 0.05 and 0.01, unperturbed (seed 0) and with the start
# perturbed by up to 1e-3 rad (seeds 1-4 at 0.05, 1-2 at 0.01); then the variants on
# a lagging plant, with a Qh leak and with Qh predicted. Format: README "Sweep files".
name: reference
description: >-
  rti on grid and random60 under the arbitrated and the patent release rule, seeded
  start perturbations, and three variants of the arbitrated rule (README "How it climbs").
walls: [../walls/grid.yaml, ../walls/random60.yaml]
solvers: [rti]
sweeps:
  - parameters: {release: [arbitrated, patent], dt_ctrl: [0.05, 0.01]}
  - parameters: {release: [arbitrated, patent], dt_ctrl: 0.05, start_perturbation: 0.001}
    seeds: [1, 2, 3, 4]
  - parameters: {release: [arbitrated, patent], dt_ctrl: 0.01, start_perturbation: 0.001}
    seeds: [1, 2]
  - parameters: {dt_ctrl: 0.05, plant_tau: 0.05}
  - parameters: {dt_ctrl: 0.05, plant_tau: 0.05, start_perturbation: 0.001}
    seeds: [1, 2]
  - parameters: {dt_ctrl: 0.05, qh_leak: 0.2}
  - robots: [patent10_qhp]
    parameters: {dt_ctrl: 0.05}
  - robots: [patent10_qhp]
    parameters: {dt_ctrl: 0.05, start_perturbation: 0.001}
    seeds: [1, 2]
