// A sweep's runs in worker processes (README "Faults in a sweep"). The sweep (one
// thread, sweep_runner.cpp) starts up to -j workers by fork+exec of its own binary
// in a hidden mode, `climb sweep-worker`, and talks to each over two pipes, one JSON
// object per line: a run to do (its RunSpec, the wall as canonical YAML, the planner's
// verdict if the sweep knows it) one way; the planner's verdict, then the run's rows
// the other. A worker writes the run's own files (solve_times/, trace/, walls/, each
// atomically) and hands back its runs.csv and grasps.csv lines; the sweep appends them
// in sweep order. A worker that dies (a signal, an abort, an exit) or overruns its
// wall-clock limit is an error row of that run, and a new worker takes the next run.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "cli/plan_cache.h"
#include "cli/results.h"
#include "cli/run_spec.h"

namespace climb::cli {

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
