// The stage-wise QP with box constraints, solved by a primal-dual interior-point
// method whose every Newton step is one Riccati recursion (the structure HPIPM
// exploits): the barrier of each bound adds a diagonal to R_k (inputs) or Q_k
// (states) and a term to the gradient, so the KKT system stays stage-wise.
//
//   min  sum_k 1/2 [dx;du]'[Q S'; S R][dx;du] + q'dx + r'du  + 1/2 dx_N'Q_N dx_N + q_N'dx_N
//   s.t. dx_0 given, dx_{k+1} = A_k dx_k + B_k du_k + b_k,
//        du_lower_k <= du_k <= du_upper_k,  dx_lower_k <= dx_k <= dx_upper_k (k >= 1)
//
// Infinite bounds are simply absent. Slacks are kept equal to the distance to
// the bound (s = d - lower), so only the multipliers are extra unknowns.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/riccati.h"

namespace climb::solver {

struct BoxQpOptions {
    int max_iterations = 50;
    double tolerance = 1e-9;   // on complementarity and on the Newton step (inf-norm)
    double sigma = 0.1;        // centring: target mu = sigma * mean complementarity
    double boundary = 0.995;   // fraction-to-the-boundary rule
    double interior = 1e-3;    // how far inside its box an infeasible starting point is put
};

template <int NX, int NU>
class BoxQp {
public:
    using Problem = Riccati<NX, NU>;
    using VecX = typename Problem::VecX;
    using VecU = typename Problem::VecU;
    template <typename T>
    using Array = typename Problem::template Array<T>;

    explicit BoxQp(int N)
        : qp(N), du_lower(N, VecU::Constant(-kInf)), du_upper(N, VecU::Constant(kInf)),
          dx_lower(N + 1, VecX::Constant(-kInf)), dx_upper(N + 1, VecX::Constant(kInf)),
          zu_lower(N, VecU::Zero()), zu_upper(N, VecU::Zero()), zx_lower(N + 1, VecX::Zero()),
          zx_upper(N + 1, VecX::Zero()), Q_(N + 1), R_(N), q_(N + 1), r_(N), du_(N), dx_(N + 1) {}

    // Problem data (Riccati's inputs) and bounds; dx_lower/upper[0] are ignored.
    Problem qp;
    Array<VecU> du_lower, du_upper;
    Array<VecX> dx_lower, dx_upper;
    BoxQpOptions options;

    // Solution: qp.dx, qp.du, qp.lambda, and the bound multipliers (>= 0).
    Array<VecU> zu_lower, zu_upper;
    Array<VecX> zx_lower, zx_upper;
    int iterations = 0;

    // False when a Newton step's reduced Hessian is not positive definite.
    bool solve(const VecX& dx0) {
        const int N = qp.horizon();
        for (int k = 0; k <= N; ++k) {
            Q_[k] = qp.Q[k];
            q_[k] = qp.q[k];
            if (k < N) {
                R_[k] = qp.R[k];
                r_[k] = qp.r[k];
            }
        }
        // A convex QP whose unconstrained optimum lies inside every box is solved by
        // that optimum, multipliers zero: one Riccati pass (most hold-phase updates).
        if (qp.solve(dx0) && inside_boxes()) {
            iterations = 1;
            for (auto* z : {&zu_lower, &zu_upper}) for (auto& v : *z) v.setZero();
            for (auto* z : {&zx_lower, &zx_upper}) for (auto& v : *z) v.setZero();
            return true;
        }
        // Start strictly inside every box, multipliers at one.
        for (int k = 0; k < N; ++k) init(du_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k]);
        for (int k = 1; k <= N; ++k) init(dx_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k]);
        dx_[0] = dx0;

        double mu = std::max(options.sigma * complementarity(), 0.1 * options.tolerance);
        bounded_ = bound_count() > 0;
        for (iterations = 1; iterations <= options.max_iterations; ++iterations) {
            // Newton step of the barrier problem, as one QP in the full variables.
            for (int k = 0; k <= N; ++k) {
                if (k < N) barrier(R_[k], r_[k], du_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], mu,
                                   qp.R[k], qp.r[k]);
                if (k >= 1) barrier(Q_[k], q_[k], dx_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], mu,
                                    qp.Q[k], qp.q[k]);
            }
            if (!qp.solve(dx0)) {
                restore();
                return false;
            }
            // Longest step that keeps slacks and multipliers positive.
            double alpha_p = 1.0, alpha_d = 1.0;
            for (int k = 0; k < N; ++k)
                step_lengths(du_[k], qp.du[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], mu,
                             alpha_p, alpha_d);
            for (int k = 1; k <= N; ++k)
                step_lengths(dx_[k], qp.dx[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], mu,
                             alpha_p, alpha_d);
            double step = 0.0;
            for (int k = 0; k < N; ++k)
                step = std::max(step, update(du_[k], qp.du[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k],
                                             mu, alpha_p, alpha_d));
            for (int k = 1; k <= N; ++k)
                step = std::max(step, update(dx_[k], qp.dx[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k],
                                             mu, alpha_p, alpha_d));
            const double gap = complementarity();
            if (!bounded_) break;  // no bounds: one Newton step is the exact solution
            if (gap < options.tolerance && step < options.tolerance) break;
            // Never drive the barrier far below the tolerance: slacks would underflow.
            mu = std::max(options.sigma * gap, 0.1 * options.tolerance);
        }
        // The final full Newton step's solution with the clean (unbarriered) data restored:
        // qp.dx/du hold the last Newton target, which is the accepted iterate when alpha = 1.
        for (int k = 0; k < N; ++k) qp.du[k] = du_[k];
        for (int k = 1; k <= N; ++k) qp.dx[k] = dx_[k];
        restore();
        if (iterations > options.max_iterations) iterations = options.max_iterations;
        return true;
    }

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();

    template <class V>
    void init(V& d, const V& lo, const V& hi, V& zl, V& zu) const {
        for (int i = 0; i < d.size(); ++i) {
            const double width = hi[i] - lo[i];
            const double margin = std::min(options.interior, 0.25 * width);
            d[i] = std::clamp(0.0, lo[i] + margin, hi[i] - margin);
            zl[i] = std::isfinite(lo[i]) ? 1.0 : 0.0;
            zu[i] = std::isfinite(hi[i]) ? 1.0 : 0.0;
        }
    }

    // Hessian + diag(zl/sl + zu/su), gradient - mu/sl + mu/su - diag(.) d.
    template <class M, class V>
    void barrier(const M& H0, const V& g0, const V& d, const V& lo, const V& hi, const V& zl, const V& zu,
                 double mu, M& H, V& g) const {
        H = H0;
        g = g0;
        for (int i = 0; i < d.size(); ++i) {
            double sig = 0.0, grad = 0.0;
            if (std::isfinite(lo[i])) {
                const double s = d[i] - lo[i];
                sig += zl[i] / s;
                grad -= mu / s;
            }
            if (std::isfinite(hi[i])) {
                const double s = hi[i] - d[i];
                sig += zu[i] / s;
                grad += mu / s;
            }
            H(i, i) += sig;
            g[i] += grad - sig * d[i];
        }
    }

    // Fraction-to-the-boundary limits for the step from d to target.
    template <class V>
    void step_lengths(const V& d, const V& target, const V& lo, const V& hi, const V& zl, const V& zu, double mu,
                      double& alpha_p, double& alpha_d) const {
        const double tau = options.boundary;
        for (int i = 0; i < d.size(); ++i) {
            const double dd = target[i] - d[i];
            if (std::isfinite(lo[i])) {
                const double s = d[i] - lo[i];
                if (dd < 0) alpha_p = std::min(alpha_p, -tau * s / dd);
                const double dz = mu / s - zl[i] - zl[i] / s * dd;
                if (dz < 0) alpha_d = std::min(alpha_d, -tau * zl[i] / dz);
            }
            if (std::isfinite(hi[i])) {
                const double s = hi[i] - d[i];
                if (dd > 0) alpha_p = std::min(alpha_p, tau * s / dd);
                const double dz = mu / s - zu[i] + zu[i] / s * dd;
                if (dz < 0) alpha_d = std::min(alpha_d, -tau * zu[i] / dz);
            }
        }
    }

    // Takes the step; returns its size (inf-norm of the primal change).
    template <class V>
    double update(V& d, const V& target, const V& lo, const V& hi, V& zl, V& zu, double mu, double alpha_p,
                  double alpha_d) const {
        double step = 0.0;
        for (int i = 0; i < d.size(); ++i) {
            const double dd = target[i] - d[i];
            if (std::isfinite(lo[i])) {
                const double s = d[i] - lo[i];
                zl[i] += alpha_d * (mu / s - zl[i] - zl[i] / s * dd);
            }
            if (std::isfinite(hi[i])) {
                const double s = hi[i] - d[i];
                zu[i] += alpha_d * (mu / s - zu[i] + zu[i] / s * dd);
            }
            d[i] += alpha_p * dd;
            step = std::max(step, std::fabs(alpha_p * dd));
        }
        return step;
    }

    bool inside_boxes() const {
        const int N = qp.horizon();
        for (int k = 0; k < N; ++k)
            if ((qp.du[k].array() < du_lower[k].array()).any() || (qp.du[k].array() > du_upper[k].array()).any())
                return false;
        for (int k = 1; k <= N; ++k)
            if ((qp.dx[k].array() < dx_lower[k].array()).any() || (qp.dx[k].array() > dx_upper[k].array()).any())
                return false;
        return true;
    }

    int bound_count() const {
        int count = 0;
        const int N = qp.horizon();
        for (int k = 0; k < N; ++k)
            count += static_cast<int>(du_lower[k].array().isFinite().count() + du_upper[k].array().isFinite().count());
        for (int k = 1; k <= N; ++k)
            count += static_cast<int>(dx_lower[k].array().isFinite().count() + dx_upper[k].array().isFinite().count());
        return count;
    }

    double complementarity() const {
        double sum = 0.0;
        int count = 0;
        auto add = [&](const auto& d, const auto& lo, const auto& hi, const auto& zl, const auto& zu) {
            for (int i = 0; i < d.size(); ++i) {
                if (std::isfinite(lo[i])) { sum += (d[i] - lo[i]) * zl[i]; ++count; }
                if (std::isfinite(hi[i])) { sum += (hi[i] - d[i]) * zu[i]; ++count; }
            }
        };
        const int N = qp.horizon();
        for (int k = 0; k < N; ++k) add(du_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k]);
        for (int k = 1; k <= N; ++k) add(dx_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k]);
        return count ? sum / count : 0.0;
    }

    void restore() {
        const int N = qp.horizon();
        for (int k = 0; k <= N; ++k) {
            qp.Q[k] = Q_[k];
            qp.q[k] = q_[k];
            if (k < N) {
                qp.R[k] = R_[k];
                qp.r[k] = r_[k];
            }
        }
    }

    // The caller's data, kept while the barrier rewrites qp's copies.
    Array<typename Problem::MatXX> Q_;
    Array<typename Problem::MatUU> R_;
    Array<VecX> q_;
    Array<VecU> r_;
    Array<VecU> du_;  // current interior iterate
    Array<VecX> dx_;
    bool bounded_ = false;
};

}  // namespace climb::solver
