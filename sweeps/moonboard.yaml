# The MoonBoard 2016 benchmarks: all 262 problems, imported from walls/moonboard2016/
# by scripts/moonboard.sh into build/moonboard/walls/ (climb walls import moonboard),
# each climbed by the robot its wall names (patent10_board) with the default solver.
# Run it with `scripts/moonboard.sh` (README "MoonBoard routes"). Format: README
# "Sweep files". Paths are relative to this file.
#
# One setting for every problem (README "MoonBoard routes" says how each was chosen):
# the rules people climb boards by (two hands may match on a hold, a foot may step
# up to 0.5 m above the waist), for the planner and the controller alike; the
# planner's next hold and its poses as the NMPC's targets (release = planned,
# pose_weight's default 0.5); the guide well across the 0.4-0.9 m gaps, and the 4 s
# such a move needs before a limb settles.
name: moonboard
description: >-
  Every MoonBoard 2016 benchmark problem (262, set for people and graded by thousands of
  climbers), rti, the planner's holds and poses as the NMPC's targets, done when a hand
  holds a finish hold.
walls: ../build/moonboard/walls/*.yaml
solvers: [rti]
parameters:
  release: planned
  match_hands: true
  foot_above: 0.5
  guide_step: 0.15
  regrasp_timeout: 4
