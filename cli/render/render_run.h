// One run's images from its results folder: images/<run_id>.png (the overview),
// images/<run_id>/frame_NNNN.png and images/<run_id>.gif. Thread-safe: each call makes
// its own OSMesa context and FreeType library, so sweep workers may call it at once.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "cli/render/render_options.h"
#include "common/thread_pool.h"

namespace climb::render {

struct RenderTimes {
    double load_s = 0, overview_s = 0, frames_s = 0, gif_s = 0, total_s = 0;
    int frames = 0;
};

// The source tree's robot files (codegen/robots), the default of RenderOptions::robots_dir.
std::string default_robots_dir();

// Renders run `run_id` of the results folder. Never throws: false and *error (a message
// for people, e.g. "run X: no trace: run with --trace or --images") on any failure; the
// folder's CSV files are only read. `times` (optional) gets where the time went.
bool render_run(const std::string& results_dir, const std::string& run_id, const RenderOptions& options,
                std::string* error, RenderTimes* times = nullptr);

// Renders runs on its own threads as they are handed in (the sweep's --images: submit each
// run after its runs.csv row is written, from any thread). finish() waits for all and
// returns the failures' messages, "RUN_ID: message" each.
class RenderQueue {
public:
    RenderQueue(std::string results_dir, RenderOptions options, int threads = 1);
    ~RenderQueue();  // finish()es
    RenderQueue(const RenderQueue&) = delete;
    RenderQueue& operator=(const RenderQueue&) = delete;

    void submit(const std::string& run_id);
    std::vector<std::string> finish();

private:
    std::string dir_;
    RenderOptions opt_;
    std::mutex mu_;
    std::vector<std::string> failures_;
    climb::common::ThreadPool pool_;  // last: its threads use the members above
};

}  // namespace climb::render
