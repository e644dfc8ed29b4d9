// What a picture of one run shows, read from a results folder only (architecture.md:
// rendering never includes solver headers): the runs.csv row, the trace, the run's grasps,
// the wall copy walls/<wall_hash>.yaml, and the robot's link tree from its robot file.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/wall.h"

namespace climb::render {

struct Point {
    double x = 0.0, y = 0.0;
};

// One trace row: the pose at t.
struct TraceSample {
    double t = 0.0;
    std::vector<Point> tips;    // per limb
    std::vector<Point> joints;  // waist, then each link's end in robot-file order
    int flying = -1;            // the limb let go, -1 none
};

struct Grasp {
    int limb = 0;
    std::string limb_name;
    int hold_id = 0;
    double start_s = 0.0, end_s = 0.0;
};

// A segment of the drawn robot: joints[from] to joints[to]; limb = the only limb whose
// tip hangs below it, -1 for body links shared by several limbs (torso, pelvis).
struct Bone {
    int from = 0, to = 0;
    int limb = -1;
};

struct Scene {
    std::map<std::string, std::string> row;  // runs.csv columns of the run, by name
    std::vector<std::string> columns;        // runs.csv header, in file order
    std::string run_id;
    walls::Wall wall;
    double sigma = 100.0;                    // 1/m^2, the run's
    double goal_height = 0.0;                // m (waist), the run's
    std::vector<std::string> limbs;          // limb names, tip order
    std::vector<TraceSample> trace;
    std::vector<Grasp> grasps;               // this run's, file order
    std::vector<Bone> bones;                 // empty: robot file not found (joints as dots)
    std::string robot_note;                  // why bones is empty, for a warning
    bool climbed = false;
    double climb_time = -1.0;                // s; < 0 not climbed
    double best_height = 0.0;

    std::string get(const std::string& column) const;  // "" when absent
};

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Everything a render of `run_id` needs; throws SceneError with a message for people
// (unknown run, no trace, a wall copy missing...).
Scene load_scene(const std::string& results_dir, const std::string& run_id, const std::string& robots_dir);

// The link tree of a robot file (codegen/robots/<robot>.yaml): bones over the trace's
// joint points. Throws SceneError when the file cannot be read.
std::vector<Bone> read_robot_bones(const std::string& robot_file);

// Every run id of runs.csv, in file order.
std::vector<std::string> list_runs(const std::string& results_dir);

}  // namespace climb::render
