#include "cli/parameters.h"

#include "solver/release/release_rule.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <utility>
#include <vector>

namespace climb::cli {

using climb::solver::ClimbOptions;
using climb::solver::Hessian;
using climb::solver::Quadrature;
using climb::solver::OptimizerOptions;

using climb::solver::WarmStart;

namespace {

double parse_real(const std::string& name, const std::string& v) {
    const char* s = v.c_str();
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(s, &end);
    if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
        throw std::invalid_argument("parameter '" + name + "': '" + v + "' is not a finite number");
    return d;
}

int parse_int(const std::string& name, const std::string& v) {
    const double d = parse_real(name, v);
    if (d != std::floor(d) || std::fabs(d) > 1e9)
        throw std::invalid_argument("parameter '" + name + "': '" + v + "' is not an integer");
    return static_cast<int>(d);
}

void require(bool ok, const std::string& name, const std::string& v, const char* what) {
    if (!ok) throw std::invalid_argument("parameter '" + name + "': " + v + " " + what);
}

struct Parameter {
    ParameterInfo info;
    std::function<std::string(const RunOptions&)> get;
    std::function<void(RunOptions&, const std::string& name, const std::string& value)> set;
};

// A numeric field of RunOptions (`field` maps the options to it) with a lower bound.
template <class Get>
Parameter real_param(const char* name, const char* unit, const char* help, Get field, double lower, bool strict) {
    return {{name, unit, help},
            [field](const RunOptions& o) { return format_number(field(o)); },
            [field, lower, strict](RunOptions& o, const std::string& n, const std::string& v) {
                const double d = parse_real(n, v);
                require(strict ? d > lower : d >= lower, n, v, strict ? fmt::format("must be > {}", lower).c_str()
                                                                      : fmt::format("must be >= {}", lower).c_str());
                field(o) = d;
            }};
}

// An integer field with bounds: the upper one keeps a run's memory and time per update
// within reach (README "Limits").
template <class Get>
Parameter int_param(const char* name, const char* unit, const char* help, Get field, int lower, int upper) {
    return {{name, unit, help}, [field](const RunOptions& o) { return std::to_string(field(o)); },
            [field, lower, upper](RunOptions& o, const std::string& n, const std::string& v) {
                const int i = parse_int(n, v);
                require(i >= lower, n, v, fmt::format("must be >= {}", lower).c_str());
                require(i <= upper, n, v, fmt::format("must be <= {}", upper).c_str());
                field(o) = i;
            }};
}

// A probability: a number in [0, 1].
template <class Get>
Parameter probability_param(const char* name, const char* help, Get field) {
    return {{name, "", help}, [field](const RunOptions& o) { return format_number(field(o)); },
            [field](RunOptions& o, const std::string& n, const std::string& v) {
                const double d = parse_real(n, v);
                require(d >= 0 && d <= 1, n, v, "must be in [0, 1]");
                field(o) = d;
            }};
}

// A true/false field.
template <class Get>
Parameter bool_param(const char* name, const char* help, Get field) {
    return {{name, "", help}, [field](const RunOptions& o) { return std::string(field(o) ? "true" : "false"); },
            [field](RunOptions& o, const std::string& n, const std::string& v) {
                if (v == "true") field(o) = true;
                else if (v == "false") field(o) = false;
                else throw std::invalid_argument("parameter '" + n + "': '" + v + "' is not true or false");
            }};
}

// A field that takes one of a few named values ("is not a, b or c" otherwise); the
// table's text is what it shows.
template <class Get, class T>
Parameter choice_param(const char* name, const char* help, Get field, std::vector<std::pair<std::string, T>> choices) {
    return {{name, "", help},
            [field, choices](const RunOptions& o) {
                for (const auto& [text, value] : choices)
                    if (field(o) == value) return text;
                return std::string();
            },
            [field, choices](RunOptions& o, const std::string& n, const std::string& v) {
                std::string names;
                for (std::size_t i = 0; i < choices.size(); ++i) {
                    if (v == choices[i].first) {
                        field(o) = choices[i].second;
                        return;
                    }
                    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
                }
                throw std::invalid_argument("parameter '" + n + "': '" + v + "' is not " + names);
            }};
}

// A hands' or feet's weight: empty (the common weight) unless given.
template <class Get>
Parameter group_weight(const char* name, const char* help, Get field) {
    return {{name, "", help},
            [field](const RunOptions& o) { return std::isnan(field(o)) ? std::string() : format_number(field(o)); },
            [field](RunOptions& o, const std::string& n, const std::string& v) {
                const double d = parse_real(n, v);
                require(d >= 0, n, v, "must be >= 0");
                field(o) = d;
            }};
}

// One weight per limb, separated by spaces: empty (by group) unless given.
template <class Get>
Parameter limb_weights(const char* name, const char* help, Get field) {
    return {{name, "", help},
            [field](const RunOptions& o) {
                std::string text;
                for (double w : field(o)) text += (text.empty() ? "" : " ") + format_number(w);
                return text;
            },
            [field](RunOptions& o, const std::string& n, const std::string& v) {
                std::vector<double> w;
                std::size_t i = 0;
                while (i < v.size()) {
                    const std::size_t j = std::min(v.find(' ', i), v.size());
                    if (j > i) {
                        const double d = parse_real(n, v.substr(i, j - i));
                        require(d >= 0, n, v, "must be >= 0 each");
                        w.push_back(d);
                    }
                    i = j + 1;
                }
                require(!w.empty(), n, v, "needs one weight per limb");
                field(o) = w;
            }};
}

// Choices that are their own names (string fields), and enum choices named by to_string.
std::vector<std::pair<std::string, std::string>> names(std::initializer_list<const char*> list) {
    std::vector<std::pair<std::string, std::string>> v;
    for (const char* n : list) v.emplace_back(n, n);
    return v;
}
template <class E>
std::vector<std::pair<std::string, E>> enum_choices(std::initializer_list<E> list) {
    std::vector<std::pair<std::string, E>> v;
    for (E e : list) v.emplace_back(climb::solver::to_string(e), e);
    return v;
}

const std::vector<Parameter>& table() {
#define F(expr) [](auto& o) -> auto& { return expr; }
    static const std::vector<Parameter> t = {
        real_param("dt_ctrl", "s", "control update period", F(o.climb.dt_ctrl), 0.0, true),
        real_param("time_limit", "s", "a run that has not reached the goal by then fails", F(o.climb.time_limit), 0.0, true),
        real_param("goal_height", "m", "waist height that completes the climb", F(o.climb.goal_height), 0.0, true),
        real_param("v_ref", "m/s", "reference climbing speed of the speed-lag weights", F(o.climb.v_ref), 0.0, false),
        int_param("stages", "", "shooting stages over the horizon", F(o.climb.stages), 1, kMaxStages),
        real_param("horizon", "s", "prediction horizon T", F(o.climb.horizon), 0.0, true),
        real_param("sigma", "1/m^2", "width of the holds' potential wells", F(o.climb.sigma), 0.0, true),
        real_param("u_bound", "rad/s, m/s", "input bound |u_i|", F(o.climb.u_bound), 0.0, true),
        real_param("Sm", "", "running weight of every limb's potential field (Sm_k)", F(o.climb.Sm), 0.0, false),
        real_param("Smf", "", "terminal weight of every limb's potential field (Smf_k)", F(o.climb.Smf), 0.0, false),
        real_param("Sh", "", "weight of every limb's and the waist's speed-lag term (Sh_k)", F(o.climb.Sh), 0.0, false),
        real_param("Su", "", "weight of the inputs", F(o.climb.Su), 0.0, false),
        group_weight("Sm_hands", "Sm of the hands (default: Sm)", F(o.climb.Sm_limbs.hands)),
        group_weight("Sm_feet", "Sm of the feet (default: Sm)", F(o.climb.Sm_limbs.feet)),
        limb_weights("Sm_limbs", "Sm per limb in tip order, e.g. '3 3 1 1' (default: by group)", F(o.climb.Sm_limbs.per_limb)),
        group_weight("Smf_hands", "Smf of the hands (default: Smf)", F(o.climb.Smf_limbs.hands)),
        group_weight("Smf_feet", "Smf of the feet (default: Smf)", F(o.climb.Smf_limbs.feet)),
        limb_weights("Smf_limbs", "Smf per limb in tip order (default: by group)", F(o.climb.Smf_limbs.per_limb)),
        group_weight("Sh_hands", "Sh of the hands (default: Sh)", F(o.climb.Sh_limbs.hands)),
        group_weight("Sh_feet", "Sh of the feet (default: Sh)", F(o.climb.Sh_limbs.feet)),
        limb_weights("Sh_limbs", "Sh per limb in tip order (default: by group; the waist's is Sh)", F(o.climb.Sh_limbs.per_limb)),
        {{"release", "", "release rule: arbitrated (docs/method.md section 8, with README's changes) or patent (the rule as written)"},
         [](const RunOptions& o) { return o.climb.release; },
         [](RunOptions& o, const std::string& n, const std::string& v) {
             const std::vector<std::string> names = climb::solver::release_rule_names();
             if (std::find(names.begin(), names.end(), v) == names.end())
                 throw std::invalid_argument("parameter '" + n + "': '" + v + "' is not " + fmt::format("{}", fmt::join(names, " or ")));
             o.climb.release = v;
         }},
        real_param("holding_weight", "", "arbitration: Sm, Smf factor of the limbs that hold", F(o.climb.holding_weight), 0.0, false),
        real_param("qh_max", "", "arbitration: clamp of every Qh (<= 0: none)", F(o.climb.qh_max), -1e300, false),
        real_param("qh_leak", "1/s", "arbitration: leak of Qh", F(o.climb.qh_leak), 0.0, false),
        real_param("regrasp_timeout", "s", "arbitration: time in flight before settling for a near hold", F(o.climb.regrasp_timeout), 0.0, true),
        real_param("reach_fraction", "", "arbitration: holds offered within this fraction of a limb's length", F(o.climb.reach_fraction), 0.0, true),
        bool_param("match_hands", "arbitration: a hand may take the hold the other hand holds (matching), true or false", F(o.climb.match_hands)),
        bool_param("lookahead", "arbitration: the moving limb's field offers only the holds fewest moves from the goal, and a limb whose move gains goes first, true or false", F(o.climb.lookahead)),
        real_param("foot_above", "m", "arbitration: a foot may take a hold up to this far above the waist (0: only below it)", F(o.climb.foot_above), 0.0, false),
        real_param("pose_weight", "1/rad^2", "release=planned: weight of the planner's poses in the cost (0: none)", F(o.climb.pose_weight), 0.0, false),
        real_param("guide_step", "m", "arbitration: a guide well this far from the moving tip towards its nearest offered hold, while that is farther (0: none)", F(o.climb.guide_step), 0.0, false),
        real_param("r_grasp", "m", "a tip this close to a hold starts holding it", F(o.climb.metrics.r_grasp), 0.0, true),
        real_param("r_release", "m", "a holding tip lets go beyond this distance (>= r_grasp)", F(o.climb.metrics.r_release), 0.0, true),
        real_param("t_grasp_min", "s", "shortest holding interval that counts as a grasp", F(o.climb.metrics.t_grasp_min), 0.0, false),
        int_param("min_support", "", "limbs that must hold once they have (0: no support rule)", F(o.climb.min_support), 0, 32),
        real_param("support_grace", "s", "support below min_support for longer than this ends the run lost_support", F(o.climb.support_grace), 0.0, false),
        bool_param("start_on_holds", "true: the nominal pose fitted onto start holds (default); false: the nominal pose", F(o.climb.start_on_holds)),
        real_param("start_tolerance", "m", "a fitted start tip farther than this from its hold is reported off its hold", F(o.climb.start_tolerance), 0.0, true),
        real_param("plant_tau", "s", "actuator lag of the plant, unknown to the controller (0: none)", F(o.climb.plant_tau), 0.0, false),
        // Disturbances (README "Disturbances"; solver/climb_options.h Disturbances).
        choice_param("fail", "a hold gives way: none, time (fail_hold at fail_time), grasp (fail_hold when first grasped) or random (each grasp with fail_probability)",
                     F(o.climb.disturb.fail), names({"none", "time", "grasp", "random"})),
        int_param("fail_hold", "", "the hold id that gives way (-1: at fail_time the highest hold held, with grasp the first grasped)", F(o.climb.disturb.fail_hold), -1, 1000000000),
        real_param("fail_time", "s", "when the hold gives way (fail=time)", F(o.climb.disturb.fail_time), 0.0, false),
        probability_param("fail_probability", "probability that a grasp's hold gives way (fail=random)", F(o.climb.disturb.fail_probability)),
        real_param("detect_delay", "s", "the controller is told of a hold that gave way or slipped this long after (< 0: never, it measures only)", F(o.climb.disturb.detect_delay), -1e300, false),
        real_param("slip_offset", "m", "a grasped hold slips this far down, the tip with it (0: none)", F(o.climb.disturb.slip_offset), 0.0, false),
        probability_param("slip_probability", "probability that a grasp's hold slips (once per hold)", F(o.climb.disturb.slip_probability)),
        real_param("noise_std", "rad, m", "Gaussian sensing noise on every measured joint angle and waist coordinate (0: none)", F(o.climb.disturb.noise_std), 0.0, false),
        real_param("measure_delay", "s", "the controller measures the plant's state this long ago (whole updates)", F(o.climb.disturb.measure_delay), 0.0, false),
        real_param("gain_error", "", "the plant's speed gain of each input is 1 + e, e uniform in [-gain_error, gain_error] from the seed", F(o.climb.disturb.gain_error), 0.0, false),
        real_param("push", "m", "the whole body pushed this far along x within the update at push_time (0: none)", F(o.climb.disturb.push), -1e300, false),
        real_param("push_time", "s", "when the push comes", F(o.climb.disturb.push_time), 0.0, false),
        real_param("start_perturbation", "rad", "uniform noise on the start pose's joint angles, drawn from the seed", F(o.climb.start_perturbation), 0.0, false),
        real_param("floor_weight", "", "weight of the floor and wall-edge penalty on every joint (0: none)", F(o.climb.floor_weight), 0.0, false),
        choice_param("edges", "the wall's side edges bound the body: none (the floor only, default) or wall (x in [-width/2, width/2])",
                     F(o.wall_edges), std::vector<std::pair<std::string, bool>>{{"wall", true}, {"none", false}}),
        choice_param("hessian", "rti/sqp QP Hessian: tip_space or exact", F(o.climb.hessian),
                     std::vector<std::pair<std::string, Hessian>>{{"tip_space", Hessian::TipSpace}, {"exact", Hessian::Exact}}),
        choice_param("quadrature", "discrete integrator's rule for the stage cost: simpson, gauss2 or rectangle (acados' h l(x_k, u_k))",
                     F(o.climb.quadrature), enum_choices({Quadrature::Simpson, Quadrature::Gauss2, Quadrature::Rectangle})),
        choice_param("warm_start", "warm start: keep, shift or fractional", F(o.solver.warm_start),
                     enum_choices({WarmStart::Keep, WarmStart::Shift, WarmStart::Fractional})),
        int_param("max_iterations", "", "iterations (nlopt: evaluations) per update, at most", F(o.solver.max_iterations), 1, kMaxIterations),
        real_param("kkt_tolerance", "", "converged below this KKT residual", F(o.solver.kkt_tolerance), 0.0, true),
        real_param("on_demand_kkt", "", "rti: past its one iteration an update iterates while the KKT residual is above this (0: never)",
                   F(o.solver.sqp.on_demand_kkt), 0.0, false),
        bool_param("final_linearisation", "rti/sqp: linearise after an update's last step for its KKT residual (false: the residual before the step decides on more iterations), true or false",
                   F(o.solver.sqp.final_linearisation)),
        int_param("qp_budget", "", "rti/sqp: Riccati passes per update at most (0: none; -1: 3000 per second of dt_ctrl)",
                  F(o.solver.sqp.qp_budget), -1, kMaxIterations),
        choice_param("nlopt_algorithm", "nlopt: slsqp, lbfgs or mma", F(o.solver.nlopt.algorithm), names({"slsqp", "lbfgs", "mma"})),
        real_param("nlopt_max_seconds", "s", "nlopt: time budget per update (0: none; makes runs depend on the machine)", F(o.solver.nlopt.max_seconds), 0.0, false),
        int_param("cgmres_kmax", "", "cgmres: GMRES iterations per update", F(o.solver.cgmres.kmax), 1, kMaxGmresIterations),
        real_param("cgmres_zeta", "1/s", "cgmres: continuation gain (0: 0.5 / dt_ctrl)", F(o.solver.cgmres.zeta), 0.0, false),
    };
#undef F
    return t;
}

}  // namespace

std::string format_number(double v) { return fmt::format("{}", v); }

const std::vector<ParameterInfo>& parameters() {
    static const std::vector<ParameterInfo> infos = [] {
        std::vector<ParameterInfo> v;
        for (const Parameter& p : table()) v.push_back(p.info);
        return v;
    }();
    return infos;
}

bool is_parameter(const std::string& name) {
    for (const Parameter& p : table())
        if (p.info.name == name) return true;
    return false;
}

RunOptions make_run_options(const std::string& solver, double wall_goal_height, const double* wall_sigma,
                            const std::map<std::string, std::string>& values) {
    RunOptions o;
    o.climb.optimizer = solver;
    o.solver = climb::solver::default_options(solver);  // throws for an unknown solver
    o.climb.goal_height = wall_goal_height;
    if (wall_sigma) o.climb.sigma = *wall_sigma;
    for (const auto& [name, value] : values) {
        const Parameter* p = nullptr;
        for (const Parameter& q : table())
            if (q.info.name == name) p = &q;
        if (!p) throw std::invalid_argument("unknown parameter '" + name + "' (climb run --help lists them)");
        p->set(o, name, value);
    }
    if (o.climb.metrics.r_release < o.climb.metrics.r_grasp)
        throw std::invalid_argument(fmt::format("parameters 'r_release' ({}) / 'r_grasp' ({}): r_release must be >= r_grasp",
                                                o.climb.metrics.r_release, o.climb.metrics.r_grasp));
    // A run's length in control updates, in floating point first (the closed loop counts
    // them in an int): at least one update, at most kMaxUpdates.
    if (o.climb.dt_ctrl > o.climb.time_limit)
        throw std::invalid_argument(fmt::format("parameters 'dt_ctrl' ({} s) / 'time_limit' ({} s): the update period is "
                                                "longer than the whole run",
                                                o.climb.dt_ctrl, o.climb.time_limit));
    if (o.climb.time_limit / o.climb.dt_ctrl > kMaxUpdates)
        throw std::invalid_argument(fmt::format("parameters 'time_limit' ({} s) / 'dt_ctrl' ({} s): {:.3g} control updates, "
                                                "more than the {} a run may have",
                                                o.climb.time_limit, o.climb.dt_ctrl, o.climb.time_limit / o.climb.dt_ctrl,
                                                kMaxUpdates));
    // The horizon's stages must be longer than nothing the integrators can take.
    if (o.climb.horizon / o.climb.stages < 1e-4)
        throw std::invalid_argument("parameters 'horizon' / 'stages': stages shorter than 0.1 ms");
    o.climb.optimizer_options = o.solver;
    return o;
}

std::vector<std::string> parameter_defaults() {
    const std::vector<std::string> solvers = climb::solver::optimizer_names();
    std::vector<std::vector<std::string>> per_solver;
    for (const std::string& solver : solvers) {
        RunOptions o;
        o.climb.optimizer = solver;
        o.solver = climb::solver::default_options(solver);
        per_solver.push_back(parameter_values(o));
    }
    std::vector<std::string> d = per_solver.front();
    for (std::size_t i = 0; i < d.size(); ++i) {
        const std::string& name = table()[i].info.name;
        if (name == "goal_height") d[i] = "wall's";
        else if (name == "sigma") d[i] = "wall's, else " + d[i];
        else
            for (const auto& v : per_solver)
                if (v[i] != d[i]) d[i] = "solver's";
    }
    return d;
}

std::vector<std::string> parameter_values(const RunOptions& o) {
    std::vector<std::string> v;
    for (const Parameter& p : table()) v.push_back(p.get(o));
    return v;
}

std::pair<std::string, std::string> split_assignment(const std::string& text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("'" + text + "' is not key=value");
    return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace climb::cli
