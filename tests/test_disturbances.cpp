// Disturbances (solver/disturbance.h, README "Disturbances"): each changes the plant or
// the measurement as it says, deterministically from the seed; and with a hold giving
// way mid-climb on the grid wall, rti still climbs. Short climbs at dt_ctrl 0.05.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"
#include "solver/disturbance.h"
#include "solver/metrics.h"
#include "reference_scenario.h"

using namespace climb::solver;
using namespace climb::test_scenario;

namespace {

const climb_model& patent10() {
    const climb_model* m = climb_model_find("patent10");
    if (!m) throw std::runtime_error("no patent10");
    return *m;
}

ClimbOptions quick(double time_limit) {
    ClimbOptions o;
    o.dt_ctrl = 0.05;
    o.time_limit = time_limit;
    o.goal_height = 3.0;
    o.record_trace = true;
    return o;
}

const DisturbanceEvent* first(const ClimbResult& r, const std::string& kind) {
    for (const DisturbanceEvent& e : r.disturbances)
        if (e.kind == kind) return &e;
    return nullptr;
}

int index_of(const std::vector<WallHold>& wall, int id) {
    for (std::size_t j = 0; j < wall.size(); ++j)
        if (wall[j].id == id) return static_cast<int>(j);
    return -1;
}

// The trace row at time t (updates are k dt_ctrl).
const ClimbTraceRow& at(const ClimbResult& r, double t) {
    for (const ClimbTraceRow& row : r.trace)
        if (std::fabs(row.t - t) < 1e-6) return row;
    throw std::runtime_error("no trace row at " + std::to_string(t));
}

}  // namespace

// A hold that gives way (never told: the controller measures only): the tip on it
// falls 0.15 m, and no tip holds that hold again although the controller, which
// still has it in its OCP, brings the tip back to where it was.
TEST(Disturbances, AHoldThatGivesWayCannotBeHeld) {
    const std::vector<WallHold> wall = grid_wall();
    ClimbOptions o = quick(9.0);
    o.disturb.fail = "time";
    o.disturb.fail_time = 5.0;
    const ClimbResult r = climb::solver::climb(patent10(), wall, o);
    const DisturbanceEvent* e = first(r, "fail");
    ASSERT_NE(e, nullptr) << r.disturbance;
    EXPECT_NEAR(e->t, 5.0, 1e-9);
    ASSERT_GE(e->limb, 0) << "the highest hold held has a tip on it";
    EXPECT_EQ(first(r, "detected"), nullptr);
    EXPECT_NEAR(r.injected_at, 5.0, 1e-9);
    const int j = index_of(wall, e->hold);
    ASSERT_GE(j, 0);
    EXPECT_TRUE(std::isnan(r.plant_holds[j].x) && std::isnan(r.plant_holds[j].y));
    // It was the highest hold any tip held, and that tip held it until the fall.
    bool held_before = false;
    for (const Grasp& g : r.metrics.grasps) {
        if (g.hold != e->hold) continue;
        EXPECT_LE(g.start, 5.0 + 1e-9) << "a grasp of the vanished hold after it vanished";
        if (g.limb == e->limb && g.end >= 5.0 - 1e-9) held_before = true;
        EXPECT_LE(g.end, 5.0 + 1e-9);
    }
    EXPECT_TRUE(held_before);
    // The tip falls: kFallSpeed over kFallDuration, 0.15 m below where it was.
    const int k = e->limb;
    const double y0 = at(r, 5.0).tips[2 * k + 1];
    EXPECT_LT(at(r, 5.3).tips[2 * k + 1], y0 - 0.1);
    // Not told, the controller pulls the tip back towards the hold's well, where the
    // plant has nothing; the fall raised that limb's Qh, the arbitration lets it go,
    // and it grasps a hold higher than the one that vanished: the climb goes on.
    double closest = 1e9;
    for (const ClimbTraceRow& row : r.trace)
        if (row.t > 5.3 + 1e-9) closest = std::min(closest, std::hypot(row.tips[2 * k] - e->x, row.tips[2 * k + 1] - e->y));
    EXPECT_LT(closest, 0.1);
    bool higher = false;
    for (const Grasp& g : r.metrics.grasps)
        if (g.limb == k && g.start > 5.0) higher |= wall[index_of(wall, g.hold)].y > e->y;
    EXPECT_TRUE(higher);
    // Support counts the plant's holds: one limb fewer after the fall.
    EXPECT_LE(r.metrics.support_min, 3);
}

// With a detection delay the controller's wall drops the hold too: its well leaves
// the OCP (stability 0, mask 0) detect_delay after it gave way.
TEST(Disturbances, TheControllerIsToldAfterTheDetectionDelay) {
    const std::vector<WallHold> wall = grid_wall();
    ClimbOptions o = quick(6.5);
    o.disturb.fail = "time";
    o.disturb.fail_time = 5.0;
    o.disturb.detect_delay = 0.5;
    const ClimbResult r = climb::solver::climb(patent10(), wall, o);
    const DisturbanceEvent* e = first(r, "fail");
    const DisturbanceEvent* d = first(r, "detected");
    ASSERT_NE(e, nullptr);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->hold, e->hold);
    EXPECT_NEAR(d->t, 5.5, 1e-9);
    EXPECT_NE(r.disturbance.find("controller told of hold " + std::to_string(e->hold) + " at 5.50 s"), std::string::npos)
        << r.disturbance;
}

// A hold that slips moves down by slip_offset over kSlipDuration, and the tip on it
// moves with it; climb_metrics judges holding against the moved hold.
TEST(Disturbances, ASlippedHoldMovesAndTheTipWithIt) {
    const std::vector<WallHold> wall = grid_wall();
    ClimbOptions o = quick(4.0);
    o.disturb.slip_offset = 0.06;
    o.disturb.slip_probability = 1.0;
    const ClimbResult r = climb::solver::climb(patent10(), wall, o);
    const DisturbanceEvent* e = first(r, "slip");
    ASSERT_NE(e, nullptr) << r.disturbance;
    ASSERT_GE(e->limb, 0);
    const int j = index_of(wall, e->hold);
    EXPECT_EQ(r.plant_holds[j].x, wall[j].x);
    EXPECT_NEAR(r.plant_holds[j].y, wall[j].y - 0.06, 1e-12);
    EXPECT_NEAR(e->y, wall[j].y, 1e-12) << "the event is where the hold was";
    const int k = e->limb;
    const double y0 = at(r, e->t).tips[2 * k + 1];
    EXPECT_NEAR(at(r, e->t + Disturbances::kSlipDuration).tips[2 * k + 1], y0 - 0.06, 0.005);
    // The hold's positions over time are in hold_changes, down to its end.
    double lowest = 1e9;
    for (const HoldChange& c : r.hold_changes)
        if (c.hold == j) lowest = std::min(lowest, c.y);
    EXPECT_NEAR(lowest, wall[j].y - 0.06, 1e-12);
    // Without the slip the same grasp was of the same hold: the run differs only after it.
    ClimbOptions calm = o;
    calm.disturb = {};
    const ClimbResult c = climb::solver::climb(patent10(), wall, calm);
    EXPECT_NEAR(at(c, e->t).tips[2 * k + 1], y0, 1e-12);
    EXPECT_GT(std::fabs(at(c, e->t + 0.2).tips[2 * k + 1] - (y0 - 0.06)), 0.03);
}

// Random holds give way from the seed: the same seed the same events, another seed others.
TEST(Disturbances, RandomFailuresFollowTheSeed) {
    const std::vector<WallHold> wall = grid_wall();
    ClimbOptions o = quick(5.0);
    o.disturb.fail = "random";
    o.disturb.fail_probability = 0.5;
    o.seed = 3;
    const ClimbResult a = climb::solver::climb(patent10(), wall, o), b = climb::solver::climb(patent10(), wall, o);
    ASSERT_FALSE(a.disturbances.empty());
    EXPECT_EQ(a.disturbance, b.disturbance);
    EXPECT_EQ(a.metrics.hold_sequence, b.metrics.hold_sequence);
    for (const DisturbanceEvent& e : a.disturbances) {
        EXPECT_EQ(e.kind, "fail");
        EXPECT_GT(e.t, 0.0) << "the start's holds do not give way";
        for (const Grasp& g : a.metrics.grasps) {
            if (g.hold == e.hold) {
                EXPECT_LE(g.start, e.t + 1e-9);
            }
        }
    }
    std::set<std::string> seen = {a.disturbance};
    for (unsigned seed = 0; seed < 2; ++seed) {
        o.seed = seed;
        seen.insert(climb::solver::climb(patent10(), wall, o).disturbance);
    }
    EXPECT_GT(seen.size(), 1u);
}

// The measurement: delayed by whole updates, and noisy with the given deviation on the
// configuration; the plant's input: gains within the bound, a push of the given length.
TEST(Disturbances, MeasurementAndInputAreChangedAsStated) {
    const climb_model& m = patent10();
    std::vector<HoldPoint> plant = {{1, 0.0, 1.0}};
    std::vector<WallHold> controller = {{1, 0.0, 1.0, 1.0, 15u}};
    Ocp ocp = reference_ocp(m);
    ocp.holds = {0.0, 1.0, 1.0, 15.0};
    ClimbOptions o;
    o.dt_ctrl = 0.05;
    o.disturb.measure_delay = 0.1;  // two updates
    {
        Disturber d(m, o, plant, controller, ocp);
        std::vector<double> meas;
        for (int i = 0; i < 5; ++i) {
            const std::vector<double> x(m.nx, static_cast<double>(i));
            d.measure(x, meas);
            EXPECT_EQ(meas[0], std::max(0, i - 2)) << "update " << i;
        }
    }
    o.disturb.measure_delay = 0.0;
    o.disturb.noise_std = 0.01;
    {
        Disturber d(m, o, plant, controller, ocp);
        std::vector<double> meas;
        const std::vector<double> x(m.nx, 0.5);
        double sum2 = 0.0;
        const int n = 2000;
        for (int i = 0; i < n; ++i) {
            d.measure(x, meas);
            for (int c = 0; c < m.nlinks + 2; ++c) sum2 += (meas[c] - 0.5) * (meas[c] - 0.5);
        }
        EXPECT_NEAR(std::sqrt(sum2 / (n * (m.nlinks + 2))), 0.01, 0.0005);
    }
    o.disturb.noise_std = 0.0;
    o.disturb.gain_error = 0.2;
    {
        Disturber d(m, o, plant, controller, ocp);
        const std::vector<double> x(m.nx, 0.3), u(m.nu, 1.0);
        std::vector<double> up(m.nu);
        d.plant_input(0.0, x.data(), u.data(), up.data());
        double lo = 9, hi = -9;
        for (double g : up) lo = std::min(lo, g), hi = std::max(hi, g);
        EXPECT_GE(lo, 0.8);
        EXPECT_LE(hi, 1.2);
        EXPECT_GT(hi - lo, 0.05) << "per-joint gains, not one";
    }
    o.disturb.gain_error = 0.0;
    o.disturb.push = 0.08;
    o.disturb.push_time = 1.0;
    {
        Disturber d(m, o, plant, controller, ocp);
        const std::vector<double> x(m.nx, 0.3), u(m.nu, 0.0);
        std::vector<double> up(m.nu);
        double moved = 0.0;
        for (int i = 0; i < 40; ++i) {
            d.plant_input(i * o.dt_ctrl, x.data(), u.data(), up.data());
            moved += up[m.nlinks] * o.dt_ctrl;
            for (int c = 0; c < m.nu; ++c) {
                if (c != m.nlinks) {
                    EXPECT_EQ(up[c], 0.0);
                }
            }
        }
        EXPECT_NEAR(moved, 0.08, 1e-12);
        ClimbResult r;
        d.finish(r);
        ASSERT_EQ(r.disturbances.size(), 1u);
        EXPECT_EQ(r.disturbances[0].kind, "push");
        EXPECT_NEAR(r.disturbances[0].t, 1.0, 1e-12);
    }
}

// The claim, measured: with the highest hold held giving way at 10 s on the
// grid wall, rti replans from what it measures and still climbs (the controller is
// never told: it keeps the hold's well and climbs on the others).
TEST(Disturbances, RtiStillClimbsTheGridWhenAHoldGivesWayMidClimb) {
    ClimbOptions o = quick(60.0);
    o.record_trace = false;
    o.disturb.fail = "time";
    o.disturb.fail_time = 10.0;
    const ClimbResult r = climb::solver::climb(patent10(), grid_wall(), o);
    ASSERT_NE(first(r, "fail"), nullptr);
    EXPECT_GE(first(r, "fail")->limb, 0);
    EXPECT_EQ(r.status, "climbed") << r.disturbance << "; best " << r.metrics.best_height;
    EXPECT_TRUE(r.metrics.climbed);
}

// Holds giving way at random (5% per grasp), the controller told after 0.5 s: the limb
// whose hold is gone is let go at once (ArbitratedRelease: a limb on a vanished hold
// holds nothing) and the climb goes on. Before that rule the climb stood still: every
// other limb waited for it to be back on its hold (README "Disturbances": 8 of 18
// climbed at 5%, now 18 of 18).
TEST(Disturbances, RtiClimbsTheGridWhenToldAHoldGaveWay) {
    ClimbOptions o = quick(60.0);
    o.dt_ctrl = 0.02;
    o.record_trace = false;
    o.disturb.fail = "random";
    o.disturb.fail_probability = 0.05;
    o.disturb.detect_delay = 0.5;
    o.start_perturbation = 0.001;
    const ClimbResult r = climb::solver::climb(patent10(), grid_wall(), o);
    ASSERT_NE(first(r, "detected"), nullptr) << r.disturbance;
    EXPECT_EQ(r.status, "climbed") << r.disturbance << "; best " << r.metrics.best_height;
    EXPECT_GE(r.metrics.support_min, 2);
}
