#include "solver/closed_loop.h"

#include "solver/plant.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace climb::solver {

namespace {

// The hold nearest to tip k (tips: x0 y0 x1 y1 ...) among those limb k may use;
// the first listed on ties; -1 if there is none.
int nearest_hold(const std::vector<WallHold>& wall, int k, const double* tips) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < wall.size(); ++j) {
        if (!((wall[j].mask >> k) & 1u)) continue;
        const double d = std::hypot(tips[2 * k] - wall[j].x, tips[2 * k + 1] - wall[j].y);
        if (d < best_d) {
            best_d = d;
            best = static_cast<int>(j);
        }
    }
    return best;
}

// The release arbitration of spec section 8, as state carried between updates:
//  * one limb at a time may let go: the holding limb with the largest Qh (ties
//    to the lowest tip); it stays designated until it grasps a new hold;
//  * its field sums only the free holds above the one it left (a foot's only
//    those below the waist); every other limb's field holds only its own hold,
//    with Sm and Smf multiplied by holding_weight;
//  * after regrasp_timeout without a new grasp (and again after every further
//    timeout) its field is the one free hold, no lower than the one it left and
//    within reach, nearest to its tip (the old hold if none is);
//  * its grasp is any free hold, no lower than the one it left, held for
//    t_grasp_min; holding limbs have no speed reward (Sh = 0), the waist keeps its.
class Arbitration {
public:
    Arbitration(const climb_model& m, const std::vector<WallHold>& wall, const ClimbOptions& o)
        : m_(m), wall_(wall), o_(o), own_(m.ntips, -1), near_count_(m.ntips, 0), near_hold_(m.ntips, -1),
          root_link_(m.ntips, -1), reach_(m.ntips, 0.0), points_(2 * (m.nlinks + 1)) {
        // A limb is the chain of links from its tip up to the first link shared with
        // another limb (the torso for an arm, the pelvis for a leg); its root is
        // where that chain starts and its reach the chain's length.
        std::vector<int> children(m.nlinks, 0);
        for (int i = 0; i < m.nlinks; ++i)
            if (m.link_parent[i] >= 0) ++children[m.link_parent[i]];
        for (int k = 0; k < m.ntips; ++k) {
            int link = m.tip_link[k];
            reach_[k] = m.link_length[link];
            while (m.link_parent[link] >= 0 && children[m.link_parent[link]] == 1) {
                link = m.link_parent[link];
                reach_[k] += m.link_length[link];
            }
            root_link_[k] = m.link_parent[link];  // -1: the limb hangs off the waist
        }
    }

    // Each limb starts attached to the hold nearest its tip.
    void start(const double* tips) {
        for (int k = 0; k < m_.ntips; ++k) own_[k] = nearest_hold(wall_, k, tips);
    }

    // Decide fields and weights for this update; writes the hold masks and the
    // Sm/Smf blocks of p.
    void update(double t, const double* x, const double* tips, double waist_y, const double* qh,
                std::vector<double>& holds, std::vector<double>& p) {
        m_.link_points(x, points_.data());
        detect_grasp(t, tips, waist_y);
        if (flying_ < 0) choose_limb(t, tips, waist_y, qh);
        // A moving limb whose field has emptied (the waist moved, a hold was taken)
        // would be pulled by nothing but its speed reward: it settles at once.
        if (flying_ >= 0 && t - since_ < o_.regrasp_timeout && !has_candidate(flying_, waist_y))
            since_ = t - o_.regrasp_timeout;
        for (std::size_t j = 0; j < wall_.size(); ++j) {
            unsigned mask = 0;
            for (int k = 0; k < m_.ntips; ++k)
                if (visible(k, static_cast<int>(j), t, waist_y)) mask |= 1u << k;
            holds[j * CLIMB_HOLD_STRIDE + 3] = static_cast<double>(mask & wall_[j].mask);
        }
        for (int k = 0; k < m_.ntips; ++k) {
            // Only a limb that is looking for a higher hold is free of the holding
            // weight and rewarded for rising; one that settles after its timeout is
            // held like the others (it may have to go back down). Holding limbs get
            // no speed reward: with every Qh near its clamp, the rewards of four limbs
            // and the waist outweigh every well and the whole body lunges up the wall
            // off its holds (watched near the top of both walls); the waist's reward
            // alone lifts the body between the holds.
            const bool searching = k == flying_ && t - since_ < o_.regrasp_timeout;
            const double w = searching ? 1.0 : o_.holding_weight;
            p[m_.p_sm + k] = o_.Sm * w;
            p[m_.p_smf + k] = o_.Smf * w;
            p[m_.p_sh + k] = searching ? o_.Sh : 0.0;
        }
    }

    int flying() const { return flying_; }

private:
    const climb_model& m_;
    const std::vector<WallHold>& wall_;
    const ClimbOptions& o_;
    std::vector<int> own_;         // the hold each limb is attached to
    std::vector<int> near_count_;  // consecutive updates near near_hold_
    std::vector<int> near_hold_;
    int flying_ = -1;              // the designated limb, or -1
    int left_ = -1;                // the hold it left
    double since_ = 0.0;           // when it was designated
    int fallback_ = -1;            // after the timeout: the one hold it may take
    int fallback_period_ = 0;      // timeouts elapsed when fallback_ was chosen
    std::vector<int> root_link_;   // per limb: the link its chain hangs off (-1 = waist)
    std::vector<double> reach_;    // per limb: length of its chain
    std::vector<double> points_;   // link_points of the current state

    // Within reach_fraction of the limb's length from its root, in the current pose.
    bool reachable(int k, int j) const {
        const int r = root_link_[k] + 1;  // index into link_points: 0 = waist
        const double d = std::hypot(wall_[j].x - points_[2 * r], wall_[j].y - points_[2 * r + 1]);
        return d <= o_.reach_fraction * reach_[k];
    }

    static bool is_foot(const climb_model& m, int k) {
        // Tips whose link chain starts at a link pointing down in the nominal pose
        // are feet: their field is limited to holds below the waist.
        int link = m.tip_link[k];
        while (m.link_parent[link] >= 0) link = m.link_parent[link];
        return m.x_nominal[link] < 0;
    }

    double distance(int k, const double* tips, int j) const {
        return std::hypot(tips[2 * k] - wall_[j].x, tips[2 * k + 1] - wall_[j].y);
    }

    bool free_hold(int j, int self) const {
        for (int k = 0; k < m_.ntips; ++k)
            if (k != self && own_[k] == j) return false;
        return true;
    }

    // A hold limb k may reach for when it lets go of hold `left`.
    bool candidate(int k, int j, int left, double waist_y) const {
        const bool above = wall_[j].y > wall_[left].y + 1e-9;
        const bool foot_ok = !is_foot(m_, k) || wall_[j].y < waist_y;
        return j != left && above && foot_ok && free_hold(j, k) && reachable(k, j);
    }

    // Whether hold j is in limb k's field now.
    bool visible(int k, int j, double t, double waist_y) const {
        if (k != flying_) return own_[k] == j;
        if (t - since_ >= o_.regrasp_timeout) return j == (fallback_ >= 0 ? fallback_ : left_);
        return candidate(k, j, left_, waist_y);
    }

    // A grasp: the designated limb within r_grasp of a hold of its field other than
    // the one it left, for t_grasp_min.
    void detect_grasp(double t, const double* tips, double waist_y) {
        if (flying_ < 0) return;
        const int k = flying_;
        // Any free hold no lower than the one it left counts, in its field or not
        // (a foot that reaches a hold just above the waist has climbed); one another
        // limb holds, or a lower one, does not: passing over it is not a grasp.
        int j = -1;
        double grasp_d = o_.metrics.r_grasp;
        for (std::size_t i = 0; i < wall_.size(); ++i) {
            const double d = distance(k, tips, static_cast<int>(i));
            const bool ok = wall_[i].y >= wall_[left_].y - 1e-9 && free_hold(static_cast<int>(i), k);
            if (d <= grasp_d && ok && ((wall_[i].mask >> k) & 1u)) {
                grasp_d = d;
                j = static_cast<int>(i);
            }
        }
        if (j >= 0 && j == near_hold_[k]) ++near_count_[k];
        else near_count_[k] = j >= 0 ? 1 : 0;
        near_hold_[k] = j;
        const bool timed_out = t - since_ >= o_.regrasp_timeout;
        const bool allowed = j >= 0 && (timed_out || j != left_);
        if (allowed && near_count_[k] * o_.dt_ctrl >= o_.metrics.t_grasp_min - 1e-9) {
            own_[k] = j;
            flying_ = -1;
        }
        // Every regrasp_timeout in flight: the nearest free hold no lower than the
        // one it left (that hold included) within reach; the old hold when none is.
        // Re-chosen at each timeout: a limb pushed away from its choice (the body
        // moved on) is not left chasing a well too far to pull it.
        const int period = static_cast<int>((t - since_) / o_.regrasp_timeout + 1e-9);
        if (period > fallback_period_) {
            fallback_period_ = period;
            int best = -1;
            double best_d = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < wall_.size(); ++i) {
                const int h = static_cast<int>(i);
                if (wall_[i].y < wall_[left_].y - 1e-9 || !free_hold(h, k) || !((wall_[i].mask >> k) & 1u)) continue;
                if (h != left_ && ((is_foot(m_, k) && wall_[i].y >= waist_y) || !reachable(k, h))) continue;
                const double d = distance(k, tips, h);
                if (d < best_d) {
                    best_d = d;
                    best = h;
                }
            }
            fallback_ = best >= 0 ? best : left_;
        }
    }

    // Designate the holding limb with the largest Qh; only limbs at their own hold count.
    bool has_candidate(int k, double waist_y) const {
        for (std::size_t j = 0; j < wall_.size(); ++j)
            if (((wall_[j].mask >> k) & 1u) && candidate(k, static_cast<int>(j), own_[k], waist_y)) return true;
        return false;
    }

    void choose_limb(double t, const double* tips, double waist_y, const double* qh) {
        int best = -1;
        for (int k = 0; k < m_.ntips; ++k) {
            if (own_[k] < 0 || distance(k, tips, own_[k]) > o_.metrics.r_grasp) continue;
            if (!has_candidate(k, waist_y)) continue;
            if (best < 0 || qh[k] > qh[best] || (qh[k] == qh[best] && tips[2 * k + 1] < tips[2 * best + 1])) best = k;
        }
        // Every limb must be holding before one may go (none is still returning).
        for (int k = 0; k < m_.ntips; ++k)
            if (own_[k] < 0 || distance(k, tips, own_[k]) > o_.metrics.r_grasp) return;
        if (best < 0) return;
        flying_ = best;
        left_ = own_[best];
        since_ = t;
        fallback_ = -1;
        fallback_period_ = 0;
        near_count_[best] = 0;
        near_hold_[best] = -1;
    }
};

// The nominal pose moved, in the least-squares sense, so that every tip sits on
// its start hold (spec section 2): Gauss-Newton on |tips(x) - holds|^2 with a
// small pull towards the nominal pose, which keeps the redundant joints put; then,
// with lift > 0, out of the floor and the edges (lift_into_bounds).
std::vector<double> start_pose(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start,
                               const WallBounds& bounds, double lift) {
    const int nt = m.ntips, nq = m.nq;
    std::vector<double> x(m.x_nominal, m.x_nominal + m.nx), tips(2 * nt), J(2 * nt * m.nx);
    const Eigen::Map<const Eigen::VectorXd> nominal(m.x_nominal, nq);
    // Levenberg-Marquardt damping: the tips fix 8 of 12 coordinates, and plain
    // Gauss-Newton takes radian-sized steps along the other 4.
    const double pull = 1e-3, damping = 1e-2;
    for (int it = 0; it < 100; ++it) {
        m.tips(x.data(), tips.data());
        m.tips_jac(x.data(), J.data());
        Eigen::VectorXd r(2 * nt);
        for (int k = 0; k < nt; ++k) {
            r[2 * k] = tips[2 * k] - wall[start[k]].x;
            r[2 * k + 1] = tips[2 * k + 1] - wall[start[k]].y;
        }
        const Eigen::MatrixXd Jq = Eigen::Map<const Eigen::MatrixXd>(J.data(), 2 * nt, m.nx).leftCols(nq);
        Eigen::Map<Eigen::VectorXd> q(x.data(), nq);
        const Eigen::MatrixXd H = Jq.transpose() * Jq + (pull + damping) * Eigen::MatrixXd::Identity(nq, nq);
        const Eigen::VectorXd step = -H.ldlt().solve(Jq.transpose() * r + pull * (q - nominal));
        q += step;
        for (int i = 0; i < nq; ++i) x[i] = std::clamp(x[i], m.x_lower[i], m.x_upper[i]);
        if (step.lpNorm<Eigen::Infinity>() < 1e-12) break;
    }
    if (lift > 0) {
        std::vector<double> targets;
        for (int k = 0; k < nt; ++k) targets.insert(targets.end(), {wall[start[k]].x, wall[start[k]].y});
        lift_into_bounds(m, bounds, targets.data(), pull, lift, x);
    }
    return x;
}

}  // namespace

ClimbResult climb(const climb_model& m, const std::vector<WallHold>& wall, const ClimbOptions& o) {
    if (wall.empty()) throw std::invalid_argument("climb: a wall needs holds");
    const int nt = m.ntips, nx = m.nx, nu = m.nu;

    Ocp ocp = reference_ocp(m);
    ocp.stages = o.stages;
    ocp.horizon = o.horizon;
    ocp.hessian = o.hessian;
    ocp.integrator = o.integrator;
    ocp.u_lower.assign(nu, -o.u_bound);
    ocp.u_upper.assign(nu, o.u_bound);
    ocp.p[m.p_sigma] = o.sigma;
    set_boundary_parameters(m, o.bounds, o.floor_weight, ocp.p);
    if (m.p_vref >= 0) ocp.p[m.p_vref] = o.v_ref;
    for (int k = 0; k < nt; ++k) {
        ocp.p[m.p_sm + k] = o.Sm;
        ocp.p[m.p_smf + k] = o.Smf;
    }
    for (int k = 0; k <= nt; ++k) ocp.p[m.p_sh + k] = o.Sh;
    for (int i = 0; i < nu; ++i) ocp.p[m.p_su + i] = o.Su;
    for (const WallHold& h : wall) ocp.holds.insert(ocp.holds.end(), {h.x, h.y, h.s, static_cast<double>(h.mask)});

    // A climber starts on holds: each tip on the hold nearest to it in the nominal
    // pose unless the caller names them (from the nominal pose itself the tips need
    // a fraction of a second to fall into their wells, with nothing holding).
    std::vector<int> start = o.start_holds;
    if (start.empty() && o.start_on_holds) {
        std::vector<double> nominal_tips(2 * nt);
        m.tips(m.x_nominal, nominal_tips.data());
        for (int k = 0; k < nt; ++k) {
            const int best = nearest_hold(wall, k, nominal_tips.data());
            if (best < 0) throw std::invalid_argument("climb: no hold on the wall that limb " + std::to_string(k) + " may use");
            start.push_back(best);
        }
    }
    if (!start.empty() && static_cast<int>(start.size()) != nt)
        throw std::invalid_argument("climb: start_holds needs one hold per limb");
    // The fit's floor weight, relative to the tips' unit weight: a joint in the floor
    // outweighs a tip off its hold by far. No floor weight, no lift (as before it).
    const double lift = o.floor_weight > 0 ? 1e4 : 0.0;
    std::vector<double> x = start.empty() ? std::vector<double>(m.x_nominal, m.x_nominal + nx)
                                          : start_pose(m, wall, start, o.bounds, lift);
    if (o.start_perturbation > 0) {
        std::mt19937_64 rng(o.seed);
        std::uniform_real_distribution<double> d(-o.start_perturbation, o.start_perturbation);
        for (int i = 0; i < m.nlinks; ++i) x[i] += d(rng);
    }
    std::vector<double> tips(2 * nt), tips_next(2 * nt), x_next(nx);
    m.tips(x.data(), tips.data());

    Arbitration arbitration(m, wall, o);
    std::vector<double> qh(nt + 1, 0.0);
    if (o.release == Release::Arbitrated) {
        arbitration.start(tips.data());
        arbitration.update(0.0, x.data(), tips.data(), x[m.nlinks + 1], qh.data(), ocp.holds, ocp.p);
    }

    // A predicted-Qh model (qh = predicted) carries Qh as states: every prediction
    // starts from the measured Qh (clamped, under arbitration) with its clock at zero.
    auto seed_qh = [&](std::vector<double>& state) {
        if (m.x_qh < 0) return;
        for (int k = 0; k <= nt; ++k) state[m.x_qh + k] = qh[k];
        state[m.x_qh + nt + 1] = 0.0;
    };
    seed_qh(x);

    // A converged solve before the first update (spec section 7: without it RTI
    // leaves the reference at once), handed to the closed-loop optimiser.
    OptimizerOptions solver_options = o.optimizer_options ? *o.optimizer_options : default_options(o.optimizer);
    if (solver_options.shift_fraction <= 0) solver_options.shift_fraction = o.dt_ctrl / ocp.stage_length();
    auto solver = make_optimizer(o.optimizer, m, o.stages, &solver_options);
    // It always predicts with the discrete integrator: a start is a start, and with
    // CVODES a converged solve costs minutes.
    {
        auto start = make_optimizer("sqp", m, o.stages);
        Ocp start_ocp = ocp;
        start_ocp.integrator = Integrator::Discrete;
        start->solve(start_ocp, x.data());
        solver->set_guess(start->states(), start->inputs());
    }

    Plant plant(m, PlantOptions{o.plant_tau});
    plant.reset(x.data());

    ClimbResult r;
    r.solver_version = solver->version();
    // The plant check: every joint point inside the floor and the edges, to floor_tolerance.
    std::vector<double> joint_points(2 * (m.nlinks + 1));
    auto check_boundary = [&](const double* state, double time) {
        const double depth = boundary_depth(m, state, o.bounds, joint_points.data());
        r.floor_depth = std::max(r.floor_depth, depth);
        if (depth > o.floor_tolerance && r.floor_violation_time < 0) {
            r.floor_violation_time = time;
            r.floor_status = "floor_violated";
        }
    };
    check_boundary(x.data(), 0.0);
    std::vector<ClimbSample> samples;
    std::vector<double> plan, u(nu);
    int plan_age = 0;
    long iterations = 0;
    double t = 0.0;
    const int steps = static_cast<int>(std::ceil(o.time_limit / o.dt_ctrl - 1e-9));
    for (int step = 0; step <= steps; ++step) {
        t = step * o.dt_ctrl;
        samples.push_back({t, tips, x[m.nlinks + 1]});
        if (x[m.nlinks + 1] >= o.goal_height || step == steps) break;

        for (int k = 0; k <= nt; ++k) ocp.p[m.p_qh + k] = qh[k];
        if (o.release == Release::Arbitrated)
            arbitration.update(t, x.data(), tips.data(), x[m.nlinks + 1], qh.data(), ocp.holds, ocp.p);

        seed_qh(x);
        const SolveStats st = solver->solve(ocp, x.data());
        ++r.updates;
        iterations += st.iterations;
        r.final_cost = st.cost;
        r.solve_seconds.push_back(st.seconds);
        const bool failed = st.status == SolveStatus::QpFailed || st.status == SolveStatus::NonFinite ||
                            st.status == SolveStatus::LineSearchFailed;
        if (!failed) {
            plan = solver->inputs();
            plan_age = 0;
            const std::vector<double>& predicted = solver->states();
            for (std::size_t i = 0; i + nx <= predicted.size(); i += nx)
                r.predicted_floor_depth = std::max(r.predicted_floor_depth,
                                                   boundary_depth(m, &predicted[i], o.bounds, joint_points.data()));
        } else {
            // Keep the previous plan, shifted by the updates since it was made.
            ++r.solver_failures;
            if (r.status.empty()) r.status = to_string(st.status);
            ++plan_age;
        }
        const int stage = std::min(static_cast<int>(plan_age * o.dt_ctrl / ocp.stage_length()), o.stages - 1);
        if (plan.empty()) std::fill(u.begin(), u.end(), 0.0);
        else std::copy(plan.begin() + stage * nu, plan.begin() + (stage + 1) * nu, u.begin());
        if (o.record_trace)
            r.trace.push_back({t, x, u, tips, qh, o.release == Release::Arbitrated ? arbitration.flying() : -1,
                               st.seconds, st.iterations, st.qp_iterations, st.line_search_cuts, st.kkt,
                               st.cost, to_string(st.status)});

        // The plant, integrated by CVODE over the update with u held. A plant that
        // cannot be integrated ends the run (its metrics up to here stay).
        try {
            plant.advance(u.data(), o.dt_ctrl);
        } catch (const std::exception& e) {
            r.status = std::string("plant_failed: ") + e.what();
            break;
        }
        std::copy(plant.state(), plant.state() + nx, x_next.begin());
        check_boundary(x_next.data(), t + o.dt_ctrl);
        m.tips(x_next.data(), tips_next.data());
        // Qh_k = integral of (v_ref - v_k,y): exactly v_ref dt - (rise of tip k) per update.
        for (int k = 0; k < nt; ++k) qh[k] += o.v_ref * o.dt_ctrl - (tips_next[2 * k + 1] - tips[2 * k + 1]);
        qh[nt] += o.v_ref * o.dt_ctrl - (x_next[m.nlinks + 1] - x[m.nlinks + 1]);
        // Clamps and leak belong to the arbitration; the patent's rule has neither.
        if (o.release == Release::Arbitrated && o.qh_leak > 0)
            for (double& q : qh) q -= o.qh_leak * o.dt_ctrl * q;
        if (o.release == Release::Arbitrated && o.qh_max > 0)
            for (double& q : qh) q = std::clamp(q, 0.0, o.qh_max);
        x.swap(x_next);
        tips.swap(tips_next);
    }

    std::vector<HoldPoint> points;
    for (const WallHold& h : wall) points.push_back({h.id, h.x, h.y});
    MetricsOptions mo = o.metrics;
    mo.goal_height = o.goal_height;
    r.metrics = climb_metrics(samples, points, nt, mo);
    r.solve_time = solve_time_stats(r.solve_seconds, o.dt_ctrl);
    r.mean_iterations = r.updates ? static_cast<double>(iterations) / r.updates : 0.0;
    if (r.status.empty()) r.status = r.metrics.climbed ? "climbed" : "time_limit";
    return r;
}

}  // namespace climb::solver
