// Where a climb starts. A climber starts on holds: the robot's nominal pose moved,
// in the least-squares sense, so that each tip sits on its start hold (named by
// the wall, else the hold nearest to the tip in the nominal pose). Holds out of
// the robot's reach leave the fitted tips short of them: the residual per tip
// says by how much, and the closed loop warns when one exceeds its tolerance.
#pragma once

#include <vector>

#include "climbmpc/model.h"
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
// has the wrong size or an index outside the wall.
StartPose fit_start_pose(const climb_model& m, const std::vector<WallHold>& wall, const std::vector<int>& start_holds,
                         bool on_holds);

}  // namespace climb::solver
