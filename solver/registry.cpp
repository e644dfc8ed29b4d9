// Every optimiser by name: one line each.
#include <stdexcept>

#include "climb_model_sizes.h"
#include "solver/cgmres_optimizer.h"
#include "solver/fault_optimizer.h"
#include "solver/nlopt_optimizer.h"
#include "solver/ipopt_optimizer.h"
#include "solver/optimizer.h"
#include "solver/sqp.h"

namespace climb::solver {

namespace {

// Sqp with fixed-size matrices for the model's (nx, nu): every size the build's
// robots have (climb_model_sizes.h, written by the generator).
std::unique_ptr<Optimizer> make_sqp(const climb_model& m, int stages, const OptimizerOptions& o, const char* name) {
#define CLIMB_MAKE_SQP(NX_, NU_) \
    if (m.nx == NX_ && m.nu == NU_) return std::make_unique<Sqp<NX_, NU_>>(m, stages, o, name);
    CLIMB_FOR_EACH_MODEL_SIZE(CLIMB_MAKE_SQP)
#undef CLIMB_MAKE_SQP
    throw std::invalid_argument(std::string("no solver instantiated for the sizes of robot ") + m.name);
}

}  // namespace

const char* to_string(WarmStart w) {
    switch (w) {
        case WarmStart::Keep: return "keep";
        case WarmStart::Shift: return "shift";
        case WarmStart::Fractional: return "fractional";
    }
    return "?";
}

std::vector<std::string> optimizer_names() {
    std::vector<std::string> names = {"rti", "sqp", "nlopt", "ipopt", "cgmres"};
    for (const std::string& n : fault_optimizer_names()) names.push_back(n);  // CLIMB_TEST_FAULTS=1 only
    return names;
}

OptimizerOptions default_options(const std::string& name) {
    OptimizerOptions o;
    if (name == "rti" || is_fault_optimizer(name)) {  // the test faults climb as rti before they fail
        // One iteration per update, up to 4 where the KKT residual stays high (escapes).
        o.sqp.min_iterations = 1;
        o.max_iterations = 4;
        o.sqp.on_demand_kkt = 1e-1;
        o.kkt_tolerance = 1e-8;
        // A Riccati budget in proportion to the control period (the closed loop sets
        // it: kQpPassesPerSecond * dt_ctrl, 30 at 0.01 s, about 3 ms with the
        // linearisations on this machine): escapes took up to 4 iterations and 140
        // passes, 10-14 ms, at dt_ctrl 0.01.
        o.sqp.qp_budget = kQpBudgetPerPeriod;
        // final_linearisation stays on: off (the residual before the step decides on a
        // second iteration) the update is 20-25% faster, but measured (README "Solver
        // benchmark") it climbs no better and the patent rule's p95 doubles.
    } else if (name == "sqp") {
        // The tip-space Hessian omits the speed term's curvature, so on its own SQP
        // converges only linearly (about x0.75 per iteration on the reference OCP);
        // below a KKT residual of 0.1 the exact Hessian takes over and Newton's
        // quadratic convergence finishes in a few iterations.
        o.max_iterations = 300;
        o.kkt_tolerance = 1e-6;
        o.sqp.exact_hessian_kkt = 1e-1;
    } else if (name == "nlopt") {
        // Single shooting through NLopt's SLSQP (solver/nlopt_optimizer.h), to NLopt's
        // relative tolerance on J; max_iterations caps NLopt's evaluations per update.
        // SLSQP restarts its quasi-Newton Hessian at every update and needs ~55-70
        // iterations each time: capped at 10 it falls off the grid wall.
        o.max_iterations = 200;
        o.kkt_tolerance = 1e-6;  // a roundoff-limited stop below it counts as converged
        o.nlopt.algorithm = "slsqp";
        o.nlopt.ftol_rel = 1e-10;
    } else if (name == "ipopt") {
        // Converged every update (solver/ipopt_optimizer.h), warm-started from the plan moved
        // by the update period (Shift at dt_ctrl = h; a whole stage at 0.01 costs 1.5x the iterations).
        o.max_iterations = 200;   // Ipopt iterations per update
        o.kkt_tolerance = 1e-6;   // tol, dual_inf_tol, constr_viol_tol (sqp's)
        o.warm_start = WarmStart::Fractional;
    } else if (name == "cgmres") {
        // Continuation/GMRES (solver/cgmres_optimizer.h); its own defaults are CgmresOptions' (solver/cgmres_options.h).
        o.kkt_tolerance = 1e-3;  // ||F||_inf, per unit time
    } else {
        throw std::invalid_argument("unknown optimiser '" + name + "'");
    }
    return o;
}

std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const climb_model& model, int stages,
                                          const OptimizerOptions* options) {
    const OptimizerOptions o = options ? *options : default_options(name);
    if (name == "rti") return make_sqp(model, stages, o, "rti");
    if (name == "sqp") return make_sqp(model, stages, o, "sqp");
    if (name == "nlopt") return make_nlopt_optimizer(model, stages, o);
    if (name == "ipopt") return std::make_unique<IpoptOptimizer>(model, stages, o);
    if (name == "cgmres") return make_cgmres(model, stages, o);
    if (is_fault_optimizer(name)) return make_fault_optimizer(name, make_sqp(model, stages, o, "rti"));
    throw std::invalid_argument("unknown optimiser '" + name + "'");
}

}  // namespace climb::solver
