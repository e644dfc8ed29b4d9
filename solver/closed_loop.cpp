#include "solver/closed_loop.h"

#include "solver/disturbance.h"
#include "solver/limbs.h"
#include "solver/plant.h"
#include "solver/release/release_rule.h"
#include "solver/start_pose.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace climb::solver {

ClimbResult climb(const climb_model& m, const std::vector<WallHold>& wall, const ClimbOptions& o) {
    if (wall.empty()) throw std::invalid_argument("climb: a wall needs holds");
    const int nt = m.ntips, nx = m.nx, nu = m.nu;
    // The finish rule's holds must be holds a hand may take, or no run could finish.
    unsigned hands = 0;
    for (int k = 0; k < nt && k < 32; ++k)
        if (!is_foot(m, k)) hands |= 1u << k;
    bool finish_for_a_hand = o.finish_holds.empty();
    for (int j : o.finish_holds) {
        if (j < 0 || static_cast<std::size_t>(j) >= wall.size())
            throw std::invalid_argument("climb: finish hold index " + std::to_string(j) + " is not a hold of the wall");
        finish_for_a_hand |= (wall[static_cast<std::size_t>(j)].mask & hands) != 0;
    }
    if (!finish_for_a_hand)
        throw std::invalid_argument("climb: no hand of robot " + std::string(m.name) + " may use a finish hold");
    for (const auto& [name, w] : {std::pair{"Sm_limbs", &o.Sm_limbs}, {"Smf_limbs", &o.Smf_limbs}, {"Sh_limbs", &o.Sh_limbs}})
        if (!w->per_limb.empty() && static_cast<int>(w->per_limb.size()) != nt)
            throw std::invalid_argument(std::string("climb: ") + name + " has " + std::to_string(w->per_limb.size()) +
                                        " weights, robot " + m.name + " has " + std::to_string(nt) + " limbs");

    // The run's length in updates, checked in floating point: a cast of more than an int
    // holds is undefined (it made runs of 0 updates).
    const double steps_wanted = o.time_limit / o.dt_ctrl;
    if (!(o.dt_ctrl > 0) || !(steps_wanted >= 0) || !(steps_wanted < 1e9))
        throw std::invalid_argument("climb: time_limit " + std::to_string(o.time_limit) + " s over dt_ctrl " +
                                    std::to_string(o.dt_ctrl) + " s is not a number of updates a run can have");

    Ocp ocp = reference_ocp(m);
    ocp.stages = o.stages;
    ocp.horizon = o.horizon;
    ocp.hessian = o.hessian;
    ocp.integrator = o.integrator;
    ocp.quadrature = o.quadrature;
    ocp.u_lower.assign(nu, -o.u_bound);
    ocp.u_upper.assign(nu, o.u_bound);
    ocp.p[m.p_sigma] = o.sigma;
    set_boundary_parameters(m, o.bounds, o.floor_weight, ocp.p);
    if (m.p_vref >= 0) ocp.p[m.p_vref] = o.v_ref;
    for (int k = 0; k < nt; ++k) {
        ocp.p[m.p_sm + k] = o.sm(m, k);
        ocp.p[m.p_smf + k] = o.smf(m, k);
        ocp.p[m.p_sh + k] = o.sh(m, k);
    }
    ocp.p[m.p_sh + nt] = o.Sh;  // the waist's
    for (int i = 0; i < nu; ++i) ocp.p[m.p_su + i] = o.Su;
    for (const WallHold& h : wall) ocp.holds.insert(ocp.holds.end(), {h.x, h.y, h.s, static_cast<double>(h.mask)});

    // No floor weight, no lift: the start as the fit left it.
    const double lift = o.floor_weight > 0 ? start_lift_weight : 0.0;
    const StartPose start = o.start_pose.empty() ? fit_start_pose(m, wall, o.start_holds, o.start_on_holds, o.bounds, lift)
                                                 : given_start_pose(m, wall, o.start_holds, o.start_pose);
    // A goal the start already reaches is no climb (it would be "climbed" at 0 s).
    if (o.finish_holds.empty() && start.x[m.nlinks + 1] >= o.goal_height)
        throw std::invalid_argument("climb: goal_height " + std::to_string(o.goal_height) +
                                    " m is not above the start's waist height " + std::to_string(start.x[m.nlinks + 1]) +
                                    " m: nothing to climb");
    std::vector<double> x = start.x;
    if (o.start_perturbation > 0) {
        std::mt19937_64 rng(o.seed);
        std::uniform_real_distribution<double> d(-o.start_perturbation, o.start_perturbation);
        for (int i = 0; i < m.nlinks; ++i) x[i] += d(rng);
    }
    std::vector<double> tips(2 * nt), tips_next(2 * nt), x_next(nx);
    m.tips(x.data(), tips.data());

    // The controller's wall: the plant's until a disturbance (solver/disturbance.h) makes
    // them differ and the controller is told; the release rule keeps a reference to it.
    std::vector<WallHold> controller_wall = wall;
    const std::unique_ptr<ReleaseRule> rule = make_release_rule(o.release, m, controller_wall, o);
    std::vector<double> qh(nt + 1, 0.0);
    rule->start({0.0, x.data(), tips.data(), qh.data()}, ocp);

    // A predicted-Qh model (qh = predicted) carries Qh as states: every prediction
    // starts from the measured Qh (clamped, under arbitration) with its clock at zero.
    auto seed_qh = [&](std::vector<double>& state) {
        if (m.x_qh < 0) return;
        for (int k = 0; k <= nt; ++k) state[m.x_qh + k] = qh[k];
        state[m.x_qh + nt + 1] = 0.0;
    };
    seed_qh(x);

    // A converged solve before the first update (docs/method.md §7: without it RTI
    // leaves the reference at once), handed to the closed-loop optimiser.
    OptimizerOptions solver_options = o.optimizer_options ? *o.optimizer_options : default_options(o.optimizer);
    if (solver_options.shift_fraction <= 0) solver_options.shift_fraction = o.dt_ctrl / ocp.stage_length();
    if (solver_options.sqp.qp_budget == kQpBudgetPerPeriod)
        solver_options.sqp.qp_budget = std::max(1, static_cast<int>(std::lround(kQpPassesPerSecond * o.dt_ctrl)));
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
    Ocp solve_ocp = ocp;  // what each update solves: `ocp` with the holds no mask admits left out

    ClimbResult r;
    r.solver_version = solver->version();
    r.start_holds = start.holds;
    r.start_residuals = start.residuals;
    for (double d : start.residuals) r.start_off_holds += d > o.start_tolerance;
    std::vector<HoldPoint> points;
    for (const WallHold& h : wall) points.push_back({h.id, h.x, h.y});
    MetricsOptions mo = o.metrics;
    mo.goal_height = o.goal_height;
    mo.finish_holds = o.finish_holds;
    mo.finish_limbs = hands;
    const bool finish_rule = !o.finish_holds.empty();
    // The plant's holds (what a tip can hold): a hold that gives way or slips changes here.
    std::vector<HoldPoint> plant_points = points;
    HoldingTracker holding(plant_points, nt, mo);
    std::optional<Disturber> disturber;
    if (o.disturb.any() || o.plant_tau > 0) disturber.emplace(m, o, plant_points, controller_wall, ocp);
    // What the controller measures (with a disturber: delayed, noisy) and its Qh's last tips.
    std::vector<double> x_meas(nx), tips_meas(2 * nt), tips_meas_prev(2 * nt), u_plant(nu);
    double waist_meas_prev = 0.0;
    bool supported = false;  // min_support reached at some time
    double below_since = std::numeric_limits<double>::quiet_NaN();
    // The plant check: every joint point inside the floor and the edges, to floor_tolerance.
    std::vector<double> joint_points(2 * (m.nlinks + 1));
    auto check_boundary = [&](const double* state, double time) {
        const double depth = boundary_depth(m, state, o.bounds, joint_points.data());
        r.floor_depth = std::max(r.floor_depth, depth);
        if (depth > o.floor_tolerance && r.floor_violation_time < 0) {
            r.floor_violation_time = time;
        }
    };
    check_boundary(x.data(), 0.0);
    std::vector<ClimbSample> samples;
    std::vector<double> plan, u(nu);
    int plan_age = 0;
    long iterations = 0;
    double t = 0.0;
    const int steps = static_cast<int>(std::ceil(steps_wanted - 1e-9));
    for (int step = 0; step <= steps; ++step) {
        t = step * o.dt_ctrl;
        samples.push_back({t, tips, x[m.nlinks + 1]});
        // A body in the floor (or through an edge) is no climb: the run ends there.
        if (r.floor_violation_time >= 0) {
            r.status = "floor_violated";
            break;
        }
        if (disturber) disturber->before_sample(t, holding);
        holding.update(t, tips.data());
        // Done: the waist at the goal, or (the finish rule) a hand has grasped a finish hold.
        const bool done = finish_rule ? finish_reached(holding, mo, t, o.dt_ctrl) : x[m.nlinks + 1] >= o.goal_height;
        if (done || step == steps) break;
        // A climb needs support: once established, a run that has fewer than
        // min_support limbs holding for longer than support_grace has fallen.
        if (holding.support() >= o.min_support) {
            supported = true;
            below_since = std::numeric_limits<double>::quiet_NaN();
        } else if (supported) {
            if (std::isnan(below_since)) below_since = t;
            if (t - below_since > o.support_grace + 1e-9) {
                r.status = "lost_support";
                r.lost_support_time = below_since;
                break;
            }
        }

        // The measured state: the plant's, or with a disturber its delayed, noisy view,
        // from which the controller also advances Qh (the rise of the tips it measures).
        std::vector<double>* measured = &x;
        const double* measured_tips = tips.data();
        if (disturber) {
            disturber->measure(x, x_meas);
            m.tips(x_meas.data(), tips_meas.data());
            if (step > 0) {
                for (int k = 0; k < nt; ++k) qh[k] += o.v_ref * o.dt_ctrl - (tips_meas[2 * k + 1] - tips_meas_prev[2 * k + 1]);
                qh[nt] += o.v_ref * o.dt_ctrl - (x_meas[m.nlinks + 1] - waist_meas_prev);
                rule->adjust_qh(o.dt_ctrl, qh);
            }
            tips_meas_prev = tips_meas;
            waist_meas_prev = x_meas[m.nlinks + 1];
            measured = &x_meas;
            measured_tips = tips_meas.data();
        }
        for (int k = 0; k <= nt; ++k) ocp.p[m.p_qh + k] = qh[k];
        rule->update({t, measured->data(), measured_tips, qh.data()}, ocp);

        seed_qh(*measured);
        copy_admitted_holds(ocp, solve_ocp);
        const SolveStats st = solver->solve(solve_ocp, measured->data());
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
            if (r.first_failure.empty()) r.first_failure = to_string(st.status);
            ++plan_age;
        }
        const int stage = std::min(static_cast<int>(plan_age * o.dt_ctrl / ocp.stage_length()), o.stages - 1);
        if (plan.empty()) std::fill(u.begin(), u.end(), 0.0);
        else std::copy(plan.begin() + stage * nu, plan.begin() + (stage + 1) * nu, u.begin());
        if (o.record_trace)
            r.trace.push_back({t, x, u, tips, qh, rule->flying(),
                               st.seconds, st.iterations, st.qp_iterations, st.line_search_cuts, st.kkt,
                               st.cost, to_string(st.status)});

        // The plant, integrated by CVODE over the update with u held. A plant that
        // cannot be integrated ends the run (its metrics up to here stay).
        try {
            if (disturber) {
                disturber->plant_input(t, x.data(), u.data(), u_plant.data());
                plant.advance(u_plant.data(), o.dt_ctrl);
            } else {
                plant.advance(u.data(), o.dt_ctrl);
            }
        } catch (const std::exception& e) {
            r.status = std::string("plant_failed: ") + e.what();
            break;
        }
        std::copy(plant.state(), plant.state() + nx, x_next.begin());
        check_boundary(x_next.data(), t + o.dt_ctrl);
        m.tips(x_next.data(), tips_next.data());
        // Qh_k = integral of (v_ref - v_k,y): exactly v_ref dt - (rise of tip k) per update
        // (with a disturber, of the measured tips, at the next update).
        if (!disturber) {
            for (int k = 0; k < nt; ++k) qh[k] += o.v_ref * o.dt_ctrl - (tips_next[2 * k + 1] - tips[2 * k + 1]);
            qh[nt] += o.v_ref * o.dt_ctrl - (x_next[m.nlinks + 1] - x[m.nlinks + 1]);
            rule->adjust_qh(o.dt_ctrl, qh);
        }
        x.swap(x_next);
        tips.swap(tips_next);
    }

    if (disturber) disturber->finish(r);
    r.metrics = disturber ? climb_metrics(samples, points, nt, mo, r.hold_changes) : climb_metrics(samples, points, nt, mo);
    r.solve_time = solve_time_stats(r.solve_seconds, o.dt_ctrl);
    r.mean_iterations = r.updates ? static_cast<double>(iterations) / r.updates : 0.0;
    if (r.status.empty()) r.status = r.metrics.climbed ? "climbed" : "time_limit";
    return r;
}

}  // namespace climb::solver
