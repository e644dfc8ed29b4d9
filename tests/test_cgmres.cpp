// cgmres (Ohtsuka's continuation/GMRES): on a linear-quadratic problem whose optimum
// is computed independently (a dense solve), tracked in closed loop after its
// transient, from a horizon that grows from zero, with active input bounds against
// the KKT conditions of the dummy-input problem and the box-constrained optimum, and
// through both prediction integrators; on the reference climbing OCP against sqp's
// optimum; and a closed-loop climb of the grid wall.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "climbmpc/model.h"
#include "solver/cgmres_optimizer.h"
#include "solver/closed_loop.h"
#include "lq_problem.h"
#include "solver/optimizer.h"
#include "reference_scenario.h"

using namespace climb::solver;
using namespace climb::test_scenario;
using namespace climb::test_lq;

namespace {


constexpr double kInf = std::numeric_limits<double>::infinity();

double max_abs_diff(const std::vector<double>& a, const Eigen::VectorXd& b) {
    double e = 0;
    for (int i = 0; i < b.size(); ++i) e = std::max(e, std::fabs(a[i] - b[i]));
    return e;
}

}  // namespace

// Both schemes: the adjoint of the discrete integrator (Simpson's rule, exact for this
// quadratic) and Ohtsuka's Euler scheme (the rectangle rule).
class CgmresLinearQuadratic : public testing::TestWithParam<bool> {};

// Unbounded inputs: the dummies' cost would bias the inputs by r_v (u - c) / v.
TEST_P(CgmresLinearQuadratic, InitialSolutionIsTheKnownOptimum) {
    const bool euler = GetParam();
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, kInf);
    OptimizerOptions o = default_options("cgmres");
    o.update_period = 0.01;
    o.cgmres.euler = euler;
    Cgmres<2, 2> solver(m, N, o);
    const Eigen::Vector2d x0(0.2, 0.3);
    const SolveStats st = solver.initialise(ocp, x0.data());
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status);
    EXPECT_LE(st.kkt, o.cgmres.init_kkt);
    const Eigen::VectorXd U_opt = lq_optimum(ocp.p, x0, N, ocp.stage_length(), euler);
    EXPECT_LE(max_abs_diff(solver.inputs(), U_opt), 1e-6);
    EXPECT_NEAR(st.cost, lq_objective(ocp.p, x0, U_opt, N, ocp.stage_length(), euler), 1e-9);
}

// In closed loop (the plant x' = u exactly) the plan tracks the optimum from the state
// it is applied at, and after the transient cgmres converges to its own tolerance.
TEST_P(CgmresLinearQuadratic, TracksTheKnownOptimumInClosedLoop) {
    const bool euler = GetParam();
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, kInf);
    OptimizerOptions o = default_options("cgmres");
    const double dt = 0.01;
    o.update_period = dt;
    o.cgmres.euler = euler;
    Cgmres<2, 2> solver(m, N, o);
    Eigen::Vector2d x(0.2, 0.3);
    SolveStats st;
    double worst = 0.0;
    for (int update = 0; update < 300; ++update) {
        st = solver.solve(ocp, x.data());
        ASSERT_NE(st.status, SolveStatus::NonFinite);
        const Eigen::Vector2d next = x + dt * Eigen::Vector2d(solver.inputs()[0], solver.inputs()[1]);
        // The plan is made for the coming interval: compare it with the optimum there.
        const Eigen::VectorXd U_opt = lq_optimum(ocp.p, next, N, ocp.stage_length(), euler);
        if (update * dt >= 0.2) worst = std::max(worst, max_abs_diff(solver.inputs(), U_opt) / std::max(1.0, U_opt.lpNorm<Eigen::Infinity>()));
        x = next;
    }
    EXPECT_LE(worst, 1e-3) << "tracking error after the transient (relative to the inputs' size)";  // measured 2.2e-4
    EXPECT_EQ(st.status, SolveStatus::Converged) << "kkt " << st.kkt;
    EXPECT_LE(st.kkt, o.kkt_tolerance);
    EXPECT_LE(max_abs_diff(solver.inputs(), lq_optimum(ocp.p, x + dt * Eigen::Vector2d(solver.inputs()[0], solver.inputs()[1]), N,
                                                       ocp.stage_length(), euler)),
              1e-4);
}

// Ohtsuka's start without a guess: the horizon grows from zero (where the solution is
// trivial), and the plan follows the optimum of the current horizon.
TEST_P(CgmresLinearQuadratic, GrowingHorizonFollowsTheOptimumOfTheCurrentHorizon) {
    const bool euler = GetParam();
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, kInf);
    OptimizerOptions o = default_options("cgmres");
    const double dt = 0.01, alpha = 2.0;
    o.update_period = dt;
    o.cgmres.euler = euler;
    o.cgmres.horizon_growth = alpha;
    Cgmres<2, 2> solver(m, N, o);
    Eigen::Vector2d x(0.2, 0.3);
    double worst = 0.0;
    for (int update = 0; update < 150; ++update) {
        const SolveStats st = solver.solve(ocp, x.data());
        ASSERT_NE(st.status, SolveStatus::NonFinite);
        const double T = solver.current_horizon(ocp);
        EXPECT_NEAR(T, ocp.horizon * (1 - std::exp(-alpha * (update + 1) * dt)), 1e-12);
        const Eigen::Vector2d next = x + dt * Eigen::Vector2d(solver.inputs()[0], solver.inputs()[1]);
        const Eigen::VectorXd U_opt = lq_optimum(ocp.p, next, N, T / N, euler);
        if (update * dt >= 0.5) worst = std::max(worst, max_abs_diff(solver.inputs(), U_opt) / std::max(1.0, U_opt.lpNorm<Eigen::Infinity>()));
        x = next;
    }
    EXPECT_LE(worst, 1e-3);  // measured 2.1e-4
}

INSTANTIATE_TEST_SUITE_P(Schemes, CgmresLinearQuadratic, testing::Values(false, true),
                         [](const testing::TestParamInfo<bool>& info) { return info.param ? "Euler" : "Integrator"; });

// Active input bounds: F = 0 is the KKT system of the dummy-input problem (checked with
// the independent objective's gradient), the bounds hold, the dummies and multipliers
// are positive, the multipliers of the bounds that bind push outwards, and the solution
// is within O(r_v) of the box-constrained optimum (found independently).
TEST(CgmresBounds, ActiveInputBoundsSatisfyKkt) {
    const climb_model m = lq_model();
    const int N = 10;
    const double bound = 0.4;  // the unconstrained optimum wants |u| > 1 at first
    const Ocp ocp = lq_ocp(m, N, bound);
    OptimizerOptions o = default_options("cgmres");
    o.update_period = 0.01;
    Cgmres<2, 2> solver(m, N, o);
    const Eigen::Vector2d x0(-0.5, 0.8);
    const SolveStats st = solver.initialise(ocp, x0.data());
    ASSERT_EQ(st.status, SolveStatus::Converged) << to_string(st.status) << " kkt " << st.kkt;

    const double h = ocp.stage_length(), rv = o.cgmres.dummy_weight;
    Eigen::VectorXd g;
    Eigen::MatrixXd H;
    quadratic_model([&](const Eigen::VectorXd& V) { return lq_objective(ocp.p, x0, V, N, h, false); }, 2 * N, g, H);
    const Eigen::VectorXd U = Eigen::Map<const Eigen::VectorXd>(solver.inputs().data(), 2 * N);
    const Eigen::VectorXd grad = g + H * U;  // of the independent objective, exact for a quadratic
    int active = 0;
    for (int k = 0; k < N; ++k)
        for (int i = 0; i < 2; ++i) {
            const int j = 2 * k + i;
            const double v = solver.dummy(k, i), mu = solver.multiplier(k, i);
            EXPECT_LT(std::fabs(U[j]), bound) << j;
            EXPECT_GT(v, 0.0) << j;
            EXPECT_GT(mu, 0.0) << j;
            EXPECT_NEAR(U[j] * U[j] + v * v, bound * bound, 1e-12) << "C = 0 at " << j;
            EXPECT_NEAR(2.0 * mu * v, rv, 1e-12) << j;
            // Stationarity per unit time: H_u + 2 mu (u - c) = 0.
            EXPECT_NEAR(grad[j] / h + 2.0 * mu * U[j], 0.0, 1e-5) << j;
            if (std::fabs(U[j]) > bound - 1e-2) {
                ++active;
                EXPECT_LT(grad[j] * U[j], 0.0) << "a binding bound pushes outwards at " << j;
            }
        }
    EXPECT_GE(active, 2) << "the test must have active bounds";

    // The box-constrained optimum of the independent objective, by projected
    // coordinate descent (H is positive definite), and the distance to it.
    Eigen::VectorXd B = Eigen::VectorXd::Zero(2 * N);
    for (int sweep = 0; sweep < 20000; ++sweep)
        for (int j = 0; j < 2 * N; ++j) {
            const double r = g[j] + H.row(j).dot(B) - H(j, j) * B[j];
            B[j] = std::clamp(-r / H(j, j), -bound, bound);
        }
    // (Measured 2.7e-6 and, with r_v / 100, 2.7e-10: here the bias falls as r_v^2.)
    EXPECT_LE((U - B).lpNorm<Eigen::Infinity>(), 1e-3 * rv) << "within O(r_v) of the box-constrained optimum";
    // A smaller dummy weight gets closer.
    o.cgmres.dummy_weight = rv / 100;
    Cgmres<2, 2> tight(m, N, o);
    ASSERT_EQ(tight.initialise(ocp, x0.data()).status, SolveStatus::Converged);
    const Eigen::VectorXd Ut = Eigen::Map<const Eigen::VectorXd>(tight.inputs().data(), 2 * N);
    EXPECT_LE((Ut - B).lpNorm<Eigen::Infinity>(), 1e-3 * rv / 100);
}

// In closed loop with bounds that bind at first: every applied input within its bounds,
// converged after the transient.
TEST(CgmresBounds, ClosedLoopRespectsTheBounds) {
    const climb_model m = lq_model();
    const int N = 10;
    const double bound = 0.4, dt = 0.01;
    const Ocp ocp = lq_ocp(m, N, bound);
    OptimizerOptions o = default_options("cgmres");
    o.update_period = dt;
    Cgmres<2, 2> solver(m, N, o);
    Eigen::Vector2d x(-0.5, 0.8);
    SolveStats st;
    int saturated = 0;
    for (int update = 0; update < 400; ++update) {
        st = solver.solve(ocp, x.data());
        ASSERT_NE(st.status, SolveStatus::NonFinite);
        for (double u : solver.inputs()) ASSERT_LT(std::fabs(u), bound);
        saturated += std::fabs(solver.inputs()[0]) > bound - 1e-2 || std::fabs(solver.inputs()[1]) > bound - 1e-2;
        x += dt * Eigen::Vector2d(solver.inputs()[0], solver.inputs()[1]);
    }
    EXPECT_GE(saturated, 10) << "the first input must saturate for a while";
    EXPECT_EQ(st.status, SolveStatus::Converged) << "kkt " << st.kkt;
}

// With the cvodes integrator (flow, cost quadrature and its gradient by CVODES) the
// stationarity is that of the exact integral: the same optimum.
TEST(CgmresIntegrators, CvodesGivesTheKnownOptimum) {
    const climb_model m = lq_model();
    const int N = 10;
    Ocp ocp = lq_ocp(m, N, kInf);
    ocp.integrator = Integrator::Cvodes;
    OptimizerOptions o = default_options("cgmres");
    o.update_period = 0.01;
    Cgmres<2, 2> solver(m, N, o);
    const Eigen::Vector2d x0(0.2, 0.3);
    const SolveStats st = solver.initialise(ocp, x0.data());
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status) << " kkt " << st.kkt;
    const Eigen::VectorXd U_opt = lq_optimum(ocp.p, x0, N, ocp.stage_length(), false);
    EXPECT_LE(max_abs_diff(solver.inputs(), U_opt), 1e-6);
    // And an update: the continuation runs through CVODES too.
    const SolveStats up = solver.solve(ocp, x0.data());
    EXPECT_NE(up.status, SolveStatus::NonFinite);
    EXPECT_LE(up.kkt, 1e-6);
}

// From sqp's optimum (bounds and a joint limit active), cgmres's Newton-GMRES finds
// the dummy-input optimum nearby: within its formulation's tolerance, set by r_v (the
// dummies' bias) and rho (the joint-limit penalty lets the pelvis past its limit by
// ~1/rho): 1.4e-3 in the inputs with the defaults, 1.4e-5 with r_v = 1e-4, rho = 1e7.
TEST(CgmresClimbing, AgreesWithSqpOnTheReferenceOcp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    auto sqp = make_optimizer("sqp", *m, ocp.stages);
    const SolveStats s = sqp->solve(ocp, x0.data());
    ASSERT_EQ(s.status, SolveStatus::Converged) << to_string(s.status) << " kkt " << s.kkt;

    struct Case {
        double rv, rho, input_tol, cost_tol;
    };
    for (const Case c : {Case{0.01, 1e5, 3e-3, 1e-5}, Case{1e-4, 1e7, 5e-5, 1e-7}}) {
        OptimizerOptions o = default_options("cgmres");
        o.update_period = 0.01;
        o.cgmres.dummy_weight = c.rv;
        o.cgmres.limit_weight = c.rho;
        Cgmres<12, 12> cg(*m, ocp.stages, o);
        cg.set_guess(sqp->states(), sqp->inputs());
        const SolveStats st = cg.initialise(ocp, x0.data());
        ASSERT_EQ(st.status, SolveStatus::Converged) << to_string(st.status) << " kkt " << st.kkt << " r_v " << c.rv;
        double err = 0.0;
        for (std::size_t i = 0; i < sqp->inputs().size(); ++i)
            err = std::max(err, std::fabs(cg.inputs()[i] - sqp->inputs()[i]));
        EXPECT_LE(err, c.input_tol) << "r_v " << c.rv << " rho " << c.rho;
        EXPECT_NEAR(st.cost, s.cost, c.cost_tol * std::fabs(s.cost)) << "r_v " << c.rv;
        for (double u : cg.inputs()) EXPECT_LT(std::fabs(u), 2.0);
    }
}

// The Euler scheme (generated Hamiltonian gradient) solves its own, coarser OCP: it
// converges there, and differs from sqp's optimum by the rectangle rule's error.
TEST(CgmresClimbing, EulerSchemeConvergesOnTheReferenceOcp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    auto sqp = make_optimizer("sqp", *m, ocp.stages);
    ASSERT_EQ(sqp->solve(ocp, x0.data()).status, SolveStatus::Converged);
    OptimizerOptions o = default_options("cgmres");
    o.update_period = 0.01;
    o.cgmres.euler = true;
    Cgmres<12, 12> cg(*m, ocp.stages, o);
    cg.set_guess(sqp->states(), sqp->inputs());
    const SolveStats st = cg.initialise(ocp, x0.data());
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status) << " kkt " << st.kkt;
    double err = 0.0;
    for (std::size_t i = 0; i < sqp->inputs().size(); ++i) err = std::max(err, std::fabs(cg.inputs()[i] - sqp->inputs()[i]));
    EXPECT_GT(err, 1e-3) << "the rectangle rule is a different OCP";
    EXPECT_LT(err, 1.0);
}

TEST(CgmresClimbing, RegistryBuildsIt) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const auto names = optimizer_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "cgmres"), names.end());
    auto opt = make_optimizer("cgmres", *m, 20);
    EXPECT_STREQ(opt->name(), "cgmres");
    EXPECT_STREQ(opt->version(), "1");
    Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    EXPECT_THROW(opt->solve(ocp, x0.data()), std::invalid_argument) << "no update period: neither set nor shift_fraction";
}

// The closed loop of docs/method.md §4 with cgmres at dt_ctrl 0.01 (C/GMRES wants small
// steps): the grid wall hold by hold (the bar of test_closed_loop.cpp).
TEST(CgmresClimbing, ClimbsTheGridWallHoldByHold) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.optimizer = "cgmres";
    o.dt_ctrl = 0.01;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.status, "climbed");
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_TRUE(r.metrics.climbed) << "best height " << r.metrics.best_height;
    EXPECT_LT(r.metrics.climb_time, o.time_limit);
    EXPECT_GE(r.metrics.share_support_ge3, 0.85);
    EXPECT_GE(r.metrics.support_min, 2);
    EXPECT_EQ(r.metrics.downward_regrasps, 0);
    for (const auto& seq : r.metrics.hold_sequence) EXPECT_GE(seq.size(), 4u);
}
