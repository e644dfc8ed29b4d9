#include "cli/plan_wall.h"

#include <stdexcept>
#include <string>

#include "cli/run_climb.h"
#include "cli/start_check.h"

namespace climb::cli {

using namespace climb::solver::planner;

PlanOptions plan_options(const climb::walls::Wall& wall, const climb_model& m, const std::vector<int>& finish,
                         const climb::solver::ClimbOptions& defaults) {
    // The floor y = 0 (walls/README.md); side edges are off by default.
    PlanOptions o = rules_of(defaults);
    o.goal_height = wall.goal_height;
    o.start = wall_start_holds(wall, m);
    // The wall's own finish holds (a route's "done when a hand holds a finish hold")
    // unless the caller names others.
    o.finish = finish_hold_indices(wall, finish.empty() ? wall.finish : finish);
    return o;
}

PlanResult plan_wall(const climb::walls::Wall& wall, const climb_model& m, const std::vector<int>& finish) {
    return plan(m, solver_wall(wall), plan_options(wall, m, finish));
}

}  // namespace climb::cli
