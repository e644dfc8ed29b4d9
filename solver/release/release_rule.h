// A release rule decides, once per control update, which limb may let go and
// what each limb's field holds: it edits the OCP's per-limb hold masks and
// per-limb weights (Sm, Smf, Sh), which the generated cost reads as parameters,
// and it may adjust the speed-lag weights Qh after each plant step.
//
// Adding a rule: one file that implements ReleaseRule, and one line in
// solver/release/registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solver/climb_options.h"
#include "solver/ocp.h"
#include "solver/wall_holds.h"

namespace climb::solver {

// What the closed loop has measured at one update.
struct LoopState {
    double t;            // s since the start
    const double* x;     // nx: the plant's state
    const double* tips;  // 2 ntips: tip positions x0 y0 x1 y1 ...
    const double* qh;    // ntips + 1: the speed-lag weights, the waist's last
};

class ReleaseRule {
public:
    virtual ~ReleaseRule() = default;
    virtual const char* name() const = 0;

    // Before the converged start solve, with the start pose (t = 0).
    virtual void start(const LoopState& s, Ocp& ocp) = 0;
    // Every update, before the solve: masks and weights of this update.
    virtual void update(const LoopState& s, Ocp& ocp) = 0;
    // After each plant step, on the Qh just integrated over dt (clamps, leaks).
    virtual void adjust_qh(double dt, std::vector<double>& qh) const = 0;
    // The limb the rule has let go, or -1 (for the trace).
    virtual int flying() const = 0;
};

// Every rule: names, and construction by name. The rule keeps references to
// model, wall and options: they must outlive it.
std::vector<std::string> release_rule_names();
std::unique_ptr<ReleaseRule> make_release_rule(const std::string& name, const climb_model& model,
                                               const std::vector<WallHold>& wall, const ClimbOptions& options);

}  // namespace climb::solver
