// The reachability planner (solver/planner/) for a wall file and a robot: the
// planner's input from the wall (its holds, start, goal) and a run's rules
// (r_grasp, reach_fraction, match_hands, foot_above; the floor), and its plan as
// the moves the `planned` release follows.
#pragma once

#include <vector>

#include "climbmpc/model.h"
#include "cli/wall.h"
#include "solver/climb_options.h"
#include "solver/planner/reachability.h"

namespace climb::cli {

// `finish`: hold ids (the goal is then a hand on one of them); empty: the wall's
// own finish holds, and without those the waist at the wall's goal_height. Throws std::invalid_argument for a finish id that is
// not on the wall, and what wall_start_holds and the planner throw.
// `rules`: r_grasp, reach_fraction, match_hands and foot_above are taken from it
// (a run's plannable column uses the run's own; `climb plan --set` sets them).
climb::solver::planner::PlanOptions plan_options(const climb::walls::Wall& wall, const climb_model& m,
                                                 const std::vector<int>& finish = {},
                                                 const climb::solver::ClimbOptions& rules = {});

climb::solver::planner::PlanResult plan_wall(const climb::walls::Wall& wall, const climb_model& m,
                                             const std::vector<int>& finish = {});

// A plan's moves as the `planned` release takes them: limb, hold index into the
// wall, and the planner's poses (the one each move starts from, the one it ends in).
std::vector<climb::solver::ClimbOptions::PlannedMove> planned_moves(const climb::solver::planner::PlanResult& plan,
                                                                    const climb::walls::Wall& wall);

}  // namespace climb::cli
