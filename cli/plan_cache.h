// The reachability planner's verdict per (wall hash, robot, rules), computed once per
// sweep: every run of a sweep carries it in runs.csv (`plannable`,
// `planned_moves`, `plan_sequences`), so "climbed / plannable" is one division. Thread-safe: the
// first run of a wall and robot plans it, runs of the same pair on other threads
// wait for that plan; the plan is deterministic, so the columns are the same
// whatever the number of threads.
//
// With CLIMB_PLAN_CACHE set to a folder, plans are also kept there across
// processes (one small file per wall, robot and build of this program: a rebuilt
// `climb` plans again), so a nightly job or a test suite that runs `climb` many
// times on the same walls plans each once.
#pragma once

#include <future>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "cli/run_spec.h"

namespace climb::cli {

struct PlanCell {
    std::string verdict;  // "climbable", "unclimbable", "search_limit"; empty: not computed (an error)
    int moves = -1;       // the fewest moves when climbable, else -1
    // Per limb (tip order) the hold ids the fewest-move sequence gives it, its start
    // hold first: the planner's hold choice beside the closed loop's hold_sequences.
    // Empty unless climbable.
    std::vector<std::vector<int>> sequences;
};

// The plan of a run's wall and robot under the run's own rules (r_grasp,
// reach_fraction, match_hands, foot_above: "climbed / plannable" compares like with
// like), from the wall's start to its goal. Never throws: a wall, robot or parameter
// the planner refuses gives an empty verdict (the run itself reports the error).
PlanCell plan_cell(const RunSpec& spec);

// What a plan depends on: the wall's hash, the robot and the run's rules; runs with
// the same key share one plan.
using PlanKey = std::pair<std::string, std::string>;
PlanKey plan_key(const RunSpec& spec);

// plan_cell through the CLIMB_PLAN_CACHE folder, when it is set.
PlanCell cached_plan_cell(const RunSpec& spec);

class PlanCache {
public:
    PlanCell get(const RunSpec& spec);
    // A verdict computed elsewhere (a sweep's other worker process), unless one is known.
    void put(const RunSpec& spec, const PlanCell& cell);

private:
    std::mutex mu_;
    std::map<PlanKey, std::shared_future<PlanCell>> plans_;
};

}  // namespace climb::cli
