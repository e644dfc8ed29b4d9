// meta.json of a results folder: what made these results (README "Results").
#pragma once

#include <string>

#include "cli/sweep_runner.h"

namespace climb::cli {

struct MetaInfo {
    std::string command;       // "sweep" or "run"
    std::string sweep_path;    // the sweep file as given ("" for run, or the bundled default)
    std::string sweep_text;    // its content
    std::string start_time, end_time;  // ISO 8601, UTC
    int jobs = 1;
    const SweepSummary* summary = nullptr;  // null while the sweep runs
    std::string previous;      // the folder's meta.json before a --resume (kept inside the new one)
};

std::string meta_json(const MetaInfo& info);
std::string utc_now();  // ISO 8601, UTC, seconds
std::string cpu_model();

// `climb --version`: the version, the git revision, and how it was built (build
// type, compiler, flags), the same facts as meta.json's.
std::string version_text();

}  // namespace climb::cli
