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

std::vector<climb::solver::ClimbOptions::PlannedMove> planned_moves(const PlanResult& plan,
                                                                    const climb::walls::Wall& wall) {
    std::vector<climb::solver::ClimbOptions::PlannedMove> moves;
    const std::vector<double>* before = &plan.start_raised;
    for (const auto& mv : plan.sequence) {
        moves.push_back({mv.limb, static_cast<int>(wall.find_hold(mv.to) - wall.holds.data()), *before, mv.reach});
        before = &mv.raised;
    }
    return moves;
}

}  // namespace climb::cli
