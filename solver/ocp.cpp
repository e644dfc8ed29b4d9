#include "solver/ocp.h"

#include <algorithm>
#include <cmath>

#include "solver/boundary.h"

namespace climb::solver {

Ocp reference_ocp(const climb_model& model) {
    Ocp ocp;
    ocp.model = &model;
    ocp.p.assign(model.np, 0.0);
    ocp.p[model.p_sigma] = 100.0;
    set_boundary_parameters(model, WallBounds{}, 0.0, ocp.p);  // the floor y = 0, no edges, weight 0: off
    ocp.u_lower.assign(model.nu, -2.0);
    ocp.u_upper.assign(model.nu, 2.0);
    ocp.x_lower.assign(model.x_lower, model.x_lower + model.nx);
    ocp.x_upper.assign(model.x_upper, model.x_upper + model.nx);
    return ocp;
}

const char* to_string(SolveStatus s) {
    switch (s) {
        case SolveStatus::Converged: return "converged";
        case SolveStatus::IterationLimit: return "iteration_limit";
        case SolveStatus::QpFailed: return "qp_failed";
        case SolveStatus::LineSearchFailed: return "line_search_failed";
        case SolveStatus::NonFinite: return "non_finite";
    }
    return "unknown";
}

void copy_admitted_holds(const Ocp& in, Ocp& out) {
    out = in;  // copy-assignment reuses out's capacities: no allocation after the first
    std::size_t kept = 0;
    for (std::size_t j = 0; j + CLIMB_HOLD_STRIDE <= out.holds.size(); j += CLIMB_HOLD_STRIDE)
        if (out.holds[j + 3] != 0.0) {
            std::copy(&out.holds[j], &out.holds[j] + CLIMB_HOLD_STRIDE, &out.holds[kept]);
            kept += CLIMB_HOLD_STRIDE;
        }
    out.holds.resize(kept);
}

}  // namespace climb::solver
