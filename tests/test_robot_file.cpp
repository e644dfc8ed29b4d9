// Robot files: the shipped robots load with the right values, and every broken
// fixture in tests/robots_broken/ fails with the exact file, line and field.
#include "robot_description.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace climb::codegen {
namespace {

std::string robot_path(const std::string& name) {
    return std::string(CLIMB_SOURCE_DIR) + "/codegen/robots/" + name;
}

std::string broken_path(const std::string& name) {
    return std::string(CLIMB_SOURCE_DIR) + "/tests/robots_broken/" + name;
}

// Writes `text` to a file in the test temp directory and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

std::vector<int> parents_of(const RobotDescription& robot) {
    std::vector<int> parents;
    for (const Link& link : robot.links) parents.push_back(link.parent);
    return parents;
}

std::vector<int> tip_links_of(const RobotDescription& robot) {
    std::vector<int> links;
    for (const Tip& tip : robot.tips) links.push_back(tip.link);
    return links;
}

void expect_parent_first(const RobotDescription& robot, const std::vector<int>& order) {
    ASSERT_EQ(order.size(), robot.links.size());
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < static_cast<int>(sorted.size()); ++i) ASSERT_EQ(sorted[i], i);
    for (std::size_t pos = 0; pos < order.size(); ++pos) {
        const int parent = robot.links[order[pos]].parent;
        if (parent < 0) continue;
        const auto parent_pos = std::find(order.begin(), order.end(), parent) - order.begin();
        EXPECT_LT(static_cast<std::size_t>(parent_pos), pos) << robot.links[order[pos]].name;
    }
}

// patent10 and patent10_lag share this geometry (docs/method.md §2).
void expect_patent10_geometry(const RobotDescription& robot) {
    const double pi = std::acos(-1.0);
    const std::vector<std::string> names = {
        "torso",  "right_upper_arm", "right_forearm", "left_upper_arm", "left_forearm",
        "pelvis", "right_thigh",     "right_shank",   "left_thigh",     "left_shank"};
    const std::vector<double> lengths = {0.35, 0.30, 0.30, 0.30, 0.30, 0.10, 0.40, 0.40, 0.40, 0.40};
    const std::vector<double> nominal = {pi / 2, -pi / 4, pi / 4, pi / 4, -pi / 4,
                                         -pi / 2, 0.4,    -0.4,   -0.4,   0.4};
    ASSERT_EQ(robot.links.size(), 10u);
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(robot.links[i].name, names[i]);
        EXPECT_DOUBLE_EQ(robot.links[i].length, lengths[i]) << names[i];
        EXPECT_DOUBLE_EQ(robot.links[i].nominal, nominal[i]) << names[i];
        EXPECT_LT(robot.links[i].lower, robot.links[i].upper) << names[i];
    }
    // L1..L10 with parents waist, L1, L2, L1, L4, waist, L6, L7, L6, L9 (0-based here).
    EXPECT_EQ(parents_of(robot), (std::vector<int>{-1, 0, 1, 0, 3, -1, 5, 6, 5, 8}));
    EXPECT_DOUBLE_EQ(robot.links[0].lower, 0.5236);
    EXPECT_DOUBLE_EQ(robot.links[0].upper, 2.6180);
    EXPECT_DOUBLE_EQ(robot.links[5].lower, -2.6180);
    EXPECT_DOUBLE_EQ(robot.links[5].upper, -0.5236);

    ASSERT_EQ(robot.tips.size(), 4u);
    EXPECT_EQ(robot.tips[0].name, "right_hand");
    EXPECT_EQ(robot.tips[1].name, "left_hand");
    EXPECT_EQ(robot.tips[2].name, "right_foot");
    EXPECT_EQ(robot.tips[3].name, "left_foot");
    EXPECT_EQ(tip_links_of(robot), (std::vector<int>{2, 4, 7, 9}));  // L3, L5, L8, L10

    EXPECT_DOUBLE_EQ(robot.base_x, 0.0);
    EXPECT_DOUBLE_EQ(robot.base_y, 0.9);
    EXPECT_EQ(robot.n_config(), 12);
}

TEST(RobotFile, LoadsPatent10) {
    const std::string path = robot_path("patent10.yaml");
    const RobotDescription robot = load_robot(path);
    EXPECT_EQ(robot.name, "patent10");
    EXPECT_EQ(robot.source_file, path);
    expect_patent10_geometry(robot);
    EXPECT_EQ(robot.dynamics, DynamicsModel::Kinematic);
    EXPECT_EQ(robot.substeps, 1);
    EXPECT_EQ(robot.qh, QhModel::Frozen);
}

TEST(RobotFile, LoadsPatent10Qhp) {
    const RobotDescription robot = load_robot(robot_path("patent10_qhp.yaml"));
    EXPECT_EQ(robot.name, "patent10_qhp");
    expect_patent10_geometry(robot);
    EXPECT_EQ(robot.dynamics, DynamicsModel::Kinematic);
    EXPECT_EQ(robot.qh, QhModel::Predicted);
    EXPECT_EQ(robot.substeps, 1);
}

TEST(RobotFile, LoadsPatent10Lag) {
    const RobotDescription robot = load_robot(robot_path("patent10_lag.yaml"));
    EXPECT_EQ(robot.name, "patent10_lag");
    expect_patent10_geometry(robot);
    EXPECT_EQ(robot.dynamics, DynamicsModel::ActuatorLag);
    EXPECT_DOUBLE_EQ(robot.tau, 0.05);
    EXPECT_EQ(robot.substeps, 2);
    EXPECT_EQ(robot.qh, QhModel::Frozen);
}

TEST(RobotFile, LoadsQuad8) {
    const RobotDescription robot = load_robot(robot_path("quad8.yaml"));
    EXPECT_EQ(robot.name, "quad8");
    ASSERT_EQ(robot.links.size(), 8u);
    EXPECT_EQ(robot.n_config(), 10);
    EXPECT_EQ(parents_of(robot), (std::vector<int>{-1, 0, -1, 2, -1, 4, -1, 6}));
    EXPECT_EQ(robot.links[0].name, "front_right_upper");
    EXPECT_DOUBLE_EQ(robot.links[0].length, 0.35);
    EXPECT_DOUBLE_EQ(robot.links[7].length, 0.40);
    EXPECT_DOUBLE_EQ(robot.links[3].nominal, -0.5);
    ASSERT_EQ(robot.tips.size(), 4u);
    EXPECT_EQ(robot.tips[3].name, "hind_left");
    EXPECT_EQ(tip_links_of(robot), (std::vector<int>{1, 3, 5, 7}));
    EXPECT_EQ(robot.dynamics, DynamicsModel::Kinematic);
}

TEST(RobotFile, ShippedRobotsAreAlreadyParentFirst) {
    for (const char* name : {"patent10.yaml", "patent10_lag.yaml", "patent10_qhp.yaml", "quad8.yaml"}) {
        const RobotDescription robot = load_robot(robot_path(name));
        const std::vector<int> order = links_parent_first(robot);
        expect_parent_first(robot, order);
        std::vector<int> file_order(robot.links.size());
        for (std::size_t i = 0; i < file_order.size(); ++i) file_order[i] = static_cast<int>(i);
        EXPECT_EQ(order, file_order) << name;
    }
}

TEST(RobotFile, ParentMayComeLaterAndDefaultsApply) {
    const std::string path = write_temp("climb_reversed.yaml", R"(name: reversed
base: {name: waist, nominal: [0.5, 1.0]}
links:
  - {name: hand, parent: arm,   length: 0.2, limits: [-1, 1]}
  - {name: arm,  parent: waist, length: 0.3, limits: [-3, 3], nominal: 1.0}
  - {name: leg,  parent: waist, length: 0.4, limits: [-3, 3]}
  - {name: foot, parent: leg,   length: 0.1, limits: [-1, 1]}
tips:
  - {name: h, link: hand}
  - {name: f, link: foot}
)");
    const RobotDescription robot = load_robot(path);
    EXPECT_EQ(parents_of(robot), (std::vector<int>{1, -1, -1, 2}));
    EXPECT_EQ(tip_links_of(robot), (std::vector<int>{0, 3}));
    EXPECT_DOUBLE_EQ(robot.links[0].nominal, 0.0);
    EXPECT_DOUBLE_EQ(robot.links[1].nominal, 1.0);
    EXPECT_DOUBLE_EQ(robot.base_x, 0.5);
    EXPECT_EQ(robot.dynamics, DynamicsModel::Kinematic);
    EXPECT_EQ(robot.substeps, 1);

    const std::vector<int> order = links_parent_first(robot);
    expect_parent_first(robot, order);
    // Each step takes the earliest link in file order whose parent is placed.
    EXPECT_EQ(order, (std::vector<int>{1, 0, 2, 3}));
}

TEST(RobotFile, ParentFirstRejectsACycle) {
    RobotDescription robot;
    robot.links.resize(2);
    robot.links[0].parent = 1;
    robot.links[1].parent = 0;
    EXPECT_THROW(links_parent_first(robot), std::invalid_argument);
}

TEST(RobotFile, ErrorMessageFormat) {
    const RobotFileError e("robots/x.yaml", 12, "links[3].parent", "unknown parent 'elbow'");
    EXPECT_STREQ(e.what(), "robots/x.yaml:12: field 'links[3].parent': unknown parent 'elbow'");
    EXPECT_EQ(e.file(), "robots/x.yaml");
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.field(), "links[3].parent");
}

void expect_error(const std::string& path, int line, const std::string& field,
                  const std::string& message) {
    try {
        load_robot(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const RobotFileError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_EQ(e.field(), field) << e.what();
        const std::string what = e.what();
        const std::string prefix = path + ":" + std::to_string(line) + ": field '" + field + "': ";
        EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
        EXPECT_NE(what.find(message, prefix.size()), std::string::npos)
            << "expected '" << message << "' in: " << what;
    }
}

TEST(RobotFile, MissingFileIsAnErrorOnLine0) {
    expect_error(broken_path("does_not_exist.yaml"), 0, "<file>", "cannot open");
}

TEST(RobotFile, DirectoryIsAnErrorOnLine0) {
    expect_error(std::string(CLIMB_SOURCE_DIR) + "/tests/robots_broken", 0, "<file>", "is a directory");
}

struct BrokenCase {
    const char* file;  // in tests/robots_broken/
    int line;
    const char* field;
    const char* message;  // a substring of the message
};

std::ostream& operator<<(std::ostream& out, const BrokenCase& c) { return out << c.file; }

class BrokenRobotFile : public testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenRobotFile, FailsWithFileLineAndField) {
    const BrokenCase& c = GetParam();
    expect_error(broken_path(c.file), c.line, c.field, c.message);
}

const BrokenCase kBrokenCases[] = {
    // links: tree
    {"unknown_parent.yaml", 8, "links[1].parent", "unknown parent 'elbow'"},
    {"parent_cycle.yaml", 8, "links[1].parent",
     "link 'middle' is in a parent cycle: middle -> lower -> middle"},
    {"self_parent.yaml", 8, "links[1].parent", "link 'lower' is in a parent cycle: lower -> lower"},
    {"duplicate_link.yaml", 9, "links[2].name", "duplicate link name 'upper' (also links[0])"},
    {"link_named_base.yaml", 7, "links[0].name", "'waist' is the base's name"},
    {"bad_link_name.yaml", 7, "links[0].name", "'2nd_arm' is not a C identifier"},
    // links: numbers
    {"length_zero.yaml", 7, "links[0].length", "must be > 0, got 0"},
    {"length_nan.yaml", 7, "links[0].length", "must be finite, got .nan"},
    {"limit_inf.yaml", 7, "links[0].limits[0]", "must be finite, got -.inf"},
    {"length_string.yaml", 8, "links[1].length", "expected a number, got the quoted string '0.3'"},
    {"limits_reversed.yaml", 8, "links[1].limits", "lower limit must be below upper, got [2.5, -2.5]"},
    {"nominal_outside.yaml", 7, "links[0].nominal", "3.5 lies outside limits [-3, 3]"},
    {"nominal_default_outside.yaml", 8, "links[1].nominal", "default 0 lies outside limits [0.5, 2.5]"},
    // tips
    {"tip_unknown_link.yaml", 10, "tips[0].link", "unknown link 'palm'"},
    {"two_tips_one_link.yaml", 11, "tips[1].link", "link 'lower' already has tip 'hand'"},
    {"duplicate_tip.yaml", 11, "tips[1].name", "duplicate tip name 'hand' (also tips[0])"},
    {"too_many_tips.yaml", 73, "tips[32]", "too many tips: at most 32"},
    // structure
    {"missing_length.yaml", 7, "links[0].length", "missing required key"},
    {"missing_tips.yaml", 2, "tips", "missing required key"},
    {"parent_empty.yaml", 8, "links[0].parent", "expected a string, got null"},
    {"unknown_key.yaml", 8, "links[1].mass", "unknown key 'mass'"},
    {"unknown_top_key.yaml", 10, "gravity", "unknown key 'gravity'"},
    {"duplicate_key.yaml", 7, "links[0].length", "duplicate key 'length'"},
    {"links_scalar.yaml", 6, "links", "expected a sequence, got 'upper'"},
    {"links_empty.yaml", 6, "links", "must not be empty"},
    {"base_scalar.yaml", 3, "base", "expected a map, got 'waist'"},
    {"base_nominal_short.yaml", 5, "base.nominal", "expected 2 numbers, got 1"},
    {"bad_robot_name.yaml", 2, "name", "'tiny-robot' is not a C identifier"},
    {"syntax_error.yaml", 5, "<yaml>", "illegal flow end"},
    {"empty.yaml", 1, "<root>", "empty file"},
    // dynamics
    {"lag_without_tau.yaml", 7, "dynamics.tau", "missing, required for model actuator_lag"},
    {"lag_tau_zero.yaml", 8, "dynamics.tau", "must be > 0, got 0"},
    {"kinematic_with_tau.yaml", 7, "dynamics.tau", "only allowed for model actuator_lag"},
    {"unknown_model.yaml", 7, "dynamics.model", "unknown model 'rigid_body'"},
    {"substeps_zero.yaml", 8, "dynamics.substeps", "must be >= 1, got 0"},
    {"substeps_fraction.yaml", 7, "dynamics.substeps", "expected an integer, got '1.5'"},
    {"qh_predicted_with_lag.yaml", 9, "dynamics.qh", "predicted is only supported for model kinematic"},
    {"qh_unknown.yaml", 7, "dynamics.qh", "unknown qh 'integrated' (expected frozen or predicted)"},
};

INSTANTIATE_TEST_SUITE_P(Fixtures, BrokenRobotFile, testing::ValuesIn(kBrokenCases),
                         [](const testing::TestParamInfo<BrokenCase>& info) {
                             const std::string file = info.param.file;
                             return file.substr(0, file.find('.'));
                         });

}  // namespace
}  // namespace climb::codegen
