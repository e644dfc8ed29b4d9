// Every optimiser by name: one line each.
#include <stdexcept>

#include "climb_model_sizes.h"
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

std::vector<std::string> optimizer_names() { return {"rti", "sqp"}; }

OptimizerOptions default_options(const std::string& name) {
    OptimizerOptions o;
    if (name == "rti") {
        // One iteration per update, up to 4 where the KKT residual stays high (escapes).
        o.min_iterations = 1;
        o.max_iterations = 4;
        o.on_demand_kkt = 1e-1;
        o.kkt_tolerance = 1e-8;
    } else if (name == "sqp") {
        // The tip-space Hessian omits the speed term's curvature, so on its own SQP
        // converges only linearly (about x0.75 per iteration on the reference OCP);
        // below a KKT residual of 0.1 the exact Hessian takes over and Newton's
        // quadratic convergence finishes in a few iterations.
        o.max_iterations = 300;
        o.kkt_tolerance = 1e-6;
        o.exact_hessian_kkt = 1e-1;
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
    throw std::invalid_argument("unknown optimiser '" + name + "'");
}

}  // namespace climb::solver
