#include "cli/start_check.h"

#include <fmt/format.h>

#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "cli/parameters.h"
#include "cli/run_climb.h"
#include "solver/start_pose.h"

namespace climb::cli {

std::vector<int> wall_start_holds(const climb::walls::Wall& wall, const climb_model& m) {
    if (wall.start.empty()) return {};
    std::vector<int> start(m.ntips, -1);
    for (const auto& [limb, id] : wall.start) {
        if (limb < 0 || limb >= m.ntips)
            throw std::invalid_argument("wall '" + wall.name + "': start names limb " + std::to_string(limb) + ", robot " +
                                        m.name + " has " + std::to_string(m.ntips));
        for (std::size_t i = 0; i < wall.holds.size(); ++i)
            if (wall.holds[i].id == id) start[limb] = static_cast<int>(i);
    }
    for (int s : start)
        if (s < 0) return {};  // partial: the closed loop's nearest holds for every limb
    return start;
}

std::vector<climb::walls::WallIssue> start_issues(const climb::walls::Wall& wall, const climb_model& m, double tolerance) {
    const std::vector<int> named = wall_start_holds(wall, m);
    const climb::solver::StartPose pose = climb::solver::fit_start_pose(m, solver_wall(wall), named, true, climb::solver::WallBounds{},
                                                                        climb::solver::start_lift_weight);  // as a run with the default floor
    std::vector<climb::walls::WallIssue> issues;
    for (int k = 0; k < m.ntips; ++k) {
        if (!(pose.residuals[k] > tolerance)) continue;
        const int h = pose.holds[k];
        const int id = wall.holds[h].id;
        const bool from_file = !named.empty();
        const int line = from_file ? wall.start_line : (h < static_cast<int>(wall.hold_lines.size()) ? wall.hold_lines[h] : 0);
        const std::string field = from_file ? fmt::format("start.{}", k) : fmt::format("holds[{}]", h);
        issues.push_back({wall.path, line, field,
                          fmt::format("{} of robot {} starts {:.0f} mm from its start hold {} (the fitted pose cannot reach "
                                      "it; start_tolerance {:.0f} mm){}",
                                      m.tip_names[k], m.name, 1e3 * pose.residuals[k], id, 1e3 * tolerance,
                                      from_file ? "" : "; the wall names no start, this is the hold nearest the nominal pose")});
    }
    return issues;
}

std::vector<climb::walls::WallIssue> strict_start_issues(const std::vector<RunSpec>& runs) {
    std::vector<climb::walls::WallIssue> issues;
    std::set<std::tuple<std::string, std::string, double>> seen;
    for (const RunSpec& r : runs) {
        const climb_model* m = climb_model_find(r.robot.c_str());
        if (!m || !r.wall) continue;  // reported by the run itself
        const climb::walls::Wall& w = *r.wall;
        const RunOptions o = make_run_options(r.solver, w.goal_height, w.sigma ? &*w.sigma : nullptr, r.parameters);
        if (!o.climb.start_on_holds || !seen.insert({r.wall_hash, r.robot, o.climb.start_tolerance}).second) continue;
        for (auto& i : start_issues(w, *m, o.climb.start_tolerance)) issues.push_back(std::move(i));
    }
    return issues;
}

}  // namespace climb::cli
