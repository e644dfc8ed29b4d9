// Sweep files (YAML): which walls, robots, solvers, integrators, parameter grids,
// seeds and repeats to run, as a cross product (README "Sweep files"). A file is
// one block or a list of blocks under `sweeps:`; a block's missing keys come from
// the top level. Wall entries are paths or globs relative to the sweep file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli/run_spec.h"

namespace climb::cli {

struct SweepBlock {
    std::vector<std::string> walls;  // patterns, resolved against the sweep file's folder
    // robots empty: each wall's own (Wall::robot, else default_robot).
    std::vector<std::string> robots, solvers{"rti"}, integrators{"discrete"};
    std::vector<std::pair<std::string, std::vector<std::string>>> parameters;  // in file order
    std::vector<int> parameter_lines;  // the line of each parameter's name, for messages
    std::vector<unsigned> seeds{0};
    int repeats = 1;
    int line = 0;  // where the block starts, for messages
};

struct Sweep {
    std::string path, text, name;
    std::vector<SweepBlock> blocks;
};

// A sweep file's error: "FILE:LINE: FIELD: message".
struct SweepError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What a sweep may ask for at most (README "Sweep files"): the file's size, and the runs
// of the cross product, counted before it is made (runs that come out the same are
// merged only after).
constexpr std::size_t kMaxSweepFileBytes = 1u << 20;
constexpr std::uint64_t kMaxSweepRuns = 100000;
constexpr std::uint64_t kSweepRunsSaturate = std::uint64_t{1} << 62;  // counts stop growing here

// Reading checks the file and every block's runs per wall (block_runs_per_wall, at most
// kMaxSweepRuns), not parameter names, walls or robots (expand_sweep does: reading
// needs no solver).
Sweep load_sweep(const std::string& path);
Sweep parse_sweep(const std::string& text, const std::string& path);

// The runs a block makes of each of its walls: robots (1 when a wall's own) x solvers x
// integrators x every parameter's values x seeds x repeats, saturating at
// kSweepRunsSaturate. And the words for it: "N runs (1 wall x 2 solvers x ...)".
std::uint64_t block_runs_per_wall(const SweepBlock& b);
std::string describe_block_runs(const SweepBlock& b, std::size_t walls, std::uint64_t runs);

// Every run of the sweep, in a stable order (block, wall, robot, solver,
// integrator, parameter values with the last varying fastest, seed, repeat), each
// run once. Loads and validates every wall and checks every name and parameter
// value, and that the cross product has at most kMaxSweepRuns runs before making it:
// throws SweepError (or the wall file's error) before anything runs.
std::vector<RunSpec> expand_sweep(const Sweep& sweep);

}  // namespace climb::cli
