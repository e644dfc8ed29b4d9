#include "cli/plan_cache.h"

#include <exception>

#include "cli/plan_wall.h"
#include "climbmpc/model.h"

namespace climb::cli {

PlanCell plan_cell(const RunSpec& spec) {
    PlanCell c;
    try {
        const climb_model* m = climb_model_find(spec.robot.c_str());
        if (!m || !spec.wall) return c;
        const climb::solver::planner::PlanResult r = plan_wall(*spec.wall, *m);
        c.verdict = climb::solver::planner::verdict_name(r.verdict);
        c.moves = r.moves;
        if (r.verdict == climb::solver::planner::Verdict::Climbable) {
            for (int hold : r.start_stance) c.sequences.push_back({hold});
            for (const climb::solver::planner::PlanMove& mv : r.sequence)
                if (mv.limb >= 0 && mv.limb < static_cast<int>(c.sequences.size())) c.sequences[mv.limb].push_back(mv.to);
        }
    } catch (const std::exception&) {
        c = PlanCell{};
    }
    return c;
}

PlanCell PlanCache::get(const RunSpec& spec) {
    std::promise<PlanCell> mine;
    std::shared_future<PlanCell> plan;
    bool first = false;
    {
        std::lock_guard<std::mutex> lock(mu_);
        auto [it, inserted] = plans_.try_emplace({spec.wall_hash, spec.robot});
        if (inserted) it->second = mine.get_future().share();
        first = inserted;
        plan = it->second;
    }
    // The first caller plans, outside the lock; the others wait for its result.
    if (first) mine.set_value(plan_cell(spec));
    return plan.get();
}

}  // namespace climb::cli
