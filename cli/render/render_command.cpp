#include "cli/render/render_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "cli/render/render_run.h"
#include "cli/render/scene.h"
#include "common/thread_pool.h"

namespace fs = std::filesystem;

namespace climb::render {
namespace {

constexpr int kOk = 0, kBadInput = 2, kRenderFailed = 3;

struct Args {
    std::string dir;
    std::vector<std::string> runs;
    RenderOptions opt;
    int jobs = 0;
    bool no_frames = false, no_gif = false, no_field = false, timing = false;
};

int render_command(const Args& a) {
    RenderOptions opt = a.opt;
    opt.frames = !a.no_frames;
    opt.gif = !a.no_gif;
    opt.field = !a.no_field;
    if (opt.width <= 0 || opt.height <= 0 || opt.frame_width <= 0 || opt.frame_height <= 0 || !(opt.scale > 0) ||
        opt.supersample < 1 || opt.supersample > 4 || opt.frame_supersample < 1 || opt.frame_supersample > 4) {
        std::fprintf(stderr, "climb render: sizes and --scale must be > 0, supersampling 1 to 4\n");
        return kBadInput;
    }
    std::vector<std::string> ids;
    try {
        const std::vector<std::string> all = list_runs(a.dir);
        const std::set<std::string> known(all.begin(), all.end());
        if (a.runs.empty()) {
            int no_trace = 0;
            for (const std::string& id : all) {
                if (fs::exists(a.dir + "/trace/" + id + ".csv"))
                    ids.push_back(id);
                else
                    ++no_trace;
            }
            if (no_trace)
                std::fprintf(stderr, "climb render: %d of %zu runs have no trace (run with --trace or --images); skipped\n",
                             no_trace, all.size());
            if (ids.empty()) {
                std::fprintf(stderr, "climb render: nothing to render in %s\n", a.dir.c_str());
                return kBadInput;
            }
        } else {
            for (const std::string& id : a.runs) {
                if (!known.count(id)) {
                    std::fprintf(stderr, "climb render: no run %s in %s/runs.csv\n", id.c_str(), a.dir.c_str());
                    return kBadInput;
                }
                if (!fs::exists(a.dir + "/trace/" + id + ".csv")) {
                    std::fprintf(stderr, "climb render: run %s: no trace: run with --trace or --images\n", id.c_str());
                    return kBadInput;
                }
                ids.push_back(id);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "climb render: %s\n", e.what());
        return kBadInput;
    }

    const int jobs = std::max(1, a.jobs > 0 ? a.jobs : static_cast<int>(std::thread::hardware_concurrency()));
    std::mutex mu;
    std::vector<std::pair<std::string, std::string>> failures;
    RenderTimes sum;
    {
        climb::common::ThreadPool pool(std::min(jobs, std::max(1, static_cast<int>(ids.size()))));
        for (const std::string& id : ids)
            pool.submit([&, id] {
                std::string err;
                RenderTimes t;
                const bool ok = render_run(a.dir, id, opt, &err, &t);
                std::lock_guard<std::mutex> lock(mu);
                if (!ok) failures.emplace_back(id, err);
                sum.load_s += t.load_s;
                sum.overview_s += t.overview_s;
                sum.frames_s += t.frames_s;
                sum.gif_s += t.gif_s;
                sum.total_s += t.total_s;
                sum.frames += t.frames;
                if (a.timing)
                    std::fprintf(stderr, "%s: load %.3f s, overview %.3f s, %d frames %.3f s, gif %.3f s, total %.3f s\n",
                                 id.c_str(), t.load_s, t.overview_s, t.frames, t.frames_s, t.gif_s, t.total_s);
            });
    }  // every render done

    std::sort(failures.begin(), failures.end());
    for (const auto& [id, err] : failures) std::fprintf(stderr, "climb render: %s: %s\n", id.c_str(), err.c_str());
    if (a.timing && !ids.empty())
        std::fprintf(stderr, "per run (mean of %zu): load %.3f s, overview %.3f s, frames %.3f s (%.1f), gif %.3f s, total %.3f s\n",
                     ids.size(), sum.load_s / ids.size(), sum.overview_s / ids.size(), sum.frames_s / ids.size(),
                     double(sum.frames) / ids.size(), sum.gif_s / ids.size(), sum.total_s / ids.size());
    std::printf("%zu runs rendered, %zu failed: %s/images/\n", ids.size() - failures.size(), failures.size(), a.dir.c_str());
    return failures.empty() ? kOk : kRenderFailed;
}

}  // namespace

void add_render_command(CLI::App& app, int* exit_code) {
    auto args = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("render", "images of runs from a results folder's traces (images/)");
    cmd->add_option("RESULTS_DIR", args->dir, "results folder (runs.csv, trace/, walls/)")->required();
    cmd->add_option("--run", args->runs, "run id (repeatable; default: every run with a trace)");
    cmd->add_option("--width", args->opt.width, "overview width (px, before --scale)")->capture_default_str();
    cmd->add_option("--height", args->opt.height, "overview height (px, before --scale)")->capture_default_str();
    cmd->add_option("--frame-width", args->opt.frame_width, "frame and GIF width")->capture_default_str();
    cmd->add_option("--frame-height", args->opt.frame_height, "frame and GIF height")->capture_default_str();
    cmd->add_option("--scale", args->opt.scale, "multiplies every size, line and font")->capture_default_str();
    cmd->add_option("--supersample", args->opt.supersample, "anti-aliasing factor of the overview (1-4)")->capture_default_str();
    cmd->add_option("--frame-supersample", args->opt.frame_supersample, "the same for frames (1-4)")->capture_default_str();
    cmd->add_option("--frame-interval", args->opt.frame_interval, "seconds of climb between frames (0: none)")->capture_default_str();
    cmd->add_option("--gif-speedup", args->opt.gif_speedup, "the GIF plays this many times faster than real time")->capture_default_str();
    cmd->add_flag("--no-frames", args->no_frames, "no frame PNGs");
    cmd->add_flag("--no-gif", args->no_gif, "no animated GIF");
    cmd->add_flag("--no-field", args->no_field, "no potential-field heat map");
    cmd->add_option("-j,--jobs", args->jobs, "runs rendered in parallel (default: the cores)");
    cmd->add_flag("--timing", args->timing, "print where the time went, per run");
    cmd->callback([args, exit_code] { *exit_code = render_command(*args); });
}

}  // namespace climb::render
