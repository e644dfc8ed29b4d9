// The linear-quadratic test problem every optimiser's tests share: a two-state
// kinematic model, x' = u, with the cost
//   l = 1/2 (x - r)' W (x - r) + sum_i Su_i u_i^2,  Phi = 1/2 wN |x - r|^2,
// r = (p[0], p[1]), W = diag(p[2], p[3]), Su = (p[4], p[5]), wN = p[6]; with f, its
// Jacobians, the cost gradient and the Hamiltonian's gradient (cgmres and CVODES
// need them), and the same objective written independently (exact stage integrals
// of the quadratic along x + t u, or the rectangle rule), whose optimum the tests
// compare against.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <vector>

#include "climbmpc/model.h"
#include "solver/ocp.h"

namespace climb::test_lq {

using climb::solver::Ocp;

constexpr int kNx = 2;
inline void lq_dyn(const double*, const double* u, double* xdot) {
    for (int i = 0; i < kNx; ++i) xdot[i] = u[i];
}
inline void lq_dyn_jac(const double* x, const double* u, double* xdot, double* fx, double* fu) {
    lq_dyn(x, u, xdot);
    for (int i = 0; i < kNx * kNx; ++i) fx[i] = fu[i] = 0.0;
    for (int i = 0; i < kNx; ++i) fu[i * (kNx + 1)] = 1.0;
}
inline void lq_step(const double* x, const double* u, double h, double* xn) {
    for (int i = 0; i < kNx; ++i) xn[i] = x[i] + h * u[i];
}
inline void lq_step_sens(const double* x, const double* u, double h, double* xn, double* A, double* B) {
    lq_step(x, u, h, xn);
    for (int i = 0; i < kNx * kNx; ++i) A[i] = B[i] = 0.0;
    for (int i = 0; i < kNx; ++i) {
        A[i * (kNx + 1)] = 1.0;
        B[i * (kNx + 1)] = h;
    }
}
inline void lq_cost(const double* x, const double* u, const double* p, const double*, int, double* l) {
    *l = 0;
    for (int i = 0; i < kNx; ++i) *l += 0.5 * p[2 + i] * (x[i] - p[i]) * (x[i] - p[i]) + p[4 + i] * u[i] * u[i];
}
inline void lq_cost_grad(const double* x, const double* u, const double* p, const double* h, int n, double* l, double* g) {
    lq_cost(x, u, p, h, n, l);
    for (int i = 0; i < kNx; ++i) {
        g[i] = p[2 + i] * (x[i] - p[i]);
        g[kNx + i] = 2 * p[4 + i] * u[i];
    }
}
inline void lq_cost_hess(const double* x, const double* u, const double* p, const double* h, int n, double* l, double* g,
                  double* H) {
    lq_cost_grad(x, u, p, h, n, l, g);
    const int nz = 2 * kNx;
    for (int i = 0; i < nz * nz; ++i) H[i] = 0.0;
    for (int i = 0; i < kNx; ++i) {
        H[i * (nz + 1)] = p[2 + i];
        H[(kNx + i) * (nz + 1)] = 2 * p[4 + i];
    }
}
inline void lq_terminal(const double* x, const double* p, const double*, int, double* phi) {
    *phi = 0;
    for (int i = 0; i < kNx; ++i) *phi += 0.5 * p[6] * (x[i] - p[i]) * (x[i] - p[i]);
}
inline void lq_terminal_hess(const double* x, const double* p, const double* h, int n, double* phi, double* g, double* H) {
    lq_terminal(x, p, h, n, phi);
    for (int i = 0; i < kNx * kNx; ++i) H[i] = 0.0;
    for (int i = 0; i < kNx; ++i) {
        g[i] = p[6] * (x[i] - p[i]);
        H[i * (kNx + 1)] = p[6];
    }
}
// H = l + lambda' u.
inline void lq_hamiltonian_grad(const double* x, const double* u, const double* lambda, const double* p, const double*, int,
                         double* Hx, double* Hu) {
    for (int i = 0; i < kNx; ++i) {
        Hx[i] = p[2 + i] * (x[i] - p[i]);
        Hu[i] = 2 * p[4 + i] * u[i] + lambda[i];
    }
}

inline climb_model lq_model() {
    climb_model m{};
    m.name = "lq";
    m.nx = m.nu = m.nq = kNx;
    m.np = 7;
    m.dyn = lq_dyn;
    m.dyn_jac = lq_dyn_jac;
    m.step = lq_step;
    m.step_sens = lq_step_sens;
    m.stage_cost = lq_cost;
    m.stage_cost_grad = lq_cost_grad;
    m.stage_cost_hess = m.stage_cost_hess_tipspace = lq_cost_hess;
    m.terminal_cost = lq_terminal;
    m.terminal_cost_hess = m.terminal_cost_hess_tipspace = lq_terminal_hess;
    m.hamiltonian_grad = lq_hamiltonian_grad;
    return m;
}

// The objective written independently, as a function of the stacked inputs: exact
// stage integrals of the quadratic along x + t u (what Simpson's rule and CVODES give),
// or the rectangle rule h sum l(x_k, u_k) (Ohtsuka's Euler scheme).
inline double lq_objective(const std::vector<double>& p, const Eigen::Vector2d& x0, const Eigen::VectorXd& U, int N,
                           double h, bool rectangle = false) {
    Eigen::Vector2d x = x0;
    const Eigen::Vector2d r(p[0], p[1]);
    double J = 0;
    for (int k = 0; k < N; ++k) {
        const Eigen::Vector2d u = U.segment<2>(2 * k), e = x - r;
        for (int i = 0; i < 2; ++i) {
            if (rectangle)
                J += h * (0.5 * p[2 + i] * e[i] * e[i] + p[4 + i] * u[i] * u[i]);
            else
                J += 0.5 * p[2 + i] * (h * e[i] * e[i] + h * h * e[i] * u[i] + h * h * h / 3 * u[i] * u[i]) +
                     h * p[4 + i] * u[i] * u[i];
        }
        x += h * u;
    }
    return J + 0.5 * p[6] * (x - r).squaredNorm();
}

// Gradient at 0 and Hessian of a quadratic by central differences (exact up to rounding).
inline void quadratic_model(const std::function<double(const Eigen::VectorXd&)>& f, int n, Eigen::VectorXd& g,
                     Eigen::MatrixXd& H) {
    const double e = 1e-2;
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    g.resize(n);
    H.resize(n, n);
    for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i) * e;
        g[i] = (f(z + ei) - f(z - ei)) / (2 * e);
        for (int j = 0; j < n; ++j) {
            const Eigen::VectorXd ej = Eigen::VectorXd::Unit(n, j) * e;
            H(i, j) = (f(z + ei + ej) - f(z + ei - ej) - f(z - ei + ej) + f(z - ei - ej)) / (4 * e * e);
        }
    }
}

// The unconstrained optimum of the independent objective from x0.
inline Eigen::VectorXd lq_optimum(const std::vector<double>& p, const Eigen::Vector2d& x0, int N, double h,
                                  bool rectangle = false) {
    Eigen::VectorXd g;
    Eigen::MatrixXd H;
    quadratic_model([&](const Eigen::VectorXd& U) { return lq_objective(p, x0, U, N, h, rectangle); }, 2 * N, g, H);
    return H.ldlt().solve(-g);
}

inline Ocp lq_ocp(const climb_model& m, int N, double bound) {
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

// KKT of min J(U), -b <= U <= b, checked on the independent objective at the
// optimiser's inputs U (2 N): interior components have zero gradient, components at
// a bound push outwards (to `tol`); at least two must be active, or the test tests
// nothing. (An interior point ends within ~mu / multiplier of its bounds.)
inline void expect_box_kkt(const Ocp& ocp, const double* x0, const std::vector<double>& inputs, int N, double bound,
                           double tol = 1e-6) {
    const Eigen::Vector2d x0v(x0[0], x0[1]);
    const Eigen::VectorXd U = Eigen::Map<const Eigen::VectorXd>(inputs.data(), 2 * N);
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
            EXPECT_LE(gi, tol) << i;
        } else if (U[i] < -bound + 1e-6) {
            ++active;
            EXPECT_GE(gi, -tol) << i;
        } else {
            EXPECT_NEAR(gi, 0.0, tol) << i;
        }
    }
    EXPECT_GE(active, 2) << "the test must have active bounds";
}

}  // namespace climb::test_lq
