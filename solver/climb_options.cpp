#include "solver/climb_options.h"

#include <cmath>

#include "solver/limbs.h"

namespace climb::solver {

double LimbWeights::of(const climb_model& m, int k, double common) const {
    if (k < static_cast<int>(per_limb.size()) && !std::isnan(per_limb[k])) return per_limb[k];
    const double group = is_foot(m, k) ? feet : hands;
    return std::isnan(group) ? common : group;
}

}  // namespace climb::solver
