// `climb compare BASELINE_DIR CANDIDATE_DIR`: did the candidate get worse? Runs are
// matched by run id (a hash of wall content, robot, solver, integrator, parameters,
// seed and repeat, the same in every version), else by those columns themselves.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "reports/results_folder.h"
#include "reports/statistics.h"

namespace climb::reports {

struct CompareOptions {
    std::string baseline_dir, candidate_dir;
    std::string out_dir;  // compare.html and compare.md; empty: candidate_dir
    // A solve-time regression needs both: the median slower by at least this fraction,
    // and a two-sided Mann-Whitney U test on the per-update times below alpha.
    double min_time_change = 0.20;
    double alpha = 0.05;
    // A climb-time regression: slower by more than both the fraction and the seconds.
    double climb_time_rel = 0.05;
    double climb_time_abs_s = 0.5;
    bool holds_fail = false;    // a changed hold choice counts as a regression
    bool missing_fail = false;  // a run on one side only counts as a regression
};

enum class Verdict { Same, Improved, Changed, Regressed };
const char* verdict_name(Verdict v);

struct RunComparison {
    const Run* base = nullptr;
    const Run* cand = nullptr;
    std::string label;       // the candidate's configuration label
    std::string matched_by;  // "run id" or "columns"
    std::optional<double> climb_time_change_s, climb_time_change_rel;
    double best_height_change_m = 0;
    std::size_t hold_distance = 0;  // summed over limbs: Levenshtein of each limb's hold sequence
    std::string first_parting;      // where the hold choice first differs ("" when it does not)
    std::optional<double> median_ratio, p95_ratio;  // candidate / baseline
    std::optional<MannWhitney> u_test;              // when both sides have solve_times/
    std::vector<std::string> regressions, improvements, changes;  // reasons, for people
    Verdict verdict = Verdict::Same;
};

struct Comparison {
    Results base, cand;
    std::vector<RunComparison> matched;  // the candidate's run order
    std::vector<const Run*> only_base, only_cand;
    int regressed = 0, improved = 0, changed = 0;
    bool failed() const { return regressed > 0; }
};

// Throws ResultsReadError when either folder does not read.
Comparison compare_results(const CompareOptions& options);

// Writes compare.html and compare.md into the options' out_dir; returns their paths.
std::vector<std::string> write_compare(const Comparison& c, const CompareOptions& options);

// The short verdict `climb compare` prints.
std::string verdict_text(const Comparison& c);

// The whole command: 0 nothing regressed, 1 something did, 2 bad input (message on err).
int run_compare(const CompareOptions& options, std::ostream& out, std::ostream& err);

}  // namespace climb::reports
