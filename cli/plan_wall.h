// The reachability planner (solver/planner/) for a wall file and a robot: the
// planner's input from the wall (its holds, start, goal) with the closed loop's
// default r_grasp, reach_fraction and floor, so that a wall's verdict is one
// number per wall and robot whatever a run's parameters.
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
// (runs and their plannable column use the defaults, so a wall's verdict is one
// per wall and robot; `climb plan --set` tries others).
climb::solver::planner::PlanOptions plan_options(const climb::walls::Wall& wall, const climb_model& m,
                                                 const std::vector<int>& finish = {},
                                                 const climb::solver::ClimbOptions& rules = {});

climb::solver::planner::PlanResult plan_wall(const climb::walls::Wall& wall, const climb_model& m,
                                             const std::vector<int>& finish = {});

}  // namespace climb::cli
