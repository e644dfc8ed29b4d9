// Closed-loop climbs on the reference walls of docs/method.md §6 (coarse dt_ctrl to
// stay quick in CI): the default configuration climbs both hold by hold over seeded
// start perturbations; the patent's rule climbs and reports its figures; a solver
// that cannot solve is reported per update and the run still ends cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "climbmpc/model.h"
#include "solver/box_qp.h"
#include "solver/closed_loop.h"
#include "solver/limbs.h"
#include "solver/metrics.h"
#include "solver/start_pose.h"
#include "reference_scenario.h"

using namespace climb::solver;
using namespace climb::test_scenario;

TEST(ClosedLoop, PatentRuleClimbsTheGridWall) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.release = "patent";
    o.dt_ctrl = 0.05;
    o.time_limit = 40.0;
    o.record_trace = true;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_TRUE(r.metrics.climbed) << "best height " << r.metrics.best_height;
    EXPECT_GE(r.metrics.best_height, o.goal_height);
    EXPECT_LT(r.metrics.climb_time, o.time_limit);
    EXPECT_EQ(r.status, "climbed");
    // It climbs by grasping: every limb grasps holds higher than where it started.
    for (const auto& seq : r.metrics.hold_sequence) {
        ASSERT_GE(seq.size(), 2u);
        EXPECT_GT(seq.back(), seq.front());  // ids grow with height on this wall
    }
    EXPECT_EQ(static_cast<int>(r.trace.size()), r.updates);
    EXPECT_EQ(static_cast<int>(r.solve_seconds.size()), r.updates);
    EXPECT_GT(r.solve_time.median, 0.0);
}

TEST(ClosedLoop, FailingSolverIsReportedAndTheRunEnds) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.release = "patent";
    o.dt_ctrl = 0.1;
    o.time_limit = 2.0;
    o.sigma = std::nan("");  // every cost is NaN: no update can succeed
    o.start_on_holds = false;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.updates, 20);
    EXPECT_EQ(r.solver_failures, r.updates);
    EXPECT_EQ(r.first_failure, "non_finite");
    EXPECT_EQ(r.status, "time_limit");
    EXPECT_FALSE(r.metrics.climbed);
    EXPECT_NEAR(r.metrics.best_height, m->x_nominal[m->nlinks + 1], 1e-12) << "with no plan the robot stays";
}

// The default configuration climbs both reference walls hold by hold (issue 3's
// bar): at least three limbs holding 85% of the time, never fewer than two, no limb
// re-grasping lower than its previous hold, the goal within the time limit. The
// first escape is a branch point (docs/method.md §7), so over perturbed starts.
class HoldByHold : public ::testing::TestWithParam<std::tuple<std::string, unsigned>> {};

TEST_P(HoldByHold, DefaultConfigurationClimbsHoldByHold) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const auto& [wall_name, seed] = GetParam();
    const std::vector<WallHold> wall = wall_name == "grid" ? grid_wall() : random60_wall();
    ClimbOptions o;
    ASSERT_EQ(o.release, "arbitrated");
    o.dt_ctrl = 0.05;
    o.start_perturbation = seed ? 1e-3 : 0.0;
    o.seed = seed;
    const ClimbResult r = climb::solver::climb(*m, wall, o);
    const ClimbMetrics& mt = r.metrics;
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_TRUE(mt.climbed) << "best height " << mt.best_height;
    EXPECT_LT(mt.climb_time, o.time_limit);
    EXPECT_GE(mt.share_support_ge3, 0.85);
    EXPECT_GE(mt.support_min, 2);
    EXPECT_EQ(mt.downward_regrasps, 0);
    for (const auto& seq : mt.hold_sequence) EXPECT_GE(seq.size(), 4u) << "every limb climbs hold by hold";
}

INSTANTIATE_TEST_SUITE_P(ReferenceWalls, HoldByHold,
                         ::testing::Combine(::testing::Values(std::string("grid"), std::string("random60")),
                                            ::testing::Values(0u, 1u, 2u)),
                         [](const auto& info) {
                             return std::get<0>(info.param) + "_seed" + std::to_string(std::get<1>(info.param));
                         });

// A climb that reaches its goal hold by hold: no solver failure, three limbs holding
// >= 85% of the time, never fewer than two, no downward regrasp.
static void expect_hold_by_hold(const ClimbResult& r, const std::string& what) {
    const ClimbMetrics& mt = r.metrics;
    EXPECT_EQ(r.solver_failures, 0) << what;
    EXPECT_TRUE(mt.climbed) << what << ": best height " << mt.best_height;
    EXPECT_GE(mt.share_support_ge3, 0.85) << what;
    EXPECT_GE(mt.support_min, 2) << what;
    EXPECT_EQ(mt.downward_regrasps, 0) << what;
}

// The `cvodes` prediction (Mode::Nodes: CVODES's flow, the rule at its nodes) climbs
// both reference walls hold by hold at dt_ctrl 0.01, the reference scenario's rate; on
// patent10 (xdot = u) the flow is the generated exact step, so the climb is the
// discrete prediction's, update for update.
TEST(ClosedLoop, CvodesPredictionClimbsBothReferenceWallsHoldByHold) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    for (const std::string wall_name : {"grid", "random60"}) {
        const std::vector<WallHold> wall = wall_name == "grid" ? grid_wall() : random60_wall();
        ClimbOptions o;
        o.integrator = climb::solver::Integrator::Cvodes;
        const ClimbResult r = climb::solver::climb(*m, wall, o);
        expect_hold_by_hold(r, wall_name);
        o.integrator = climb::solver::Integrator::Discrete;
        const ClimbResult discrete = climb::solver::climb(*m, wall, o);
        EXPECT_EQ(r.updates, discrete.updates) << wall_name;
        EXPECT_EQ(r.metrics.climb_time, discrete.metrics.climb_time) << wall_name;
    }
}

// The lag in the model: patent10_lag (vdot = (u - v)/tau, the generated RK4 step)
// controls its own lagging plant and climbs both reference walls hold by hold at the
// reference scenario's dt_ctrl 0.01 (README "Robots are data": what it buys, measured).
TEST(ClosedLoop, LagAwareControllerClimbsBothReferenceWallsHoldByHold) {
    const climb_model* m = climb_model_find("patent10_lag");
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->dynamics, CLIMB_DYNAMICS_ACTUATOR_LAG);
    for (const std::string wall_name : {"grid", "random60"}) {
        const std::vector<WallHold> wall = wall_name == "grid" ? grid_wall() : random60_wall();
        ClimbOptions o;
        const ClimbResult r = climb::solver::climb(*m, wall, o);
        expect_hold_by_hold(r, wall_name);
    }
}

// Model mismatch: a plant whose actuators lag the commands by 50 ms (which the
// controller does not model) is still climbed hold by hold.
TEST(ClosedLoop, LaggingPlantStillClimbsHoldByHold) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.dt_ctrl = 0.05;
    o.plant_tau = 0.05;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.status, "climbed");
    EXPECT_TRUE(r.metrics.climbed) << "best height " << r.metrics.best_height;
    EXPECT_GE(r.metrics.share_support_ge3, 0.85);
    EXPECT_GE(r.metrics.support_min, 2);
    EXPECT_EQ(r.metrics.downward_regrasps, 0);
}

// rti's Riccati budget bounds its worst update by work, not by a clock (the same
// climb whatever the machine): at dt_ctrl 0.01 it is 30 passes, and no update may
// exceed it by more than the last QP's active-set passes and minimal interior point.
// Without it escapes took 4 SQP iterations and over 100 passes. Either way the grid
// is climbed hold by hold.
TEST(ClosedLoop, RtisRiccatiBudgetBoundsEveryUpdate) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const int budget = static_cast<int>(kQpPassesPerSecond * 0.01);
    const int slack = 1 + BoxQpOptions{}.active_set_passes + 3;  // the last QP's passes
    auto worst = [&](int qp_budget, ClimbResult& r) {
        ClimbOptions o;
        o.dt_ctrl = 0.01;
        o.record_trace = true;
        OptimizerOptions solver = default_options("rti");
        if (qp_budget >= 0) solver.sqp.qp_budget = qp_budget;
        o.optimizer_options = solver;
        r = climb::solver::climb(*m, grid_wall(), o);
        int most = 0;
        for (const ClimbTraceRow& row : r.trace) most = std::max(most, row.qp_iterations);
        return most;
    };
    ClimbResult bounded, unbounded;
    EXPECT_LE(worst(-1, bounded), budget + slack);
    EXPECT_GT(worst(0, unbounded), budget + slack) << "the climb no longer needs the budget: find a harder one";
    for (const ClimbResult* r : {&bounded, &unbounded}) {
        EXPECT_TRUE(r->metrics.climbed) << "best height " << r->metrics.best_height;
        EXPECT_GE(r->metrics.support_min, 2);
        EXPECT_EQ(r->metrics.downward_regrasps, 0);
    }
}

// A climb needs support. On a MoonBoard route (holds 0.4-0.8 m apart) the patent's
// rule winds up every Qh, then throws the body up the wall with every limb off its
// hold (docs/method.md §7's frog): without gravity the body floats towards the goal,
// and that is no climb.
TEST(ClosedLoop, FloatingClimbIsLostSupport) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.release = "patent";
    o.dt_ctrl = 0.05;
    o.goal_height = kMoonboard29901Goal;
    o.start_holds = kMoonboard29901Start;
    o.record_trace = true;
    const std::vector<WallHold> wall = moonboard_29901_wall();
    const ClimbResult r = climb::solver::climb(*m, wall, o);
    EXPECT_EQ(r.status, "lost_support");
    EXPECT_FALSE(r.metrics.climbed);
    ASSERT_TRUE(std::isfinite(r.lost_support_time));
    // Replayed from the trace: support held at first, and fell below two for good
    // at lost_support_time, more than support_grace before the run ended.
    std::vector<HoldPoint> points;
    for (const WallHold& h : wall) points.push_back({h.id, h.x, h.y});
    HoldingTracker holding(points, m->ntips, o.metrics);
    double last_supported = -1.0;
    for (const ClimbTraceRow& row : r.trace)
        if (holding.update(row.tips.data()), holding.support() >= 2) last_supported = row.t;
    EXPECT_GT(last_supported, 0.0) << "it held on at first";
    EXPECT_NEAR(r.lost_support_time, last_supported + o.dt_ctrl, 1e-9);
    EXPECT_GT(r.trace.back().t - r.lost_support_time, o.support_grace - o.dt_ctrl - 1e-9);
    // With the support rule off, the same loop floats on, higher than where it fell.
    o.min_support = 0;
    o.record_trace = false;
    const ClimbResult floating = climb::solver::climb(*m, wall, o);
    EXPECT_NE(floating.status, "lost_support");
    EXPECT_LT(floating.metrics.support_min, 2);
    EXPECT_GT(floating.metrics.best_height, r.metrics.best_height);
}

// The grid's start holds (nearest the nominal tips) are out of patent10's reach:
// the fitted pose leaves every tip 40-42 mm short, and the run says so.
TEST(StartPose, GridStartHoldsAreOutOfReachAndReported) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const StartPose p = fit_start_pose(*m, grid_wall(), {}, true);
    ASSERT_EQ(p.residuals.size(), 4u);
    for (double d : p.residuals) {
        EXPECT_GT(d, 0.035);
        EXPECT_LT(d, 0.045);
    }
    // A reachable start (the nominal tips moved 3 cm, each its own way) is met exactly.
    std::vector<double> tips(2 * m->ntips);
    m->tips(m->x_nominal, tips.data());
    std::vector<WallHold> reachable;
    for (int k = 0; k < m->ntips; ++k)
        reachable.push_back({k, tips[2 * k] + 0.03 * std::cos(k), tips[2 * k + 1] + 0.03 * std::sin(k), 0.8, 15u});
    const StartPose q = fit_start_pose(*m, reachable, {0, 1, 2, 3}, true);
    for (double d : q.residuals) EXPECT_LT(d, 1e-6);
    // The nominal pose, on request, is the nominal pose.
    const StartPose nominal = fit_start_pose(*m, grid_wall(), {}, false);
    EXPECT_TRUE(nominal.residuals.empty());
    EXPECT_EQ(nominal.x, std::vector<double>(m->x_nominal, m->x_nominal + m->nx));

    ClimbOptions o;
    o.dt_ctrl = 0.05;
    o.time_limit = 0.2;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.start_off_holds, 4);
    EXPECT_EQ(r.start_residuals, p.residuals);
    o.start_tolerance = 0.05;
    EXPECT_EQ(climb::solver::climb(*m, grid_wall(), o).start_off_holds, 0);
}

// Per-limb weights: a limb's own value, else its group's (hands, feet), else the common one.
TEST(ClimbOptions, PerLimbWeightsTakeTheMostSpecificValue) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.Sm = 3;
    o.Sm_limbs.feet = 2;
    o.Sm_limbs.per_limb = {std::nan(""), 7, std::nan(""), 5};
    // patent10: tips 0, 1 hands, 2, 3 feet.
    EXPECT_EQ(o.sm(*m, 0), 3);
    EXPECT_EQ(o.sm(*m, 1), 7);
    EXPECT_EQ(o.sm(*m, 2), 2);
    EXPECT_EQ(o.sm(*m, 3), 5);
    EXPECT_EQ(o.smf(*m, 2), o.Smf);
    o.Sh_limbs.hands = 4;
    EXPECT_EQ(o.sh(*m, 0), 4);
    EXPECT_EQ(o.sh(*m, 3), o.Sh);
    o.Smf_limbs.per_limb = {1, 2};  // not one per limb
    EXPECT_THROW(climb::solver::climb(*m, grid_wall(), o), std::invalid_argument);
}

// The MoonBoard rule in the loop: a wall whose finish hold is within a hand's reach above
// its start hold ends "climbed" when a hand has grasped it, at that grasp's start, and
// the loop stops there. goal_height is below the start waist: without finish holds the
// run is refused (nothing to climb), so the finish rule, not the goal, decides.
TEST(ClosedLoop, AHandOnAFinishHoldEndsTheClimbAtThatGrasp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    // Feet-only holds under the feet, a hold under each hand 0.16 m below the nominal
    // hands (so the arms have reach left), the finish hold 0.1 m above them, between.
    const std::vector<WallHold> wall = {{0, -0.16, 0.03, 0.8, 12u}, {1, 0.16, 0.03, 0.8, 12u},
                                        {2, -0.21, 1.6, 0.8, 15u},  {3, 0.21, 1.6, 0.8, 15u},
                                        {4, 0.0, 1.7, 1.0, 15u}};
    ClimbOptions o;
    o.dt_ctrl = 0.05;
    o.time_limit = 5.0;
    o.goal_height = 0.5;
    o.start_holds = {3, 2, 1, 0};  // right hand, left hand, right foot, left foot
    o.finish_holds = {4};
    const ClimbResult r = climb::solver::climb(*m, wall, o);
    ASSERT_EQ(r.status, "climbed") << "best height " << r.metrics.best_height;
    ASSERT_TRUE(r.metrics.climbed);
    // The climb time is the start of the first grasp of hold 4 by a hand.
    double first = HUGE_VAL;
    for (const Grasp& g : r.metrics.grasps)
        if (g.hold == 4 && !is_foot(*m, g.limb)) first = std::min(first, g.start);
    ASSERT_TRUE(std::isfinite(first)) << "no hand grasped the finish hold";
    EXPECT_EQ(r.metrics.climb_time, first);
    EXPECT_GT(r.metrics.climb_time, 0.0);
    // Stopped as soon as the grasp counted: t_grasp_min after its start (one period short,
    // the last sample's period counts).
    const double stop = (r.updates) * o.dt_ctrl;
    EXPECT_NEAR(stop, first + o.metrics.t_grasp_min - o.dt_ctrl, 1e-9);

    // Without finish holds the waist is already above goal_height: no climb to make, and
    // refused before any update (it used to be "climbed" at 0 s).
    o.finish_holds.clear();
    try {
        climb::solver::climb(*m, wall, o);
        ADD_FAILURE() << "a goal below the start was run";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("goal_height 0.5"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nothing to climb"), std::string::npos) << e.what();
    }

    // A finish hold no hand may use is refused.
    o.finish_holds = {0};
    EXPECT_THROW(climb::solver::climb(*m, wall, o), std::invalid_argument);
}
