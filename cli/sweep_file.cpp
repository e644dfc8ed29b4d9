#include "cli/sweep_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/yaml_load.h"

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

// A map's key: a plain name.
std::string key_of(const std::string& path, const YAML::Node& n, const std::string& parent) {
    if (!n.IsScalar()) fail(path, n, parent.empty() ? "<root>" : parent, "keys must be plain names");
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
        const std::string key = key_of(path, kv.first, top ? "" : "sweeps[]");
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
                const std::string name = key_of(path, p.first, "parameters");
                // The names are checked against the parameter table by expand_sweep (at this
                // line), so that reading a sweep file needs no solver.
                auto it = std::find_if(b.parameters.begin(), b.parameters.end(), [&](const auto& e) { return e.first == name; });
                std::vector<std::string> values = scalars(path, p.second, "parameters." + name);
                const int line = p.first.Mark().line + 1;
                if (it != b.parameters.end()) {  // a block overrides the top level's
                    it->second = std::move(values);
                    b.parameter_lines[static_cast<std::size_t>(it - b.parameters.begin())] = line;
                } else {
                    b.parameters.emplace_back(name, std::move(values));
                    b.parameter_lines.push_back(line);
                }
            }
        } else if (top && (key == "name" || key == "description" || key == "sweeps")) {
            continue;
        } else {
            fail(path, kv.first, key, "unknown key (known: name, description, sweeps, walls, robots, solvers, integrators, parameters, seeds, repeats)");
        }
    }
}

}  // namespace

Sweep parse_sweep(const std::string& text, const std::string& path) {
    Sweep s;
    s.path = path;
    s.text = text;
    YAML::Node root;
    try {
        // Bounded first (common/yaml_load.h): YAML::Load alone takes what follows a
        // first document without a word, and aliases of aliases without bound.
        climb::common::YamlLimits limits;
        limits.max_bytes = kMaxSweepFileBytes;
        limits.kind = "sweep file";
        const climb::common::YamlDocuments docs = climb::common::load_yaml(text, limits);
        if (docs.second_document_line > 0)
            throw SweepError(path + ":" + std::to_string(docs.second_document_line) +
                             ": <yaml>: more than one YAML document (a sweep file is one)");
        root = docs.first;
    } catch (const climb::common::YamlLimitError& e) {
        throw SweepError(path + (e.line() > 0 ? ":" + std::to_string(e.line()) + ": <yaml>: " : ": ") + e.what());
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
    for (const SweepBlock& b : s.blocks) {
        if (b.walls.empty()) throw SweepError(path + ":" + std::to_string(b.line) + ": walls: no walls given");
        // Each wall alone must not make too many runs; expand_sweep checks the walls too.
        const std::uint64_t n = block_runs_per_wall(b);
        if (n > kMaxSweepRuns)
            throw SweepError(path + ":" + std::to_string(b.line) + ": " + describe_block_runs(b, 1, n) + ", more than the " +
                             std::to_string(kMaxSweepRuns) + " a sweep may have");
    }
    return s;
}

namespace {
std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
    if (a == 0 || b == 0) return 0;
    return a > kSweepRunsSaturate / b ? kSweepRunsSaturate : a * b;
}
}  // namespace

std::uint64_t block_runs_per_wall(const SweepBlock& b) {
    std::uint64_t n = b.robots.empty() ? 1 : b.robots.size();
    n = saturating_product(n, b.solvers.size());
    n = saturating_product(n, b.integrators.size());
    for (const auto& [name, values] : b.parameters) n = saturating_product(n, values.size());
    n = saturating_product(n, b.seeds.size());
    return saturating_product(n, static_cast<std::uint64_t>(std::max(b.repeats, 0)));
}

std::string describe_block_runs(const SweepBlock& b, std::size_t walls, std::uint64_t runs) {
    std::string parts = std::to_string(walls) + (walls == 1 ? " wall" : " walls");
    parts += " x " + (b.robots.empty() ? std::string("1 robot") : std::to_string(b.robots.size()) + " robots");
    parts += " x " + std::to_string(b.solvers.size()) + " solvers x " + std::to_string(b.integrators.size()) + " integrators";
    for (const auto& [name, values] : b.parameters) parts += " x " + std::to_string(values.size()) + " " + name;
    parts += " x " + std::to_string(b.seeds.size()) + " seeds x " + std::to_string(b.repeats) + " repeats";
    const std::string count = runs >= kSweepRunsSaturate ? "more than 10^18" : std::to_string(runs);
    return count + " runs (" + parts + ")";
}

Sweep load_sweep(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SweepError(path + ": cannot open the sweep file");
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (!ec && size > kMaxSweepFileBytes)
        throw SweepError(path + ": is " + std::to_string(size) + " bytes, more than the " +
                         climb::common::byte_size(kMaxSweepFileBytes) + " a sweep file may have");
    const std::string text = climb::common::read_at_most(in, kMaxSweepFileBytes);
    if (text.size() > kMaxSweepFileBytes)  // not a regular file (a pipe, a device)
        throw SweepError(path + ": is more than the " + climb::common::byte_size(kMaxSweepFileBytes) +
                         " a sweep file may have");
    return parse_sweep(text, path);
}

}  // namespace climb::cli
