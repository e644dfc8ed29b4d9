// Every generated first and second derivative, for every generated robot,
// against central finite differences of the generated values: 1,000 random
// states and inputs per robot and wall (1, 20, 200 holds; all-limb and mixed
// masks). First derivatives to 1e-6, second to 1e-4, relative to the
// derivative's scale (see relative_error).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <functional>
#include <string>

#include "climbmpc/model.h"
#include "model_sampling.h"

using climbtest::Masks;
using climbtest::relative_error;
using climbtest::Sample;
using Vec = std::vector<double>;

namespace {

constexpr int kSamples = 1000;
constexpr double kFirst = 1e-6, kSecond = 1e-4;

// Column-major Jacobian of f: R^n -> R^m by central differences.
Vec fd_jacobian(const std::function<Vec(const Vec&)>& f, const Vec& z, int m, double step) {
    const int n = static_cast<int>(z.size());
    Vec J(static_cast<std::size_t>(m) * n);
    Vec zp = z, zm = z;
    for (int c = 0; c < n; ++c) {
        const double h = step * std::max(1.0, std::fabs(z[c]));
        zp[c] = z[c] + h;
        zm[c] = z[c] - h;
        const Vec fp = f(zp), fm = f(zm);
        for (int r = 0; r < m; ++r) J[r + static_cast<std::size_t>(m) * c] = (fp[r] - fm[r]) / (2 * h);
        zp[c] = zm[c] = z[c];
    }
    return J;
}

Vec join(const Vec& a, const Vec& b) {
    Vec z = a;
    z.insert(z.end(), b.begin(), b.end());
    return z;
}

double min_eigenvalue(const Vec& H, int n) {
    const Eigen::Map<const Eigen::MatrixXd> M(H.data(), n, n);
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff();
}

bool symmetric(const Vec& H, int n) {
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < r; ++c)
            if (H[r + n * c] != H[c + n * r]) return false;
    return true;
}

struct Case {
    const climb_model* model;
    int n_holds;
    Masks masks;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.model->name << ", " << c.n_holds << " holds, " << (c.masks == Masks::AllLimbs ? "all-limb" : "mixed") << " masks";
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
    return std::string(info.param.model->name) + "_" + std::to_string(info.param.n_holds) + "holds_" +
           (info.param.masks == Masks::AllLimbs ? "all" : "mixed");
}

std::vector<Case> cases() {
    std::vector<Case> v;
    for (const climb_model* m : climbtest::all_models())
        for (int n : {1, 20, 200})
            for (Masks k : {Masks::AllLimbs, Masks::Mixed}) v.push_back({m, n, k});
    return v;
}

class GeneratedDerivatives : public testing::TestWithParam<Case> {
protected:
    const climb_model& m = *GetParam().model;
    int nx = m.nx, nu = m.nu, nz = m.nx + m.nu, nt = m.ntips;

    void SetUp() override { ASSERT_NE(GetParam().model, nullptr); }

    template <class Check>
    void for_samples(Check check) {
        climbtest::Sampler sampler(m, 12345u + static_cast<unsigned>(GetParam().n_holds));
        for (int i = 0; i < kSamples; ++i) {
            const Sample s = sampler.draw(GetParam().n_holds, GetParam().masks);
            check(s);
            if (HasFailure()) {
                ADD_FAILURE() << "at sample " << i;
                return;
            }
        }
    }
};

TEST_P(GeneratedDerivatives, Kinematics) {
    for_samples([&](const Sample& s) {
        auto tips = [&](const Vec& x) { Vec t(2 * nt); m.tips(x.data(), t.data()); return t; };
        Vec J(2 * nt * nx);
        m.tips_jac(s.x.data(), J.data());
        EXPECT_LT(relative_error(J, fd_jacobian(tips, s.x, 2 * nt, 1e-6)), kFirst);

        Vec R((nt + 1) * nx);
        m.vy_rows(s.x.data(), R.data());
        for (int k = 0; k < nt; ++k)
            for (int c = 0; c < nx; ++c) EXPECT_EQ(R[k + (nt + 1) * c], J[2 * k + 1 + 2 * nt * c]);
        for (int c = 0; c < nx; ++c) EXPECT_EQ(R[nt + (nt + 1) * c], c == m.nq - 1 ? 1.0 : 0.0);

        Vec pts(2 * (m.nlinks + 1)), t = tips(s.x);
        m.link_points(s.x.data(), pts.data());
        auto points = [&](const Vec& x) { Vec q(2 * (m.nlinks + 1)); m.link_points(x.data(), q.data()); return q; };
        Vec Jp(2 * (m.nlinks + 1) * nx);
        m.link_points_jac(s.x.data(), Jp.data());
        EXPECT_LT(relative_error(Jp, fd_jacobian(points, s.x, 2 * (m.nlinks + 1), 1e-6)), kFirst);
        EXPECT_EQ(pts[0], s.x[m.nlinks]);
        EXPECT_EQ(pts[1], s.x[m.nlinks + 1]);
        for (int k = 0; k < nt; ++k) {
            EXPECT_EQ(pts[2 * (m.tip_link[k] + 1)], t[2 * k]);
            EXPECT_EQ(pts[2 * (m.tip_link[k] + 1) + 1], t[2 * k + 1]);
        }
    });
}

TEST_P(GeneratedDerivatives, DynamicsAndDiscreteStep) {
    const double h = 0.05;
    for_samples([&](const Sample& s) {
        const Vec z = join(s.x, s.u);
        auto dyn = [&](const Vec& zz) { Vec f(nx); m.dyn(zz.data(), zz.data() + nx, f.data()); return f; };
        auto step = [&](const Vec& zz) { Vec xn(nx); m.step(zz.data(), zz.data() + nx, h, xn.data()); return xn; };

        Vec f(nx), fx(nx * nx), fu(nx * nu);
        m.dyn_jac(s.x.data(), s.u.data(), f.data(), fx.data(), fu.data());
        EXPECT_EQ(f, dyn(z));
        const Vec fd = fd_jacobian(dyn, z, nx, 1e-6);
        EXPECT_LT(relative_error(join(fx, fu), fd), kFirst);

        Vec xn(nx), A(nx * nx), B(nx * nu);
        m.step_sens(s.x.data(), s.u.data(), h, xn.data(), A.data(), B.data());
        EXPECT_EQ(xn, step(z));
        EXPECT_LT(relative_error(join(A, B), fd_jacobian(step, z, nx, 1e-6)), kFirst);
    });
}

TEST_P(GeneratedDerivatives, StageCost) {
    for_samples([&](const Sample& s) {
        const Vec z = join(s.x, s.u);
        auto cost = [&](const Vec& zz) {
            double l;
            m.stage_cost(zz.data(), zz.data() + nx, s.p.data(), s.holds.data(), s.n_holds, &l);
            return Vec{l};
        };
        auto grad = [&](const Vec& zz) {
            double l;
            Vec g(nz);
            m.stage_cost_grad(zz.data(), zz.data() + nx, s.p.data(), s.holds.data(), s.n_holds, &l, g.data());
            return g;
        };
        double l, lh, lt;
        Vec g(nz), gh(nz), H(nz * nz), gt(nz), Ht(nz * nz);
        m.stage_cost_grad(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &l, g.data());
        m.stage_cost_hess(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &lh, gh.data(), H.data());
        m.stage_cost_hess_tipspace(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &lt, gt.data(), Ht.data());
        EXPECT_DOUBLE_EQ(l, cost(z)[0]);
        EXPECT_DOUBLE_EQ(lh, l);
        EXPECT_DOUBLE_EQ(lt, l);
        EXPECT_LT(relative_error(gh, g), 1e-14);
        EXPECT_LT(relative_error(gt, g), 1e-14);

        EXPECT_LT(relative_error(g, fd_jacobian(cost, z, 1, 1e-6)), kFirst);
        EXPECT_LT(relative_error(H, fd_jacobian(grad, z, nz, 1e-5)), kSecond);
        EXPECT_TRUE(symmetric(H, nz));

        // The tip-space Hessian: symmetric, PSD, 2 Su on the input diagonal.
        EXPECT_TRUE(symmetric(Ht, nz));
        const double scale = *std::max_element(Ht.begin(), Ht.end());
        EXPECT_GE(min_eigenvalue(Ht, nz), -1e-10 * std::max(1.0, scale));
        for (int i = 0; i < nu; ++i) EXPECT_EQ(Ht[(nx + i) * (nz + 1)], 2 * s.p[m.p_su + i]);
    });
}

TEST_P(GeneratedDerivatives, TerminalCost) {
    for_samples([&](const Sample& s) {
        auto cost = [&](const Vec& x) {
            double phi;
            m.terminal_cost(x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi);
            return Vec{phi};
        };
        auto grad = [&](const Vec& x) {
            double phi;
            Vec g(nx), H(nx * nx);
            m.terminal_cost_hess(x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi, g.data(), H.data());
            return g;
        };
        double phi, phit;
        Vec g(nx), H(nx * nx), gt(nx), Ht(nx * nx);
        m.terminal_cost_hess(s.x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi, g.data(), H.data());
        m.terminal_cost_hess_tipspace(s.x.data(), s.p.data(), s.holds.data(), s.n_holds, &phit, gt.data(), Ht.data());
        EXPECT_DOUBLE_EQ(phi, cost(s.x)[0]);
        EXPECT_DOUBLE_EQ(phit, phi);
        EXPECT_LT(relative_error(gt, g), 1e-14);
        EXPECT_LT(relative_error(g, fd_jacobian(cost, s.x, 1, 1e-6)), kFirst);
        EXPECT_LT(relative_error(H, fd_jacobian(grad, s.x, nx, 1e-5)), kSecond);
        EXPECT_TRUE(symmetric(Ht, nx));
        const double scale = *std::max_element(Ht.begin(), Ht.end());
        EXPECT_GE(min_eigenvalue(Ht, nx), -1e-10 * std::max(1.0, scale));
    });
}

TEST_P(GeneratedDerivatives, Hamiltonian) {
    for_samples([&](const Sample& s) {
        // H = l + lambda' f, from the generated l and f
        auto ham = [&](const Vec& z) {
            double l;
            Vec f(nx);
            m.stage_cost(z.data(), z.data() + nx, s.p.data(), s.holds.data(), s.n_holds, &l);
            m.dyn(z.data(), z.data() + nx, f.data());
            for (int i = 0; i < nx; ++i) l += s.lambda[i] * f[i];
            return Vec{l};
        };
        Vec Hx(nx), Hu(nu);
        m.hamiltonian_grad(s.x.data(), s.u.data(), s.lambda.data(), s.p.data(), s.holds.data(), s.n_holds,
                           Hx.data(), Hu.data());
        EXPECT_LT(relative_error(join(Hx, Hu), fd_jacobian(ham, join(s.x, s.u), 1, 1e-6)), kFirst);
    });
}

INSTANTIATE_TEST_SUITE_P(AllRobots, GeneratedDerivatives, testing::ValuesIn(cases()), case_name);

// The discrete step against the exact flow of each dynamics model.
TEST(GeneratedStep, KinematicStepIsTheExactFlow) {
    for (const climb_model* m : climbtest::all_models()) {
        // A predicted-Qh model integrates z' = -v_k,y(x, u) by RK4: tests/test_qh_predicted.cpp.
        if (m->dynamics != CLIMB_DYNAMICS_KINEMATIC || m->x_qh >= 0) continue;
        climbtest::Sampler sampler(*m, 7);
        for (int i = 0; i < 100; ++i) {
            const Sample s = sampler.draw(1, Masks::AllLimbs);
            Vec xn(m->nx), A(m->nx * m->nx), B(m->nx * m->nu);
            m->step_sens(s.x.data(), s.u.data(), 0.05, xn.data(), A.data(), B.data());
            for (int r = 0; r < m->nx; ++r) {
                EXPECT_EQ(xn[r], s.x[r] + 0.05 * s.u[r]) << m->name;
                for (int c = 0; c < m->nx; ++c) EXPECT_EQ(A[r + m->nx * c], r == c ? 1.0 : 0.0);
                for (int c = 0; c < m->nu; ++c) EXPECT_EQ(B[r + m->nx * c], r == c ? 0.05 : 0.0);
            }
        }
    }
}

TEST(GeneratedStep, ActuatorLagStepMatchesTheAnalyticSolution) {
    const climb_model* m = climb_model_find("patent10_lag");
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->dynamics, CLIMB_DYNAMICS_ACTUATOR_LAG);
    const double tau = 0.05;  // as in codegen/robots/patent10_lag.yaml
    climbtest::Sampler sampler(*m, 11);
    for (int i = 0; i < 100; ++i) {
        const Sample s = sampler.draw(1, Masks::AllLimbs);
        for (double h : {0.01, 0.05}) {
            Vec xn(m->nx);
            m->step(s.x.data(), s.u.data(), h, xn.data());
            const double e = std::exp(-h / tau);
            for (int j = 0; j < m->nq; ++j) {
                const double v0 = s.x[m->nq + j], u = s.u[j];
                const double q = s.x[j] + u * h + (v0 - u) * tau * (1 - e);
                const double v = u + (v0 - u) * e;
                // RK4 error per step ~ (h / tau)^5 / 120 relative to the transient
                const double tol = h <= 0.01 ? 5e-7 : 2e-3;
                EXPECT_NEAR(xn[j], q, tol * tau * std::fabs(v0 - u) + 1e-15);
                EXPECT_NEAR(xn[m->nq + j], v, tol * std::fabs(v0 - u) + 1e-15);
            }
        }
    }
}

}  // namespace
