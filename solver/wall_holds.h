// A wall as the solver sees it: holds with a position, a stability and the
// limbs that may use them. Reading and validating wall files is the CLI's job.
#pragma once

#include <vector>

namespace climb::solver {

struct WallHold {
    int id;
    double x, y, s;
    unsigned mask;  // limbs that may use it (bit k = tip k)
};

// The hold nearest to tip k (tips: x0 y0 x1 y1 ...) among those limb k may use;
// the first listed on ties; -1 if there is none.
int nearest_hold(const std::vector<WallHold>& wall, int k, const double* tips);

}  // namespace climb::solver
