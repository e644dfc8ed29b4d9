#include "cli/sweep_file.h"

#include <glob.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "cli/parameters.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"
#include "common/yaml_load.h"
#include "solver/optimizer.h"

// expand_sweep: a sweep file's runs (the file itself is read by sweep_file.cpp, which
// needs neither the walls nor the solver).
namespace climb::cli {

namespace fs = std::filesystem;

namespace {

// Matching files as paths to open; `shown` gets them relative to the sweep file's
// folder (what runs.csv records, the same wherever the project is checked out).
std::vector<std::string> resolve_walls(const std::string& sweep_path, const std::string& pattern,
                                       std::vector<std::string>& shown) {
    const fs::path base = sweep_path.empty() ? fs::current_path() : fs::path(sweep_path).parent_path();
    const fs::path p = fs::path(pattern).is_absolute() ? fs::path(pattern) : base / pattern;
    glob_t g{};
    const int rc = ::glob(p.c_str(), GLOB_ERR, nullptr, &g);
    std::vector<std::string> files;
    if (rc == 0)
        for (std::size_t i = 0; i < g.gl_pathc; ++i) files.push_back(fs::path(g.gl_pathv[i]).lexically_normal().string());
    globfree(&g);
    std::sort(files.begin(), files.end());  // glob sorts too; this keeps it explicit
    for (const std::string& f : files) {
        const fs::path rel = fs::path(f).lexically_relative(base.empty() ? fs::path(".") : base);
        shown.push_back(fs::path(pattern).is_absolute() || rel.empty() ? f : rel.string());
    }
    return files;
}

}  // namespace

std::vector<RunSpec> expand_sweep(const Sweep& sweep) {
    std::vector<RunSpec> runs;
    std::set<std::string> ids;
    std::map<std::string, std::shared_ptr<const climb::walls::Wall>> loaded;
    const std::vector<std::string> solvers = climb::solver::optimizer_names();
    std::uint64_t total_runs = 0;
    for (const SweepBlock& b : sweep.blocks) {
        const std::string at = sweep.path + ":" + std::to_string(b.line);
        for (const std::string& r : b.robots)
            if (!climb_model_find(r.c_str())) throw SweepError(at + ": robots: unknown robot '" + r + "' (climb robots lists them)");
        for (const std::string& s : b.solvers)
            if (std::find(solvers.begin(), solvers.end(), s) == solvers.end())
                throw SweepError(at + ": solvers: unknown solver '" + s + "' (climb solvers lists them)");
        for (const std::string& i : b.integrators)
            if (i != "discrete" && i != "cvodes") throw SweepError(at + ": integrators: '" + i + "' is not discrete or cvodes");

        for (std::size_t i = 0; i < b.parameters.size(); ++i) {
            const std::string& name = b.parameters[i].first;
            if (!is_parameter(name)) {
                const int line = i < b.parameter_lines.size() ? b.parameter_lines[i] : b.line;
                throw SweepError(sweep.path + ":" + std::to_string(line) + ": parameters." + name +
                                 ": unknown parameter (climb run --help lists them)");
            }
        }

        std::vector<std::string> files, shown;
        for (const std::string& pattern : b.walls) {
            const std::vector<std::string> found = resolve_walls(sweep.path, pattern, shown);
            if (found.empty()) throw SweepError(at + ": walls: '" + pattern + "' matches no file");
            files.insert(files.end(), found.begin(), found.end());
        }
        // The cross product's size before it is made (a few lines of lists can ask for
        // billions of runs).
        const std::uint64_t block_runs = std::min<std::uint64_t>(
            kSweepRunsSaturate, files.size() > 0 && block_runs_per_wall(b) > kSweepRunsSaturate / files.size()
                                    ? kSweepRunsSaturate
                                    : block_runs_per_wall(b) * files.size());
        total_runs = std::min<std::uint64_t>(kSweepRunsSaturate, total_runs + block_runs);
        if (total_runs > kMaxSweepRuns) {
            throw SweepError(at + ": " + describe_block_runs(b, files.size(), block_runs) + (total_runs > block_runs ? " after " + std::to_string(total_runs - block_runs) + " runs of the blocks before" : "") +
                             ", more than the " + std::to_string(kMaxSweepRuns) + " a sweep may have");
        }
        for (const std::string& f : shown) {
            // Run ids, runs.csv, meta.json and reports are UTF-8 text.
            if (const auto bad = climb::common::first_invalid_utf8(f); bad.line > 0) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "0x%02x", bad.byte);
                throw SweepError(at + ": walls: the file name '" + f + "' is not UTF-8 (byte " + hex + " at character " +
                                 std::to_string(bad.column) + "): rename it");
            }
        }
        // Parameter grid: every combination, the last parameter varying fastest.
        std::vector<std::map<std::string, std::string>> grid{{}};
        for (const auto& [name, values] : b.parameters) {
            std::vector<std::map<std::string, std::string>> next;
            for (const auto& g : grid)
                for (const std::string& v : values) {
                    auto e = g;
                    e[name] = v;
                    next.push_back(std::move(e));
                }
            grid = std::move(next);
        }
        for (std::size_t f = 0; f < files.size(); ++f) {
            const std::string& file = files[f];
            auto& wall = loaded[file];
            if (!wall) wall = std::make_shared<const climb::walls::Wall>(climb::walls::load_wall(file));
            const std::string hash = climb::walls::wall_hash(*wall);
            // A block's own robots were checked above; a wall's is checked here.
            const std::vector<std::string> robots =
                b.robots.empty() ? std::vector<std::string>{climb::walls::robot_for(*wall, "")} : b.robots;
            if (b.robots.empty() && !climb_model_find(robots[0].c_str()))
                throw SweepError(shown[f] + ": robot: unknown robot '" + robots[0] + "' (climb robots lists them)");
            for (const std::string& robot : robots)
                for (const std::string& solver : b.solvers)
                    for (const std::string& integrator : b.integrators)
                        for (const auto& params : grid) {
                            // Every value is checked now, not when its run comes up.
                            try {
                                make_run_options(solver, wall->goal_height, wall->sigma ? &*wall->sigma : nullptr, params);
                            } catch (const std::exception& e) {
                                throw SweepError(at + ": " + e.what());
                            }
                            for (unsigned seed : b.seeds)
                                for (int rep = 0; rep < b.repeats; ++rep) {
                                    RunSpec r;
                                    r.wall_file = shown[f];
                                    r.wall = wall;
                                    r.wall_hash = hash;
                                    r.robot = robot;
                                    r.solver = solver;
                                    r.integrator = integrator;
                                    r.parameters = params;
                                    r.seed = seed;
                                    r.repeat = rep;
                                    r.run_id = make_run_id(r);
                                    if (ids.insert(r.run_id).second) runs.push_back(std::move(r));
                                }
                        }
        }
    }
    return runs;
}

}  // namespace climb::cli
