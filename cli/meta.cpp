#include "cli/meta.h"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <thread>

#include "build_info.h"
#include "git_revision.h"

namespace climb::cli {

std::string utc_now() {
    return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const std::size_t colon = line.find(':');
            if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
        }
    return "unknown";
}

std::string version_text() {
    return fmt::format("climb (climbmpc) {}\ngit revision {}\nbuilt {} with {}, flags {}", CLIMB_VERSION,
                       CLIMB_GIT_REVISION, CLIMB_BUILD_TYPE, CLIMB_COMPILER, CLIMB_CXX_FLAGS);
}

std::string meta_json(const MetaInfo& m) {
    nlohmann::ordered_json j;
    j["climbmpc_version"] = CLIMB_VERSION;
    j["git_revision"] = CLIMB_GIT_REVISION;
    j["compiler"] = CLIMB_COMPILER;
    j["build_type"] = CLIMB_BUILD_TYPE;
    j["cxx_flags"] = CLIMB_CXX_FLAGS;
    j["cpu"] = cpu_model();
    j["cores"] = std::thread::hardware_concurrency();
    j["jobs"] = m.jobs;
    j["command"] = m.command;
    j["start_time"] = m.start_time;
    j["end_time"] = m.end_time.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(m.end_time);
    j["sweep_file"] = m.sweep_path;
    j["sweep"] = m.sweep_text;
    if (m.summary) {
        j["runs"] = {{"total", m.summary->total},       {"skipped_resumed", m.summary->skipped},
                     {"finished", m.summary->finished}, {"climbed", m.summary->climbed},
                     {"errors", m.summary->errors},     {"interrupted", m.summary->interrupted}};
    }
    // A resumed sweep keeps what its earlier sessions wrote.
    if (!m.previous.empty()) {
        nlohmann::ordered_json old = nlohmann::ordered_json::parse(m.previous, nullptr, false);
        if (!old.is_discarded() && old.is_object()) {
            nlohmann::ordered_json earlier = old.contains("earlier_sessions") ? old["earlier_sessions"] : nlohmann::ordered_json::array();
            old.erase("earlier_sessions");
            earlier.push_back(old);
            j["earlier_sessions"] = earlier;
        }
    }
    // The command line and paths are bytes from outside: a byte that is not UTF-8 becomes
    // U+FFFD here rather than an exception (JSON is UTF-8; sweep files are checked when read).
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace climb::cli
