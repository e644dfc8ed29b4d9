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
    std::string label;             // a name for people (a board's grid label, "E6"); may be empty

    bool operator==(const Hold& o) const {
        return id == o.id && x == o.x && y == o.y && stability == o.stability &&
               limb_mask == o.limb_mask && label == o.label;
    }
    bool operator!=(const Hold& o) const { return !(*this == o); }
};

// A wall that is a route set on a board (a MoonBoard problem): who set it and how hard
// it is, for reports to group by. Metadata only: it does not change a climb.
struct Route {
    std::string board;               // e.g. "MoonBoard 2016"; may be empty
    int problem_id = 0;              // the board's id of the problem (required in a file)
    std::string name, setter;        // may be empty
    std::string grade;               // the grade as the board writes it (Font "6B+"); may be empty
    std::optional<int> grade_index;  // the board's ordinal of the grade (0 = easiest), >= 0

    bool operator==(const Route& o) const {
        return board == o.board && problem_id == o.problem_id && name == o.name && setter == o.setter &&
               grade == o.grade && grade_index == o.grade_index;
    }
    bool operator!=(const Route& o) const { return !(*this == o); }
};

// The robot of a wall that names none.
inline constexpr const char* default_robot = "patent10";

struct Wall {
    std::string name;
    std::string description;      // free text, may be empty
    std::optional<Route> route;   // the route this wall is, if it is one
    double width = 0.0;           // m
    double height = 0.0;          // m
    double goal_height = 0.0;     // m, waist height that completes the climb; in (0, height]
    std::optional<double> sigma;  // m^-2, the wall's potential-field width; none: the run's
    // The robot a run on this wall uses unless the run or sweep names one (a board set
    // for people: patent10_board); empty: default_robot. Not part of the wall's hash
    // (the run id has the robot).
    std::string robot;
    std::map<int, int> start;     // limb index -> id of the hold it starts on (may be empty)
    // Ids of the finish holds, file order. Not empty: the climb is done when a hand holds
    // one of them (the MoonBoard rule), not when the waist reaches goal_height.
    std::vector<int> finish;
    std::string generator;        // provenance map as YAML text (block style); empty: none
    std::vector<Hold> holds;      // file order (also the order the solver sums them in)
    std::string path;             // where it was read from (messages only; not content)
    int start_line = 0;           // line of `start` in that file, 0: none (messages only)
    int finish_line = 0;          // line of `finish` in that file, 0: none (messages only)
    std::vector<int> hold_lines;  // line of each hold in that file (messages only)

    // Content equality: every field but `path`.
    bool operator==(const Wall& o) const {
        return name == o.name && description == o.description && route == o.route && width == o.width &&
               height == o.height && goal_height == o.goal_height && sigma == o.sigma && robot == o.robot &&
               start == o.start && finish == o.finish && generator == o.generator && holds == o.holds;
    }
    bool operator!=(const Wall& o) const { return !(*this == o); }

    const Hold* find_hold(int id) const {
        for (const Hold& h : holds) {
            if (h.id == id) return &h;
        }
        return nullptr;
    }
};

// The robot a run on `w` uses: the one asked for, else the wall's, else default_robot.
inline std::string robot_for(const Wall& w, const std::string& asked) {
    return !asked.empty() ? asked : !w.robot.empty() ? w.robot : std::string(default_robot);
}

}  // namespace climb::walls
