#include "solver/disturbance.h"

#include <Eigen/Dense>
#include <cstdint>
#include <cstdio>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace climb::solver {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// printf into a string (the solver library has no fmt).
template <class... A>
std::string format(const char* f, A... a) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a...);
    return buf;
}
constexpr std::uint64_t kStream = 0x9e3779b97f4a7c15ull;  // the disturbances' stream, apart from the start's
}  // namespace

Disturber::Disturber(const climb_model& m, const ClimbOptions& o, std::vector<HoldPoint>& plant_holds,
                     std::vector<WallHold>& controller_wall, Ocp& ocp)
    : m_(m), o_(o), d_(o.disturb), plant_(plant_holds), controller_(controller_wall), ocp_(ocp),
      rng_(static_cast<std::uint64_t>(o.seed) ^ kStream), gain_(static_cast<std::size_t>(m.nu), 1.0),
      own_joints_(static_cast<std::size_t>(m.ntips)), failed_(plant_holds.size(), 0), slipped_(plant_holds.size(), 0),
      drawn_since_(static_cast<std::size_t>(m.ntips), kNaN), tips_(2 * static_cast<std::size_t>(m.ntips)),
      jac_(2 * static_cast<std::size_t>(m.ntips) * static_cast<std::size_t>(m.nx)) {
    if (d_.fail != "none" && d_.fail != "time" && d_.fail != "grasp" && d_.fail != "random")
        throw std::invalid_argument("climb: disturbance fail '" + d_.fail + "' is not none, time, grasp or random");
    if (!(d_.fail_probability >= 0 && d_.fail_probability <= 1) || !(d_.slip_probability >= 0 && d_.slip_probability <= 1))
        throw std::invalid_argument("climb: a disturbance probability outside [0, 1]");
    if (!(d_.noise_std >= 0) || !(d_.measure_delay >= 0) || !(d_.gain_error >= 0) || !(d_.slip_offset >= 0))
        throw std::invalid_argument("climb: a negative disturbance strength");
    if (d_.fail_hold >= 0 && d_.fail != "none") {
        bool found = false;
        for (const HoldPoint& h : plant_) found |= h.id == d_.fail_hold;
        if (!found) throw std::invalid_argument("climb: fail_hold " + std::to_string(d_.fail_hold) + " is not a hold of the wall");
    }
    if (d_.gain_error > 0) {
        std::uniform_real_distribution<double> e(-d_.gain_error, d_.gain_error);
        for (double& g : gain_) g = 1.0 + e(rng_);
    }
    // Whole updates, no more than the run has (a longer delay measures the start throughout).
    delay_steps_ = static_cast<int>(std::min(std::round(d_.measure_delay / o.dt_ctrl), std::ceil(o.time_limit / o.dt_ctrl) + 1));
    // A limb's own joints: from its tip's link up, while no other tip hangs below.
    std::vector<int> users(static_cast<std::size_t>(m.nlinks), 0);
    for (int k = 0; k < m.ntips; ++k)
        for (int l = m.tip_link[k]; l >= 0; l = m.link_parent[l]) ++users[static_cast<std::size_t>(l)];
    for (int k = 0; k < m.ntips; ++k)
        for (int l = m.tip_link[k]; l >= 0 && users[static_cast<std::size_t>(l)] == 1; l = m.link_parent[l])
            own_joints_[static_cast<std::size_t>(k)].push_back(l);
}

int Disturber::steps_of(double duration) const {
    return std::max(1, static_cast<int>(std::lround(duration / o_.dt_ctrl)));
}

void Disturber::give_way(int j, double t, const HoldingTracker& holding) {
    failed_[static_cast<std::size_t>(j)] = 1;
    HoldPoint& h = plant_[static_cast<std::size_t>(j)];
    DisturbanceEvent e{t, "fail", h.id, -1, h.x, h.y};
    // Every tip on it falls away: kFallSpeed down over the fall's updates.
    const int n = steps_of(Disturbances::kFallDuration);
    for (int k = 0; k < m_.ntips; ++k)
        if (holding.held()[static_cast<std::size_t>(k)] == j) {
            if (e.limb < 0) e.limb = k;
            drags_.push_back({k, t + (n - 0.5) * o_.dt_ctrl, 0.0, -Disturbances::kFallSpeed * Disturbances::kFallDuration / (n * o_.dt_ctrl)});
        }
    events_.push_back(e);
    h.x = h.y = kNaN;
    changes_.push_back({t, j, kNaN, kNaN});
    if (d_.detect_delay >= 0) pending_.push_back({t + d_.detect_delay, j, true, 0, 0});
}

void Disturber::slip(int j, double t, const HoldingTracker& holding) {
    slipped_[static_cast<std::size_t>(j)] = 1;
    const HoldPoint& h = plant_[static_cast<std::size_t>(j)];
    DisturbanceEvent e{t, "slip", h.id, -1, h.x, h.y};
    const int n = steps_of(Disturbances::kSlipDuration);
    for (int k = 0; k < m_.ntips; ++k)
        if (holding.held()[static_cast<std::size_t>(k)] == j) {
            if (e.limb < 0) e.limb = k;
            drags_.push_back({k, t + (n - 0.5) * o_.dt_ctrl, 0.0, -d_.slip_offset / (n * o_.dt_ctrl)});
        }
    events_.push_back(e);
    slips_.push_back({j, t, h.y});
    if (d_.detect_delay >= 0) pending_.push_back({t + d_.detect_delay, j, false, h.x, h.y - d_.slip_offset});
}

void Disturber::before_sample(double t, const HoldingTracker& holding) {
    // Slips in progress: the hold moves down by slip_offset over its updates.
    const int ns = steps_of(Disturbances::kSlipDuration);
    for (const Slip& s : slips_) {
        const double done = std::min(1.0, (t - s.start) / (ns * o_.dt_ctrl) + 1e-12);
        HoldPoint& h = plant_[static_cast<std::size_t>(s.hold)];
        if (failed_[static_cast<std::size_t>(s.hold)] || t <= s.start + 1e-9 || h.y == s.y0 - d_.slip_offset) continue;
        h.y = done >= 1.0 ? s.y0 - d_.slip_offset : s.y0 - d_.slip_offset * done;
        changes_.push_back({t, s.hold, h.x, h.y});
    }
    // A hold at a given time: the named one, or the highest a tip holds then.
    if (d_.fail == "time" && !fired_ && t >= d_.fail_time - 1e-9) {
        fired_ = true;
        int j = -1;
        for (std::size_t i = 0; i < plant_.size(); ++i)
            if (plant_[i].id == d_.fail_hold) j = static_cast<int>(i);
        if (d_.fail_hold < 0)
            for (int h : holding.held())
                if (h >= 0 && (j < 0 || plant_[static_cast<std::size_t>(h)].y > plant_[static_cast<std::size_t>(j)].y)) j = h;
        if (j >= 0 && !failed_[static_cast<std::size_t>(j)]) give_way(j, t, holding);
    }
    // Grasps made during the climb (not the start's), each drawn for once: a holding
    // interval that began after t = 0 and has lasted t_grasp_min by this sample.
    if (d_.fail == "grasp" || d_.fail == "random" || d_.slip_offset > 0) {
        for (int k = 0; k < m_.ntips; ++k) {
            const int j = holding.held()[static_cast<std::size_t>(k)];
            const double since = holding.holding_since(k);
            if (j < 0 || !(since > 1e-9) || since == drawn_since_[static_cast<std::size_t>(k)] ||
                t - since < o_.metrics.t_grasp_min - 1e-9 || failed_[static_cast<std::size_t>(j)])
                continue;
            drawn_since_[static_cast<std::size_t>(k)] = since;
            if (d_.fail == "grasp" && !fired_ && (d_.fail_hold < 0 || plant_[static_cast<std::size_t>(j)].id == d_.fail_hold)) {
                fired_ = true;
                give_way(j, t, holding);
                continue;
            }
            if (d_.fail == "random") {
                std::uniform_real_distribution<double> u01(0.0, 1.0);
                if (u01(rng_) < d_.fail_probability) {
                    give_way(j, t, holding);
                    continue;
                }
            }
            if (d_.slip_offset > 0 && !slipped_[static_cast<std::size_t>(j)]) {
                std::uniform_real_distribution<double> u01(0.0, 1.0);
                if (u01(rng_) < d_.slip_probability) slip(j, t, holding);
            }
        }
    }
    // What the controller is told now (detect_delay after the event).
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (it->t > t + 1e-9) {
            ++it;
            continue;
        }
        WallHold& w = controller_[static_cast<std::size_t>(it->hold)];
        double* oh = &ocp_.holds[static_cast<std::size_t>(it->hold) * CLIMB_HOLD_STRIDE];
        if (it->gone) {
            w.mask = 0;   // no limb's any more: the release rule offers it to none
            w.s = 0.0;
            oh[2] = 0.0;  // no well
            oh[3] = 0.0;
        } else {
            w.y = it->y;
            oh[1] = it->y;
        }
        events_.push_back({t, "detected", w.id, -1, w.x, w.y});
        it = pending_.erase(it);
    }
}

void Disturber::measure(const std::vector<double>& x, std::vector<double>& measured) {
    if (delay_steps_ > 0) {
        history_.push_back(x);
        const std::size_t n = history_.size();
        measured = history_[n > static_cast<std::size_t>(delay_steps_) ? n - 1 - static_cast<std::size_t>(delay_steps_) : 0];
        if (history_.size() > static_cast<std::size_t>(delay_steps_) + 1) history_.erase(history_.begin());
    } else {
        measured = x;
    }
    if (d_.noise_std > 0) {
        std::normal_distribution<double> noise(0.0, d_.noise_std);
        for (int i = 0; i < m_.nlinks + 2; ++i) measured[static_cast<std::size_t>(i)] += noise(rng_);
    }
}

void Disturber::plant_input(double t, const double* x, const double* u, double* u_plant) {
    const int nu = m_.nu;
    for (int i = 0; i < nu; ++i) u_plant[i] = gain_[static_cast<std::size_t>(i)] * u[i];
    if (d_.push != 0) {
        // The update that starts at push_time (the first at or after it).
        if (t >= d_.push_time - 1e-9 && t < d_.push_time + o_.dt_ctrl - 1e-9) {
            const double* ws = x + m_.nlinks;
            events_.push_back({t, "push", -1, -1, ws[0], ws[1]});
            u_plant[m_.nlinks] += d_.push / o_.dt_ctrl;  // the waist's x speed: the whole body moves
        }
    }
    drags_.erase(std::remove_if(drags_.begin(), drags_.end(), [&](const Drag& d) { return t >= d.until; }), drags_.end());
    if (drags_.empty()) return;
    // A dragged tip: its limb's own joints move it at the drag's velocity, given what
    // the rest of the body does (damped least squares), whatever they were commanded.
    m_.tips_jac(x, jac_.data());
    const Eigen::Map<const Eigen::MatrixXd> J(jac_.data(), 2 * m_.ntips, m_.nx);
    for (const Drag& d : drags_) {
        const std::vector<int>& own = own_joints_[static_cast<std::size_t>(d.tip)];
        if (own.empty()) continue;
        Eigen::Vector2d v(d.vx, d.vy);
        for (int i = 0; i < m_.nq && i < nu; ++i)
            if (std::find(own.begin(), own.end(), i) == own.end()) v -= J.block(2 * d.tip, i, 2, 1) * u_plant[i];
        Eigen::MatrixXd Jo(2, static_cast<Eigen::Index>(own.size()));
        for (std::size_t c = 0; c < own.size(); ++c) Jo.col(static_cast<Eigen::Index>(c)) = J.block(2 * d.tip, own[c], 2, 1);
        const Eigen::VectorXd q = Jo.transpose() * (Jo * Jo.transpose() + 1e-6 * Eigen::Matrix2d::Identity()).ldlt().solve(v);
        for (std::size_t c = 0; c < own.size(); ++c) u_plant[own[c]] = q[static_cast<Eigen::Index>(c)];
    }
}

void Disturber::finish(ClimbResult& r) const {
    std::vector<std::string> parts;
    auto limb = [&](int k) { return k >= 0 ? format(" (%s on it)", m_.tip_names[k]) : std::string(" (no tip on it)"); };
    for (const DisturbanceEvent& e : events_) {
        if (e.kind == "fail") parts.push_back(format("hold %d gave way at %.2f s%s", e.hold, e.t, limb(e.limb).c_str()));
        else if (e.kind == "slip") parts.push_back(format("hold %d slipped %g m at %.2f s%s", e.hold, d_.slip_offset, e.t, limb(e.limb).c_str()));
        else if (e.kind == "push") parts.push_back(format("push %g m at %.2f s", d_.push, e.t));
        else if (e.kind == "detected") parts.push_back(format("controller told of hold %d at %.2f s", e.hold, e.t));
        if (e.kind != "detected" && std::isnan(r.injected_at)) r.injected_at = e.t;
    }
    std::vector<std::string> continuous;
    if (d_.noise_std > 0) continuous.push_back(format("sensing noise %g", d_.noise_std));
    if (delay_steps_ > 0) continuous.push_back(format("measurement delay %g s", delay_steps_ * o_.dt_ctrl));
    if (d_.gain_error > 0) {
        std::string g;
        for (double x : gain_) g += (g.empty() ? "" : " ") + format("%.3f", x);
        continuous.push_back(format("speed gains %s", g.c_str()));
    }
    if (o_.plant_tau > 0) continuous.push_back(format("plant lag %g s", o_.plant_tau));
    if (!continuous.empty()) r.injected_at = 0.0;
    continuous.insert(continuous.end(), parts.begin(), parts.end());
    if (continuous.empty() && d_.any()) continuous.push_back("nothing drawn");
    for (const std::string& p : continuous) r.disturbance += (r.disturbance.empty() ? "" : "; ") + p;
    r.disturbances = events_;
    r.plant_holds = plant_;
    r.hold_changes = changes_;
}

}  // namespace climb::solver
