// A wall's start for a robot: the start holds the wall names (or the closed
// loop's nearest holds) and whether the fitted start pose puts every tip on its
// hold. A hold out of the robot's reach leaves its tip short: a warning in a
// run's summary, an error with --strict (walls validate, run, sweep).
#pragma once

#include <vector>

#include "climbmpc/model.h"
#include "cli/run_spec.h"
#include "cli/wall.h"
#include "cli/wall_file.h"

namespace climb::cli {

// The wall's start holds (limb -> hold id) as indices into its holds, one per
// limb; empty when the wall names none or only some (then the closed loop takes
// the hold nearest to each tip for every limb). Throws std::invalid_argument when
// the wall names a limb the robot does not have.
std::vector<int> wall_start_holds(const climb::walls::Wall& wall, const climb_model& m);

// One issue per tip the fitted start pose leaves farther than `tolerance` (m)
// from its hold, at the wall file's `start` line (or the hold's line when the
// start holds are the nearest ones).
std::vector<climb::walls::WallIssue> start_issues(const climb::walls::Wall& wall, const climb_model& m, double tolerance);

// --strict for a list of runs: start_issues of every distinct wall, robot and
// start_tolerance among them (runs with start_on_holds false have none). Throws
// what make_run_options throws for bad parameters.
std::vector<climb::walls::WallIssue> strict_start_issues(const std::vector<RunSpec>& runs);

}  // namespace climb::cli
