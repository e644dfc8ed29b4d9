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
std::vector<double> fit_onto(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start,
                             std::vector<double> x) {
    const int nt = m.ntips, nq = m.nq;
    std::vector<double> trial(x), tips(2 * nt), J(2 * nt * m.nx);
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

double worst_residual(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start,
                      const std::vector<double>& x) {
    std::vector<double> tips(2 * m.ntips);
    m.tips(x.data(), tips.data());
    double worst = 0.0;
    for (int k = 0; k < m.ntips; ++k)
        worst = std::max(worst, std::hypot(tips[2 * k] - wall[start[k]].x, tips[2 * k + 1] - wall[start[k]].y));
    return worst;
}

// The fit from the nominal pose; when that leaves a tip more than kOnHold off while
// another seed puts every tip within it, that one. The other seeds (the planner's,
// solver/planner/reachability.cpp): the nominal pose moved so that its tips'
// centroid is the holds', and that moved 0.2-0.8 m down or 0.2-0.4 m up. The fit is
// local: a MoonBoard start at 0.57 m with the feet on the floor left the hands 16 cm
// off holds a pose reaches. A start out of reach (the grid's) keeps the first fit.
std::vector<double> fit_from_seeds(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start,
                                   const WallBounds& bounds, double lift) {
    constexpr double kOnHold = 0.01;  // m: ClimbOptions::start_tolerance's default
    std::vector<double> targets;
    for (int h : start) targets.insert(targets.end(), {wall[h].x, wall[h].y});
    // Fitted onto holds low on a wall, the tips' least squares can put the knees in
    // the floor: lifted out, the tips kept on their holds (a tiny pull only to keep
    // the step well posed along the redundant joints).
    auto fit = [&](std::vector<double> seed) {
        std::vector<double> x = fit_onto(m, wall, start, std::move(seed));
        if (lift > 0) lift_into_bounds(m, bounds, targets.data(), 1e-6, lift, x);
        return x;
    };
    std::vector<double> x = fit(std::vector<double>(m.x_nominal, m.x_nominal + m.nx));
    if (worst_residual(m, wall, start, x) <= kOnHold) return x;
    const int wy = m.nlinks + 1;
    const std::vector<double> seed = nominal_under(m, targets.data());
    for (const double dy : {0.0, -0.2, -0.4, -0.6, -0.8, 0.2, 0.4}) {
        std::vector<double> moved = seed;
        moved[wy] += dy;
        std::vector<double> fitted = fit(moved);
        if (worst_residual(m, wall, start, fitted) <= kOnHold) return fitted;
    }
    return x;
}

}  // namespace

std::vector<double> nominal_under(const climb_model& m, const double* targets) {
    const int nt = m.ntips, wy = m.nlinks + 1;
    std::vector<double> seed(m.x_nominal, m.x_nominal + m.nx), tips(2 * nt);
    m.tips(seed.data(), tips.data());
    for (int k = 0; k < nt; ++k) {
        seed[wy - 1] += (targets[2 * k] - tips[2 * k]) / nt;
        seed[wy] += (targets[2 * k + 1] - tips[2 * k + 1]) / nt;
    }
    return seed;
}

// One start hold per tip, each on the wall.
static void check_start_holds(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& holds) {
    if (static_cast<int>(holds.size()) != m.ntips) throw std::invalid_argument("climb: start_holds needs one hold per limb");
    for (int h : holds)
        if (h < 0 || h >= static_cast<int>(wall.size())) throw std::invalid_argument("climb: a start hold is not on the wall");
}

// Each tip's distance from its start hold.
static void set_residuals(const climb_model& m, const std::vector<WallHold>& wall, StartPose& s) {
    const int nt = m.ntips;
    std::vector<double> tips(2 * nt);
    m.tips(s.x.data(), tips.data());
    s.residuals.clear();
    for (int k = 0; k < nt; ++k) {
        const WallHold& h = wall[s.holds[k]];
        s.residuals.push_back(std::hypot(tips[2 * k] - h.x, tips[2 * k + 1] - h.y));
    }
}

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
    check_start_holds(m, wall, s.holds);
    s.x = fit_from_seeds(m, wall, s.holds, bounds, lift);
    set_residuals(m, wall, s);
    return s;
}

StartPose given_start_pose(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start_holds,
                           const std::vector<double>& q) {
    if (static_cast<int>(q.size()) != m.nq) throw std::invalid_argument("climb: start_pose needs nq entries");
    check_start_holds(m, wall, start_holds);
    StartPose s;
    s.holds = start_holds;
    s.x.assign(m.x_nominal, m.x_nominal + m.nx);
    std::copy(q.begin(), q.end(), s.x.begin());
    set_residuals(m, wall, s);
    return s;
}

}  // namespace climb::solver
