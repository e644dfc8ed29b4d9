# The README's "Disturbances" table: every disturbance at three strengths on both
# reference walls (docs/method.md §6) with every real-time solver, beside the same runs
# undisturbed (strength 0); three seeds each (the start perturbed by up to 1e-3 rad, and
# whatever the disturbance draws). dt_ctrl 0.02 keeps it to a few minutes on 2 cores.
# `climb report` on its results folder has the "Robustness" section. Format: README
# "Sweep files".
name: robustness
description: >-
  rti, sqp and cgmres on grid and random60 undisturbed and with holds that give way
  (never told, or told after 0.5 s), holds that slip, sensing noise, a measurement
  delay, speed-gain errors, an actuator lag and a push, each at three strengths.
walls: [../walls/grid.yaml, ../walls/random60.yaml]
solvers: [rti, sqp, cgmres]
parameters: {dt_ctrl: 0.02, start_perturbation: 0.001}
seeds: [0, 1, 2]
sweeps:
  - parameters: {}
  - parameters: {fail: random, fail_probability: [0.05, 0.1, 0.2]}
  - parameters: {fail: random, fail_probability: [0.05, 0.1, 0.2], detect_delay: 0.5}
  - parameters: {slip_offset: [0.03, 0.06, 0.12]}
  - parameters: {noise_std: [0.005, 0.01, 0.02]}
  - parameters: {measure_delay: [0.02, 0.06, 0.1]}
  - parameters: {gain_error: [0.25, 0.5, 0.75]}
  - parameters: {plant_tau: [0.1, 0.2, 0.4]}
  - parameters: {push: [0.1, 0.2, 0.4]}
