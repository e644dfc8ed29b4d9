// Runs a list of climbs in up to N worker processes (cli/sweep_worker.h) and hands
// every finished run to the results folder in list order (a finished run waits for
// the ones before it), so runs.csv has the same rows in the same order whatever N is.
// A run whose process dies (a signal, an abort, an exit) or overruns its wall-clock
// limit is an error row with the signal or the limit, and the sweep goes on. Progress
// on stderr.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "cli/results.h"
#include "cli/run_spec.h"

namespace climb::cli {

struct SweepSummary {
    int total = 0, skipped = 0, finished = 0, climbed = 0, errors = 0;
    bool interrupted = false;  // stop was raised: runs not started are left for --resume
};

struct SweepOptions {
    int jobs = 1;
    // Wall-clock seconds a run may take before its process is killed (an error row);
    // 0: kDefaultTimeoutPerSimSecond x the run's time_limit.
    double run_timeout = 0;
    // The program whose `sweep-worker` mode runs the climbs; empty: this one (/proc/self/exe).
    std::string worker_binary;
};

// The default wall-clock limit per simulated second of a run's time_limit (60 s: 100 min):
// far beyond any run that is working (the slowest, nlopt's SLSQP, ~0.5 s per update).
constexpr double kDefaultTimeoutPerSimSecond = 100;

// `stop` is polled before each run starts (Ctrl-C); runs under way finish.
// `on_record` (optional) sees every run after its rows are written (the main thread).
// Throws ResultsWriteError when the results cannot be written (the runs under way are
// then stopped; every row written before is kept).
SweepSummary run_sweep(const std::vector<RunSpec>& runs, const SweepOptions& options, ResultsFolder& results,
                       std::atomic<bool>& stop, const std::function<void(const RunRows&)>& on_record = {});

}  // namespace climb::cli
