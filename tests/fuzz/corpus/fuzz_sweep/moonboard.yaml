# The MoonBoard 2016 benchmarks: all 262 problems, imported from walls/moonboard2016/
# by scripts/moonboard.sh into build/moonboard/walls/ (climb walls import moonboard),
# each climbed by the robot its wall names (patent10_board) with the default solver.
# Run it with `scripts/moonboard.sh` (README "MoonBoard routes"). Format: README
# "Sweep files". Paths are relative to this file.
name: moonboard
description: >-
  Every MoonBoard 2016 benchmark problem (262, set for people and graded by thousands of
  climbers), rti with the default parameters, done when a hand holds a finish hold.
walls: ../build/moonboard/walls/*.yaml
solvers: [rti]
