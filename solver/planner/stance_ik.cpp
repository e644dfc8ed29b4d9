#include "solver/planner/stance_ik.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace climb::solver::planner {

namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;
using Vec = Eigen::VectorXd;

// The raise's penalty weight: the tips then overshoot their 0.9 r_grasp bound by
// about 1 / (2 mu) m, far inside r_grasp.
constexpr double kRaisePenalty = 1e3;
constexpr double kRaiseBound = 0.9;  // x r_grasp: where the raise's penalty starts

}  // namespace

StanceIk::StanceIk(const climb_model& m, const StanceIkOptions& o)
    : m_(m), o_(o), nt_(m.ntips), nq_(m.nq), np_(m.nlinks + 1), tips_(2 * m.ntips), J_(2 * m.ntips * m.nx),
      pts_(2 * (m.nlinks + 1)), Jp_(2 * (m.nlinks + 1) * m.nx), trial_(m.nx), H_(m.nq, m.nq), g_(m.nq), step_(m.nq),
      ldlt_(m.nq) {}

double StanceIk::residual(const double* targets, const double* weights, double r0, double pull,
                          const std::vector<double>& x, std::vector<double>* r, std::vector<double>* Jr) {
    const int rows = 2 * nt_ + np_ + m_.nlinks;
    m_.tips(x.data(), tips_.data());
    m_.link_points(x.data(), pts_.data());
    if (Jr) {
        m_.tips_jac(x.data(), J_.data());
        m_.link_points_jac(x.data(), Jp_.data());
        Jr->assign(static_cast<std::size_t>(rows) * nq_, 0.0);
    }
    r->assign(rows, 0.0);
    auto jr = [&](int row, int col) -> double& { return (*Jr)[row + static_cast<std::size_t>(rows) * col]; };
    double f = 0.0;
    // Tips: (1 - r0/d)(p - h), zero inside the dead zone; its Jacobian
    // [(1 - r0/d) I + r0/d^3 e e'] dp/dx.
    for (int k = 0; k < nt_; ++k) {
        if (weights[k] <= 0) continue;
        const double ex = tips_[2 * k] - targets[2 * k], ey = tips_[2 * k + 1] - targets[2 * k + 1];
        const double d = std::hypot(ex, ey);
        if (d <= r0) continue;
        const double s = std::sqrt(weights[k]), a = 1.0 - r0 / d, b = d > 0 ? r0 / (d * d * d) : 0.0;
        (*r)[2 * k] = s * a * ex;
        (*r)[2 * k + 1] = s * a * ey;
        if (Jr) {
            const double Axx = a + b * ex * ex, Axy = b * ex * ey, Ayy = a + b * ey * ey;
            for (int c = 0; c < nq_; ++c) {
                const double jx = J_[2 * k + 2 * nt_ * c], jy = J_[2 * k + 1 + 2 * nt_ * c];
                jr(2 * k, c) = s * (Axx * jx + Axy * jy);
                jr(2 * k + 1, c) = s * (Axy * jx + Ayy * jy);
            }
        }
    }
    // The floor: every joint point's depth below it.
    const double sl = std::sqrt(o_.lift);
    for (int i = 0; i < np_; ++i) {
        const double depth = pts_[2 * i + 1] - o_.floor_y;
        if (depth >= 0) continue;
        (*r)[2 * nt_ + i] = sl * depth;
        if (Jr)
            for (int c = 0; c < nq_; ++c) jr(2 * nt_ + i, c) = sl * Jp_[2 * i + 1 + 2 * np_ * c];
    }
    // The pull to the nominal joint angles (not the waist: it goes where the holds are).
    if (pull > 0) {
        const double sp = std::sqrt(pull);
        for (int i = 0; i < m_.nlinks; ++i) {
            (*r)[2 * nt_ + np_ + i] = sp * (x[i] - m_.x_nominal[i]);
            if (Jr) jr(2 * nt_ + np_ + i, i) = sp;
        }
    }
    for (double v : *r) f += v * v;
    return f;
}

double StanceIk::worst_tip(const double* targets, const double* weights, const std::vector<double>& x) {
    m_.tips(x.data(), tips_.data());
    double worst = 0.0;
    for (int k = 0; k < nt_; ++k)
        if (weights[k] > 0)
            worst = std::max(worst, std::hypot(tips_[2 * k] - targets[2 * k], tips_[2 * k + 1] - targets[2 * k + 1]));
    return worst;
}

bool StanceIk::holds(const double* targets, const double* weights, const std::vector<double>& x) {
    if (worst_tip(targets, weights, x) > o_.r_grasp) return false;
    m_.link_points(x.data(), pts_.data());
    for (int i = 0; i < np_; ++i)
        if (pts_[2 * i + 1] < o_.floor_y - o_.floor_tolerance) return false;
    return true;
}

bool StanceIk::solve(const double* targets, const double* weights, std::vector<double>& x, double stall) {
    const int rows = 2 * nt_ + np_ + m_.nlinks;
    const double r0 = o_.dead_zone * o_.r_grasp;
    std::vector<double> r, Jr, rt;
    double f = residual(targets, weights, r0, o_.pull, x, &r, &Jr);
    double damping = 1e-3;
    for (int it = 0; it < o_.max_iterations && damping < 1e8; ++it) {
        const Eigen::Map<const Mat> A(Jr.data(), rows, nq_);
        const Eigen::Map<const Vec> rv(r.data(), rows);
        // Lazy products: at these sizes (nq ~ 12) a blocked product costs more than it saves.
        Mat& H = H_;
        Vec& g = g_;
        H.noalias() = A.transpose().lazyProduct(A);
        g.noalias() = A.transpose().lazyProduct(rv);
        // Joints at a limit that the gradient pushes further out stay there
        // (projected Newton), as in lift_into_bounds.
        for (int i = 0; i < nq_; ++i)
            if ((x[i] <= m_.x_lower[i] && g[i] > 0) || (x[i] >= m_.x_upper[i] && g[i] < 0)) {
                H.row(i).setZero();
                H.col(i).setZero();
                H(i, i) = 1.0;
                g[i] = 0.0;
            }
        if (g.lpNorm<Eigen::Infinity>() < 1e-12) break;
        H.diagonal().array() += damping;
        ldlt_.compute(H);
        const Vec& step = step_ = -ldlt_.solve(g);
        H.diagonal().array() -= damping;
        trial_ = x;
        for (int i = 0; i < nq_; ++i) trial_[i] = std::clamp(x[i] + step[i], m_.x_lower[i], m_.x_upper[i]);
        const double ft = residual(targets, weights, r0, o_.pull, trial_, &rt, nullptr);
        if (ft < f) {
            // Stalled (a relative decrease below `stall`): converged, or as close as
            // the holds allow; the pull alone would otherwise creep on for hundreds of steps.
            const bool stalled = f - ft < stall * f;
            x.swap(trial_);
            f = residual(targets, weights, r0, o_.pull, x, &r, &Jr);
            damping = std::max(1e-9, damping / 3);
            if (stalled || step.lpNorm<Eigen::Infinity>() < 1e-10) break;
        } else {
            damping *= 8;
        }
    }
    return holds(targets, weights, x);
}

double StanceIk::raise_waist(const double* targets, std::vector<double>& x) {
    const int rows = 2 * nt_ + np_ + m_.nlinks, wy = m_.nlinks + 1;
    const std::vector<double> all(nt_, 1.0);
    const double r1 = kRaiseBound * o_.r_grasp, mu = kRaisePenalty;
    std::vector<double> best = x, r, Jr, rt;
    double best_y = holds(targets, all.data(), x) ? x[wy] : -HUGE_VAL;
    // F = -waist_y + mu |tips beyond r1, floor|^2: a linear pull up against the
    // holds' penalty; every holding iterate is a lower bound of the true maximum.
    auto F = [&](const std::vector<double>& at, std::vector<double>* rr, std::vector<double>* JJ) {
        return -at[wy] + mu * residual(targets, all.data(), r1, 0.0, at, rr, JJ);
    };
    double f = F(x, &r, &Jr), damping = 1e-3;
    for (int it = 0; it < o_.raise_iterations && damping < 1e8; ++it) {
        const Eigen::Map<const Mat> A(Jr.data(), rows, nq_);
        const Eigen::Map<const Vec> rv(r.data(), rows);
        Mat& H = H_;
        Vec& g = g_;
        H.noalias() = (2 * mu) * A.transpose().lazyProduct(A);
        g.noalias() = (2 * mu) * A.transpose().lazyProduct(rv);
        g[wy] -= 1.0;
        for (int i = 0; i < nq_; ++i)
            if ((x[i] <= m_.x_lower[i] && g[i] > 0) || (x[i] >= m_.x_upper[i] && g[i] < 0)) {
                H.row(i).setZero();
                H.col(i).setZero();
                H(i, i) = 1.0;
                g[i] = 0.0;
            }
        H.diagonal().array() += damping;
        ldlt_.compute(H);
        const Vec& step = step_ = -ldlt_.solve(g);
        H.diagonal().array() -= damping;
        trial_ = x;
        for (int i = 0; i < nq_; ++i) trial_[i] = std::clamp(x[i] + step[i], m_.x_lower[i], m_.x_upper[i]);
        const double ft = F(trial_, &rt, nullptr);
        if (ft < f - 1e-12) {
            x.swap(trial_);
            f = F(x, &r, &Jr);
            damping = std::max(1e-9, damping / 3);
            if (x[wy] > best_y && holds(targets, all.data(), x)) {
                best_y = x[wy];
                best = x;
            }
            if (step.lpNorm<Eigen::Infinity>() < 1e-9) break;
        } else {
            damping *= 8;
        }
    }
    x = best;
    return best_y;
}

}  // namespace climb::solver::planner
