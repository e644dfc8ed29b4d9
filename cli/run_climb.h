// Runs one RunSpec through the solver core's closed loop and keeps what the
// results folder needs. Never throws: a run that cannot be set up or fails
// midway is a record with status "error" and its message.
#pragma once

#include <string>
#include <vector>

#include "cli/parameters.h"
#include "cli/plan_cache.h"
#include "cli/run_spec.h"
#include "solver/closed_loop.h"

namespace climb::cli {

struct RunRecord {
    RunSpec spec;
    std::vector<std::string> parameter_values;  // every parameter, parameters() order ("" if unknown)
    climb::solver::ClimbResult result;
    std::vector<std::string> limb_names;
    std::string solver_version;
    // "climbed" (the goal reached, or a finish hold grasped by a hand, with support), "not_climbed" (the time limit),
    // "lost_support" (fewer than min_support limbs held for longer than support_grace)
    // or "error"
    std::string status;
    std::string error;   // why, for "error"
    std::string first_failure;  // the first failed update's status (the loop kept the last plan), if any
    double run_seconds = 0.0;  // wall-clock time of the whole run
    PlanCell plan;             // the reachability planner's verdict on the run's wall and robot
};

// `plans`: where the planner's verdict of the run's wall and robot is computed
// once (a sweep's cache, shared by its threads); null: planned for this run.
RunRecord run_climb(const RunSpec& spec, PlanCache* plans = nullptr);

// The solver core's walls (indices in the wall's hold order) and start holds.
std::vector<climb::solver::WallHold> solver_wall(const climb::walls::Wall& wall);
// Finish hold ids as indices into solver_wall(wall); throws std::invalid_argument for
// an id that is not on the wall.
std::vector<int> finish_hold_indices(const climb::walls::Wall& wall, const std::vector<int>& ids);
// The wall's own finish holds so (ClimbOptions::finish_holds).
std::vector<int> wall_finish_holds(const climb::walls::Wall& wall);

}  // namespace climb::cli
