// Runs a list of climbs on N worker threads and hands every finished run to the
// results folder in list order (a finished run waits for the ones before it), so
// runs.csv has the same rows in the same order whatever N is. Progress on stderr.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "cli/results.h"
#include "cli/run_spec.h"

namespace climb::cli {

struct SweepSummary {
    int total = 0, skipped = 0, finished = 0, climbed = 0, errors = 0;
    bool interrupted = false;  // stop was raised: runs not started are left for --resume
};

// `stop` is polled before each run starts (Ctrl-C); runs under way finish.
// `on_record` (optional) sees every record after it is written (the main thread).
SweepSummary run_sweep(const std::vector<RunSpec>& runs, int jobs, ResultsFolder& results,
                       std::atomic<bool>& stop, const std::function<void(const RunRecord&)>& on_record = {});

}  // namespace climb::cli
