// The report's "Robustness" section (README "Disturbances"): when some runs of a results
// folder carry a disturbance (its parameters, runs.csv: fail, slip_offset, noise_std,
// measure_delay, gain_error, plant_tau, push), success against strength per solver and
// disturbance, strength 0 being the undisturbed runs of the same solver; and the time a
// disturbance cost, against the undisturbed run of the same wall, solver and seed. The
// figures (RobustnessStats) apart from the document, so they can be tested alone.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reports/document.h"
#include "reports/plots.h"
#include "reports/results_folder.h"

namespace climb::reports {

// A run's disturbance as the report names it: kind ("" none) and strength (the value of
// the kind's strength parameter: fail_probability for fail=random, 1 for fail=time or
// grasp, slip_offset, noise_std, measure_delay, gain_error, plant_tau, |push|), and the
// strength parameter's name. A run with several is of a kind "a + b", its strength the first's.
struct RunDisturbance {
    std::string kind, strength_name;
    double strength = 0;
};
RunDisturbance run_disturbance(const Run& run);

struct RobustnessCell {
    std::string kind, solver;
    double strength = 0;            // 0: the solver's undisturbed runs
    std::size_t runs = 0, climbed = 0, lost_support = 0, floor_violated = 0, errored = 0;
    std::vector<double> time_lost_s;  // climbed runs whose undisturbed twin climbed: climb time minus its
};

struct RobustnessStats {
    std::vector<std::string> kinds;    // first appearance order
    std::vector<std::string> solvers;  // first appearance order
    std::vector<std::string> strength_names;  // per kind
    // Per kind, solver and strength (strength 0 first, from the undisturbed runs).
    std::vector<RobustnessCell> cells;
    std::size_t undisturbed = 0;       // runs without a disturbance
};

bool has_disturbances(const Results& results);
RobustnessStats robustness_stats(const Results& results);

// The section, heading included; `plot` draws an SVG by name and returns its path for the
// document (report.cpp's add_svg and plots directory).
void add_robustness_section(Document& doc, const Results& results,
                            const std::function<std::string(const std::string& name, const XYPlot& plot)>& plot);

}  // namespace climb::reports
