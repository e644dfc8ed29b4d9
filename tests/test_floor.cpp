// The floor and the wall's side edges (climbmpc/model.h, "boundary penalty"): the
// generated term against its formula, every optimiser's plan kept out of the floor,
// the start pose lifted out of it, and the closed loop from a start low on a wall,
// where every tip and joint stays above the floor over the whole run, while without
// the penalty the plant check reports the body going through the floor.
// (Derivatives: test_generated_derivatives.cpp; agreement with the hand-written
// model: test_generated_vs_reference.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "climbmpc/model.h"
#include "model_sampling.h"
#include "reference_scenario.h"
#include "solver/boundary.h"
#include "solver/closed_loop.h"
#include "solver/ocp.h"
#include "solver/optimizer.h"

using namespace climb::solver;
using climb::test_scenario::grid_wall;
using Vec = std::vector<double>;

namespace {

double smooth_h(double d) {
    const double q = 0.5 * (d - std::sqrt(d * d + CLIMB_BOUNDARY_EPS * CLIMB_BOUNDARY_EPS));
    return q * q;
}

// Deepest joint point below y = 0 (m, >= 0) over a plan's states, row by row.
double plan_depth(const climb_model& m, const Vec& states, const WallBounds& b = {}) {
    Vec pts(2 * (m.nlinks + 1));
    double depth = 0.0;
    for (std::size_t i = 0; i + m.nx <= states.size(); i += m.nx)
        depth = std::max(depth, boundary_depth(m, &states[i], b, pts.data()));
    return depth;
}

int hold_at(const std::vector<WallHold>& wall, double x, double y) {
    for (std::size_t j = 0; j < wall.size(); ++j)
        if (std::fabs(wall[j].x - x) < 1e-9 && std::fabs(wall[j].y - y) < 1e-9) return static_cast<int>(j);
    return -1;
}

}  // namespace

// B(x) = S_floor sum_i [h(c_i,y - floor_y) + h(c_i,x - x_min) + h(x_max - c_i,x)] in
// the stage and the terminal cost, with nothing else in the cost.
TEST(BoundaryPenalty, GeneratedTermIsTheDocumentedFormula) {
    for (const climb_model* m : climbtest::all_models()) {
        SCOPED_TRACE(m->name);
        climbtest::Sampler sampler(*m, 5);
        for (int s = 0; s < 50; ++s) {
            const climbtest::Sample smp = sampler.draw(1, climbtest::Masks::AllLimbs);
            Vec p(m->np, 0.0), u(m->nu, 0.0), pts(2 * (m->nlinks + 1));
            p[m->p_sigma] = 100.0;
            p[m->p_floor] = smp.p[m->p_floor];
            p[m->p_floor_y] = smp.p[m->p_floor_y];
            p[m->p_wall_xmin] = smp.p[m->p_wall_xmin];
            p[m->p_wall_xmax] = smp.p[m->p_wall_xmax];
            m->link_points(smp.x.data(), pts.data());
            double expect = 0.0;
            for (int i = 0; i <= m->nlinks; ++i)
                expect += smooth_h(pts[2 * i + 1] - p[m->p_floor_y]) + smooth_h(pts[2 * i] - p[m->p_wall_xmin]) +
                          smooth_h(p[m->p_wall_xmax] - pts[2 * i]);
            expect *= p[m->p_floor];
            double l, phi;
            m->stage_cost(smp.x.data(), u.data(), p.data(), nullptr, 0, &l);
            m->terminal_cost(smp.x.data(), p.data(), nullptr, 0, &phi);
            EXPECT_NEAR(l, expect, 1e-13 * std::max(1.0, expect));
            EXPECT_NEAR(phi, expect, 1e-13 * std::max(1.0, expect));
        }
    }
}

// Bounds CLIMB_NO_EDGE away are no bounds: not a bit of cost or gradient, at any weight.
TEST(BoundaryPenalty, FarBoundsCostNothing) {
    for (const climb_model* m : climbtest::all_models()) {
        Vec p(m->np, 0.0), u(m->nu, 0.0), g(m->nx + m->nu), H((m->nx + m->nu) * (m->nx + m->nu));
        p[m->p_sigma] = 100.0;
        set_boundary_parameters(*m, WallBounds{-HUGE_VAL, -HUGE_VAL, HUGE_VAL}, 1e6, p);
        EXPECT_EQ(p[m->p_floor_y], -CLIMB_NO_EDGE);
        EXPECT_EQ(p[m->p_wall_xmax], CLIMB_NO_EDGE);
        double l;
        m->stage_cost_hess(m->x_nominal, u.data(), p.data(), nullptr, 0, &l, g.data(), H.data());
        EXPECT_EQ(l, 0.0) << m->name;
        EXPECT_EQ(*std::max_element(g.begin(), g.end()), 0.0) << m->name;
        EXPECT_EQ(*std::min_element(g.begin(), g.end()), 0.0) << m->name;
    }
}

// The reference OCP keeps the penalty off (weight 0) with the floor at y = 0 and no
// side edges; the closed loop turns it on.
TEST(BoundaryPenalty, ReferenceOcpHasItOff) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = reference_ocp(*m);
    EXPECT_EQ(ocp.p[m->p_floor], 0.0);
    EXPECT_EQ(ocp.p[m->p_floor_y], 0.0);
    EXPECT_EQ(ocp.p[m->p_wall_xmin], -CLIMB_NO_EDGE);
    EXPECT_EQ(ocp.p[m->p_wall_xmax], CLIMB_NO_EDGE);
    EXPECT_GT(ClimbOptions{}.floor_weight, 0.0);
}

// Every optimiser sees the floor through the generated cost: with the feet's wells
// 0.15 m under the floor, their plans put the feet 9 cm into it without the penalty,
// and keep every joint out of it (to 0.8 mm; cgmres, which ends near but not at its
// optimum after its updates from sqp's unpenalised plan, 5 mm above) with the closed
// loop's default weight.
class FloorInThePlan : public ::testing::TestWithParam<std::string> {
protected:
    const climb_model* m = climb_model_find("patent10");

    Ocp feet_into_the_floor(double weight) const {
        Ocp ocp = reference_ocp(*m);
        for (int k = 0; k < m->ntips; ++k) ocp.p[m->p_sm + k] = ocp.p[m->p_smf + k] = 5.0;
        for (int i = 0; i < m->nu; ++i) ocp.p[m->p_su + i] = 1.0;
        set_boundary_parameters(*m, WallBounds{}, weight, ocp.p);
        Vec tips(2 * m->ntips);
        m->tips(m->x_nominal, tips.data());
        for (int k = 0; k < m->ntips; ++k) {
            const bool foot = k >= 2;  // patent10: right_hand, left_hand, right_foot, left_foot
            ocp.holds.insert(ocp.holds.end(),
                             {tips[2 * k], foot ? -0.15 : tips[2 * k + 1], 0.9, static_cast<double>(1u << k)});
        }
        return ocp;
    }

    // The optimiser's plan for `ocp` from the nominal pose, solved to its own convergence.
    Vec plan(const Ocp& ocp) const {
        const std::string name = GetParam();
        const Vec x0(m->x_nominal, m->x_nominal + m->nx);
        OptimizerOptions o = default_options(name);
        o.warm_start = WarmStart::Keep;  // the same x0 every call: iterate on one OCP
        o.update_period = 0.01;
        auto opt = make_optimizer(name, *m, ocp.stages, &o);
        if (name == "cgmres") {  // a continuation method: from sqp's plan without the floor, then its own updates
            auto sqp = make_optimizer("sqp", *m, ocp.stages);
            sqp->solve(feet_into_the_floor(0.0), x0.data());
            opt->set_guess(sqp->states(), sqp->inputs());
        }
        const int calls = name == "rti" ? 100 : name == "cgmres" ? 300 : 1;
        for (int i = 0; i < calls; ++i) opt->solve(ocp, x0.data());
        return opt->states();
    }
};

TEST_P(FloorInThePlan, KeepsEveryJointOutOfTheFloor) {
    ASSERT_NE(m, nullptr);
    const double without = plan_depth(*m, plan(feet_into_the_floor(0.0)));
    const double with = plan_depth(*m, plan(feet_into_the_floor(ClimbOptions{}.floor_weight)));
    EXPECT_GT(without, 0.05) << "the wells pull the feet under the floor";
    EXPECT_LT(with, 0.005) << "without " << without;
}

INSTANTIATE_TEST_SUITE_P(EveryOptimiser, FloorInThePlan,
                         ::testing::Values("rti", "sqp", "cgmres", "ipopt", "nlopt"),
                         [](const auto& info) { return info.param; });

// The start low on the grid wall: feet on the floor holds at x = +-0.6, hands on the
// holds at y = 0.6. The tips' least-squares fit alone puts the knees 0.18 m into the floor.
class LowStart : public ::testing::Test {
protected:
    const climb_model* m = climb_model_find("patent10");
    const std::vector<WallHold> wall = grid_wall();

    ClimbOptions options(double weight) const {
        ClimbOptions o;
        o.dt_ctrl = 0.05;
        o.floor_weight = weight;
        o.record_trace = true;
        o.start_holds = {hold_at(wall, 0.3, 0.6), hold_at(wall, -0.3, 0.6), hold_at(wall, 0.6, 0.0),
                         hold_at(wall, -0.6, 0.0)};
        return o;
    }
};

TEST_F(LowStart, StartPoseIsLiftedOutOfTheFloor) {
    ASSERT_NE(m, nullptr);
    ClimbOptions o = options(ClimbOptions{}.floor_weight);
    o.time_limit = o.dt_ctrl;
    const ClimbResult lifted = climb::solver::climb(*m, wall, o);
    ASSERT_FALSE(lifted.trace.empty());
    EXPECT_LT(lifted.floor_depth, 1e-4);
    Vec tips(2 * m->ntips);
    m->tips(lifted.trace[0].x.data(), tips.data());
    for (int k = 0; k < m->ntips; ++k)  // still on its start holds
        EXPECT_LT(std::hypot(tips[2 * k] - wall[o.start_holds[k]].x, tips[2 * k + 1] - wall[o.start_holds[k]].y),
                  o.metrics.r_grasp)
            << "tip " << k;
    o.floor_weight = 0.0;  // no penalty, no lift: the fit as it was
    const ClimbResult fitted = climb::solver::climb(*m, wall, o);
    EXPECT_GT(fitted.floor_depth, 0.1);
    EXPECT_EQ(fitted.status, "floor_violated");
    EXPECT_EQ(fitted.floor_violation_time, 0.0);
}

TEST_F(LowStart, EveryTipAndJointStaysAboveTheFloorOverTheWholeRun) {
    ASSERT_NE(m, nullptr);
    const ClimbOptions o = options(ClimbOptions{}.floor_weight);
    const ClimbResult r = climb::solver::climb(*m, wall, o);
    EXPECT_TRUE(r.metrics.climbed) << "best height " << r.metrics.best_height;
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_EQ(r.status, "climbed");
    EXPECT_EQ(r.floor_violation_time, -1.0);
    EXPECT_LT(r.floor_depth, o.floor_tolerance);
    EXPECT_LT(r.predicted_floor_depth, o.floor_tolerance);
    // Every plant state of the run, by its own joint points (tips included).
    ASSERT_EQ(static_cast<int>(r.trace.size()), r.updates);
    Vec pts(2 * (m->nlinks + 1));
    double lowest = HUGE_VAL;
    for (const ClimbTraceRow& row : r.trace) {
        m->link_points(row.x.data(), pts.data());
        for (int i = 0; i <= m->nlinks; ++i) lowest = std::min(lowest, pts[2 * i + 1]);
    }
    EXPECT_GT(lowest, -o.floor_tolerance);
    EXPECT_LE(-lowest, r.floor_depth + 1e-15) << "the check saw the lowest point";
}

// Without the penalty the same start is in the floor: the run ends there, at t = 0,
// and is no climb.
TEST_F(LowStart, WithoutThePenaltyTheRunEndsFloorViolatedAtTheStart) {
    ASSERT_NE(m, nullptr);
    const ClimbResult r = climb::solver::climb(*m, wall, options(0.0));
    EXPECT_EQ(r.status, "floor_violated");
    EXPECT_FALSE(r.metrics.climbed);
    EXPECT_EQ(r.floor_violation_time, 0.0);
    EXPECT_EQ(r.updates, 0);
    EXPECT_GT(r.floor_depth, 0.1);
}

// A floor raised to 0.15 m, above the feet's start holds: the start is lifted onto it,
// but a penalty too weak to hold the feet lets their wells pull them under it. The
// plant check finds the first joint in the floor during the run and ends it then.
TEST_F(LowStart, AWeakPenaltyEndsTheRunWhenAJointGoesIntoTheFloor) {
    ASSERT_NE(m, nullptr);
    ClimbOptions o = options(1e-6);
    o.bounds.floor_y = 0.15;
    const ClimbResult r = climb::solver::climb(*m, wall, o);
    EXPECT_EQ(r.status, "floor_violated");
    EXPECT_FALSE(r.metrics.climbed);
    EXPECT_GT(r.floor_violation_time, 0.0);
    EXPECT_GT(r.floor_depth, o.floor_tolerance);
    ASSERT_FALSE(r.trace.empty());
    // The run ended at the first plant state out by more than the tolerance.
    EXPECT_NEAR(r.trace.back().t + o.dt_ctrl, r.floor_violation_time, 1e-12);
    Vec pts(2 * (m->nlinks + 1));
    for (const ClimbTraceRow& row : r.trace)
        EXPECT_LE(boundary_depth(*m, row.x.data(), o.bounds, pts.data()), o.floor_tolerance) << "t " << row.t;
}

// The side edges: with the wall's extent as bounds, the plant check sees a joint
// beyond an edge like one below the floor.
TEST(BoundaryCheck, DepthIsTheDeepestPointBeyondAnyBound) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    Vec pts(2 * (m->nlinks + 1));
    m->link_points(m->x_nominal, pts.data());
    double lowest = HUGE_VAL, left = HUGE_VAL, right = -HUGE_VAL;
    for (int i = 0; i <= m->nlinks; ++i) {
        lowest = std::min(lowest, pts[2 * i + 1]);
        left = std::min(left, pts[2 * i]);
        right = std::max(right, pts[2 * i]);
    }
    EXPECT_EQ(boundary_depth(*m, m->x_nominal, WallBounds{}, pts.data()), 0.0);
    EXPECT_DOUBLE_EQ(boundary_depth(*m, m->x_nominal, WallBounds{lowest + 0.1, -1.0, 1.0}, pts.data()), 0.1);
    EXPECT_DOUBLE_EQ(boundary_depth(*m, m->x_nominal, WallBounds{-1.0, left + 0.05, 1.0}, pts.data()), 0.05);
    EXPECT_DOUBLE_EQ(boundary_depth(*m, m->x_nominal, WallBounds{-1.0, -1.0, right - 0.2}, pts.data()), 0.2);
}
