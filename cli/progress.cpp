#include "cli/progress.h"

#include <unistd.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

namespace climb::cli {

std::string format_duration(double s) {
    if (!std::isfinite(s) || s < 0) return "?";
    const long t = std::lround(s);
    if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
    if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
    return fmt::format("{}s", t);
}

Progress::Progress(int total, int jobs)
    : total_(total), jobs_(jobs), tty_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {
    if (tty_ && total_) std::fprintf(stderr, "[%s] 0/%d", std::string(30, '.').c_str(), total_), std::fflush(stderr);
}

void Progress::finished(const RunRecord& r, int climbed, int errors) {
    ++count_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // Runs finish in parallel: the rate so far predicts the rest.
    const double eta = count_ ? elapsed / count_ * (total_ - count_) : NAN;
    std::string what;
    if (r.status == "climbed") what = fmt::format("climbed in {:.1f} s", r.result.metrics.climb_time);
    else if (r.status == "not_climbed") what = fmt::format("not climbed (best height {:.2f} m)", r.result.metrics.best_height);
    else if (r.status == "lost_support") what = fmt::format("lost support at {:.1f} s (best height {:.2f} m)", r.result.lost_support_time, r.result.metrics.best_height);
    else what = "error: " + r.error;
    if (tty_) {
        const int width = 30, fill = total_ ? width * count_ / total_ : width;
        std::fprintf(stderr, "\r\033[K[%s%s] %d/%d  climbed %d  errors %d  elapsed %s  ETA %s  (%s)", std::string(fill, '#').c_str(),
                     std::string(width - fill, '.').c_str(), count_, total_, climbed, errors,
                     format_duration(elapsed).c_str(), format_duration(eta).c_str(), r.spec.run_id.c_str());
    } else {
        std::fprintf(stderr, "[%d/%d] %s: %s, solve median %.3f ms (%s)\n", count_, total_, r.spec.run_id.c_str(),
                     what.c_str(), r.result.solve_time.median, format_duration(r.run_seconds).c_str());
    }
    std::fflush(stderr);
}

void Progress::done() {
    if (tty_ && count_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
    (void)jobs_;
}

}  // namespace climb::cli
