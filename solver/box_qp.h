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
    double boundary = 0.995;   // fraction-to-the-boundary rule
    double interior = 1e-3;    // how far inside its box an infeasible starting point is put
    int active_set_passes = 10; // warm-started active-set passes before the interior point (0: none)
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
          zx_upper(N + 1, VecX::Zero()), Q_(N + 1), R_(N), q_(N + 1), r_(N), du_(N), dx_(N + 1),
          du_aff_(N, VecU::Zero()), du_dir_(N, VecU::Zero()), dx_aff_(N + 1, VecX::Zero()), dx_dir_(N + 1, VecX::Zero()),
          au_(N, VecU::Zero()), mult_u_(N, VecU::Zero()), ax_(N + 1, VecX::Zero()), mult_x_(N + 1, VecX::Zero()) {}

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
        // When the last solve ended with active bounds, that pass is skipped: they are
        // likely active again, and the active set starts from them directly.
        const bool warm = options.active_set_passes > 0 && any_active();
        if (!warm && qp.solve(dx0) && inside_boxes()) {
            iterations = 1;
            for (auto* z : {&zu_lower, &zu_upper}) for (auto& v : *z) v.setZero();
            for (auto* z : {&zx_lower, &zx_upper}) for (auto& v : *z) v.setZero();
            for (auto& a : au_) a.setZero();
            for (auto& a : ax_) a.setZero();
            return true;
        }
        // Between real-time updates the active bounds rarely change: an active set
        // warm-started from the last solve usually finishes in one or two passes,
        // where the interior point needs five to ten. Fall back to it otherwise.
        if (options.active_set_passes > 0) {
            if (active_set(dx0, !warm)) {
                if (!warm) ++iterations;  // the unconstrained pass
                return true;
            }
        }
        // Riccati passes so far (counted with the interior point's below).
        const int active_set_iterations = (warm ? 0 : 1) + std::max(options.active_set_passes, 0);
        // Start strictly inside every box, multipliers at one.
        for (int k = 0; k < N; ++k) init(du_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k]);
        for (int k = 1; k <= N; ++k) init(dx_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k]);
        dx_[0] = dx0;

        bounded_ = bound_count() > 0;
        const VecU* no_u = nullptr;  // no second-order correction (the affine step)
        const VecX* no_x = nullptr;
        // Mehrotra's predictor-corrector: per iteration one factorisation and two
        // solves with it. The affine step (mu = 0) predicts how far complementarity
        // can fall; the centring sigma = (mu_aff / mu)^3 and the second-order term
        // dS_aff dZ_aff correct it. Both solves share the barrier Hessian, so the
        // second is Riccati's vector pass only.
        for (iterations = 1; iterations <= options.max_iterations; ++iterations) {
            for (int k = 0; k <= N; ++k) {
                if (k < N) barrier_hessian(R_[k], du_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], qp.R[k]);
                if (k >= 1) barrier_hessian(Q_[k], dx_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], qp.Q[k]);
            }
            for (int k = 0; k <= N; ++k) {
                if (k < N) barrier_gradient(r_[k], du_[k], no_u, du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], 0.0, qp.r[k]);
                if (k >= 1) barrier_gradient(q_[k], dx_[k], no_x, dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], 0.0, qp.q[k]);
            }
            if (!qp.solve(dx0)) {
                restore();
                return false;
            }
            if (!bounded_) {
                // No bounds: one Newton step is the exact solution.
                for (int k = 0; k < N; ++k) du_[k] = qp.du[k];
                for (int k = 1; k <= N; ++k) dx_[k] = qp.dx[k];
                break;
            }
            // Affine direction and its longest feasible step.
            for (int k = 0; k < N; ++k) du_aff_[k] = qp.du[k] - du_[k];
            for (int k = 1; k <= N; ++k) dx_aff_[k] = qp.dx[k] - dx_[k];
            double ap = 1.0, ad = 1.0;
            for (int k = 0; k < N; ++k)
                step_lengths(du_[k], du_aff_[k], no_u, du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], 0.0, 1.0, ap, ad);
            for (int k = 1; k <= N; ++k)
                step_lengths(dx_[k], dx_aff_[k], no_x, dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], 0.0, 1.0, ap, ad);
            const double gap0 = complementarity();
            const double gap_aff = affine_complementarity(ap, ad);
            const double centring = std::clamp(std::pow(gap_aff / std::max(gap0, 1e-300), 3), 0.0, 1.0);
            const double mu = std::max(centring * gap0, 0.1 * options.tolerance);
            // Corrector: same Hessian, new gradient.
            for (int k = 0; k <= N; ++k) {
                if (k < N) barrier_gradient(r_[k], du_[k], &du_aff_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], mu, qp.r[k]);
                if (k >= 1) barrier_gradient(q_[k], dx_[k], &dx_aff_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], mu, qp.q[k]);
            }
            qp.resolve(dx0);
            for (int k = 0; k < N; ++k) du_dir_[k] = qp.du[k] - du_[k];
            for (int k = 1; k <= N; ++k) dx_dir_[k] = qp.dx[k] - dx_[k];
            double alpha_p = 1.0, alpha_d = 1.0;
            for (int k = 0; k < N; ++k)
                step_lengths(du_[k], du_dir_[k], &du_aff_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], mu,
                             options.boundary, alpha_p, alpha_d);
            for (int k = 1; k <= N; ++k)
                step_lengths(dx_[k], dx_dir_[k], &dx_aff_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], mu,
                             options.boundary, alpha_p, alpha_d);
            double step = 0.0;
            for (int k = 0; k < N; ++k)
                step = std::max(step, update(du_[k], du_dir_[k], &du_aff_[k], du_lower[k], du_upper[k], zu_lower[k],
                                             zu_upper[k], mu, alpha_p, alpha_d));
            for (int k = 1; k <= N; ++k)
                step = std::max(step, update(dx_[k], dx_dir_[k], &dx_aff_[k], dx_lower[k], dx_upper[k], zx_lower[k],
                                             zx_upper[k], mu, alpha_p, alpha_d));
            const double gap = complementarity();
            if (gap < options.tolerance && step < options.tolerance) break;
        }
        // The interior iterate is the solution; the clean (unbarriered) data restored.
        for (int k = 0; k < N; ++k) qp.du[k] = du_[k];
        for (int k = 1; k <= N; ++k) qp.dx[k] = dx_[k];
        restore();
        if (iterations > options.max_iterations) iterations = options.max_iterations;
        // Remember which bounds ended active, for the next solve's active set.
        for (int k = 0; k < N; ++k) remember(du_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k], au_[k]);
        for (int k = 1; k <= N; ++k) remember(dx_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k], ax_[k]);
        iterations += active_set_iterations;
        return true;
    }

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    static constexpr double kPin = 1e8;  // penalty that pins an active component to its bound

    // Primal active set on Riccati: active components are pinned to their bounds by
    // an augmented-Lagrangian penalty (1/2 M (d - b)^2 -+ z (d - b), with z the
    // multiplier estimate, so the pin is exact after one vector-only resolve); then
    // violated free components join, active ones with a negative multiplier leave.
    bool any_active() const {
        for (const auto& a : au_)
            if ((a.array() != 0).any()) return true;
        for (const auto& a : ax_)
            if ((a.array() != 0).any()) return true;
        return false;
    }

    bool active_set(const VecX& dx0, bool after_unconstrained_pass) {
        const int N = qp.horizon();
        // Start from the last active set, plus what the unconstrained step violates.
        if (after_unconstrained_pass) {
            for (int k = 0; k < N; ++k) join_violated(qp.du[k], du_lower[k], du_upper[k], au_[k]);
            for (int k = 1; k <= N; ++k) join_violated(qp.dx[k], dx_lower[k], dx_upper[k], ax_[k]);
        }
        for (int k = 1; k <= N; ++k) mult_x_[k].setZero();
        for (int k = 0; k < N; ++k) mult_u_[k].setZero();
        for (iterations = 1; iterations <= options.active_set_passes; ++iterations) {
            for (int k = 0; k <= N; ++k) {
                if (k < N) pin(R_[k], r_[k], du_lower[k], du_upper[k], au_[k], qp.R[k], qp.r[k]);
                if (k >= 1) pin(Q_[k], q_[k], dx_lower[k], dx_upper[k], ax_[k], qp.Q[k], qp.q[k]);
            }
            if (!qp.solve(dx0)) break;
            // Multiplier estimates from the penalty's force, then the exact pin.
            for (int k = 0; k < N; ++k) estimate(qp.du[k], du_lower[k], du_upper[k], au_[k], mult_u_[k]);
            for (int k = 1; k <= N; ++k) estimate(qp.dx[k], dx_lower[k], dx_upper[k], ax_[k], mult_x_[k]);
            for (int k = 0; k <= N; ++k) {
                if (k < N) pin_gradient(r_[k], du_lower[k], du_upper[k], au_[k], mult_u_[k], qp.r[k]);
                if (k >= 1) pin_gradient(q_[k], dx_lower[k], dx_upper[k], ax_[k], mult_x_[k], qp.q[k]);
            }
            qp.resolve(dx0);
            for (int k = 0; k < N; ++k) estimate_refined(qp.du[k], du_lower[k], du_upper[k], au_[k], mult_u_[k]);
            for (int k = 1; k <= N; ++k) estimate_refined(qp.dx[k], dx_lower[k], dx_upper[k], ax_[k], mult_x_[k]);
            bool changed = false;
            for (int k = 0; k < N; ++k) changed |= revise(qp.du[k], du_lower[k], du_upper[k], au_[k], mult_u_[k]);
            for (int k = 1; k <= N; ++k) changed |= revise(qp.dx[k], dx_lower[k], dx_upper[k], ax_[k], mult_x_[k]);
            if (!changed) {
                for (int k = 0; k < N; ++k) split(au_[k], mult_u_[k], zu_lower[k], zu_upper[k]);
                for (int k = 1; k <= N; ++k) split(ax_[k], mult_x_[k], zx_lower[k], zx_upper[k]);
                zx_lower[0].setZero();
                zx_upper[0].setZero();
                restore();
                return true;
            }
        }
        restore();
        for (auto& a : au_) a.setZero();
        for (auto& a : ax_) a.setZero();
        return false;
    }

    template <class V>
    static void join_violated(const V& d, const V& lo, const V& hi, V& a) {
        for (int i = 0; i < d.size(); ++i) {
            if (d[i] < lo[i]) a[i] = -1;
            else if (d[i] > hi[i]) a[i] = 1;
            if ((a[i] < 0 && !std::isfinite(lo[i])) || (a[i] > 0 && !std::isfinite(hi[i]))) a[i] = 0;
        }
    }

    // H + M on pinned diagonals; gradient -M b (the multiplier term is added by pin_gradient).
    template <class M, class V>
    static void pin(const M& H0, const V& g0, const V& lo, const V& hi, const V& a, M& H, V& g) {
        H = H0;
        g = g0;
        for (int i = 0; i < a.size(); ++i) {
            if (a[i] == 0) continue;
            H(i, i) += kPin;
            g[i] -= kPin * (a[i] < 0 ? lo[i] : hi[i]);
        }
    }

    // Gradient with the multiplier estimate z: lower pin -z, upper pin +z.
    template <class V>
    static void pin_gradient(const V& g0, const V& lo, const V& hi, const V& a, const V& z, V& g) {
        g = g0;
        for (int i = 0; i < a.size(); ++i) {
            if (a[i] == 0) continue;
            g[i] -= kPin * (a[i] < 0 ? lo[i] : hi[i]);
            g[i] += a[i] < 0 ? -z[i] : z[i];
        }
    }

    // The penalty's force on a pinned component: the bound's multiplier (>= 0 when right).
    template <class V>
    static void estimate(const V& d, const V& lo, const V& hi, const V& a, V& z) {
        for (int i = 0; i < a.size(); ++i)
            z[i] = a[i] == 0 ? 0.0 : (a[i] < 0 ? kPin * (lo[i] - d[i]) : kPin * (d[i] - hi[i]));
    }
    template <class V>
    static void estimate_refined(const V& d, const V& lo, const V& hi, const V& a, V& z) {
        for (int i = 0; i < a.size(); ++i)
            if (a[i] != 0) z[i] += a[i] < 0 ? kPin * (lo[i] - d[i]) : kPin * (d[i] - hi[i]);
    }

    // Joins violated free components, releases pinned ones with a negative multiplier.
    template <class V>
    bool revise(const V& d, const V& lo, const V& hi, V& a, const V& z) const {
        bool changed = false;
        const double tol = 1e-9 * (1.0 + d.cwiseAbs().maxCoeff());
        for (int i = 0; i < a.size(); ++i) {
            if (a[i] == 0) {
                if (d[i] < lo[i] - tol) { a[i] = -1; changed = true; }
                else if (d[i] > hi[i] + tol) { a[i] = 1; changed = true; }
            } else if (z[i] < -options.tolerance) {
                a[i] = 0;
                changed = true;
            }
        }
        return changed;
    }

    template <class V>
    static void split(const V& a, const V& z, V& zl, V& zu) {
        for (int i = 0; i < a.size(); ++i) {
            zl[i] = a[i] < 0 ? std::max(z[i], 0.0) : 0.0;
            zu[i] = a[i] > 0 ? std::max(z[i], 0.0) : 0.0;
        }
    }

    template <class V>
    static void remember(const V& d, const V& lo, const V& hi, const V& zl, const V& zu, V& a) {
        for (int i = 0; i < d.size(); ++i) {
            a[i] = 0;
            if (std::isfinite(lo[i]) && zl[i] > 1e-6 && d[i] - lo[i] < 1e-6) a[i] = -1;
            if (std::isfinite(hi[i]) && zu[i] > 1e-6 && hi[i] - d[i] < 1e-6) a[i] = 1;
        }
    }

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

    // Along direction dd (primal) from d: the affine multiplier changes
    // dz = -z -/+ z dd / s, and Mehrotra's second-order terms dS_aff dZ_aff.
    static double corr_lower(double s, double z, double dd_aff) { return dd_aff * (-z - z * dd_aff / s); }
    static double corr_upper(double s, double z, double dd_aff) { return -dd_aff * (-z + z * dd_aff / s); }

    // Hessian + diag(zl/sl + zu/su).
    template <class M, class V>
    static void barrier_hessian(const M& H0, const V& d, const V& lo, const V& hi, const V& zl, const V& zu, M& H) {
        H = H0;
        for (int i = 0; i < d.size(); ++i) {
            double sig = 0.0;
            if (std::isfinite(lo[i])) sig += zl[i] / (d[i] - lo[i]);
            if (std::isfinite(hi[i])) sig += zu[i] / (hi[i] - d[i]);
            H(i, i) += sig;
        }
    }

    // Gradient of the Newton QP whose solution is d + (the Newton step) for the
    // complementarity targets s z = mu - corr: g0 - (mu - cl)/sl + (mu - cu)/su - diag(.) d.
    template <class V>
    static void barrier_gradient(const V& g0, const V& d, const V* aff, const V& lo, const V& hi, const V& zl,
                                 const V& zu, double mu, V& g) {
        g = g0;
        for (int i = 0; i < d.size(); ++i) {
            double sig = 0.0, grad = 0.0;
            if (std::isfinite(lo[i])) {
                const double s = d[i] - lo[i];
                const double c = aff ? corr_lower(s, zl[i], (*aff)[i]) : 0.0;
                sig += zl[i] / s;
                grad -= (mu - c) / s;
            }
            if (std::isfinite(hi[i])) {
                const double s = hi[i] - d[i];
                const double c = aff ? corr_upper(s, zu[i], (*aff)[i]) : 0.0;
                sig += zu[i] / s;
                grad += (mu - c) / s;
            }
            g[i] += grad - sig * d[i];
        }
    }

    // Multiplier directions for primal direction dd (with the corrections of aff).
    static double dz_lower(double s, double z, double dd, double mu, double c) { return (mu - c) / s - z - z / s * dd; }
    static double dz_upper(double s, double z, double dd, double mu, double c) { return (mu - c) / s - z + z / s * dd; }

    // Fraction-to-the-boundary (tau) limits for the step dd from d.
    template <class V>
    static void step_lengths(const V& d, const V& dd, const V* aff, const V& lo, const V& hi, const V& zl,
                             const V& zu, double mu, double tau, double& alpha_p, double& alpha_d) {
        for (int i = 0; i < d.size(); ++i) {
            if (std::isfinite(lo[i])) {
                const double s = d[i] - lo[i];
                if (dd[i] < 0) alpha_p = std::min(alpha_p, -tau * s / dd[i]);
                const double c = aff ? corr_lower(s, zl[i], (*aff)[i]) : 0.0;
                const double dz = dz_lower(s, zl[i], dd[i], mu, c);
                if (dz < 0) alpha_d = std::min(alpha_d, -tau * zl[i] / dz);
            }
            if (std::isfinite(hi[i])) {
                const double s = hi[i] - d[i];
                if (dd[i] > 0) alpha_p = std::min(alpha_p, tau * s / dd[i]);
                const double c = aff ? corr_upper(s, zu[i], (*aff)[i]) : 0.0;
                const double dz = dz_upper(s, zu[i], dd[i], mu, c);
                if (dz < 0) alpha_d = std::min(alpha_d, -tau * zu[i] / dz);
            }
        }
    }

    // Takes the step; returns its size (inf-norm of the primal change).
    template <class V>
    static double update(V& d, const V& dd, const V* aff, const V& lo, const V& hi, V& zl, V& zu, double mu,
                         double alpha_p, double alpha_d) {
        double step = 0.0;
        for (int i = 0; i < d.size(); ++i) {
            if (std::isfinite(lo[i])) {
                const double s = d[i] - lo[i];
                const double c = aff ? corr_lower(s, zl[i], (*aff)[i]) : 0.0;
                zl[i] += alpha_d * dz_lower(s, zl[i], dd[i], mu, c);
            }
            if (std::isfinite(hi[i])) {
                const double s = hi[i] - d[i];
                const double c = aff ? corr_upper(s, zu[i], (*aff)[i]) : 0.0;
                zu[i] += alpha_d * dz_upper(s, zu[i], dd[i], mu, c);
            }
            d[i] += alpha_p * dd[i];
            step = std::max(step, std::fabs(alpha_p * dd[i]));
        }
        return step;
    }

    // Mean complementarity after the affine step (alpha_p, alpha_d), without taking it.
    double affine_complementarity(double alpha_p, double alpha_d) const {
        double sum = 0.0;
        int count = 0;
        auto add = [&](const auto& d, const auto& dd, const auto& lo, const auto& hi, const auto& zl, const auto& zu) {
            for (int i = 0; i < d.size(); ++i) {
                if (std::isfinite(lo[i])) {
                    const double s = d[i] - lo[i];
                    const double dz = dz_lower(s, zl[i], dd[i], 0.0, 0.0);
                    sum += (s + alpha_p * dd[i]) * (zl[i] + alpha_d * dz);
                    ++count;
                }
                if (std::isfinite(hi[i])) {
                    const double s = hi[i] - d[i];
                    const double dz = dz_upper(s, zu[i], dd[i], 0.0, 0.0);
                    sum += (s - alpha_p * dd[i]) * (zu[i] + alpha_d * dz);
                    ++count;
                }
            }
        };
        const int N = qp.horizon();
        for (int k = 0; k < N; ++k) add(du_[k], du_aff_[k], du_lower[k], du_upper[k], zu_lower[k], zu_upper[k]);
        for (int k = 1; k <= N; ++k) add(dx_[k], dx_aff_[k], dx_lower[k], dx_upper[k], zx_lower[k], zx_upper[k]);
        return count ? sum / count : 0.0;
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
    Array<VecU> du_aff_, du_dir_;  // affine and corrected directions
    Array<VecX> dx_aff_, dx_dir_;
    Array<VecU> au_, mult_u_;      // active set: -1 at lower, +1 at upper, 0 free; multipliers
    Array<VecX> ax_, mult_x_;
    bool bounded_ = false;
};

}  // namespace climb::solver
