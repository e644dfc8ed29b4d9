// What kind of limb a tip ends: the only anatomy the release rules and the
// per-limb weights need, read from the robot's link tree.
#pragma once

#include "climbmpc/model.h"

namespace climb::solver {

// A foot: the tip's chain of links starts at a link that points down in the
// nominal pose (patent10's legs hang off the pelvis); every other tip is a hand.
inline bool is_foot(const climb_model& m, int tip) {
    int link = m.tip_link[tip];
    while (m.link_parent[link] >= 0) link = m.link_parent[link];
    return m.x_nominal[link] < 0;
}

}  // namespace climb::solver
