// A sweep's runs in worker processes (README "Faults in a sweep"). The sweep (one
// thread, sweep_runner.cpp) starts up to -j workers by fork+exec of its own binary
// in a hidden mode, `climb sweep-worker`, and talks to each over two pipes, one JSON
// object per line: a run to do (its RunSpec, the wall as canonical YAML, the planner's
// verdict if the sweep knows it) one way; the planner's verdict, then the run's rows
// the other. A worker writes the run's own files (solve_times/, trace/, walls/, each
// atomically) and hands back its runs.csv and grasps.csv lines; the sweep appends them
// in sweep order. A worker that dies (a signal, an abort, an exit) or overruns its
// wall-clock limit is an error row of that run, and a new worker takes the next run.
//
// The planner's verdict (runs.csv's plannable, planned_moves, plan_sequences) is
// computed once per wall and robot in a sweep: the first run of a pair plans it (and
// sends it before it climbs); a run of the same pair started while that plan is under
// way climbs without it ("plan_later") and the sweep fills its plan columns in when
// the plan comes; later runs get the plan with their spec.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "cli/plan_cache.h"
#include "cli/results.h"
#include "cli/run_spec.h"

namespace climb::cli {

// The record of a run that ended in `message` before it could say more: its
// parameters and limbs (when they can be made), status "error".
RunRecord error_record(const RunSpec& spec, const std::string& message, double seconds = 0);

// The hidden command: runs from `in_fd`, replies on `out_fd`, until `in_fd` ends.
// `parent_pid`: the sweep; the worker dies with it (PR_SET_PDEATHSIG) and ignores
// SIGINT and SIGTERM (the sweep decides what happens to the runs under way).
int sweep_worker_main(const std::string& results_dir, int in_fd, int out_fd, long parent_pid);

// The messages.
nlohmann::json spec_to_json(const RunSpec& spec, const std::string& wall_yaml);
// Throws std::exception on a malformed message.
RunSpec spec_from_json(const nlohmann::json& j);
nlohmann::json plan_to_json(const PlanCell& cell);
PlanCell plan_from_json(const nlohmann::json& j);
nlohmann::json rows_to_json(const RunRows& rows);
RunRows rows_from_json(const nlohmann::json& j);

// One line of JSON (no line break inside; bytes that are not UTF-8 replaced).
std::string json_line(const nlohmann::json& j);

}  // namespace climb::cli
