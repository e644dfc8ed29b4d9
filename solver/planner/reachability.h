// The reachability planner: which walls the robot's geometry can climb under the
// rules the release arbitration enforces (solver/release/arbitrated.*), as a
// yardstick for the closed loop ("climbed / plannable"). An A* search over
// stances (one hold per limb) by move count: a move lets one limb go and
// take a free, strictly higher hold its mask allows (a foot only one below the
// waist), within reach_fraction of the limb's length from its root, while the
// other limbs keep holding. No dynamics, no cost, no Qh: the geometry only.
#pragma once

#include <string>
#include <vector>

#include "climbmpc/model.h"
#include "solver/climb_options.h"
#include "solver/wall_holds.h"

namespace climb::solver::planner {

struct PlanOptions {
    double goal_height = 3.0;      // m: the waist height that completes a climb
    std::vector<int> start;        // per tip: its start hold (index into the wall); empty: nearest to the nominal tips
    std::vector<int> finish;       // hold indices; non-empty: the goal is a hand on one of them instead
    double r_grasp = 0.05;         // m (MetricsOptions::r_grasp)
    double reach_fraction = 0.9;   // ClimbOptions::reach_fraction
    bool match_hands = false;      // ClimbOptions::match_hands: a hand may take the other hand's hold
    double foot_above = 0.0;       // ClimbOptions::foot_above: m a foot's new hold may be above the waist
    double floor_y = 0.0;          // m
    double floor_tolerance = 0.005;  // m (ClimbOptions::floor_tolerance)
    int max_expanded = 20000;      // stances expanded before the search gives up ("search_limit")
    double move_step = 0.15;       // m: the moving tip's path is followed in steps this long
};

enum class Verdict { Climbable, Unclimbable, SearchLimit };
const char* verdict_name(Verdict v);  // "climbable", "unclimbable", "search_limit"

struct PlanMove {
    int limb;       // tip index
    int from, to;   // hold ids (WallHold::id)
    double waist_y; // m: the highest waist found for the stance the move ends in
    std::vector<double> reach;   // nq: the pose the move's IK ended in
    std::vector<double> raised;  // nq: that stance's pose with the waist at waist_y
};

struct PlanResult {
    Verdict verdict = Verdict::Unclimbable;
    bool start_feasible = false;    // the start stance has a holding pose (else nothing moves)
    int moves = -1;                 // the fewest moves to the goal; -1 unless climbable
    std::vector<int> start_stance;  // hold ids per tip
    std::vector<int> goal_stance;   // hold ids per tip of the stance that reaches the goal (climbable)
    std::vector<PlanMove> sequence; // the fewest-move sequence (climbable)
    std::vector<double> start_pose;    // nq: the start stance's holding pose (start_feasible)
    std::vector<double> start_raised;  // nq: the start stance's pose with the waist raised (climbable)
    double highest_waist = 0.0;     // m: over every expanded stance (the goal's when climbable)
    std::vector<int> highest_stance;  // hold ids per tip of the stance where it is reached
    int expanded = 0;               // stances expanded (their move checked, their pose known)
    int moves_checked = 0;          // moves whose IK ran (the rest were never the best open one)
    int stances = 0;                // distinct stances the rules allow that the search met
};

// The rules a run climbs by (ClimbOptions: r_grasp, reach_fraction, match_hands,
// foot_above, the floor) as the planner's options; goal, start and finish are the caller's.
PlanOptions rules_of(const ClimbOptions& o);

// Per limb (tip order), per hold: the fewest moves that limb alone needs from that
// hold to a goal hold (a finish hold for a hand; for the waist goal one high enough),
// each move within what one move can rise and span (the search's lower bound, A*'s
// heuristic); kUnreachable where none leads there. Cheap (holds^2 per limb).
constexpr int kUnreachable = 1 << 20;
std::vector<std::vector<int>> moves_to_goal(const climb_model& m, const std::vector<WallHold>& wall, const PlanOptions& o);

// Throws std::invalid_argument when a limb has no hold it may use, or `start`
// has the wrong size or an index outside the wall.
PlanResult plan(const climb_model& m, const std::vector<WallHold>& wall, const PlanOptions& o);

}  // namespace climb::solver::planner
