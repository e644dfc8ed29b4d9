// rti and sqp: on a linear-quadratic problem whose optimum is computed
// independently (a dense solve), with active input bounds against the KKT
// conditions, and on the reference climbing OCP, where repeated RTI iterations
// must reach SQP's optimum.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>

#include "climbmpc/model.h"
#include "solver/optimizer.h"
#include "solver/sqp.h"

using namespace climb::solver;

namespace {

// A two-state kinematic model, x' = u, with the cost
//   l = 1/2 (x - r)' W (x - r) + sum_i Su_i u_i^2,  Phi = 1/2 wN |x - r|^2,
// r = (p[0], p[1]), W = diag(p[2], p[3]), Su = (p[4], p[5]), wN = p[6].
constexpr int kNx = 2;
void lq_step(const double* x, const double* u, double h, double* xn) {
    for (int i = 0; i < kNx; ++i) xn[i] = x[i] + h * u[i];
}
void lq_step_sens(const double* x, const double* u, double h, double* xn, double* A, double* B) {
    lq_step(x, u, h, xn);
    for (int i = 0; i < kNx * kNx; ++i) A[i] = B[i] = 0.0;
    for (int i = 0; i < kNx; ++i) {
        A[i * (kNx + 1)] = 1.0;
        B[i * (kNx + 1)] = h;
    }
}
void lq_cost(const double* x, const double* u, const double* p, const double*, int, double* l) {
    *l = 0;
    for (int i = 0; i < kNx; ++i) *l += 0.5 * p[2 + i] * (x[i] - p[i]) * (x[i] - p[i]) + p[4 + i] * u[i] * u[i];
}
void lq_cost_hess(const double* x, const double* u, const double* p, const double* h, int n, double* l, double* g,
                  double* H) {
    lq_cost(x, u, p, h, n, l);
    const int nz = 2 * kNx;
    for (int i = 0; i < nz * nz; ++i) H[i] = 0.0;
    for (int i = 0; i < kNx; ++i) {
        g[i] = p[2 + i] * (x[i] - p[i]);
        g[kNx + i] = 2 * p[4 + i] * u[i];
        H[i * (nz + 1)] = p[2 + i];
        H[(kNx + i) * (nz + 1)] = 2 * p[4 + i];
    }
}
void lq_terminal(const double* x, const double* p, const double*, int, double* phi) {
    *phi = 0;
    for (int i = 0; i < kNx; ++i) *phi += 0.5 * p[6] * (x[i] - p[i]) * (x[i] - p[i]);
}
void lq_terminal_hess(const double* x, const double* p, const double* h, int n, double* phi, double* g, double* H) {
    lq_terminal(x, p, h, n, phi);
    for (int i = 0; i < kNx * kNx; ++i) H[i] = 0.0;
    for (int i = 0; i < kNx; ++i) {
        g[i] = p[6] * (x[i] - p[i]);
        H[i * (kNx + 1)] = p[6];
    }
}

climb_model lq_model() {
    climb_model m{};
    m.name = "lq";
    m.nx = m.nu = m.nq = kNx;
    m.np = 7;
    m.step = lq_step;
    m.step_sens = lq_step_sens;
    m.stage_cost = lq_cost;
    m.stage_cost_hess = m.stage_cost_hess_tipspace = lq_cost_hess;
    m.terminal_cost = lq_terminal;
    m.terminal_cost_hess = m.terminal_cost_hess_tipspace = lq_terminal_hess;
    return m;
}

// The same objective written independently: exact stage integrals of the
// quadratic along x + t u, as a function of the stacked inputs.
double lq_objective(const std::vector<double>& p, const Eigen::Vector2d& x0, const Eigen::VectorXd& U, int N, double h) {
    Eigen::Vector2d x = x0;
    const Eigen::Vector2d r(p[0], p[1]);
    double J = 0;
    for (int k = 0; k < N; ++k) {
        const Eigen::Vector2d u = U.segment<2>(2 * k), e = x - r;
        for (int i = 0; i < 2; ++i)
            J += 0.5 * p[2 + i] * (h * e[i] * e[i] + h * h * e[i] * u[i] + h * h * h / 3 * u[i] * u[i]) +
                 h * p[4 + i] * u[i] * u[i];
        x += h * u;
    }
    return J + 0.5 * p[6] * (x - r).squaredNorm();
}

// Gradient and Hessian of a quadratic by central differences (exact up to rounding).
void quadratic_model(const std::function<double(const Eigen::VectorXd&)>& f, int n, Eigen::VectorXd& g,
                     Eigen::MatrixXd& H) {
    const double e = 1e-2;
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    g.resize(n);
    H.resize(n, n);
    for (int i = 0; i < n; ++i) {
        Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i) * e;
        g[i] = (f(z + ei) - f(z - ei)) / (2 * e);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd ej = Eigen::VectorXd::Unit(n, j) * e;
            H(i, j) = (f(z + ei + ej) - f(z + ei - ej) - f(z - ei + ej) + f(z - ei - ej)) / (4 * e * e);
        }
    }
}

Ocp lq_ocp(const climb_model& m, int N, double bound) {
    Ocp ocp;
    ocp.model = &m;
    ocp.stages = N;
    ocp.horizon = 1.0;
    ocp.p = {1.0, -0.5, 4.0, 2.0, 0.05, 0.1, 3.0};
    ocp.u_lower.assign(2, -bound);
    ocp.u_upper.assign(2, bound);
    ocp.x_lower.assign(2, -INFINITY);
    ocp.x_upper.assign(2, INFINITY);
    return ocp;
}

}  // namespace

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
    options.qp_active_set_passes = active_set_passes;
    Sqp<2, 2> solver(m, N, options, name);
    const double x0[2] = {-0.5, 0.8};
    SolveStats st;
    for (int update = 0; update < 30; ++update) st = solver.solve(ocp, x0);
    EXPECT_EQ(st.status, SolveStatus::Converged) << to_string(st.status);

    const Eigen::Vector2d x0v(x0[0], x0[1]);
    const Eigen::VectorXd U = Eigen::Map<const Eigen::VectorXd>(solver.inputs().data(), 2 * N);
    // KKT of min J(U), -b <= U <= b, from the independent objective:
    // interior components have zero gradient, bound components push outwards.
    const auto J = [&](const Eigen::VectorXd& V) { return lq_objective(ocp.p, x0v, V, N, ocp.stage_length()); };
    int active = 0;
    for (int i = 0; i < 2 * N; ++i) {
        const double e = 1e-6;
        Eigen::VectorXd up = U, dn = U;
        up[i] += e;
        dn[i] -= e;
        const double gi = (J(up) - J(dn)) / (2 * e);
        EXPECT_LE(std::fabs(U[i]), bound + 1e-9);
        if (U[i] > bound - 1e-6) {
            ++active;
            EXPECT_LE(gi, 1e-6) << i;
        } else if (U[i] < -bound + 1e-6) {
            ++active;
            EXPECT_GE(gi, -1e-6) << i;
        } else {
            EXPECT_NEAR(gi, 0.0, 1e-6) << i;
        }
    }
    EXPECT_GE(active, 2) << "the test must have active bounds";
}

TEST_P(SqpLinearQuadratic, ActiveInputBoundsSatisfyKkt) { expect_active_bounds_satisfy_kkt(GetParam(), 10); }

TEST_P(SqpLinearQuadratic, ActiveInputBoundsSatisfyKktWithTheInteriorPointAlone) {
    expect_active_bounds_satisfy_kkt(GetParam(), 0);
}

INSTANTIATE_TEST_SUITE_P(Optimizers, SqpLinearQuadratic, testing::Values("rti", "sqp"));

TEST(SqpClimbing, RepeatedRtiReachesSqpOptimumOnTheReferenceOcp) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    Ocp ocp = reference_ocp(*m);
    for (int k = 0; k <= m->ntips; ++k) {
        ocp.p[m->p_qh + k] = 0.3 + 0.1 * k;
        ocp.p[m->p_sh + k] = 10.0;
    }
    for (int k = 0; k < m->ntips; ++k) ocp.p[m->p_sm + k] = ocp.p[m->p_smf + k] = 1.0;
    for (int i = 0; i < m->nu; ++i) ocp.p[m->p_su + i] = 1.0;
    for (double x : {-0.6, -0.3, 0.0, 0.3, 0.6})  // the grid wall of spec section 6
        for (int j = 0; j < 14; ++j) ocp.holds.insert(ocp.holds.end(), {x, 0.3 * j, 0.8, 15.0});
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
