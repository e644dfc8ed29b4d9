// The closed loop of docs/method.md §4: at every update solve the OCP from the
// measured state, apply the first input, advance the plant by dt_ctrl, update
// the speed-lag weights Qh from the plant's motion, and stop when the waist
// reaches the goal (or, with finish holds, a hand has grasped one) or the time
// runs out.
//
// Which limb may let go and which holds each limb's field sums is the release
// rule's (solver/release/: `patent`, `arbitrated`), called once per update.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "solver/climb_options.h"
#include "solver/boundary.h"
#include "solver/metrics.h"
#include "solver/optimizer.h"
#include "solver/wall_holds.h"

namespace climb::solver {

// One control update, when ClimbOptions::record_trace is set.
struct ClimbTraceRow {
    double t;
    std::vector<double> x, u, tips, qh;
    int flying;  // the limb arbitration lets go, or -1
    double solve_seconds;
    int iterations;        // SQP iterations of this update
    int qp_iterations;     // interior-point iterations, summed over them
    int line_search_cuts;
    double kkt;            // KKT residual at the end of the update
    double cost;           // the plan's cost J at the end of the update
    const char* status;
};

// One disturbance injected (ClimbOptions::disturb), in the order they happened.
struct DisturbanceEvent {
    double t;          // s
    std::string kind;  // "fail" (a hold gave way), "slip" (a hold began to slip), "push", "detected" (the controller told)
    int hold = -1;     // hold id; -1: none (a push)
    int limb = -1;     // a tip that held it then (the first), -1: none
    double x = 0, y = 0;  // where: the hold where it was, or the waist at the push
};

struct ClimbResult {
    ClimbMetrics metrics;
    SolveTimeStats solve_time;
    std::vector<double> solve_seconds;  // per update
    int updates = 0;
    int solver_failures = 0;            // updates whose status was a failure
    double mean_iterations = 0.0;
    double final_cost = 0.0;            // the cost J of the last update's plan
    // How the run ended: "climbed", "time_limit", "lost_support", "floor_violated",
    // or "plant_failed: ..."
    // (the plant could not be integrated); the first failed update, if any, is
    // first_failure (the loop kept its previous plan then and went on).
    std::string status;
    std::string first_failure;
    double lost_support_time = std::numeric_limits<double>::quiet_NaN();  // s: when support fell for good
    std::vector<int> start_holds;       // per tip, index into the wall (-1: nominal pose)
    std::vector<double> start_residuals;  // per tip: fitted tip to its start hold (m); empty: nominal pose
    int start_off_holds = 0;            // tips whose residual exceeds start_tolerance
    std::string solver_version;         // Optimizer::version() of the closed loop's optimiser
    // The plant check (ClimbOptions::bounds): the deepest any joint point of the plant
    // went below the floor or beyond an edge over the run (m, 0: never out), and when
    // one first went further out than floor_tolerance (s, -1: never). A violation
    // ends the run "floor_violated" (the plant has no contact model: a body in the
    // floor has no physics left to simulate, and is no climb).
    double floor_depth = 0.0;
    double floor_violation_time = -1.0;
    double predicted_floor_depth = 0.0;  // the same depth over every update's plan (its states)
    std::vector<ClimbTraceRow> trace;
    // Disturbances: what was injected, in words ("" nothing: no disturbance set, or
    // none drawn), when first (s; NaN: never; the continuous ones, noise, delay, gain
    // errors, plant_tau, at 0), every hold event, and the plant's holds at the end (a
    // hold that gave way has NaN coordinates; a slipped one where it slipped to).
    std::string disturbance;
    double injected_at = std::numeric_limits<double>::quiet_NaN();
    std::vector<DisturbanceEvent> disturbances;
    std::vector<HoldPoint> plant_holds;
    std::vector<HoldChange> hold_changes;  // the plant's holds over time (climb_metrics)
};

// `model` is a frozen-Qh robot (patent10: Qh a parameter, the patent's rule) or
// its predicted-Qh variant (patent10_qhp, qh = predicted: Qh states seeded from
// the measured Qh at every update, v_ref set from the options).
ClimbResult climb(const climb_model& model, const std::vector<WallHold>& wall, const ClimbOptions& options);

}  // namespace climb::solver
