// The `cvodes` prediction integrator (solver/integrator_cvodes.h) against the exact flow
// of the shipped robots (x + t u for the kinematic ones, the closed-form actuator lag for
// patent10_lag) and high-accuracy composite Simpson quadratures along that flow; the
// gradient and the exact Hessian also against central differences of the integrator itself.
#include "solver/integrator_cvodes.h"
#include "solver/integrator_discrete.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "model_sampling.h"

namespace {

using climb::solver::CvodesIntegrator;
using climb::solver::Hessian;
using climb::solver::StageData;
using climb::solver::StageResult;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const char* const kRobots[] = {"patent10", "quad8", "patent10_lag"};

const climb_model& robot(const char* name) {
    const climb_model* m = climb_model_find(name);
    if (!m) throw std::runtime_error(std::string("no generated robot ") + name);
    return *m;
}

// The lag time constant, read off the model's own dynamics: vdot = (u - v) / tau.
double lag_tau(const climb_model& m) {
    std::vector<double> x(m.nx, 0.0), u(m.nu, 1.0), xd(m.nx);
    m.dyn(x.data(), u.data(), xd.data());
    return 1.0 / xd[m.nq];
}

// The exact flow x(t) and Sx(t) = [dx(t)/dx0, dx(t)/du] (nx x nz).
void exact_flow(const climb_model& m, const double* x0, const double* u, double t, VectorXd& x, MatrixXd& Sx) {
    const int nx = m.nx, nu = m.nu, nq = m.nq;
    x.resize(nx);
    Sx.setZero(nx, nx + nu);
    if (m.dynamics == CLIMB_DYNAMICS_KINEMATIC) {
        for (int i = 0; i < nx; ++i) {
            x[i] = x0[i] + t * u[i];
            Sx(i, i) = 1.0;
            Sx(i, nx + i) = t;
        }
        return;
    }
    const double tau = lag_tau(m), E = std::exp(-t / tau);
    for (int i = 0; i < nq; ++i) {
        const double q0 = x0[i], v0 = x0[nq + i], ui = u[i];
        x[i] = q0 + ui * t + (v0 - ui) * tau * (1.0 - E);
        x[nq + i] = ui + (v0 - ui) * E;
        Sx(i, i) = 1.0;                                   // dq/dq0
        Sx(i, nq + i) = tau * (1.0 - E);                  // dq/dv0
        Sx(i, nx + i) = t - tau * (1.0 - E);              // dq/du
        Sx(nq + i, nq + i) = E;                           // dv/dv0
        Sx(nq + i, nx + i) = 1.0 - E;                     // dv/du
    }
}

// Composite Simpson (n even intervals) along the exact flow of
//   cost = int l,  grad = int g' S,  hess = int S' H S   (H by `kind`).
struct Reference {
    double cost = 0;
    VectorXd grad;
    MatrixXd hess;
};

Reference simpson_reference(const climb_model& m, const StageData& d, const double* x0, const double* u, Hessian kind,
                            int n) {
    const int nx = m.nx, nz = m.nx + m.nu;
    Reference r;
    r.grad.setZero(nz);
    r.hess.setZero(nz, nz);
    VectorXd x, g(nz);
    MatrixXd Sx, S(nz, nz), H(nz, nz);
    const double dt = d.h / n;
    for (int k = 0; k <= n; ++k) {
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        exact_flow(m, x0, u, k * dt, x, Sx);
        S.setZero();
        S.topRows(nx) = Sx;
        S.bottomRightCorner(m.nu, m.nu).setIdentity();
        double l = 0;
        if (kind == Hessian::TipSpace)
            m.stage_cost_hess_tipspace(x.data(), u, d.p, d.holds, d.n_holds, &l, g.data(), H.data());
        else
            m.stage_cost_hess(x.data(), u, d.p, d.holds, d.n_holds, &l, g.data(), H.data());
        double l_only = 0;
        m.stage_cost(x.data(), u, d.p, d.holds, d.n_holds, &l_only);
        r.cost += w * l_only;
        r.grad += w * (S.transpose() * g);
        r.hess += w * (S.transpose() * H * S);
    }
    r.cost *= dt / 3;
    r.grad *= dt / 3;
    r.hess *= dt / 3;
    return r;
}

// A stage problem: a random state near the nominal pose, u in [-2, 2], the spec's parameter
// ranges with sigma = 100, and holds near the tips (every limb sees every hold) plus two more.
struct Problem {
    climbtest::Sample s;
    StageData d;
};

Problem draw(const climb_model& m, unsigned seed, double h) {
    climbtest::Sampler sampler(m, seed);
    Problem pr;
    pr.s = sampler.draw(m.ntips + 2, climbtest::Masks::AllLimbs);
    pr.s.p[m.p_sigma] = 100.0;
    pr.d.model = &m;
    pr.d.p = pr.s.p.data();
    pr.d.holds = pr.s.holds.data();
    pr.d.n_holds = pr.s.n_holds;
    pr.d.h = h;
    return pr;
}

const double kH[] = {0.05, 0.02, 0.05, 0.01};
constexpr int kSamples = 4;

MatrixXd as_matrix(const std::vector<double>& v, int rows, int cols) {
    return Eigen::Map<const MatrixXd>(v.data(), rows, cols);
}

double rel(double a, double b, double floor) { return std::fabs(a - b) / std::max(floor, std::fabs(b)); }

// max |a - b| / max(1, max |b|)
double rel(const MatrixXd& a, const MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST(CvodesIntegrator, FlowAndSensitivitiesMatchTheExactFlow) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        CvodesIntegrator integ(m);
        StageResult out;
        out.resize(m);
        if (m.dynamics == CLIMB_DYNAMICS_ACTUATOR_LAG) {
            EXPECT_NEAR(lag_tau(m), 0.05, 1e-12) << name;
        }
        for (int k = 0; k < kSamples; ++k) {
            const Problem pr = draw(m, 100 + k, kH[k]);
            integ.stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, out);
            VectorXd x;
            MatrixXd Sx;
            exact_flow(m, pr.s.x.data(), pr.s.u.data(), pr.d.h, x, Sx);
            const double tol = m.dynamics == CLIMB_DYNAMICS_KINEMATIC ? 1e-10 : 1e-9;
            const MatrixXd xn = as_matrix(out.x_next, m.nx, 1);
            EXPECT_LT((xn - x).cwiseAbs().maxCoeff(), tol) << name << " sample " << k;
            EXPECT_LT((as_matrix(out.A, m.nx, m.nx) - Sx.leftCols(m.nx)).cwiseAbs().maxCoeff(), tol)
                << name << " sample " << k;
            EXPECT_LT((as_matrix(out.B, m.nx, m.nu) - Sx.rightCols(m.nu)).cwiseAbs().maxCoeff(), tol)
                << name << " sample " << k;
        }
    }
}

TEST(CvodesIntegrator, CostAndGradientMatchAFineQuadratureOfTheExactFlow) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        CvodesIntegrator integ(m);
        StageResult out;
        out.resize(m);
        for (int k = 0; k < kSamples; ++k) {
            const Problem pr = draw(m, 200 + k, kH[k]);
            integ.stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, out);
            const Reference ref = simpson_reference(m, pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, 2000);
            // Relative, with a floor of h * 1 (a unit-size integrand) against a near-zero cost.
            EXPECT_LT(rel(out.cost, ref.cost, pr.d.h), 1e-8) << name << " sample " << k << ": " << out.cost
                                                             << " vs " << ref.cost;
            EXPECT_LT(rel(as_matrix(out.grad, m.nx + m.nu, 1), ref.grad), 1e-8) << name << " sample " << k;
        }
    }
}

TEST(CvodesIntegrator, GradientMatchesCentralDifferencesOfItsOwnCost) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        const int nx = m.nx, nz = m.nx + m.nu;
        CvodesIntegrator integ(m);
        StageResult out, tmp;
        out.resize(m);
        tmp.resize(m);
        for (int k = 0; k < 2; ++k) {
            const Problem pr = draw(m, 300 + k, kH[k]);
            integ.stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, out);
            std::vector<double> x = pr.s.x, u = pr.s.u;
            VectorXd fd(nz);
            const double eps = 1e-5;
            for (int j = 0; j < nz; ++j) {
                double& zj = j < nx ? x[j] : u[j - nx];
                const double z0 = zj;
                zj = z0 + eps;
                integ.stage(pr.d, x.data(), u.data(), Hessian::TipSpace, tmp);
                const double cp = tmp.cost;
                zj = z0 - eps;
                integ.stage(pr.d, x.data(), u.data(), Hessian::TipSpace, tmp);
                zj = z0;
                fd[j] = (cp - tmp.cost) / (2 * eps);
            }
            EXPECT_LT(rel(as_matrix(out.grad, nz, 1), fd), 1e-6) << name << " sample " << k;
        }
    }
}

TEST(CvodesIntegrator, TipSpaceHessianIsSymmetricPsdAndMatchesAFineQuadrature) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        const int nz = m.nx + m.nu;
        CvodesIntegrator integ(m);
        StageResult out;
        out.resize(m);
        for (int k = 0; k < kSamples; ++k) {
            const Problem pr = draw(m, 400 + k, kH[k]);
            integ.stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, out);
            const MatrixXd Hm = as_matrix(out.hess, nz, nz);
            const double scale = Hm.cwiseAbs().maxCoeff();
            ASSERT_GT(scale, 0) << name;
            EXPECT_LE((Hm - Hm.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale) << name << " sample " << k;
            const Eigen::SelfAdjointEigenSolver<MatrixXd> es(0.5 * (Hm + Hm.transpose()));
            EXPECT_GE(es.eigenvalues().minCoeff(), -1e-9 * scale) << name << " sample " << k;
            const Reference ref = simpson_reference(m, pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, 1000);
            EXPECT_LT(rel(Hm, ref.hess), 1e-6) << name << " sample " << k;
        }
    }
}

// For the shipped models the flow is linear in (x0, u), so the integral of S' H_exact S is the
// exact Hessian of the stage cost: check it against a quadrature and against central
// differences of the integrator's own gradient.
TEST(CvodesIntegrator, ExactHessianMatchesQuadratureAndDifferencesOfTheGradient) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        const int nx = m.nx, nz = m.nx + m.nu;
        CvodesIntegrator integ(m);
        StageResult out, tmp;
        out.resize(m);
        tmp.resize(m);
        const Problem pr = draw(m, 500, 0.05);
        integ.stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::Exact, out);
        const MatrixXd Hm = as_matrix(out.hess, nz, nz);
        const Reference ref = simpson_reference(m, pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::Exact, 1000);
        EXPECT_LT(rel(Hm, ref.hess), 1e-6) << name;

        std::vector<double> x = pr.s.x, u = pr.s.u;
        MatrixXd fd(nz, nz);
        const double eps = 1e-5;
        for (int j = 0; j < nz; ++j) {
            double& zj = j < nx ? x[j] : u[j - nx];
            const double z0 = zj;
            zj = z0 + eps;
            integ.stage(pr.d, x.data(), u.data(), Hessian::Exact, tmp);
            const VectorXd gp = as_matrix(tmp.grad, nz, 1);
            zj = z0 - eps;
            integ.stage(pr.d, x.data(), u.data(), Hessian::Exact, tmp);
            zj = z0;
            fd.col(j) = (gp - as_matrix(tmp.grad, nz, 1)) / (2 * eps);
        }
        EXPECT_LT(rel(Hm, fd), 1e-6) << name;
        // ... and the tip-space one differs from it (the wells' negative curvature, the Sh term).
        integ.stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, tmp);
        EXPECT_GT(rel(as_matrix(tmp.hess, nz, nz), Hm), 1e-3) << name;
    }
}

TEST(CvodesIntegrator, ReinitialisesEveryStage) {
    const climb_model& m = robot("patent10_lag");
    CvodesIntegrator integ(m);
    StageResult a, b, c;
    a.resize(m);
    b.resize(m);
    c.resize(m);
    const Problem p1 = draw(m, 600, 0.05), p2 = draw(m, 601, 0.02);
    integ.stage(p1.d, p1.s.x.data(), p1.s.u.data(), Hessian::TipSpace, a);
    integ.stage(p2.d, p2.s.x.data(), p2.s.u.data(), Hessian::Exact, b);
    integ.stage(p1.d, p1.s.x.data(), p1.s.u.data(), Hessian::TipSpace, c);
    EXPECT_EQ(a.x_next, c.x_next);
    EXPECT_EQ(a.A, c.A);
    EXPECT_EQ(a.B, c.B);
    EXPECT_EQ(a.cost, c.cost);
    EXPECT_EQ(a.grad, c.grad);
    EXPECT_EQ(a.hess, c.hess);
    EXPECT_NE(a.cost, b.cost);

    const climb_model& other = robot("quad8");
    StageData wrong = p1.d;
    wrong.model = &other;
    EXPECT_THROW(integ.stage(wrong, p1.s.x.data(), p1.s.u.data(), Hessian::TipSpace, a), std::invalid_argument);
    StageResult unsized;
    EXPECT_THROW(integ.stage(p1.d, p1.s.x.data(), p1.s.u.data(), Hessian::TipSpace, unsized), std::invalid_argument);
}

// Not a check: the cost of one stage call, printed for the record.
TEST(CvodesIntegrator, TimingPerStage) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        CvodesIntegrator integ(m);
        StageResult out;
        out.resize(m);
        const Problem pr = draw(m, 700, 0.05);
        for (Hessian kind : {Hessian::TipSpace, Hessian::Exact}) {
            const int reps = 10;
            long steps = 0;
            const auto t0 = std::chrono::steady_clock::now();
            for (int r = 0; r < reps; ++r) {
                integ.stage(pr.d, pr.s.x.data(), pr.s.u.data(), kind, out);
                steps += integ.last_num_steps();
            }
            const double us =
                std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / reps;
            std::printf("[ cvodes   ] %-13s h=0.05 %-8s %8.1f us/stage, %ld steps\n", name,
                        kind == Hessian::TipSpace ? "tipspace" : "exact", us, steps / reps);
        }
    }
}

// The optimisers' prediction (make_prediction_cvodes, Mode::Nodes): the state map and
// sensitivities are CVODES's flow, within its tolerance of the exact flow (patent10_lag,
// rtol 1e-4: measured 1.4e-5 at the nominal pose, the generated RK4 step 1.8e-4), and
// the exact step itself where f does not depend on x (patent10, quad8); the cost,
// gradient and Hessian are the stage's quadrature rule at the flow's nodes, which on
// the kinematic robots is the discrete integrator's result to the last digit.
TEST(CvodesPrediction, FlowIsTheExactFlowWithinTheTolerance) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        const bool exact = m.dynamics == CLIMB_DYNAMICS_KINEMATIC;
        auto integ = climb::solver::make_prediction_cvodes(m);
        for (int k = 0; k < kSamples; ++k) {
            Problem pr = draw(m, 40 + k, kH[k]);
            pr.d.quadrature = climb::solver::Quadrature::Simpson;  // an interior node, then the end
            StageResult out;
            out.resize(m);
            integ->stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, out);
            VectorXd x;
            MatrixXd Sx;
            exact_flow(m, pr.s.x.data(), pr.s.u.data(), pr.d.h, x, Sx);
            const double tol = exact ? 1e-12 : 2e-4;
            EXPECT_LT(rel(as_matrix(out.x_next, m.nx, 1), x), tol) << name << " sample " << k;
            EXPECT_LT(rel(as_matrix(out.A, m.nx, m.nx), Sx.leftCols(m.nx)), tol) << name << " sample " << k;
            EXPECT_LT(rel(as_matrix(out.B, m.nx, m.nu), Sx.rightCols(m.nu)), tol) << name << " sample " << k;
        }
    }
}

TEST(CvodesPrediction, CostGradientAndHessianAreTheRuleAtTheFlowsNodes) {
    for (const char* name : kRobots) {
        const climb_model& m = robot(name);
        const bool exact = m.dynamics == CLIMB_DYNAMICS_KINEMATIC;
        auto integ = climb::solver::make_prediction_cvodes(m);
        climb::solver::DiscreteIntegrator discrete(m);
        for (auto rule : {climb::solver::Quadrature::Rectangle, climb::solver::Quadrature::Simpson}) {
            Problem pr = draw(m, 60, 0.05);
            pr.d.quadrature = rule;
            StageResult a, b;
            a.resize(m);
            b.resize(m);
            integ->stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, a);
            discrete.stage(pr.d, pr.s.x.data(), pr.s.u.data(), Hessian::TipSpace, true, b);
            if (exact) {  // the same functions on the same nodes
                EXPECT_EQ(a.cost, b.cost) << name;
                EXPECT_EQ(a.grad, b.grad) << name;
                EXPECT_EQ(a.hess, b.hess) << name;
                EXPECT_EQ(a.x_next, b.x_next) << name;
                continue;
            }
            // Only the nodes' states differ: CVODES's against the RK4 step's (1.8e-4).
            EXPECT_LT(rel(a.cost, b.cost, 1.0), 1e-3) << name;
            EXPECT_LT(rel(as_matrix(a.grad, m.nx + m.nu, 1), as_matrix(b.grad, m.nx + m.nu, 1)), 1e-2) << name;
            EXPECT_LT(rel(as_matrix(a.hess, m.nx + m.nu, m.nx + m.nu), as_matrix(b.hess, m.nx + m.nu, m.nx + m.nu)), 1e-2)
                << name;
        }
    }
}

}  // namespace
