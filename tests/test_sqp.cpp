// rti and sqp: on a linear-quadratic problem whose optimum is computed
// independently (a dense solve), with active input bounds against the KKT
// conditions, and on the reference climbing OCP, where repeated RTI iterations
// must reach SQP's optimum; sqp along closed-loop climbs through escapes (every
// update converged), and a shifted warm start inside the joint limits.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "climbmpc/model.h"
#include "lq_problem.h"
#include "reference_scenario.h"
#include "solver/closed_loop.h"
#include "solver/optimizer.h"
#include "solver/sqp.h"

using namespace climb::solver;
using namespace climb::test_lq;
using namespace climb::test_scenario;

class SqpLinearQuadratic : public testing::TestWithParam<const char*> {};

TEST_P(SqpLinearQuadratic, ReachesTheKnownOptimum) {
    const climb_model m = lq_model();
    const int N = 10;
    const Ocp ocp = lq_ocp(m, N, 100.0);  // bounds far away
    OptimizerOptions o = default_options(GetParam());
    Sqp<2, 2> solver(m, N, o, GetParam());
    const double x0[2] = {0.2, 0.3};
    SolveStats st;
    for (int update = 0; update < 20; ++update) st = solver.solve(ocp, x0);  // RTI: one step per update
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status);

    Eigen::VectorXd g;
    Eigen::MatrixXd H;
    const Eigen::Vector2d x0v(x0[0], x0[1]);
    quadratic_model([&](const Eigen::VectorXd& U) { return lq_objective(ocp.p, x0v, U, N, ocp.stage_length()); },
                    2 * N, g, H);
    const Eigen::VectorXd U_opt = H.ldlt().solve(-g);
    for (int i = 0; i < 2 * N; ++i) EXPECT_NEAR(solver.inputs()[i], U_opt[i], 1e-6) << i;
    EXPECT_NEAR(st.cost, lq_objective(ocp.p, x0v, U_opt, N, ocp.stage_length()), 1e-9);
}

// Both QP methods: the warm-started active set (default) and the interior point
// it falls back to (active_set_passes = 0: the interior point alone).
void expect_active_bounds_satisfy_kkt(const char* name, int active_set_passes) {
    const climb_model m = lq_model();
    const int N = 10;
    const double bound = 0.4;  // the unconstrained optimum wants |u| > 1 at first
    const Ocp ocp = lq_ocp(m, N, bound);
    OptimizerOptions options = default_options(name);
    options.sqp.qp_active_set_passes = active_set_passes;
    Sqp<2, 2> solver(m, N, options, name);
    const double x0[2] = {-0.5, 0.8};
    SolveStats st;
    for (int update = 0; update < 30; ++update) st = solver.solve(ocp, x0);
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status);

    expect_box_kkt(ocp, x0, solver.inputs(), N, bound);
}

TEST_P(SqpLinearQuadratic, ActiveInputBoundsSatisfyKkt) { expect_active_bounds_satisfy_kkt(GetParam(), 10); }

TEST_P(SqpLinearQuadratic, ActiveInputBoundsSatisfyKktWithTheInteriorPointAlone) {
    expect_active_bounds_satisfy_kkt(GetParam(), 0);
}

INSTANTIATE_TEST_SUITE_P(Optimizers, SqpLinearQuadratic, testing::Values("rti", "sqp"));

TEST(SqpClimbing, RepeatedRtiReachesSqpOptimumOnTheReferenceOcp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);

    auto sqp = make_optimizer("sqp", *m, ocp.stages);
    const SolveStats s = sqp->solve(ocp, x0.data());
    ASSERT_EQ(s.status, SolveStatus::Converged) << to_string(s.status) << " kkt " << s.kkt;

    auto rti = make_optimizer("rti", *m, ocp.stages);
    SolveStats r;
    for (int update = 0; update < 400 && r.status != SolveStatus::Converged; ++update) r = rti->solve(ocp, x0.data());
    ASSERT_EQ(r.status, SolveStatus::Converged) << to_string(r.status) << " kkt " << r.kkt;
    for (std::size_t i = 0; i < sqp->inputs().size(); ++i) EXPECT_NEAR(rti->inputs()[i], sqp->inputs()[i], 1e-5) << i;
    EXPECT_NEAR(r.cost, s.cost, 1e-8 * std::fabs(s.cost));
}

// The closed loop solves a copy of the OCP without the holds no mask admits
// (copy_admitted_holds): the generated sums skip such a hold, so the plans must be
// the same to the last bit, and the copy must really be shorter.
TEST(SqpClimbing, AdmittedHoldsAloneGiveTheSamePlanBitForBit) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    Ocp full = climbing_ocp(*m);
    const int n = full.n_holds();
    ASSERT_GT(n, 4);
    for (int j = 0; j < n; j += 3) full.holds[j * CLIMB_HOLD_STRIDE + 3] = 0.0;  // a third admitted by no tip
    full.holds[1 * CLIMB_HOLD_STRIDE + 3] = 2.0;                                 // one by a single tip
    Ocp admitted;
    copy_admitted_holds(full, admitted);
    EXPECT_EQ(admitted.n_holds(), n - (n + 2) / 3);
    EXPECT_EQ(admitted.p, full.p);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    for (const char* name : {"rti", "sqp"}) {
        auto a = make_optimizer(name, *m, full.stages);
        auto b = make_optimizer(name, *m, full.stages);
        SolveStats sa, sb;
        for (int update = 0; update < 3; ++update) {
            sa = a->solve(full, x0.data());
            sb = b->solve(admitted, x0.data());
        }
        EXPECT_EQ(sa.cost, sb.cost) << name;
        EXPECT_EQ(sa.iterations, sb.iterations) << name;
        EXPECT_EQ(a->inputs(), b->inputs()) << name;
    }
}

// Without the final linearisation an RTI update whose residual before the step is
// below on_demand_kkt ends on that step: the same plan and the same cost (the line
// search's value is the linearisation's, bit for bit), the residual before the step
// reported, and one linearisation fewer.
TEST(SqpClimbing, RtiWithoutTheFinalLinearisationTakesTheSameStep) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const std::vector<double> x0(m->x_nominal, m->x_nominal + m->nx);
    auto warm = make_optimizer("rti", *m, ocp.stages);
    SolveStats w;
    for (int update = 0; update < 60; ++update) w = warm->solve(ocp, x0.data());
    ASSERT_LT(w.kkt, default_options("rti").sqp.on_demand_kkt) << "the plan is not settled: a harder case than meant";
    OptimizerOptions lazy = default_options("rti");
    lazy.sqp.final_linearisation = false;
    OptimizerOptions eager = default_options("rti");
    eager.sqp.final_linearisation = true;
    auto a = make_optimizer("rti", *m, ocp.stages, &lazy);
    auto b = make_optimizer("rti", *m, ocp.stages, &eager);
    a->set_guess(warm->states(), warm->inputs());
    b->set_guess(warm->states(), warm->inputs());
    const SolveStats sa = a->solve(ocp, x0.data()), sb = b->solve(ocp, x0.data());
    EXPECT_EQ(sa.iterations, 1);
    EXPECT_EQ(sb.iterations, 1);
    EXPECT_EQ(a->inputs(), b->inputs());
    EXPECT_EQ(a->states(), b->states());
    EXPECT_EQ(sa.cost, sb.cost);
    EXPECT_GE(sa.kkt, sb.kkt) << "the residual before the step, not after it";
}

// sqp along closed-loop climbs (dt_ctrl 0.05), over the stretches where it used to
// stop short of convergence: escapes from holds, where the exact Hessian (taken
// below a KKT residual of 0.1) is indefinite. Before its inertia correction each
// stretch had an update whose line search failed at every cut (the QP's step an
// ascent direction, d'Hd < 0), at t = 4.25, 9.5, 12.95 and 20.7 s in the order below
// (and the first one an update of over 150 iterations, crawling with the input block
// regularised by 100). The whole climbs of both walls and rules are measured in README.
struct ClimbStretch {
    const char* wall;
    const char* release;  // "patent" or "arbitrated"
    unsigned seed;   // > 0: start perturbed by 1e-3 rad
    double seconds;  // the stretch: from the start to here
};

void PrintTo(const ClimbStretch& s, std::ostream* os) {
    *os << s.wall << " " << s.release << " seed " << s.seed << ", "
        << s.seconds << " s";
}

class SqpAlongClimbs : public testing::TestWithParam<ClimbStretch> {};

TEST_P(SqpAlongClimbs, ConvergesAtEveryUpdate) {
    const ClimbStretch& s = GetParam();
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    ClimbOptions o;
    o.optimizer = "sqp";
    o.release = s.release;
    o.dt_ctrl = 0.05;
    o.time_limit = s.seconds;
    o.start_perturbation = s.seed ? 1e-3 : 0.0;
    o.seed = s.seed;
    o.record_trace = true;
    const ClimbResult r = climb::solver::climb(*m, std::string(s.wall) == "grid" ? grid_wall() : random60_wall(), o);
    ASSERT_GE(r.trace.size(), static_cast<std::size_t>(s.seconds / o.dt_ctrl) - 1);
    int not_converged = 0, most_iterations = 0;
    for (const ClimbTraceRow& row : r.trace) {
        most_iterations = std::max(most_iterations, row.iterations);
        if (std::string(row.status) == to_string(SolveStatus::Converged)) continue;
        if (++not_converged <= 5)
            ADD_FAILURE() << "t " << row.t << " s: " << row.status << ", KKT " << row.kkt << " after " << row.iterations
                          << " iterations";
    }
    EXPECT_EQ(not_converged, 0) << "of " << r.trace.size() << " updates";
    EXPECT_EQ(r.solver_failures, 0);
    EXPECT_LT(most_iterations, 150);  // the cap is 300; over whole climbs now at most 77
}

INSTANTIATE_TEST_SUITE_P(Escapes, SqpAlongClimbs,
                         testing::Values(ClimbStretch{"grid", "patent", 7, 6.0},
                                         ClimbStretch{"random60", "patent", 0, 10.0},
                                         ClimbStretch{"grid", "arbitrated", 0, 13.5},
                                         ClimbStretch{"random60", "arbitrated", 0, 21.0}),
                         [](const testing::TestParamInfo<ClimbStretch>& info) {
                             return std::string(info.param.wall) +
                                    "_" + std::string(info.param.release) + "_seed" +
                                    std::to_string(info.param.seed);
                         });

// A shifted warm start re-predicts the end state from the last input; it stays inside
// the joint limits (outside, the QP's pull back into the box was an ascent of the l1
// merit and the line search failed at every cut).
TEST(SqpClimbing, ShiftedWarmStartKeepsTheEndStateInsideTheJointLimits) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const Ocp ocp = climbing_ocp(*m);
    const int N = ocp.stages, nx = m->nx, nu = m->nu;
    ASSERT_TRUE(std::isfinite(ocp.x_upper[0]));
    std::vector<double> X, U(N * nu, 0.0);
    for (int k = 0; k <= N; ++k) X.insert(X.end(), m->x_nominal, m->x_nominal + nx);
    X[N * nx] = ocp.x_upper[0];   // the end state at the torso's upper limit ...
    U[(N - 1) * nu] = ocp.u_upper[0];  // ... and the last input pushing it further
    OptimizerOptions o = default_options("sqp");
    o.warm_start = WarmStart::Shift;
    o.max_iterations = 0;  // the warm start only
    auto sqp = make_optimizer("sqp", *m, N, &o);
    sqp->set_guess(X, U);
    sqp->solve(ocp, X.data());
    const std::vector<double>& shifted = sqp->states();
    EXPECT_NEAR(shifted[(N - 1) * nx], ocp.x_upper[0], 1e-12);  // moved one stage forward
    for (int i = 0; i < nx; ++i) {
        EXPECT_LE(shifted[N * nx + i], ocp.x_upper[i]) << i;
        EXPECT_GE(shifted[N * nx + i], ocp.x_lower[i]) << i;
    }
    EXPECT_EQ(shifted[N * nx], ocp.x_upper[0]);  // clamped, where the step alone leaves the box

    o.max_iterations = default_options("sqp").max_iterations;
    auto converged = make_optimizer("sqp", *m, N, &o);
    converged->set_guess(X, U);
    const SolveStats st = converged->solve(ocp, X.data());
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status) << " kkt " << st.kkt;
}
