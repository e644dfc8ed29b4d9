// A wall as data: its size, goal and holds, as read from a wall file (walls/*.yaml).
// The solver sees only the holds (as WallHold arrays); everything else here is what a
// run needs to set up and judge a climb, plus provenance for people.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace climb::walls {

// Mask of a hold every limb may use. Bit k of a mask is limb (tip) k of the robot, so a
// wall file does not know how many limbs the robot has: "every limb" is all 32 bits.
inline constexpr unsigned kAllLimbs = ~0u;
// Limb indices a wall file may name (the bits of a mask).
inline constexpr int kMaxLimbs = 32;

struct Hold {
    int id = 0;                    // unique within the wall
    double x = 0.0;                // m, right; the wall spans [-width/2, width/2]
    double y = 0.0;                // m, up; the wall spans [0, height]
    double stability = 1.0;        // (0, 1]: the depth of the hold's potential well
    unsigned limb_mask = kAllLimbs;  // bit k set: limb k may use the hold

    bool operator==(const Hold& o) const {
        return id == o.id && x == o.x && y == o.y && stability == o.stability &&
               limb_mask == o.limb_mask;
    }
    bool operator!=(const Hold& o) const { return !(*this == o); }
};

struct Wall {
    std::string name;
    std::string description;      // free text, may be empty
    double width = 0.0;           // m
    double height = 0.0;          // m
    double goal_height = 0.0;     // m, waist height that completes the climb; in (0, height]
    std::optional<double> sigma;  // m^-2, the wall's potential-field width; none: the run's
    std::map<int, int> start;     // limb index -> id of the hold it starts on (may be empty)
    std::string generator;        // provenance map as YAML text (block style); empty: none
    std::vector<Hold> holds;      // file order (also the order the solver sums them in)
    std::string path;             // where it was read from (messages only; not content)
    int start_line = 0;           // line of `start` in that file, 0: none (messages only)
    std::vector<int> hold_lines;  // line of each hold in that file (messages only)

    // Content equality: every field but `path`.
    bool operator==(const Wall& o) const {
        return name == o.name && description == o.description && width == o.width &&
               height == o.height && goal_height == o.goal_height && sigma == o.sigma &&
               start == o.start && generator == o.generator && holds == o.holds;
    }
    bool operator!=(const Wall& o) const { return !(*this == o); }

    const Hold* find_hold(int id) const {
        for (const Hold& h : holds) {
            if (h.id == id) return &h;
        }
        return nullptr;
    }
};

}  // namespace climb::walls
