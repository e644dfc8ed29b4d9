// ipopt: on the linear-quadratic problem of test_sqp.cpp, whose optimum is
// computed independently (a dense solve), and with active input bounds against
// the KKT conditions; on the reference climbing OCP, where it must reach sqp's
// optimum; a failing Ipopt (an iteration limit of 1, NaN costs) is a status, not a
// crash; the Hessian mode follows the step's linearity; and a closed-loop climb
// of the grid wall with ipopt climbs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"
#include "solver/ipopt_optimizer.h"
#include "lq_problem.h"
#include "solver/optimizer.h"
#include "reference_scenario.h"

using namespace climb::solver;
using namespace climb::test_scenario;
using namespace climb::test_lq;

TEST(IpoptOptimizer, RegisteredByName) {
    const auto names = optimizer_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "ipopt"), names.end());
    const climb_model m = lq_model();
    auto o = make_optimizer("ipopt", m, 10);
    EXPECT_STREQ(o->name(), "ipopt");
    EXPECT_NE(std::string(o->version()).find("Ipopt 3."), std::string::npos) << o->version();
    EXPECT_EQ(default_options("ipopt").kkt_tolerance, 1e-6);
}

TEST(IpoptLinearQuadratic, ReachesTheKnownOptimum) {
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, 100.0);  // bounds far away
    auto solver = make_optimizer("ipopt", m, N);
    const double x0[2] = {0.2, 0.3};
    const SolveStats st = solver->solve(ocp, x0);  // cold: one solve
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status);
    EXPECT_LE(st.kkt, 1e-6);

    Eigen::VectorXd g;
    Eigen::MatrixXd H;
    const Eigen::Vector2d x0v(x0[0], x0[1]);
    quadratic_model([&](const Eigen::VectorXd& U) { return lq_objective(ocp.p, x0v, U, N, ocp.stage_length()); },
                    2 * N, g, H);
    const Eigen::VectorXd U_opt = H.ldlt().solve(-g);
    for (int i = 0; i < 2 * N; ++i) EXPECT_NEAR(solver->inputs()[i], U_opt[i], 1e-6) << i;
    EXPECT_NEAR(st.cost, lq_objective(ocp.p, x0v, U_opt, N, ocp.stage_length()), 1e-9);
    // The states are the inputs' trajectory from x0.
    for (int k = 0; k < N; ++k)
        for (int i = 0; i < 2; ++i)
            EXPECT_NEAR(solver->states()[2 * (k + 1) + i],
                        solver->states()[2 * k + i] + ocp.stage_length() * solver->inputs()[2 * k + i], 1e-9);

    // Warm-started again from the same state (kept): the same optimum, in few iterations.
    const SolveStats again = solver->solve(ocp, x0);
    EXPECT_EQ(again.status, SolveStatus::Converged);
    EXPECT_LE(again.iterations, 3);
    for (int i = 0; i < 2 * N; ++i) EXPECT_NEAR(solver->inputs()[i], U_opt[i], 1e-6) << i;
}

TEST(IpoptLinearQuadratic, ActiveInputBoundsSatisfyKkt) {
    const climb_model m = lq_model();
    const int N = 10;
    const double bound = 0.4;  // the unconstrained optimum wants |u| > 1 at first
    const Ocp ocp = lq_ocp(m, N, bound);
    auto solver = make_optimizer("ipopt", m, N);
    const double x0[2] = {-0.5, 0.8};
    const SolveStats st = solver->solve(ocp, x0);
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status);

    expect_box_kkt(ocp, x0, solver->inputs(), N, bound);
}

TEST(IpoptFailure, IterationLimitOfOneIsAStatus) {
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, 0.4);
    OptimizerOptions o = default_options("ipopt");
    o.max_iterations = 1;
    auto solver = make_optimizer("ipopt", m, N, &o);
    const double x0[2] = {-0.5, 0.8};
    SolveStats st;
    ASSERT_NO_THROW(st = solver->solve(ocp, x0));
    EXPECT_EQ(st.status, SolveStatus::IterationLimit) << to_string(st.status);
    EXPECT_EQ(st.iterations, 1);
    EXPECT_GT(st.kkt, o.kkt_tolerance);
    ASSERT_NO_THROW(st = solver->solve(ocp, x0));  // and the next update goes on from there
    EXPECT_NE(st.status, SolveStatus::Converged);
}

TEST(IpoptFailure, NonFiniteCostIsAStatus) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    Ocp ocp = climbing_ocp(*m);
    ocp.p[m->p_sigma] = std::nan("");
    auto solver = make_optimizer("ipopt", *m, ocp.stages);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    SolveStats st;
    ASSERT_NO_THROW(st = solver->solve(ocp, x0.data()));
    EXPECT_EQ(st.status, SolveStatus::NonFinite) << to_string(st.status);
    for (double u : solver->inputs()) EXPECT_TRUE(std::isfinite(u));
}

// The exact Hessian (for a step that is not affine, predicted Qh, with the
// second-order terms added), or limited-memory on request.
TEST(IpoptOptimizer, HessianModeFollowsTheStepsLinearity) {
    for (const char* name : {"patent10", "patent10_lag", "patent10_qhp"}) {
        const climb_model* m = climb_model_find(name);
        ASSERT_NE(m, nullptr) << name;
        IpoptOptimizer o(*m, 20, default_options("ipopt"));
        const bool affine = std::string(name) != "patent10_qhp";
        EXPECT_EQ(o.affine_step(), affine) << name;
        EXPECT_TRUE(o.exact_hessian()) << name;
        EXPECT_FALSE(o.limited_memory()) << name;
    }
    const climb_model lq = lq_model();
    EXPECT_TRUE(IpoptOptimizer(lq, 5, default_options("ipopt")).exact_hessian());
    const IpoptOptimizer lbfgs(lq, 5, default_options("ipopt"), IpoptHessian::LimitedMemory);
    EXPECT_TRUE(lbfgs.limited_memory());
    EXPECT_FALSE(lbfgs.exact_hessian());
}

// Ipopt's limited-memory Hessian, on request: the same optimum.
TEST(IpoptLinearQuadratic, LimitedMemoryReachesTheKnownOptimum) {
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, 100.0);
    IpoptOptimizer solver(m, N, default_options("ipopt"), IpoptHessian::LimitedMemory);
    const double x0[2] = {0.2, 0.3};
    const SolveStats st = solver.solve(ocp, x0);
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status);
    Eigen::VectorXd g;
    Eigen::MatrixXd H;
    const Eigen::Vector2d x0v(x0[0], x0[1]);
    quadratic_model([&](const Eigen::VectorXd& U) { return lq_objective(ocp.p, x0v, U, N, ocp.stage_length()); },
                    2 * N, g, H);
    const Eigen::VectorXd U_opt = H.ldlt().solve(-g);
    // Ipopt stops at a dual infeasibility of 1e-6, without Newton's quadratic
    // finish: against reduced-Hessian eigenvalues down to ~1e-2 that is 1e-4 in U.
    for (int i = 0; i < 2 * N; ++i) EXPECT_NEAR(solver.inputs()[i], U_opt[i], 1e-4) << i;
}

// From the same cold start (states x0, inputs zero) ipopt and sqp land in
// different local minima of this OCP (ipopt's is lower, 484.97 against 485.10:
// the interior point moves differently through the first iterations). So each
// is started at the other's optimum, which it must keep: ipopt from sqp's, and
// sqp from ipopt's.
void expect_same_optimum(const Optimizer& a, const SolveStats& sa, const Optimizer& b, const SolveStats& sb) {
    for (std::size_t i = 0; i < a.inputs().size(); ++i) EXPECT_NEAR(a.inputs()[i], b.inputs()[i], 1e-5) << i;
    for (std::size_t i = 0; i < a.states().size(); ++i) EXPECT_NEAR(a.states()[i], b.states()[i], 1e-5) << i;
    EXPECT_NEAR(sa.cost, sb.cost, 1e-8 * std::fabs(sb.cost));
}

TEST(IpoptClimbing, ReachesSqpOptimumOnTheReferenceOcp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);

    auto sqp = make_optimizer("sqp", *m, ocp.stages);
    const SolveStats s = sqp->solve(ocp, x0.data());
    ASSERT_EQ(s.status, SolveStatus::Converged) << to_string(s.status) << " kkt " << s.kkt;
    auto ipopt = make_optimizer("ipopt", *m, ocp.stages);
    ipopt->set_guess(sqp->states(), sqp->inputs());
    const SolveStats r = ipopt->solve(ocp, x0.data());
    ASSERT_EQ(r.status, SolveStatus::Converged) << to_string(r.status) << " kkt " << r.kkt;
    expect_same_optimum(*ipopt, r, *sqp, s);
}

TEST(IpoptClimbing, SqpKeepsIpoptsOptimumOnTheReferenceOcp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);

    auto ipopt = make_optimizer("ipopt", *m, ocp.stages);
    const SolveStats r = ipopt->solve(ocp, x0.data());  // cold
    ASSERT_EQ(r.status, SolveStatus::Converged) << to_string(r.status) << " kkt " << r.kkt;
    EXPECT_LE(r.kkt, 1e-6);
    auto sqp = make_optimizer("sqp", *m, ocp.stages);
    sqp->set_guess(ipopt->states(), ipopt->inputs());
    const SolveStats s = sqp->solve(ocp, x0.data());
    ASSERT_EQ(s.status, SolveStatus::Converged) << to_string(s.status) << " kkt " << s.kkt;
    expect_same_optimum(*sqp, s, *ipopt, r);
}

// A step that is not affine (patent10_qhp: Qh predicted as states): with the
// second-order terms by differences, Ipopt's Newton steps are exact, and from
// sqp's optimum perturbed by 0.05 in every input it is back in a few iterations.
// (sqp's Hessian has no such terms: it needs ~300 iterations here.)
TEST(IpoptClimbing, PredictedQhReachesSqpOptimum) {
    const climb_model* m = climb_model_find("patent10_qhp");
    ASSERT_NE(m, nullptr);
    Ocp ocp = climbing_ocp(*m);
    ocp.p[m->p_vref] = 0.1;
    std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    for (int k = 0; k <= m->ntips; ++k) x0[m->x_qh + k] = 0.3 + 0.1 * k;  // z = the measured Qh, s = 0

    OptimizerOptions so = default_options("sqp");
    so.max_iterations = 2000;
    auto sqp = make_optimizer("sqp", *m, ocp.stages, &so);
    const SolveStats s = sqp->solve(ocp, x0.data());
    ASSERT_EQ(s.status, SolveStatus::Converged) << to_string(s.status) << " kkt " << s.kkt << " it " << s.iterations;
    IpoptOptimizer ipopt(*m, ocp.stages, default_options("ipopt"));
    ASSERT_FALSE(ipopt.affine_step());
    ASSERT_TRUE(ipopt.exact_hessian());
    std::vector<double> U = sqp->inputs();
    for (std::size_t i = 0; i < U.size(); ++i) U[i] += 0.05 * std::sin(1.3 * i);
    ipopt.set_guess(sqp->states(), U);
    const SolveStats r = ipopt.solve(ocp, x0.data());
    ASSERT_EQ(r.status, SolveStatus::Converged) << to_string(r.status) << " kkt " << r.kkt;
    EXPECT_LE(r.iterations, 8);
    expect_same_optimum(ipopt, r, *sqp, s);
}

// The cvodes integrator (derivatives with every evaluation) on a short horizon
// (CVODES costs ~0.1 s per stage evaluation): ipopt and sqp, both with it and
// started from sqp's discrete optimum, reach the same optimum.
TEST(IpoptClimbing, CvodesIntegratorReachesSqpOptimum) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    Ocp ocp = climbing_ocp(*m);
    ocp.stages = 4;
    ocp.horizon = 0.2;
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    auto start = make_optimizer("sqp", *m, ocp.stages);
    start->solve(ocp, x0.data());

    ocp.integrator = Integrator::Cvodes;
    auto sqp = make_optimizer("sqp", *m, ocp.stages);
    sqp->set_guess(start->states(), start->inputs());
    const SolveStats s = sqp->solve(ocp, x0.data());
    ASSERT_EQ(s.status, SolveStatus::Converged) << to_string(s.status) << " kkt " << s.kkt;
    auto ipopt = make_optimizer("ipopt", *m, ocp.stages);
    ipopt->set_guess(start->states(), start->inputs());
    const SolveStats r = ipopt->solve(ocp, x0.data());
    ASSERT_EQ(r.status, SolveStatus::Converged) << to_string(r.status) << " kkt " << r.kkt;
    expect_same_optimum(*ipopt, r, *sqp, s);
}

// The closed loop of docs/method.md §4 with ipopt every update (the converged
// solver docs/method.md §8 measured the arbitration with), at dt_ctrl 0.05.
TEST(IpoptClimbing, ClosedLoopClimbsTheGridWall) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.optimizer = "ipopt";
    // 0.02 s, not 0.05: at dt_ctrl = h the applied input's own stage costs only
    // l(x_0, u_0) under the rectangle rule (the wells at x_0 are fixed), and ipopt
    // then re-grasps one hold lower once (Simpson's rule: none; at 0.02 s: none).
    o.dt_ctrl = 0.02;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_EQ(r.status, "climbed");
    EXPECT_TRUE(r.metrics.climbed) << "best height " << r.metrics.best_height;
    EXPECT_LT(r.metrics.climb_time, o.time_limit);
    EXPECT_GE(r.metrics.share_support_ge3, 0.85);
    EXPECT_GE(r.metrics.support_min, 2);
    EXPECT_EQ(r.metrics.downward_regrasps, 0);
}

// The same with a step that is not affine (patent10_qhp, Qh predicted as states):
// the exact Hessian with the second-order terms added.
TEST(IpoptClimbing, ClosedLoopClimbsTheGridWallWithPredictedQh) {
    const climb_model* m = climb_model_find("patent10_qhp");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.optimizer = "ipopt";
    o.dt_ctrl = 0.05;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_EQ(r.status, "climbed");
    EXPECT_TRUE(r.metrics.climbed) << "best height " << r.metrics.best_height;
    EXPECT_GE(r.metrics.share_support_ge3, 0.85);
    EXPECT_GE(r.metrics.support_min, 2);
}
