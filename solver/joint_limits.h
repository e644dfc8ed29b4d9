// Projected Newton at the joint limits, for the least-squares fits of poses (the start
// lifted out of the floor, the planner's stance IK): a joint at a limit that the
// gradient pushes further out stays there, its row and column out of the step.
#pragma once

#include "climbmpc/model.h"

namespace climb::solver {

template <class Matrix, class Vector>
void freeze_joints_at_limits(const climb_model& m, const double* x, int nq, Matrix& H, Vector& g) {
    for (int i = 0; i < nq; ++i)
        if ((x[i] <= m.x_lower[i] && g[i] > 0) || (x[i] >= m.x_upper[i] && g[i] < 0)) {
            H.row(i).setZero();
            H.col(i).setZero();
            H(i, i) = 1.0;
            g[i] = 0.0;
        }
}

}  // namespace climb::solver
