// Reading a results folder (README "Results folder"): runs.csv, grasps.csv,
// solve_times/, trace/, walls/, meta.json. Only the files, never the solver: a folder
// written by an older climbmpc reads the same, and columns this version does not know
// are kept by name.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace climb::reports {

// The folder is missing, or a file in it does not parse: `climb report` and
// `climb compare` exit 2 on it.
class ResultsReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Grasp {
    int limb = 0;
    std::string limb_name;
    int hold = 0;
    double start_s = 0, end_s = 0;
};

struct Run {
    std::map<std::string, std::string> columns;  // every runs.csv column, as written
    std::string run_id, wall, wall_hash, robot, solver, integrator, status, error;
    bool climbed = false;
    std::optional<double> climb_time_s;
    double best_height_m = 0;
    double solve_ms_median = 0, solve_ms_p95 = 0, rt_factor = 0;
    int deadline_misses = 0;  // 0 also in folders written before the column
    int n_grasps = 0, support_min = 0, updates = 0, solver_failures = 0;
    std::vector<std::string> limbs;               // limb names, tip order
    std::vector<std::vector<int>> hold_sequences;  // per limb, time order
    // The wall's route and the reachability planner's verdict (empty / nullopt when the
    // column is absent or empty: a wall that is no route, an older folder, a search limit).
    std::string grade;                        // as the board writes it: "6B+"
    std::optional<int> grade_index;           // the board's ordinal of it (0 = 5+, 1 = 6A, ...)
    std::optional<bool> plannable;
    std::optional<int> planned_moves;
    std::vector<std::vector<int>> plan_sequences;  // per limb, the planner's holds (start first)
    std::vector<Grasp> grasps;                    // grasps.csv rows of this run, file order
    bool has_grasp_rows = false;                  // grasps.csv exists (a run may have no grasps)

    // A column's text, "" when absent.
    const std::string& get(const std::string& column) const;
};

struct WallInfo {
    bool found = false;   // walls/<hash>.yaml was there and parsed
    std::string name;
    int hold_count = 0;
    double mean_stability = 0;
    double goal_height = 0, width = 0, height = 0;
};

struct Results {
    std::string dir;
    std::vector<std::string> header;           // runs.csv columns in file order
    std::vector<std::string> parameter_columns;  // those between `integrator` and `seed`
    std::vector<Run> runs;                     // file order
    nlohmann::json meta;                       // {} when meta.json is absent
    std::map<std::string, WallInfo> walls;     // by wall_hash
    std::vector<std::string> notes;            // what was missing or odd, for the reader

    const Run* find(const std::string& run_id) const;
};

// Throws ResultsReadError when the folder or runs.csv is missing or a file does not
// parse. Missing optional parts (grasps.csv, walls/, meta.json) become notes.
Results read_results(const std::string& dir);

// Per-update solve times (ms) of a run, solve_times/<run_id>.csv; empty when absent.
std::vector<double> read_solve_times(const std::string& dir, const std::string& run_id);

// Waist height against time from trace/<run_id>.csv (t_s, joint0_y); nullopt when absent.
struct WaistTrace {
    std::vector<double> t_s, y_m;
};
std::optional<WaistTrace> read_waist_trace(const std::string& dir, const std::string& run_id);

// A number from CSV text; nullopt for empty or non-numeric text.
std::optional<double> to_number(const std::string& text);

// Rows of a CSV file (libcsv), the header first. Throws ResultsReadError.
std::vector<std::vector<std::string>> read_csv_rows(const std::string& path);

}  // namespace climb::reports
