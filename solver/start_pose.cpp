#include "solver/start_pose.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace climb::solver {

namespace {

// The nominal pose moved, in the least-squares sense, so that every tip sits on
// its start hold (docs/method.md §2): Levenberg-Marquardt on |tips(x) - holds|^2
// within the joint limits, first with a small pull towards the nominal pose,
// which keeps the redundant joints put, then without it, so that holds within
// reach are met exactly (the pull alone left every tip ~7 mm short of holds the
// robot reaches) and holds out of reach are met as closely as the limbs allow.
std::vector<double> fit_onto(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start) {
    const int nt = m.ntips, nq = m.nq;
    std::vector<double> x(m.x_nominal, m.x_nominal + m.nx), trial(x), tips(2 * nt), J(2 * nt * m.nx);
    const Eigen::Map<const Eigen::VectorXd> nominal(m.x_nominal, nq);
    auto residual = [&](const std::vector<double>& at, Eigen::VectorXd& r) {
        m.tips(at.data(), tips.data());
        for (int k = 0; k < nt; ++k) {
            r[2 * k] = tips[2 * k] - wall[start[k]].x;
            r[2 * k + 1] = tips[2 * k + 1] - wall[start[k]].y;
        }
    };
    Eigen::VectorXd r(2 * nt), rt(2 * nt);
    for (const double pull : {1e-3, 0.0}) {
        auto objective = [&](const std::vector<double>& at, const Eigen::VectorXd& res) {
            return res.squaredNorm() + pull * (Eigen::Map<const Eigen::VectorXd>(at.data(), nq) - nominal).squaredNorm();
        };
        // Levenberg-Marquardt: the tips fix 8 of 12 coordinates, and plain
        // Gauss-Newton takes radian-sized steps along the other 4 (and at the
        // singular, stretched poses of holds out of reach).
        double damping = 1e-2;
        residual(x, r);
        double f = objective(x, r);
        for (int it = 0; it < 200 && damping < 1e6; ++it) {
            m.tips_jac(x.data(), J.data());
            const Eigen::MatrixXd Jq = Eigen::Map<const Eigen::MatrixXd>(J.data(), 2 * nt, m.nx).leftCols(nq);
            const Eigen::Map<const Eigen::VectorXd> q(x.data(), nq);
            const Eigen::MatrixXd H = Jq.transpose() * Jq + (pull + damping) * Eigen::MatrixXd::Identity(nq, nq);
            const Eigen::VectorXd step = -H.ldlt().solve(Jq.transpose() * r + pull * (q - nominal));
            trial = x;
            for (int i = 0; i < nq; ++i) trial[i] = std::clamp(x[i] + step[i], m.x_lower[i], m.x_upper[i]);
            residual(trial, rt);
            const double ft = objective(trial, rt);
            if (ft < f) {
                x.swap(trial);
                r = rt;
                f = ft;
                damping = std::max(1e-9, 0.3 * damping);
                if (step.lpNorm<Eigen::Infinity>() < 1e-12) break;
            } else {
                damping *= 10;
            }
        }
    }
    return x;
}

}  // namespace

StartPose fit_start_pose(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start_holds,
                         bool on_holds, const WallBounds& bounds, double lift) {
    const int nt = m.ntips;
    StartPose s;
    if (!on_holds) {
        s.x.assign(m.x_nominal, m.x_nominal + m.nx);
        s.holds.assign(nt, -1);
        return s;
    }
    s.holds = start_holds;
    if (s.holds.empty()) {
        // From the nominal pose itself the tips would need a fraction of a second to
        // fall into their wells, with nothing holding: the nearest holds instead.
        std::vector<double> nominal_tips(2 * nt);
        m.tips(m.x_nominal, nominal_tips.data());
        for (int k = 0; k < nt; ++k) {
            const int best = nearest_hold(wall, k, nominal_tips.data());
            if (best < 0) throw std::invalid_argument("climb: no hold on the wall that limb " + std::to_string(k) + " may use");
            s.holds.push_back(best);
        }
    }
    if (static_cast<int>(s.holds.size()) != nt) throw std::invalid_argument("climb: start_holds needs one hold per limb");
    for (int h : s.holds)
        if (h < 0 || h >= static_cast<int>(wall.size())) throw std::invalid_argument("climb: a start hold is not on the wall");
    s.x = fit_onto(m, wall, s.holds);
    if (lift > 0) {
        // Fitted onto holds low on a wall, the tips' least squares can put the knees in
        // the floor: lifted out, the tips kept on their holds (a tiny pull only to keep
        // the step well posed along the redundant joints).
        std::vector<double> targets;
        for (int k = 0; k < nt; ++k) targets.insert(targets.end(), {wall[s.holds[k]].x, wall[s.holds[k]].y});
        lift_into_bounds(m, bounds, targets.data(), 1e-6, lift, s.x);
    }
    std::vector<double> tips(2 * nt);
    m.tips(s.x.data(), tips.data());
    for (int k = 0; k < nt; ++k) {
        const WallHold& h = wall[s.holds[k]];
        s.residuals.push_back(std::hypot(tips[2 * k] - h.x, tips[2 * k + 1] - h.y));
    }
    return s;
}

}  // namespace climb::solver
