#include "cli/run_climb.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "climbmpc/model.h"
#include "cli/plan_wall.h"
#include "cli/start_check.h"

namespace climb::cli {

using namespace climb::solver;

std::vector<WallHold> solver_wall(const climb::walls::Wall& wall) {
    std::vector<WallHold> holds;
    holds.reserve(wall.holds.size());
    for (const climb::walls::Hold& h : wall.holds) holds.push_back({h.id, h.x, h.y, h.stability, h.limb_mask});
    return holds;
}

std::vector<int> finish_hold_indices(const climb::walls::Wall& wall, const std::vector<int>& ids) {
    std::vector<int> finish;
    for (int id : ids) {
        const climb::walls::Hold* h = wall.find_hold(id);
        if (!h) throw std::invalid_argument("finish hold " + std::to_string(id) + " is not on wall '" + wall.name + "'");
        finish.push_back(static_cast<int>(h - wall.holds.data()));
    }
    return finish;
}

std::vector<int> wall_finish_holds(const climb::walls::Wall& wall) { return finish_hold_indices(wall, wall.finish); }

RunRecord run_climb(const RunSpec& spec, PlanCache* plans) {
    RunRecord rec;
    rec.spec = spec;
    // Before the climb, outside run_s (the yardstick is the wall's, not the run's).
    rec.plan = plans ? plans->get(spec) : cached_plan_cell(spec);
    const auto begin = std::chrono::steady_clock::now();
    rec.parameter_values.assign(parameters().size(), "");
    try {
        const climb_model* m = climb_model_find(spec.robot.c_str());
        if (!m) throw std::invalid_argument("unknown robot '" + spec.robot + "'");
        for (int k = 0; k < m->ntips; ++k) rec.limb_names.push_back(m->tip_names[k]);
        const climb::walls::Wall& wall = *spec.wall;
        const double* sigma = wall.sigma ? &*wall.sigma : nullptr;
        RunOptions o = make_run_options(spec.solver, wall.goal_height, sigma, spec.parameters);
        rec.parameter_values = parameter_values(o);
        if (spec.integrator == "discrete") o.climb.integrator = Integrator::Discrete;
        else if (spec.integrator == "cvodes") o.climb.integrator = Integrator::Cvodes;
        else throw std::invalid_argument("unknown integrator '" + spec.integrator + "' (discrete or cvodes)");
        o.climb.seed = spec.seed;
        o.climb.record_trace = spec.trace;
        o.climb.start_holds = wall_start_holds(wall, *m);
        o.climb.finish_holds = wall_finish_holds(wall);
        // The wall's extent (walls/README.md: the floor y = 0; with edges=wall also
        // x in [-width/2, width/2]).
        const double edge = o.wall_edges ? wall.width / 2 : HUGE_VAL;
        o.climb.bounds = {0.0, -edge, edge};
        // (Not again where this run's plan cell, under the same rules, found none.)
        if (o.climb.release == "planned" && (rec.plan.verdict.empty() || rec.plan.verdict == "climbable")) {
            // The planner's fewest-move sequence under this run's rules, its poses and
            // its start pose: the NMPC's targets.
            const climb::solver::planner::PlanResult plan =
                climb::solver::planner::plan(*m, solver_wall(wall), plan_options(wall, *m, {}, o.climb));
            o.climb.planned_moves = planned_moves(plan, wall);
            if (plan.verdict == climb::solver::planner::Verdict::Climbable) o.climb.start_pose = plan.start_pose;
        }
        rec.result = climb::solver::climb(*m, solver_wall(wall), o.climb);
        rec.solver_version = rec.result.solver_version;
        const std::string& s = rec.result.status;
        rec.first_failure = rec.result.first_failure;
        if (s.rfind("plant_failed", 0) == 0) {
            rec.status = "error";
            rec.error = s;
        } else if (s == "lost_support" || s == "floor_violated") {
            rec.status = s;
        } else {
            rec.status = rec.result.metrics.climbed ? "climbed" : "not_climbed";
        }
    } catch (const std::exception& e) {
        rec.status = "error";
        rec.error = e.what();
    }
    rec.run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return rec;
}

}  // namespace climb::cli
