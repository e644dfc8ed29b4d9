// Sweep files (YAML): which walls, robots, solvers, integrators, parameter grids,
// seeds and repeats to run, as a cross product (README "Sweep files"). A file is
// one block or a list of blocks under `sweeps:`; a block's missing keys come from
// the top level. Wall entries are paths or globs relative to the sweep file.
#pragma once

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

Sweep load_sweep(const std::string& path);
Sweep parse_sweep(const std::string& text, const std::string& path);

// Every run of the sweep, in a stable order (block, wall, robot, solver,
// integrator, parameter values with the last varying fastest, seed, repeat), each
// run once. Loads and validates every wall and checks every name and parameter
// value: throws SweepError (or the wall file's error) before anything runs.
std::vector<RunSpec> expand_sweep(const Sweep& sweep);

}  // namespace climb::cli
