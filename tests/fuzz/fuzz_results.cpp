// Results folders: the input is split into the files of one folder at lines "@@ NAME"
// (runs.csv, grasps.csv, meta.json, solve_times/ID.csv, trace/ID.csv, walls/HASH.yaml),
// written to a scratch folder, and read as `climb report` and `climb compare` read it:
// read_results, every run's solve times (with the statistics compare takes of them) and
// waist trace. Anything but a ResultsReadError escaping is a failure.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "reports/results_folder.h"
#include "reports/statistics.h"

namespace fs = std::filesystem;

namespace {

const fs::path& scratch() {
    static const fs::path dir = fs::temp_directory_path() / ("climb_fuzz_results_" + std::to_string(::getpid()));
    return dir;
}

// A file name the harness may write: one of the folder's, no way out of it.
bool allowed(const std::string& name) {
    if (name.empty() || name.size() > 80 || name.find("..") != std::string::npos || name.front() == '/') return false;
    for (const char* prefix : {"runs.csv", "grasps.csv", "meta.json", "solve_times/", "trace/", "walls/"})
        if (name.rfind(prefix, 0) == 0) return name.find('/', name.find('/') + 1) == std::string::npos;
    return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::error_code ec;
    fs::remove_all(scratch(), ec);
    fs::create_directories(scratch() / "solve_times");
    fs::create_directories(scratch() / "trace");
    fs::create_directories(scratch() / "walls");
    // "@@ NAME" on a line of its own starts a file; what comes before the first is runs.csv.
    std::string name = "runs.csv";
    std::size_t start = 0;
    for (;;) {
        std::size_t marker = text.rfind("@@ ", 0) == 0 && start == 0 && name == "runs.csv" ? 0 : std::string::npos;
        if (marker == std::string::npos) {
            const std::size_t nl = text.find("\n@@ ", start == 0 ? 0 : start - 1);
            marker = nl == std::string::npos ? nl : nl + 1;
        }
        const std::size_t end = marker == std::string::npos ? text.size() : marker;
        if (allowed(name)) std::ofstream(scratch() / name, std::ios::binary) << text.substr(start, end - start);
        if (marker == std::string::npos) break;
        const std::size_t name_end = std::min(text.find('\n', marker), text.size());
        name = text.substr(marker + 3, name_end - marker - 3);
        start = std::min(name_end + 1, text.size());
        if (name_end == text.size()) {
            if (allowed(name)) std::ofstream(scratch() / name, std::ios::binary);
            break;
        }
    }
    const std::string dir = scratch().string();
    try {
        const climb::reports::Results res = climb::reports::read_results(dir);
        for (const climb::reports::Run& r : res.runs) {
            if (r.run_id.empty()) std::abort();
            const std::vector<double> times = climb::reports::read_solve_times(dir, r.run_id);
            if (!times.empty()) {
                (void)climb::reports::quantile(times, 0.95);
                (void)climb::reports::mann_whitney_u(times, times);
            }
            (void)climb::reports::read_waist_trace(dir, r.run_id);
        }
    } catch (const climb::reports::ResultsReadError&) {
    }
    return 0;
}
