#include "cli/render/render_run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "cli/render/gif_writer.h"
#include "cli/render/picture.h"
#include "cli/render/png_io.h"
#include "cli/render/scene.h"

namespace fs = std::filesystem;

namespace climb::render {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What a PNG says about itself (tEXt): enough to find the run again and know what it was.
TextChunks text_chunks(const Scene& s, const std::string& what) {
    TextChunks t;
    t.emplace_back("Title", s.wall.name + " · " + s.get("solver") + " · " + what);
    t.emplace_back("Software", "climbmpc climb render");
    for (const char* c : {"run_id", "wall", "wall_hash", "robot", "solver", "solver_version", "integrator", "status",
                          "climbed", "climb_time_s", "best_height_m", "hold_sequences"})
        t.emplace_back(c, s.get(c));
    // Every parameter column (runs.csv order: between `integrator` and `climbed`).
    std::string params;
    bool in = false;
    for (const std::string& c : s.columns) {
        if (c == "climbed") break;
        if (in) params += (params.empty() ? "" : " ") + c + "=" + s.get(c);
        if (c == "integrator") in = true;
    }
    t.emplace_back("parameters", params);
    return t;
}

}  // namespace

std::string default_robots_dir() { return std::string(CLIMB_SOURCE_DIR) + "/codegen/robots"; }

bool render_run(const std::string& results_dir, const std::string& run_id, const RenderOptions& options_in,
                std::string* error, RenderTimes* times) {
    RenderTimes tm;
    const auto t_start = Clock::now();
    try {
        RenderOptions opt = options_in;
        if (opt.robots_dir.empty()) opt.robots_dir = default_robots_dir();
        if (opt.width <= 0 || opt.height <= 0 || opt.frame_width <= 0 || opt.frame_height <= 0 || !(opt.scale > 0))
            throw std::runtime_error("bad image size or scale");
        auto t0 = Clock::now();
        const Scene scene = load_scene(results_dir, run_id, opt.robots_dir);
        tm.load_s = since(t0);
        // Not an error (the joints are drawn as dots), but worth saying once per run.
        if (!scene.robot_note.empty()) std::fprintf(stderr, "climb render: %s: %s\n", run_id.c_str(), scene.robot_note.c_str());

        const std::string images = results_dir + "/images";
        fs::create_directories(images);
        ClimbPainter painter(scene, opt);

        t0 = Clock::now();
        const Image overview = painter.overview();
        write_png(images + "/" + run_id + ".png", overview, text_chunks(scene, "overview"));
        tm.overview_s = since(t0);

        const bool want_frames = opt.frames && opt.frame_interval > 0, want_gif = opt.gif && opt.frame_interval > 0;
        if (want_frames || want_gif) {
            const std::string frame_dir = images + "/" + run_id;
            if (want_frames) {
                fs::create_directories(frame_dir);
                // A re-render with fewer frames must not leave old ones behind.
                for (const auto& e : fs::directory_iterator(frame_dir))
                    if (e.path().filename().string().rfind("frame_", 0) == 0) fs::remove(e.path());
            }
            const double t_end = scene.trace.back().t;
            std::vector<double> ts;
            for (int i = 0; i * opt.frame_interval < t_end - 1e-9; ++i) ts.push_back(i * opt.frame_interval);
            ts.push_back(t_end);  // the last pose always has its frame
            std::unique_ptr<GifWriter> gif;
            const int delay = std::max(2, static_cast<int>(std::lround(100 * opt.frame_interval / opt.gif_speedup)));
            for (std::size_t i = 0; i < ts.size(); ++i) {
                t0 = Clock::now();
                const Image f = painter.frame(ts[i]);
                if (want_frames) {
                    char name[32];
                    std::snprintf(name, sizeof name, "/frame_%04zu.png", i);
                    TextChunks tc = text_chunks(scene, "frame");
                    tc.emplace_back("t_s", std::to_string(ts[i]));
                    // Frames are many: the fastest zlib level (the files grow ~15%).
                    write_png(frame_dir + name, f, tc, 1);
                }
                tm.frames_s += since(t0);
                t0 = Clock::now();
                if (want_gif) {
                    // The overview has every colour the frames use: the GIF's palette comes from it.
                    if (!gif) gif = std::make_unique<GifWriter>(images + "/" + run_id + ".gif", f.width, f.height, overview);
                    gif->add(f, i + 1 == ts.size() ? 250 : delay);  // linger on the end
                }
                tm.gif_s += since(t0);
            }
            t0 = Clock::now();
            if (gif) gif->close();
            tm.gif_s += since(t0);
            tm.frames = static_cast<int>(ts.size());
        }
        tm.total_s = since(t_start);
        if (times) *times = tm;
        return true;
    } catch (const std::exception& e) {
        if (error) *error = e.what();
    } catch (...) {
        if (error) *error = "unknown error";
    }
    tm.total_s = since(t_start);
    if (times) *times = tm;
    return false;
}

RenderQueue::RenderQueue(std::string results_dir, RenderOptions options, int threads)
    : dir_(std::move(results_dir)), opt_(std::move(options)), pool_(threads) {}

RenderQueue::~RenderQueue() { finish(); }

void RenderQueue::submit(const std::string& run_id) {
    pool_.submit([this, run_id] {
        std::string err;
        if (!render_run(dir_, run_id, opt_, &err)) {
            std::lock_guard<std::mutex> lock(mu_);
            failures_.push_back(run_id + ": " + err);
        }
    });
}

std::vector<std::string> RenderQueue::finish() {
    pool_.wait();
    std::lock_guard<std::mutex> lock(mu_);
    std::sort(failures_.begin(), failures_.end());  // the same report whatever finished first
    return failures_;
}

}  // namespace climb::render
