// Where a climb starts. A climber starts on holds: the robot's nominal pose moved,
// in the least-squares sense, so that each tip sits on its start hold (named by
// the wall, else the hold nearest to the tip in the nominal pose). Holds out of
// the robot's reach leave the fitted tips short of them: the residual per tip
// says by how much, and the closed loop warns when one exceeds its tolerance.
#pragma once

#include <vector>

#include "climbmpc/model.h"
#include "solver/boundary.h"
#include "solver/wall_holds.h"

namespace climb::solver {

struct StartPose {
    std::vector<double> x;          // nx: the start state
    std::vector<int> holds;         // per tip: its start hold (index into the wall), or -1 (nominal pose)
    std::vector<double> residuals;  // per tip: distance from its start hold (m); empty for the nominal pose
};

// on_holds false: the nominal pose as it is. Otherwise `start_holds` (one hold per
// tip, indices into the wall) or, if empty, the holds nearest the nominal tips.
// Throws std::invalid_argument when a limb has no hold it may use, or start_holds
// has the wrong size or an index outside the wall. lift > 0: a fit with a joint out
// of `bounds` (a knee in the floor) is then lifted back in (lift_into_bounds, the
// weight of the bounds against the tips' unit weight); the residuals are the lifted
// pose's.
// The lift's weight the closed loop uses (with a floor weight): a joint in the floor
// outweighs a tip off its hold by far.
inline constexpr double start_lift_weight = 1e4;

// The nominal pose moved so that its tips' centroid is the centroid of `targets`
// (2 ntips: x0 y0 x1 y1 ...): a seed for a fit or an IK onto holds far from it.
std::vector<double> nominal_under(const climb_model& m, const double* targets);

StartPose fit_start_pose(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start_holds,
                         bool on_holds, const WallBounds& bounds = {}, double lift = 0.0);

// A pose given from outside (the planner's, for release = planned: nq entries, the
// rest of the state as x_nominal), with its residuals from `start_holds` (one per
// tip). Throws std::invalid_argument on a wrong size or a hold off the wall.
StartPose given_start_pose(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start_holds,
                           const std::vector<double>& q);

}  // namespace climb::solver
