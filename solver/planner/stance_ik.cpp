#include "solver/planner/stance_ik.h"

#include "solver/joint_limits.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace climb::solver::planner {

namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;
using Vec = Eigen::VectorXd;

// The raise (raise_waist): the waist held this far above the best pose so far,
// the step halved when that does not hold, down to the tolerance; while held,
// the waist's row weighs kRaiseHold per m^2 (the tips' 1 per m^2: a near-constraint).
constexpr double kRaiseStep = 0.08;       // m
constexpr double kRaiseTolerance = 0.01;  // m
constexpr double kRaiseHold = 1e2;

}  // namespace

StanceIk::StanceIk(const climb_model& m, const StanceIkOptions& o)
    : m_(m), o_(o), nt_(m.ntips), nq_(m.nq), np_(m.nlinks + 1), tips_(2 * m.ntips), J_(2 * m.ntips * m.nx),
      pts_(2 * (m.nlinks + 1)), Jp_(2 * (m.nlinks + 1) * m.nx), trial_(m.nx), H_(m.nq, m.nq), g_(m.nq), step_(m.nq),
      ldlt_(m.nq) {
    for (int k = 0; k < nt_; ++k) {
        double w = 0.0;
        for (int l = m.tip_link[k]; l >= 0; l = m.link_parent[l]) w += m.link_length[l];
        to_waist_.push_back(w);
    }
}

double StanceIk::residual(const double* targets, const double* weights, double r0, double pull,
                          const std::vector<double>& x, std::vector<double>* r, std::vector<double>* Jr) {
    const int rows = 2 * nt_ + np_ + m_.nlinks + 1;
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
    // raise_waist's row: the waist no lower than waist_goal_ (off: NaN).
    const int wy = m_.nlinks + 1;
    if (!std::isnan(waist_goal_) && x[wy] < waist_goal_) {
        const double sw = std::sqrt(kRaiseHold);
        (*r)[rows - 1] = sw * (x[wy] - waist_goal_);
        if (Jr) jr(rows - 1, wy) = sw;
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
    const int rows = 2 * nt_ + np_ + m_.nlinks + 1;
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
        freeze_joints_at_limits(m_, x.data(), nq_, H, g);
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

// Continuation: the waist held at least kRaiseStep above the best holding pose
// found (solve with the waist's row), from that pose; a step that does not hold
// is halved, down to kRaiseTolerance. Every pose kept holds, so the result is a
// lower bound of the highest waist, within about kRaiseTolerance of a local
// maximum. The raise before (a linear pull on the waist against a penalty on the
// tips, 60 Levenberg-Marquardt iterations) crept up a few mm per iteration as
// the limbs neared full extension and stopped 0.1-0.3 m short: on the MoonBoard
// walls a foot's higher hold then stayed above the waist (the foot rule) and the
// feet never left the kickboard (tests/test_planner.cpp, RaiseFindsTheHighestWaist).
double StanceIk::raise_waist(const double* targets, std::vector<double>& x) {
    const int wy = m_.nlinks + 1;
    const std::vector<double> all(nt_, 1.0);
    if (!holds(targets, all.data(), x)) return -HUGE_VAL;
    // No holding pose has the waist above a tip's target + its path to the waist + r_grasp.
    double bound = HUGE_VAL;
    for (int k = 0; k < nt_; ++k) bound = std::min(bound, targets[2 * k + 1] + to_waist_[k] + o_.r_grasp);
    std::vector<double> best = x, trial;
    double step = kRaiseStep;
    for (int solves = 0; step >= kRaiseTolerance && best[wy] + step <= bound && solves < o_.raise_iterations; ++solves) {
        trial = best;
        waist_goal_ = best[wy] + step;
        const bool held = solve(targets, all.data(), trial, 1e-4) && trial[wy] >= waist_goal_ - kRaiseTolerance / 2;
        waist_goal_ = NAN;
        if (held) best.swap(trial);
        else step /= 2;
    }
    x = best;
    return x[wy];
}

}  // namespace climb::solver::planner
