// Every release rule by name: one line each.
#include <stdexcept>

#include "solver/release/arbitrated.h"
#include "solver/release/patent.h"
#include "solver/release/release_rule.h"

namespace climb::solver {

std::vector<std::string> release_rule_names() { return {"arbitrated", "patent", "planned"}; }

std::unique_ptr<ReleaseRule> make_release_rule(const std::string& name, const climb_model& model,
                                               const std::vector<WallHold>& wall, const ClimbOptions& options) {
    if (name == "arbitrated") return std::make_unique<ArbitratedRelease>(model, wall, options);
    // planned without a plan (the planner found none): the arbitration's own choice.
    if (name == "planned") return std::make_unique<ArbitratedRelease>(model, wall, options, !options.planned_moves.empty());
    if (name == "patent") return std::make_unique<PatentRelease>();
    throw std::invalid_argument("unknown release rule '" + name + "'");
}

}  // namespace climb::solver
