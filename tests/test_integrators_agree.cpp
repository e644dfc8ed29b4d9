// The two prediction integrators on the same stages: the state maps agree to
// 1e-10 (both are exact or nearly so for these models), costs, gradients and
// Hessians to the error of discrete's Simpson rule, which shrinks as h^4.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "climbmpc/model.h"
#include "solver/integrator_cvodes.h"
#include "solver/integrator_discrete.h"

using namespace climb::solver;

namespace {

double max_rel(const std::vector<double>& a, const std::vector<double>& b) {
    double err = 0, scale = 1;
    for (std::size_t i = 0; i < a.size(); ++i) {
        err = std::max(err, std::fabs(a[i] - b[i]));
        scale = std::max(scale, std::fabs(b[i]));
    }
    return err / scale;
}

}  // namespace

TEST(IntegratorsAgree, DiscreteAndCvodesOnPatent10) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> d(-1, 1);
    std::vector<double> x(m->x_nominal, m->x_nominal + m->nx), u(m->nu), p(m->np, 1.0), holds;
    for (int i = 0; i < m->nlinks; ++i) x[i] += 0.2 * d(rng);
    for (double& v : u) v = 0.5 * d(rng);
    p[m->p_sigma] = 100;
    for (int j = 0; j < 14; ++j)
        for (double hx : {-0.6, -0.3, 0.0, 0.3, 0.6}) holds.insert(holds.end(), {hx, 0.3 * j, 0.8, 15.0});

    DiscreteIntegrator discrete(*m);
    CvodesIntegrator cvodes(*m);
    for (Hessian kind : {Hessian::Exact, Hessian::TipSpace}) {
        double previous_cost_error = 0;
        for (double h : {0.05, 0.025}) {
            const StageData data{m, p.data(), holds.data(), static_cast<int>(holds.size() / 4), h};
            StageResult a, b;
            a.resize(*m);
            b.resize(*m);
            discrete.stage(data, x.data(), u.data(), kind, true, a);
            cvodes.stage(data, x.data(), u.data(), kind, b);
            EXPECT_LT(max_rel(a.x_next, b.x_next), 1e-10);
            EXPECT_LT(max_rel(a.A, b.A), 1e-10);
            EXPECT_LT(max_rel(a.B, b.B), 1e-10);
            const double cost_error = std::fabs(a.cost - b.cost) / std::fabs(b.cost);
            EXPECT_LT(cost_error, 1e-4) << "h " << h;
            EXPECT_LT(max_rel(a.grad, b.grad), 1e-3) << "h " << h;
            // The tip-space Hessian clamps each tip's well curvature at zero: a kink in
            // the integrand wherever an eigenvalue changes sign, which Simpson's rule
            // resolves only to O(h^1.5) (0.5% at h = 0.05 here); the exact one is smooth.
            EXPECT_LT(max_rel(a.hess, b.hess), kind == Hessian::Exact ? 1e-3 : 1e-2) << "h " << h;
            // Simpson's error is O(h^5) per stage: halving h divides it by about 32.
            if (previous_cost_error > 0) {
                EXPECT_LT(cost_error, previous_cost_error / 8) << "h " << h;
            }
            previous_cost_error = cost_error;
        }
    }
}
