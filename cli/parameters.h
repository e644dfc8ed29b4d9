// The parameters a run can set (`climb run --set key=value`, a sweep's
// `parameters:`), by name, with their units and defaults: one table, so the CLI,
// the sweep file, the runs.csv columns and the README all use the same names.
//
// Where a value comes from, last wins: the solver core's defaults (ClimbOptions,
// default_options(solver)), the wall's own `sigma` and `goal_height`, then the
// parameters given.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "solver/closed_loop.h"

namespace climb::cli {

// Bounds on what a run may ask for (README "Limits"), beyond each parameter's own range:
// make_run_options refuses more, before any solver runs.
constexpr double kMaxUpdates = 1e6;        // control updates of one run: time_limit / dt_ctrl
constexpr int kMaxStages = 1000;           // stages
constexpr int kMaxIterations = 100000;     // max_iterations
constexpr int kMaxGmresIterations = 1000;  // cgmres_kmax

struct ParameterInfo {
    std::string name, unit, help;
};

// Every parameter, in the order of the runs.csv columns.
const std::vector<ParameterInfo>& parameters();
bool is_parameter(const std::string& name);

// The default of every parameter, in parameters() order, as `climb run --help` shows
// it: the value ClimbOptions and default_options(solver) give (formatted as in
// runs.csv), "solver's" where the solvers' defaults differ, "wall's" for what the wall
// file sets (goal_height; sigma: "wall's, else 100").
std::vector<std::string> parameter_defaults();

// The options of one run. Throws std::invalid_argument naming the parameter and
// the value when a value does not parse or is out of range, or a name is unknown.
struct RunOptions {
    climb::solver::ClimbOptions climb;
    climb::solver::OptimizerOptions solver;
    // The wall's side edges bound the body too, beside the floor (run_climb then sets
    // ClimbOptions::bounds from the wall's width); false (the default): the floor only.
    // Off by default: at the bundled walls' widths (the holds' own extent) random60,
    // poisson and uniform60_seed7 are no longer climbed by any solver (README "The
    // floor and the wall's edges").
    bool wall_edges = false;
};
RunOptions make_run_options(const std::string& solver, double wall_goal_height, const double* wall_sigma,
                            const std::map<std::string, std::string>& values);

// The value of every parameter in `o`, formatted (shortest exact round trip for
// numbers), in parameters() order.
std::vector<std::string> parameter_values(const RunOptions& o);

// "key=value" -> (key, value); throws std::invalid_argument.
std::pair<std::string, std::string> split_assignment(const std::string& text);

// Shortest text that reads back as exactly `v`.
std::string format_number(double v);

}  // namespace climb::cli
