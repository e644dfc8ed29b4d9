#include "cli/sweep_file.h"

#include <glob.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cli/parameters.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"
#include "solver/optimizer.h"

namespace climb::cli {

namespace fs = std::filesystem;

namespace {

std::string where(const std::string& path, const YAML::Node& n) {
    return path + ":" + std::to_string(n.Mark().line + 1);
}

[[noreturn]] void fail(const std::string& path, const YAML::Node& n, const std::string& field, const std::string& msg) {
    throw SweepError(where(path, n) + ": " + field + ": " + msg);
}

std::string scalar(const std::string& path, const YAML::Node& n, const std::string& field) {
    if (!n.IsScalar()) fail(path, n, field, "expected a value");
    return n.Scalar();
}

// A value or a list of values.
std::vector<std::string> scalars(const std::string& path, const YAML::Node& n, const std::string& field) {
    std::vector<std::string> v;
    if (n.IsSequence()) {
        for (std::size_t i = 0; i < n.size(); ++i) v.push_back(scalar(path, n[i], field + "[" + std::to_string(i) + "]"));
        if (v.empty()) fail(path, n, field, "an empty list runs nothing");
    } else {
        v.push_back(scalar(path, n, field));
    }
    return v;
}

const std::set<std::string> kBlockKeys = {"walls", "robots", "solvers", "integrators", "parameters", "seeds", "repeats"};

void read_block(const std::string& path, const YAML::Node& n, SweepBlock& b, bool top) {
    if (!n.IsMap()) fail(path, n, top ? "sweep" : "sweeps[]", "expected a map of keys");
    for (const auto& kv : n) {
        const std::string key = kv.first.as<std::string>();
        const YAML::Node& v = kv.second;
        if (key == "walls") b.walls = scalars(path, v, key);
        else if (key == "robots") b.robots = scalars(path, v, key);
        else if (key == "solvers") b.solvers = scalars(path, v, key);
        else if (key == "integrators") b.integrators = scalars(path, v, key);
        else if (key == "seeds") {
            b.seeds.clear();
            for (const std::string& s : scalars(path, v, key)) {
                try {
                    std::size_t used = 0;
                    const unsigned long x = std::stoul(s, &used);
                    if (used != s.size() || x > 0xffffffffUL) throw std::invalid_argument(s);
                    b.seeds.push_back(static_cast<unsigned>(x));
                } catch (const std::exception&) {
                    fail(path, v, key, "'" + s + "' is not a seed (a non-negative integer)");
                }
            }
        } else if (key == "repeats") {
            const std::string s = scalar(path, v, key);
            try {
                std::size_t used = 0;
                b.repeats = std::stoi(s, &used);
                if (used != s.size() || b.repeats < 1) throw std::invalid_argument(s);
            } catch (const std::exception&) {
                fail(path, v, key, "'" + s + "' is not a positive integer");
            }
        } else if (key == "parameters") {
            if (!v.IsMap()) fail(path, v, key, "expected a map: name: value or name: [values]");
            for (const auto& p : v) {
                const std::string name = p.first.as<std::string>();
                if (!is_parameter(name)) fail(path, p.first, "parameters." + name, "unknown parameter (climb run --help lists them)");
                auto it = std::find_if(b.parameters.begin(), b.parameters.end(), [&](const auto& e) { return e.first == name; });
                std::vector<std::string> values = scalars(path, p.second, "parameters." + name);
                if (it != b.parameters.end()) it->second = std::move(values);  // a block overrides the top level's
                else b.parameters.emplace_back(name, std::move(values));
            }
        } else if (top && (key == "name" || key == "description" || key == "sweeps")) {
            continue;
        } else {
            fail(path, kv.first, key, "unknown key (known: name, description, sweeps, walls, robots, solvers, integrators, parameters, seeds, repeats)");
        }
    }
}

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

Sweep parse_sweep(const std::string& text, const std::string& path) {
    Sweep s;
    s.path = path;
    s.text = text;
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw SweepError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    if (!root.IsMap()) throw SweepError(path + ":1: expected a map of keys (walls, solvers, ...)");
    SweepBlock top;
    top.line = 1;
    read_block(path, root, top, true);
    if (root["name"]) s.name = scalar(path, root["name"], "name");
    if (const YAML::Node list = root["sweeps"]) {
        if (!list.IsSequence() || list.size() == 0) fail(path, list, "sweeps", "expected a non-empty list of blocks");
        for (std::size_t i = 0; i < list.size(); ++i) {
            SweepBlock b = top;
            b.line = list[i].Mark().line + 1;
            read_block(path, list[i], b, false);
            s.blocks.push_back(std::move(b));
        }
    } else {
        s.blocks.push_back(top);
    }
    for (const SweepBlock& b : s.blocks)
        if (b.walls.empty()) throw SweepError(path + ":" + std::to_string(b.line) + ": walls: no walls given");
    return s;
}

Sweep load_sweep(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SweepError(path + ": cannot open the sweep file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_sweep(text.str(), path);
}

std::vector<RunSpec> expand_sweep(const Sweep& sweep) {
    std::vector<RunSpec> runs;
    std::set<std::string> ids;
    std::map<std::string, std::shared_ptr<const climb::walls::Wall>> loaded;
    const std::vector<std::string> solvers = climb::solver::optimizer_names();
    for (const SweepBlock& b : sweep.blocks) {
        const std::string at = sweep.path + ":" + std::to_string(b.line);
        for (const std::string& r : b.robots)
            if (!climb_model_find(r.c_str())) throw SweepError(at + ": robots: unknown robot '" + r + "' (climb robots lists them)");
        for (const std::string& s : b.solvers)
            if (std::find(solvers.begin(), solvers.end(), s) == solvers.end())
                throw SweepError(at + ": solvers: unknown solver '" + s + "' (climb solvers lists them)");
        for (const std::string& i : b.integrators)
            if (i != "discrete" && i != "cvodes") throw SweepError(at + ": integrators: '" + i + "' is not discrete or cvodes");

        std::vector<std::string> files, shown;
        for (const std::string& pattern : b.walls) {
            const std::vector<std::string> found = resolve_walls(sweep.path, pattern, shown);
            if (found.empty()) throw SweepError(at + ": walls: '" + pattern + "' matches no file");
            files.insert(files.end(), found.begin(), found.end());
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
