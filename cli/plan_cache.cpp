#include "cli/plan_cache.h"

#include <fmt/format.h>
#include <xxhash.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "cli/parameters.h"
#include "cli/plan_wall.h"
#include "cli/run_climb.h"
#include "climbmpc/model.h"

namespace climb::cli {

namespace {

namespace fs = std::filesystem;

// Line 1 this header, line 2 "verdict moves", then one line per limb: its planned
// hold ids (none unless climbable).
constexpr const char* kCacheHeader = "climbmpc plan 2";

// Which build of this program planned: its file's path, size and time. A rebuilt
// planner must not read its predecessor's plans.
const std::string& build_identity() {
    static const std::string id = [] {
        std::error_code ec;
        const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        if (ec) return std::string();
        const auto size = fs::file_size(exe, ec);
        if (ec) return std::string();
        const auto time = fs::last_write_time(exe, ec);
        if (ec) return std::string();
        const std::string key = fmt::format("{}\x1f{}\x1f{}", exe.string(), size, time.time_since_epoch().count());
        return fmt::format("{:016x}", static_cast<unsigned long long>(XXH3_64bits(key.data(), key.size())));
    }();
    return id;
}

// The run's rules as the planner takes them; throws on a bad parameter.
climb::solver::ClimbOptions run_rules(const RunSpec& spec) {
    const double* sigma = spec.wall && spec.wall->sigma ? &*spec.wall->sigma : nullptr;
    return make_run_options(spec.solver, spec.wall ? spec.wall->goal_height : 0.0, sigma, spec.parameters).climb;
}

// The rules in a key: the planner's parameters, shortest exact round trip.
std::string rules_text(const RunSpec& spec) {
    try {
        const climb::solver::planner::PlanOptions o = climb::solver::planner::rules_of(run_rules(spec));
        return fmt::format("r_grasp={} reach_fraction={} match_hands={} foot_above={}", o.r_grasp, o.reach_fraction,
                           o.match_hands, o.foot_above);
    } catch (const std::exception&) {
        return "-";  // the run reports its bad parameter; its plan is empty
    }
}

// The cache file of a wall, robot and rules, or empty when there is no cache.
fs::path cache_file(const RunSpec& spec) {
    const char* dir = std::getenv("CLIMB_PLAN_CACHE");
    if (!dir || !*dir || build_identity().empty() || spec.wall_hash.empty()) return {};
    const std::string rules = rules_text(spec);
    const auto rules_hash = static_cast<unsigned long long>(XXH3_64bits(rules.data(), rules.size()));
    return fs::path(dir) / fmt::format("{}-{}-{:016x}-{}.plan", spec.robot, spec.wall_hash, rules_hash, build_identity());
}

bool read_cell(const fs::path& file, PlanCell& c) {
    std::ifstream in(file);
    std::string header, verdict;
    int moves = -1;
    if (!std::getline(in, header) || header != kCacheHeader) return false;
    if (!(in >> verdict >> moves)) return false;
    std::string line;
    std::getline(in, line);  // the rest of line 2
    std::vector<std::vector<int>> sequences;
    while (std::getline(in, line)) {
        std::istringstream holds(line);
        std::vector<int> limb;
        for (int h; holds >> h;) limb.push_back(h);
        if (!holds.eof()) return false;
        sequences.push_back(std::move(limb));
    }
    if ((verdict == "climbable") != !sequences.empty()) return false;
    c.verdict = verdict == "-" ? "" : verdict;
    c.moves = moves;
    c.sequences = std::move(sequences);
    return true;
}

// Written whole or not at all (a temporary file renamed over), so that concurrent
// processes read either nothing or a complete plan.
void write_cell(const fs::path& file, const PlanCell& c) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    const fs::path tmp = file.string() + fmt::format(".{}.tmp", static_cast<long>(::getpid()));
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << kCacheHeader << "\n" << (c.verdict.empty() ? "-" : c.verdict) << " " << c.moves << "\n";
        for (const std::vector<int>& limb : c.sequences) {
            for (std::size_t i = 0; i < limb.size(); ++i) out << (i ? " " : "") << limb[i];
            out << "\n";
        }
        if (!out) return;
    }
    fs::rename(tmp, file, ec);
    if (ec) fs::remove(tmp, ec);
}

}  // namespace

PlanCell cached_plan_cell(const RunSpec& spec) {
    const fs::path file = cache_file(spec);
    PlanCell c;
    if (!file.empty() && read_cell(file, c)) return c;
    c = plan_cell(spec);
    if (!file.empty() && !c.verdict.empty()) write_cell(file, c);
    return c;
}

PlanCell plan_cell(const RunSpec& spec) {
    PlanCell c;
    try {
        const climb_model* m = climb_model_find(spec.robot.c_str());
        if (!m || !spec.wall) return c;
        const climb::solver::planner::PlanResult r =
            climb::solver::planner::plan(*m, solver_wall(*spec.wall), plan_options(*spec.wall, *m, {}, run_rules(spec)));
        c.verdict = climb::solver::planner::verdict_name(r.verdict);
        c.moves = r.moves;
        if (r.verdict == climb::solver::planner::Verdict::Climbable) {
            for (int hold : r.start_stance) c.sequences.push_back({hold});
            for (const climb::solver::planner::PlanMove& mv : r.sequence)
                if (mv.limb >= 0 && mv.limb < static_cast<int>(c.sequences.size())) c.sequences[mv.limb].push_back(mv.to);
        }
    } catch (const std::exception&) {
        c = PlanCell{};
    }
    return c;
}

PlanKey plan_key(const RunSpec& spec) { return {spec.wall_hash, spec.robot + "\x1f" + rules_text(spec)}; }

PlanCell PlanCache::get(const RunSpec& spec) {
    std::promise<PlanCell> mine;
    std::shared_future<PlanCell> plan;
    bool first = false;
    {
        std::lock_guard<std::mutex> lock(mu_);
        auto [it, inserted] = plans_.try_emplace(plan_key(spec));
        if (inserted) it->second = mine.get_future().share();
        first = inserted;
        plan = it->second;
    }
    // The first caller plans, outside the lock; the others wait for its result.
    if (first) mine.set_value(cached_plan_cell(spec));
    return plan.get();
}

void PlanCache::put(const RunSpec& spec, const PlanCell& cell) {
    std::lock_guard<std::mutex> lock(mu_);
    auto [it, inserted] = plans_.try_emplace(plan_key(spec));
    if (!inserted) return;
    std::promise<PlanCell> ready;
    ready.set_value(cell);
    it->second = ready.get_future().share();
}

}  // namespace climb::cli
