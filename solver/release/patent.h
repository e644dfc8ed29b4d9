// The patent's rule exactly: every limb sees every hold it may use, every Qh
// acts with its weight, no clamps and no arbitration (docs/method.md §7: it climbs
// in bursts, all limbs letting go together).
#pragma once

#include "solver/release/release_rule.h"

namespace climb::solver {

class PatentRelease final : public ReleaseRule {
public:
    const char* name() const override { return "patent"; }
    void start(const LoopState&, Ocp&) override {}
    void update(const LoopState&, Ocp&) override {}
    void adjust_qh(double, std::vector<double>&) const override {}
    int flying() const override { return -1; }
};

}  // namespace climb::solver
