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

// A stage of the grid wall's OCP: the nominal pose perturbed, random inputs, the
// reference parameters (every weight 1, sigma 100), the grid's 70 holds for every tip.
struct GridStage {
    std::vector<double> x, u, p, holds;
};

GridStage grid_stage(const climb_model& m, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> d(-1, 1);
    GridStage c{std::vector<double>(m.x_nominal, m.x_nominal + m.nx), std::vector<double>(m.nu),
                std::vector<double>(m.np, 1.0), {}};
    for (int i = 0; i < m.nlinks; ++i) c.x[i] += 0.2 * d(rng);
    for (double& v : c.u) v = 0.5 * d(rng);
    c.p[m.p_sigma] = 100;
    for (int j = 0; j < 14; ++j)
        for (double hx : {-0.6, -0.3, 0.0, 0.3, 0.6}) c.holds.insert(c.holds.end(), {hx, 0.3 * j, 0.8, 15.0});
    return c;
}

}  // namespace

TEST(IntegratorsAgree, DiscreteAndCvodesOnPatent10) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const GridStage c = grid_stage(*m, 5);
    const std::vector<double>&x = c.x, &u = c.u, &p = c.p, &holds = c.holds;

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

// Each quadrature rule of the discrete integrator against CVODES' integral of the
// same stage: the state map and its sensitivities are the rule's business not at all
// (1e-10 whatever the rule), and the cost's error falls with h as the rule's order
// says: Gauss-Legendre's two nodes as Simpson's three (O(h^5) per stage, so relative
// to the stage's cost O(h^4): x16 when h halves, at least x8 here), the rectangle
// rule's one node O(h^2), relative O(h) (x2: at least x1.8). Measured: 1.9e-8,
// 1.3e-8 and 1.6e-4 at h = 0.05.
// The gradient and Hessian follow the cost, to the rule's error.
TEST(IntegratorsAgree, EveryQuadratureRuleHasItsOrder) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const GridStage c = grid_stage(*m, 7);
    const std::vector<double>&x = c.x, &u = c.u, &p = c.p, &holds = c.holds;
    DiscreteIntegrator discrete(*m);
    CvodesIntegrator cvodes(*m);
    struct Rule {
        Quadrature q;
        double at_005;   // relative cost error allowed at h = 0.05
        double falls_by; // at least, when h halves
    };
    for (const Rule& rule : {Rule{Quadrature::Simpson, 1e-4, 8}, Rule{Quadrature::Gauss2, 1e-4, 8},
                             Rule{Quadrature::Rectangle, 1e-3, 1.8}}) {
        SCOPED_TRACE(to_string(rule.q));
        double previous = 0;
        for (double h : {0.05, 0.025}) {
            StageData data{m, p.data(), holds.data(), static_cast<int>(holds.size() / 4), h};
            data.quadrature = rule.q;
            StageResult a, b, v;
            a.resize(*m);
            b.resize(*m);
            v.resize(*m);
            discrete.stage(data, x.data(), u.data(), Hessian::Exact, true, a);
            discrete.stage(data, x.data(), u.data(), Hessian::Exact, false, v);  // the line search's value
            cvodes.stage(data, x.data(), u.data(), Hessian::Exact, b);
            EXPECT_LT(max_rel(a.x_next, b.x_next), 1e-10);
            EXPECT_LT(max_rel(v.x_next, b.x_next), 1e-10);
            EXPECT_LT(max_rel(a.A, b.A), 1e-10);
            EXPECT_LT(max_rel(a.B, b.B), 1e-10);
            EXPECT_EQ(a.cost, v.cost) << "the value alone and with derivatives must be one cost";
            const double error = std::fabs(a.cost - b.cost) / std::fabs(b.cost);
            EXPECT_GT(error, 0.0);
            if (h == 0.05) {
                EXPECT_LT(error, rule.at_005);
            }
            if (rule.q != Quadrature::Rectangle) {  // its one node at tau = 0 has no well curvature in u
                EXPECT_LT(max_rel(a.grad, b.grad), 1e-3) << "h " << h;
                EXPECT_LT(max_rel(a.hess, b.hess), 1e-3) << "h " << h;
            }
            // Every rule's gradient is the derivative of its own cost (central differences
            // of the value alone), and its Hessian that of its gradient.
            const int nz = m->nx + m->nu;
            std::vector<double> zx = x, zu = u;
            StageResult plus, minus;
            plus.resize(*m);
            minus.resize(*m);
            double worst = 0, worst_h = 0;
            for (int i = 0; i < nz; ++i) {
                double& zi = i < m->nx ? zx[i] : zu[i - m->nx];
                const double keep = zi, e = 1e-6;
                zi = keep + e;
                discrete.stage(data, zx.data(), zu.data(), Hessian::Exact, true, plus);
                zi = keep - e;
                discrete.stage(data, zx.data(), zu.data(), Hessian::Exact, true, minus);
                zi = keep;
                worst = std::max(worst, std::fabs((plus.cost - minus.cost) / (2 * e) - a.grad[i]));
                for (int r = 0; r < nz; ++r)
                    worst_h = std::max(worst_h, std::fabs((plus.grad[r] - minus.grad[r]) / (2 * e) - a.hess[i * nz + r]));
            }
            EXPECT_LT(worst, 1e-6) << "h " << h;
            EXPECT_LT(worst_h, 1e-5) << "h " << h;
            if (previous > 0) {
                EXPECT_LT(error, previous / rule.falls_by) << "h " << h;
            }
            previous = error;
        }
    }
}
