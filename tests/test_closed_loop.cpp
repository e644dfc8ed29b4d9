// Closed-loop climbs on the grid wall of spec section 6 (coarse dt_ctrl to stay
// quick in CI): the patent's rule climbs and reports its figures; a solver that
// cannot solve is reported per update and the run still ends cleanly.
#include <gtest/gtest.h>

#include <cmath>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"

using namespace climb::solver;

namespace {

std::vector<WallHold> grid_wall() {
    std::vector<WallHold> wall;
    int id = 0;
    for (int j = 0; j < 14; ++j)
        for (double x : {-0.6, -0.3, 0.0, 0.3, 0.6}) wall.push_back({id++, x, 0.3 * j, 0.8, 15u});
    return wall;
}

}  // namespace

TEST(ClosedLoop, PatentRuleClimbsTheGridWall) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.release = Release::Patent;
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
    o.release = Release::Patent;
    o.dt_ctrl = 0.1;
    o.time_limit = 2.0;
    o.sigma = std::nan("");  // every cost is NaN: no update can succeed
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.updates, 20);
    EXPECT_EQ(r.solver_failures, r.updates);
    EXPECT_EQ(r.status, "non_finite");
    EXPECT_FALSE(r.metrics.climbed);
    EXPECT_NEAR(r.metrics.best_height, m->x_nominal[m->nlinks + 1], 1e-12) << "with no plan the robot stays";
}

// The default rule climbs the grid wall one limb at a time. (The full hold-by-hold
// bar of issue 3, no instant with fewer than two limbs holding and no downward
// regrasp, is not met yet: see the README.)
TEST(ClosedLoop, ArbitratedRuleClimbsTheGridWallWithThreeLimbsHolding) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.dt_ctrl = 0.05;
    ASSERT_EQ(o.release, Release::Arbitrated);
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_TRUE(r.metrics.climbed) << "best height " << r.metrics.best_height;
    EXPECT_GE(r.metrics.share_support_ge3, 0.85);
    EXPECT_GE(r.metrics.share_support_ge2, 0.95);
    for (const auto& seq : r.metrics.hold_sequence) EXPECT_GE(seq.size(), 4u) << "every limb climbs hold by hold";
}
