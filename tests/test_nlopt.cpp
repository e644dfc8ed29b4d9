// nlopt (single shooting through NLopt): on the linear-quadratic problem of
// test_sqp.cpp with a known optimum and with active input bounds against the KKT
// conditions, for SLSQP, L-BFGS and MMA; the adjoint gradient and the constraint
// rows against finite differences on the reference climbing OCP; there, the cvodes
// integrator against the discrete one and agreement with sqp; evaluation and time
// budgets and NaN reported as statuses, not exceptions; a closed-loop climb.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <random>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"
#include "solver/nlopt_optimizer.h"
#include "lq_problem.h"
#include "solver/optimizer.h"
#include "reference_scenario.h"

using namespace climb::solver;
using namespace climb::test_scenario;
using namespace climb::test_lq;

namespace {


// Tight tolerances for the known optima.
OptimizerOptions tight(const char* algorithm) {
    OptimizerOptions o = default_options("nlopt");
    o.nlopt.algorithm = algorithm;
    o.max_iterations = 5000;
    o.nlopt.ftol_rel = 1e-15;
    o.nlopt.xtol_rel = 1e-12;
    o.kkt_tolerance = 1e-9;
    return o;
}

}  // namespace

class NloptLinearQuadratic : public testing::TestWithParam<const char*> {};

TEST_P(NloptLinearQuadratic, ReachesTheKnownOptimum) {
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, 100.0);  // bounds far away
    const OptimizerOptions o = tight(GetParam());
    auto solver = make_optimizer("nlopt", m, N, &o);
    const double x0[2] = {0.2, 0.3};
    SolveStats st = solver->solve(ocp, x0);
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status) << " kkt " << st.kkt;
    EXPECT_LT(st.kkt, 1e-6);

    Eigen::VectorXd g;
    Eigen::MatrixXd H;
    const Eigen::Vector2d x0v(x0[0], x0[1]);
    quadratic_model([&](const Eigen::VectorXd& U) { return lq_objective(ocp.p, x0v, U, N, ocp.stage_length()); },
                    2 * N, g, H);
    const Eigen::VectorXd U_opt = H.ldlt().solve(-g);
    for (int i = 0; i < 2 * N; ++i) EXPECT_NEAR(solver->inputs()[i], U_opt[i], 1e-6) << i;
    EXPECT_NEAR(st.cost, lq_objective(ocp.p, x0v, U_opt, N, ocp.stage_length()), 1e-9);
    // The plan's states are the rollout of its inputs.
    Eigen::Vector2d x = x0v;
    for (int k = 0; k < N; ++k) x += ocp.stage_length() * U_opt.segment<2>(2 * k);
    EXPECT_NEAR(solver->states()[2 * N], x[0], 1e-6);
    EXPECT_NEAR(solver->states()[2 * N + 1], x[1], 1e-6);
}

TEST_P(NloptLinearQuadratic, ActiveInputBoundsSatisfyKkt) {
    const climb_model m = lq_model();
    const int N = 10;
    const double bound = 0.4;  // the unconstrained optimum wants |u| > 1 at first
    const Ocp ocp = lq_ocp(m, N, bound);
    const OptimizerOptions o = tight(GetParam());
    auto solver = make_optimizer("nlopt", m, N, &o);
    const double x0[2] = {-0.5, 0.8};
    const SolveStats st = solver->solve(ocp, x0);
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status) << " kkt " << st.kkt;

    expect_box_kkt(ocp, x0, solver->inputs(), N, bound);
}

// A budget of one evaluation ends the update with IterationLimit, not an exception.
TEST_P(NloptLinearQuadratic, OneEvaluationBudgetIsAnIterationLimit) {
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, 0.4);
    OptimizerOptions o = tight(GetParam());
    o.max_iterations = 1;
    auto solver = make_optimizer("nlopt", m, N, &o);
    const double x0[2] = {-0.5, 0.8};
    SolveStats st;
    ASSERT_NO_THROW(st = solver->solve(ocp, x0));
    EXPECT_EQ(st.status, SolveStatus::IterationLimit) << to_string(st.status);
    EXPECT_LE(st.iterations, 2);  // the warm start's evaluation (and the plan's, at most)
    EXPECT_TRUE(std::isfinite(st.cost));
}

INSTANTIATE_TEST_SUITE_P(Algorithms, NloptLinearQuadratic, testing::Values("slsqp", "lbfgs", "mma"));

TEST(Nlopt, NamesAndVersion) {
    const climb_model m = lq_model();
    for (const char* a : {"slsqp", "lbfgs", "mma"}) {
        OptimizerOptions o = default_options("nlopt");
        o.nlopt.algorithm = a;
        auto s = make_optimizer("nlopt", m, 5, &o);
        EXPECT_STREQ(s->name(), "nlopt");
        EXPECT_NE(std::string(s->version()).find("NLopt 2."), std::string::npos) << s->version();
    }
    OptimizerOptions o = default_options("nlopt");
    EXPECT_EQ(o.nlopt.algorithm, "slsqp");
    o.nlopt.algorithm = "newton";
    EXPECT_THROW(make_optimizer("nlopt", m, 5, &o), std::invalid_argument);
    const auto names = optimizer_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "nlopt"), names.end());
}

TEST(Nlopt, NonFiniteCostIsReported) {
    const climb_model m = lq_model();
    Ocp ocp = lq_ocp(m, 10, 1.0);
    ocp.p[2] = std::nan("");
    auto solver = make_optimizer("nlopt", m, 10);
    const double x0[2] = {0.1, 0.1};
    SolveStats st;
    ASSERT_NO_THROW(st = solver->solve(ocp, x0));
    EXPECT_EQ(st.status, SolveStatus::NonFinite);
    const double bad[2] = {NAN, 0.0};
    ocp.p[2] = 4.0;
    ASSERT_NO_THROW(st = solver->solve(ocp, bad));
    EXPECT_EQ(st.status, SolveStatus::NonFinite);
}

// The adjoint gradient, the joint-limit rows and the penalty's gradient against
// central differences of the rollout on the reference climbing OCP.
TEST(NloptClimbing, AdjointGradientMatchesFiniteDifferences) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    const int N = ocp.stages, n = N * m->nu;
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> du(-1.0, 1.0);
    std::vector<double> U(n);
    for (double& u : U) u = du(rng);
    for (int k = 0; k < N; ++k) U[k * m->nu] = 1.5;  // the torso past its upper limit (2.618) after 0.7 s
    SingleShooting ss(*m, N), fd(*m, N);
    for (double penalty : {0.0, 1e3}) {
        ss.evaluate(ocp, x0.data(), U.data(), true, penalty);
        const std::vector<double> g = ss.gradient();
        if (penalty > 0) {  // the random inputs must drive some joint past a limit
            int violated = 0;
            for (int k = 1; k <= N; ++k)
                for (int i = 0; i < m->nx; ++i) {
                    const double x = ss.states()[k * m->nx + i];
                    violated += x > ocp.x_upper[i] || x < ocp.x_lower[i];
                }
            ASSERT_GT(violated, 0);
        }
        double gmax = 0.0;
        for (double v : g) gmax = std::max(gmax, std::fabs(v));
        for (int j = 0; j < n; ++j) {
            const double e = 1e-6;
            std::vector<double> up = U, dn = U;
            up[j] += e;
            dn[j] -= e;
            const double fd_j = (fd.evaluate(ocp, x0.data(), up.data(), false, penalty) -
                                 fd.evaluate(ocp, x0.data(), dn.data(), false, penalty)) /
                                (2 * e);
            EXPECT_NEAR(g[j], fd_j, 1e-6 * gmax + 1e-5) << "penalty " << penalty << " input " << j;
        }
    }
    // d x_{k,i} / dU for a few states.
    ss.evaluate(ocp, x0.data(), U.data(), true);
    std::vector<double> row(n);
    for (auto [k, i] : {std::pair{1, 0}, std::pair{7, 2}, std::pair{20, 9}, std::pair{13, 11}}) {
        ss.state_gradient(k, i, row.data());
        for (int j = 0; j < n; ++j) {
            const double e = 1e-6;
            std::vector<double> up = U, dn = U;
            up[j] += e;
            dn[j] -= e;
            fd.evaluate(ocp, x0.data(), up.data(), false);
            const double xp = fd.states()[k * m->nx + i];
            fd.evaluate(ocp, x0.data(), dn.data(), false);
            const double xm = fd.states()[k * m->nx + i];
            EXPECT_NEAR(row[j], (xp - xm) / (2 * e), 1e-8) << "x_" << k << "," << i << " by input " << j;
        }
    }
}

// A time budget ends an update with IterationLimit and a plan no worse than its start
// (SLSQP from zero inputs needs ~120 evaluations, over a second, on the reference OCP).
TEST(NloptClimbing, TimeBudgetIsAnIterationLimit) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    SingleShooting ss(*m, ocp.stages);
    const std::vector<double> zero(ocp.stages * m->nu, 0.0);
    const double J0 = ss.evaluate(ocp, x0.data(), zero.data(), false);
    OptimizerOptions o = default_options("nlopt");
    o.max_iterations = 100000;
    o.nlopt.max_seconds = 0.02;
    auto nl = make_optimizer("nlopt", *m, ocp.stages, &o);
    SolveStats st;
    ASSERT_NO_THROW(st = nl->solve(ocp, x0.data()));
    EXPECT_EQ(st.status, SolveStatus::IterationLimit) << to_string(st.status);
    EXPECT_LT(st.seconds, 0.5);
    EXPECT_LE(st.cost, J0);
}

// The cvodes integrator in the same rollout: its cost and adjoint gradient agree
// with the discrete integrator's up to Simpson's error, and a budgeted update with it
// lowers the cost and reports its budget.
TEST(NloptClimbing, CvodesIntegratorAgreesWithDiscrete) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    const int N = ocp.stages, n = N * m->nu;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> du(-0.5, 0.5);
    std::vector<double> U(n);
    for (double& u : U) u = du(rng);
    SingleShooting discrete(*m, N), cvodes(*m, N);
    const double Jd = discrete.evaluate(ocp, x0.data(), U.data(), true);
    ocp.integrator = Integrator::Cvodes;
    const double Jc = cvodes.evaluate(ocp, x0.data(), U.data(), true);
    EXPECT_NEAR(Jc, Jd, 1e-4 * std::fabs(Jd));
    double gmax = 0.0;
    for (double g : discrete.gradient()) gmax = std::max(gmax, std::fabs(g));
    for (int j = 0; j < n; ++j) EXPECT_NEAR(cvodes.gradient()[j], discrete.gradient()[j], 1e-3 * gmax) << j;
    for (std::size_t i = 0; i < discrete.states().size(); ++i)
        EXPECT_NEAR(cvodes.states()[i], discrete.states()[i], 1e-8) << i;

    OptimizerOptions o = default_options("nlopt");
    o.max_iterations = 3;
    auto nl = make_optimizer("nlopt", *m, N, &o);
    nl->set_guess(std::vector<double>((N + 1) * m->nx, 0.0), U);
    const SolveStats st = nl->solve(ocp, x0.data());
    EXPECT_EQ(st.status, SolveStatus::IterationLimit) << to_string(st.status);
    EXPECT_LT(st.cost, Jc);
}

// On the reference OCP from the nominal state nlopt (SLSQP) and sqp agree. From
// zero inputs SLSQP finds another, lower local minimum (J = 484.58 against sqp's
// 485.10, 2.5 apart in the inputs), so it starts from sqp's solution perturbed by up
// to 0.05 in every input, and must find its way back: a joint limit is active there.
TEST(NloptClimbing, AgreesWithSqpOnTheReferenceOcp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    auto sqp = make_optimizer("sqp", *m, ocp.stages);
    const SolveStats s = sqp->solve(ocp, x0.data());
    ASSERT_EQ(s.status, SolveStatus::Converged) << to_string(s.status);

    OptimizerOptions o = default_options("nlopt");
    o.max_iterations = 1000;
    o.nlopt.ftol_rel = 1e-15;
    o.kkt_tolerance = 1e-6;
    auto nl = make_optimizer("nlopt", *m, ocp.stages, &o);
    std::vector<double> U = sqp->inputs();
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> d(-0.05, 0.05);
    for (std::size_t i = 0; i < U.size(); ++i)
        U[i] = std::clamp(U[i] + d(rng), ocp.u_lower[i % m->nu], ocp.u_upper[i % m->nu]);
    nl->set_guess(sqp->states(), U);
    const SolveStats r = nl->solve(ocp, x0.data());
    EXPECT_EQ(r.status, SolveStatus::Converged) << to_string(r.status) << " kkt " << r.kkt;
    EXPECT_LT(r.kkt, 1e-5);
    for (std::size_t i = 0; i < sqp->inputs().size(); ++i)
        EXPECT_NEAR(nl->inputs()[i], sqp->inputs()[i], 1e-5) << i;
    EXPECT_NEAR(r.cost, s.cost, 1e-10 * std::fabs(s.cost));
    for (std::size_t i = 0; i < sqp->states().size(); ++i)
        EXPECT_NEAR(nl->states()[i], sqp->states()[i], 1e-5) << i;
}

// Closed loop on the grid wall (dt_ctrl 0.05), hold by hold, with L-BFGS: SLSQP
// climbs it too, but its dense subproblem over 240 inputs costs ~1 s per update here
// (a ten-minute test); see the README.
TEST(NloptClosedLoop, LbfgsClimbsTheGridWallHoldByHold) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.optimizer = "nlopt";
    OptimizerOptions oo = default_options("nlopt");
    oo.nlopt.algorithm = "lbfgs";
    o.optimizer_options = oo;
    o.dt_ctrl = 0.05;
    const ClimbResult r = climb::solver::climb(*m, grid_wall(), o);
    const ClimbMetrics& mt = r.metrics;
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_EQ(r.status, "climbed");
    EXPECT_TRUE(mt.climbed) << "best height " << mt.best_height;
    EXPECT_LT(mt.climb_time, o.time_limit);
    EXPECT_GE(mt.share_support_ge3, 0.85);
    EXPECT_GE(mt.support_min, 2);
    EXPECT_EQ(mt.downward_regrasps, 0);
    for (const auto& seq : mt.hold_sequence) EXPECT_GE(seq.size(), 4u) << "every limb climbs hold by hold";
}
