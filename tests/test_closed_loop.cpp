// Closed-loop climbs on the reference walls of spec section 6 (coarse dt_ctrl to
// stay quick in CI): the default configuration climbs both hold by hold over seeded
// start perturbations; the patent's rule climbs and reports its figures; a solver
// that cannot solve is reported per update and the run still ends cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"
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
    EXPECT_EQ(r.status, "non_finite");
    EXPECT_FALSE(r.metrics.climbed);
    EXPECT_NEAR(r.metrics.best_height, m->x_nominal[m->nlinks + 1], 1e-12) << "with no plan the robot stays";
}

// The default configuration climbs both reference walls hold by hold (issue 3's
// bar): at least three limbs holding 85% of the time, never fewer than two, no limb
// re-grasping lower than its previous hold, the goal within the time limit. The
// first escape is a branch point (spec section 7), so over perturbed starts.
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
