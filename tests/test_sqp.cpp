// rti and sqp: on a linear-quadratic problem whose optimum is computed
// independently (a dense solve), with active input bounds against the KKT
// conditions, and on the reference climbing OCP, where repeated RTI iterations
// must reach SQP's optimum.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>

#include "climbmpc/model.h"
#include "lq_problem.h"
#include "reference_scenario.h"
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
