// The options of `nlopt` (solver/nlopt_optimizer.h) beyond OptimizerOptions' common
// ones (max_iterations caps its objective evaluations per update): OptimizerOptions::nlopt.
// No NLopt here, so that optimizer.h stays light.
#pragma once

#include <string>

namespace climb::solver {

struct NloptOptions {
    std::string algorithm = "slsqp";  // "slsqp", "lbfgs" or "mma"; default "slsqp"
    double max_seconds = 0.0;         // s, > 0: time budget per update (NLopt's maxtime); default 0 (none)
    double ftol_rel = 1e-10;          // NLopt's relative tolerance on J between iterations; default 1e-10
    double xtol_rel = 0.0;            // NLopt's relative tolerance on the inputs; default 0 (off)
    double limit_margin = 0.3;        // state units: joint limits this close to the warm start are constraints; default 0.3
    double penalty = 1e4;             // lbfgs: weight of the quadratic joint-limit penalty; default 1e4
};

}  // namespace climb::solver
