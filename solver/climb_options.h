// The options of one closed-loop climb (spec section 4): the OCP's settings,
// the weights, the release rule and its knobs, the plant and the start.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solver/metrics.h"
#include "solver/optimizer.h"

namespace climb::solver {

struct ClimbOptions {
    std::string optimizer = "rti";
    std::optional<OptimizerOptions> optimizer_options;  // none: default_options(optimizer)
    std::string release = "arbitrated";  // a release rule (solver/release/): "arbitrated" or "patent"
    double dt_ctrl = 0.01;      // s, update period
    double time_limit = 60.0;   // s
    double goal_height = 3.0;   // waist y (m)
    double v_ref = 0.1;         // m/s
    int stages = 20;
    double horizon = 1.0;       // s
    double sigma = 100.0;
    double u_bound = 2.0;
    Hessian hessian = Hessian::TipSpace;
    Integrator integrator = Integrator::Discrete;
    // Weights: spec section 7's tuned values for the random wall (Sm = Smf = 3),
    // which under this arbitration climb both reference walls (the grid's Sm = 1
    // loses support on random60 in some seeds).
    double Sm = 3.0, Smf = 3.0, Sh = 10.0, Su = 1.0;
    // Arbitration (section 8).
    double holding_weight = 5.0;  // Sm and Smf factor for limbs that hold
    double qh_max = 1.0;          // clamp of every Qh to [0, qh_max]; <= 0: no clamp
    double qh_leak = 0.0;         // 1/s: Qh' = v_ref - v_y - qh_leak Qh (spec section 8 measured it to stall); 0: none
    double regrasp_timeout = 2.0; // s in flight before the limb settles for a near hold
    double reach_fraction = 0.9;  // a moving limb is offered only holds this close to its root (x its length)
    MetricsOptions metrics;       // r_grasp, t_grasp_min (goal_height is set from above)
    // The plant (SUNDIALS CVODE between updates): the model itself, or with a
    // first-order lag of time constant plant_tau (s) between commanded and actual
    // speeds, which the controller does not model (robustness to mismatch).
    double plant_tau = 0.0;
    // Start holds per limb (indices into the wall): the start pose is the nominal
    // pose moved onto them (least squares). Empty: with start_on_holds, the hold
    // nearest to each tip of the nominal pose; without, the nominal pose itself.
    std::vector<int> start_holds;
    bool start_on_holds = true;
    double start_perturbation = 0.0;  // rad, added to every joint angle of the start pose
    unsigned seed = 0;                // for the perturbation
    bool record_trace = false;
};

}  // namespace climb::solver
