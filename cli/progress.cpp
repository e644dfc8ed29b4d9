#include "cli/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace climb::cli {

namespace {

constexpr int kBarMax = 30, kBarMin = 10;

}  // namespace

std::string format_duration(double s) {
    if (!std::isfinite(s) || s < 0) return "?";
    const long t = std::lround(s);
    if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
    if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
    return fmt::format("{}s", t);
}

int terminal_columns() {
    winsize w{};
    if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
    if (const char* c = std::getenv("COLUMNS")) {
        char* end = nullptr;
        const long v = std::strtol(c, &end, 10);
        if (end != c && *end == '\0' && v > 0 && v < 100000) return static_cast<int>(v);
    }
    return 80;
}

std::string progress_line(const ProgressState& p, int columns) {
    const std::size_t room = static_cast<std::size_t>(std::max(columns - 1, 1));
    const std::string counts = fmt::format("{}/{}", p.done, p.total);
    const std::string eta = "  ETA " + format_duration(p.eta_s);
    const std::string tally = fmt::format("  climbed {}  errors {}", p.climbed, p.errors);
    const std::string elapsed = "  elapsed " + format_duration(p.elapsed_s);
    const std::string run = p.last_run.empty() ? "" : "  (" + p.last_run + ")";
    const auto bar = [&](int width) {
        const int fill = p.total ? static_cast<int>(static_cast<long long>(width) * p.done / p.total) : width;
        return "[" + std::string(fill, '#') + std::string(width - fill, '.') + "] ";
    };
    // Richest first: what follows the bar, and the bar as wide as the rest leaves.
    for (const std::string& tail : {tally + elapsed + eta + run, tally + elapsed + eta, tally + eta, eta,
                                    std::string()}) {
        const std::size_t text = counts.size() + tail.size();
        if (text + kBarMin + 3 <= room)
            return bar(static_cast<int>(std::min<std::size_t>(kBarMax, room - text - 3))) + counts + tail;
    }
    // No room for a bar: the counts, the ETA if it fits.
    if (counts.size() + eta.size() <= room) return counts + eta;
    return counts.substr(0, room);
}

Progress::Progress(int total, int jobs)
    : total_(total), jobs_(jobs), tty_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {
    if (tty_ && total_) {
        ProgressState s;
        s.total = total_;
        s.eta_s = NAN;
        std::fprintf(stderr, "%s", progress_line(s, terminal_columns()).c_str());
        std::fflush(stderr);
    }
}

std::string progress_text(const RunRecord& r) {
    std::string what;
    if (r.status == "climbed") what = fmt::format("climbed in {:.1f} s", r.result.metrics.climb_time);
    else if (r.status == "not_climbed") what = fmt::format("not climbed (best height {:.2f} m)", r.result.metrics.best_height);
    else if (r.status == "lost_support")
        what = fmt::format("lost support at {:.1f} s (best height {:.2f} m)", r.result.lost_support_time, r.result.metrics.best_height);
    else if (r.status == "floor_violated")
        what = fmt::format("floor violated at {:.1f} s (best height {:.2f} m)", r.result.floor_violation_time, r.result.metrics.best_height);
    else what = "error: " + r.error;
    return fmt::format("{}, solve median {:.3f} ms ({})", what, r.result.solve_time.median, format_duration(r.run_seconds));
}

void Progress::finished(const std::string& run_id, const std::string& text, int climbed, int errors) {
    ++count_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // Runs finish in parallel: the rate so far predicts the rest.
    const double eta = count_ ? elapsed / count_ * (total_ - count_) : NAN;
    if (tty_) {
        const ProgressState s{count_, total_, climbed, errors, elapsed, eta, run_id};
        std::fprintf(stderr, "\r\033[K%s", progress_line(s, terminal_columns()).c_str());
    } else {
        std::fprintf(stderr, "[%d/%d] %s: %s\n", count_, total_, run_id.c_str(), text.c_str());
    }
    std::fflush(stderr);
}

void Progress::done() {
    if (tty_ && count_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
    (void)jobs_;
}

}  // namespace climb::cli
