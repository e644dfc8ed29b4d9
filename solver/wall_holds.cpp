#include "solver/wall_holds.h"

#include <cmath>
#include <limits>

namespace climb::solver {

int nearest_hold(const std::vector<WallHold>& wall, int k, const double* tips) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < wall.size(); ++j) {
        if (!((wall[j].mask >> k) & 1u)) continue;
        const double d = std::hypot(tips[2 * k] - wall[j].x, tips[2 * k + 1] - wall[j].y);
        if (d < best_d) {
            best_d = d;
            best = static_cast<int>(j);
        }
    }
    return best;
}

}  // namespace climb::solver
