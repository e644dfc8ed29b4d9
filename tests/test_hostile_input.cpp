// Hostile input (issue 14): files and numbers from outside that once made a reader loop,
// allocate without bound, abort, or read damage without a word. Each class has a test of
// its own here; inputs the fuzzers (tests/fuzz/) found are here too. None asserts speed:
// a reader that hangs again fails by the suite's timeout.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/meta.h"
#include "cli/parameters.h"
#include "cli/render/render_run.h"
#include "cli/run_climb.h"
#include "cli/sweep_file.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"
#include "common/yaml_load.h"
#include "reports/compare.h"
#include "reports/report_command.h"
#include "reports/results_folder.h"
#include "reports/statistics.h"
#include "robot_description.h"
#include "solver/closed_loop.h"

namespace fs = std::filesystem;
using climb::walls::WallError;

namespace {

const std::string kSource = CLIMB_SOURCE_DIR;

// A small valid wall; `extra` goes at the top level.
std::string small_wall(const std::string& extra = "") {
    return "name: small\nwidth: 1.6\nheight: 4\ngoal_height: 3\n" + extra +
           "holds:\n  - {id: 0, x: 0, y: 0.5, stability: 1}\n  - {id: 1, x: 0.3, y: 1, stability: 1}\n";
}

// The issues of a wall text that must not read; fails the test if it does.
std::vector<climb::walls::WallIssue> wall_issues(const std::string& text) {
    try {
        climb::walls::parse_wall(text, "w.yaml");
    } catch (const WallError& e) {
        return e.issues();
    }
    ADD_FAILURE() << "read without an error:\n" << text.substr(0, 200);
    return {};
}

// Every issue's text, one per line.
std::string joined(const std::vector<climb::walls::WallIssue>& issues) {
    std::string out;
    for (const auto& i : issues) out += i.to_string() + "\n";
    return out;
}

std::string sweep_error(const std::string& text, const std::string& path = "s.yaml") {
    try {
        const climb::cli::Sweep s = climb::cli::parse_sweep(text, path);
        climb::cli::expand_sweep(s);
    } catch (const climb::cli::SweepError& e) {
        return e.what();
    }
    ADD_FAILURE() << "sweep read without an error:\n" << text.substr(0, 200);
    return "";
}

std::string robot_error(const std::string& text) {
    try {
        climb::codegen::parse_robot(text, "r.yaml");
    } catch (const climb::codegen::RobotFileError& e) {
        return std::string("line ") + std::to_string(e.line()) + ": " + e.field() + ": " + e.what();
    }
    ADD_FAILURE() << "robot read without an error";
    return "";
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("climb_hostile_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// yaml-cpp 0.7's LoadAll loops for ever on this (its parser hands out an empty document
// at column 22 of line 4 again and again, allocating each).
const std::string kStuckParser =
    "- macro: m\n"
    "  condition:\n"
    "    (a in (\n"
    "\"/usr/local/bin/x.sh\",\n"
    "    \"-c\"\n"
    "    )  )\n";

std::string nested(int depth) { return "a: " + std::string(depth, '[') + std::string(depth, ']') + "\n"; }

// Nine aliases of nine aliases ... of a nine-item list: 9^9 items when walked.
std::string laughs(const std::string& key) {
    std::string s = key + ":\n  l0: &l0 [x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 9; ++i) {
        s += "  l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
        for (int k = 0; k < 9; ++k) s += (k ? ", *l" : "*l") + std::to_string(i - 1);
        s += "]\n";
    }
    return s;
}

}  // namespace

// --- the YAML loader -------------------------------------------------------------------

TEST(HostileYaml, AParserThatStopsAdvancingIsRefusedNotLoopedOn) {
    const auto issues = wall_issues(kStuckParser);
    ASSERT_EQ(issues.size(), 1u) << joined(issues);
    EXPECT_EQ(issues[0].line, 4);
    EXPECT_EQ(issues[0].field, "<yaml>");
    EXPECT_NE(issues[0].message.find("column 22"), std::string::npos) << issues[0].message;
    // The robot and sweep readers go through the same guard.
    EXPECT_NE(robot_error(kStuckParser).find("line 4"), std::string::npos);
    EXPECT_NE(sweep_error(kStuckParser).find("s.yaml:4:"), std::string::npos);
}

// Found by fuzz_wall on the readers before this guard (a mutated walls/ladder.yaml, 90 s):
// a line that starts with ',' alone sends yaml-cpp 0.7's LoadAll into its endless loop.
TEST(HostileYaml, ALeadingCommaFoundByTheFuzzerIsRefused) {
    for (const auto& [text, line] : std::vector<std::pair<std::string, int>>{
             {",\n", 1}, {"# climbmpc wall file\n,  y: 0,    stability: 0.789}\n  - {id: 2, x: -0.3}\n", 2}}) {
        const auto issues = wall_issues(text);
        ASSERT_EQ(issues.size(), 1u) << joined(issues);
        EXPECT_EQ(issues[0].to_string(), "w.yaml:" + std::to_string(line) +
                                             ": <yaml>: not YAML that can be read from column 1 on (the parser stops "
                                             "here: a syntax error)");
        EXPECT_NE(robot_error(text).find("line " + std::to_string(line)), std::string::npos);
    }
}

TEST(HostileYaml, DeepNestingIsRefusedWithItsLine) {
    for (int depth : {65, 5000}) {
        const auto issues = wall_issues("name: x\n" + nested(depth));
        ASSERT_EQ(issues.size(), 1u) << joined(issues);
        EXPECT_EQ(issues[0].line, 2);
        EXPECT_NE(issues[0].message.find("nested more than 64 deep"), std::string::npos) << issues[0].message;
    }
    // 64 levels are only YAML: the wall's own checks speak then.
    EXPECT_NE(joined(wall_issues("name: x\n" + nested(63))).find("unknown key 'a'"), std::string::npos);
    EXPECT_NE(sweep_error(nested(100)).find("s.yaml:1: <yaml>: sequences and maps nested"), std::string::npos);
    EXPECT_NE(robot_error(nested(100)).find("nested more than 64"), std::string::npos);
}

TEST(HostileYaml, AliasesOfAliasesInAFreeFormMapAreRefused) {
    // The generator map is free-form: its copy used to walk all 9^9 items.
    const auto issues = wall_issues(small_wall(laughs("generator")));
    ASSERT_EQ(issues.size(), 1u) << joined(issues);
    EXPECT_EQ(issues[0].field, "<yaml>");
    EXPECT_GT(issues[0].line, 5);
    EXPECT_NE(issues[0].message.find("with every alias expanded"), std::string::npos) << issues[0].message;
    // Aliases within bounds are still YAML.
    const climb::walls::Wall w =
        climb::walls::parse_wall(small_wall("generator: {a: &v [1, 2], b: *v}\n"), "w.yaml");
    EXPECT_NE(w.generator.find("b:"), std::string::npos) << w.generator;
    EXPECT_NE(sweep_error("walls: x.yaml\n" + laughs("parameters")).find("with every alias expanded"), std::string::npos);
}

TEST(HostileYaml, AnAliasInsideItsOwnAnchorIsRefused) {
    const auto issues = wall_issues(small_wall("generator: &g {a: *g}\n"));
    ASSERT_EQ(issues.size(), 1u) << joined(issues);
    EXPECT_EQ(issues[0].line, 5);
    EXPECT_NE(issues[0].message.find("a cycle"), std::string::npos) << issues[0].message;
}

TEST(HostileYaml, AFileLargerThanTheLimitIsRefusedWhole) {
    const std::string big = small_wall("description: \"" + std::string(climb::walls::kMaxWallFileBytes, 'x') + "\"\n");
    const auto issues = wall_issues(big);
    ASSERT_EQ(issues.size(), 1u) << joined(issues);
    EXPECT_EQ(issues[0].line, 0);
    EXPECT_EQ(issues[0].field, "<file>");
    EXPECT_NE(issues[0].message.find("more than the 8 MiB a wall file may have"), std::string::npos) << issues[0].message;
    // From disk the file is not even read (a sparse file of 1 GiB costs nothing here).
    const fs::path dir = scratch("large");
    write(dir / "huge.yaml", small_wall());
    fs::resize_file(dir / "huge.yaml", std::uintmax_t{1} << 30);
    try {
        climb::walls::load_wall((dir / "huge.yaml").string());
        ADD_FAILURE() << "a 1 GiB wall file was read";
    } catch (const WallError& e) {
        EXPECT_NE(std::string(e.what()).find("huge.yaml: <file>: is 1073741824 bytes"), std::string::npos) << e.what();
    }
    // A device that never ends is read no further than the limit.
    try {
        climb::walls::load_wall("/dev/zero");
        ADD_FAILURE() << "/dev/zero was read as a wall";
    } catch (const WallError& e) {
        EXPECT_EQ(std::string(e.what()), "/dev/zero: <file>: is more than the 8 MiB a wall file may have");
    }
    write(dir / "huge_sweep.yaml", "walls: x\n");
    fs::resize_file(dir / "huge_sweep.yaml", std::uintmax_t{1} << 30);
    EXPECT_THROW(climb::cli::load_sweep((dir / "huge_sweep.yaml").string()), climb::cli::SweepError);
    fs::remove_all(dir);
}

TEST(HostileYaml, TextAfterTheFirstDocumentIsNotDropped) {
    // YAML::Load took the first document and dropped the rest of a sweep file.
    EXPECT_NE(sweep_error("walls: a.yaml\n---\nwalls: b.yaml\n").find("s.yaml:3: <yaml>: more than one YAML document"),
              std::string::npos);
    const auto issues = wall_issues(small_wall() + "---\nname: second\n");
    ASSERT_EQ(issues.size(), 1u) << joined(issues);
    EXPECT_EQ(issues[0].line, 9);
    // A trailing "---" is no document.
    EXPECT_NO_THROW(climb::walls::parse_wall(small_wall() + "---\n", "w.yaml"));
}

// --- invalid UTF-8 -----------------------------------------------------------------------

TEST(HostileUtf8, InvalidUtf8InAWallOrSweepIsRefusedAtItsLineAndColumn) {
    const auto issues = wall_issues(small_wall("description: \"caf\xc3\"\n"));
    ASSERT_EQ(issues.size(), 1u) << joined(issues);
    EXPECT_EQ(issues[0].line, 5);
    EXPECT_NE(issues[0].message.find("not UTF-8: byte 0xc3 at column 18"), std::string::npos) << issues[0].message;
    // Overlong forms and surrogates are not UTF-8 either.
    EXPECT_EQ(climb::common::first_invalid_utf8("a\xc0\xaf").column, 2);
    EXPECT_EQ(climb::common::first_invalid_utf8("\xed\xa0\x80").line, 1);
    EXPECT_EQ(climb::common::first_invalid_utf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80").line, 0);
    EXPECT_NE(sweep_error("name: \"\xff\"\nwalls: x.yaml\n").find("s.yaml:1: <yaml>: not UTF-8: byte 0xff"),
              std::string::npos);
}

TEST(HostileUtf8, AWallFileNameThatIsNotUtf8IsRefusedBySweep) {
    const fs::path dir = scratch("utf8_name");
    std::ifstream grid(kSource + "/walls/grid.yaml");
    std::ostringstream text;
    text << grid.rdbuf();
    write(dir / "bad\xff.yaml", text.str());
    const std::string err = sweep_error("walls: \"*.yaml\"\n", (dir / "s.yaml").string());
    EXPECT_NE(err.find("the file name 'bad"), std::string::npos) << err;
    EXPECT_NE(err.find("is not UTF-8 (byte 0xff at character 4): rename it"), std::string::npos) << err;
    fs::remove_all(dir);
}

TEST(HostileUtf8, MetaJsonStaysJsonWhenTheCommandLineIsNotUtf8) {
    climb::cli::MetaInfo m;
    m.command = "run";
    m.sweep_text = "run --wall walls/bad\xff.yaml";
    const std::string text = climb::cli::meta_json(m);  // threw nlohmann's type_error 316
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j.at("sweep").get<std::string>(), "run --wall walls/bad\xef\xbf\xbd.yaml");
}

// --- walls: sizes and holds ------------------------------------------------------------

TEST(HostileWall, HoldsAtOneSpotAreReportedOncePerHoldNotPerPair) {
    // 1,500 holds at one spot: 1,499 lines (it was 1,124,250, one per pair).
    std::string text = "name: pile\nwidth: 1.6\nheight: 4\ngoal_height: 3\nholds:\n";
    const int n = 1500;
    for (int i = 0; i < n; ++i) text += "  - {id: " + std::to_string(i) + ", x: 0.2, y: 1, stability: 1}\n";
    const auto issues = wall_issues(text);
    ASSERT_EQ(static_cast<int>(issues.size()), n - 1);
    EXPECT_EQ(issues[0].to_string(), "w.yaml:7: holds[1]: hold 1 is at the same spot as hold 0 (holds[0]): 0 mm apart, closer than 1 mm");
    EXPECT_EQ(issues.back().line, 5 + n);
    EXPECT_NE(issues.back().message.find("same spot as hold 0 "), std::string::npos) << issues.back().message;
    // A hold near two others names the first of them in the file.
    const auto three = wall_issues(
        "name: t\nwidth: 1.6\nheight: 4\ngoal_height: 3\nholds:\n  - {id: 7, x: 0.1, y: 1, stability: 1}\n"
        "  - {id: 8, x: 0.1016, y: 1, stability: 1}\n  - {id: 9, x: 0.1008, y: 1, stability: 1}\n");
    ASSERT_EQ(three.size(), 1u) << joined(three);
    EXPECT_NE(three[0].message.find("hold 9 is at the same spot as hold 7 "), std::string::npos) << three[0].message;
}

TEST(HostileWall, MoreHoldsThanTheLimitAreOneIssue) {
    std::string text = "name: many\nwidth: 100\nheight: 100\ngoal_height: 3\nholds:\n";
    const std::size_t n = climb::walls::kMaxHolds + 1;
    for (std::size_t i = 0; i < n; ++i)
        text += "  - {id: " + std::to_string(i) + ", x: " + std::to_string(0.01 * static_cast<double>(i % 100) - 0.5) +
                ", y: " + std::to_string(0.01 * static_cast<double>(i / 100)) + ", stability: 1}\n";
    const auto issues = wall_issues(text);
    ASSERT_EQ(issues.size(), 1u) << joined(issues).substr(0, 500);
    EXPECT_EQ(issues[0].to_string(), "w.yaml:6: holds: 10001 holds, more than the 10000 a wall may have");
}

TEST(HostileWall, AbsurdSizesAndNonFiniteNumbersAreRefused) {
    const auto tall = wall_issues(
        "name: t\nwidth: 1.6\nheight: 1e300\ngoal_height: 3\nholds:\n  - {id: 0, x: 0, y: 1e300, stability: 1}\n");
    ASSERT_EQ(tall.size(), 1u) << joined(tall);
    EXPECT_EQ(tall[0].to_string(), "w.yaml:3: height: 1e+300 m is more than the 100 m a wall may have");
    const auto far = wall_issues("name: t\nwidth: 1.6\nheight: 4\ngoal_height: 3\nholds:\n  - {id: 0, x: 1e300, y: 1, stability: 1}\n");
    ASSERT_EQ(far.size(), 1u) << joined(far);
    EXPECT_EQ(far[0].to_string(), "w.yaml:6: holds[0].x: 1e+300 is outside the wall (x in [-0.8, 0.8])");
    const auto nan = wall_issues("name: t\nwidth: 1.6\nheight: 4\ngoal_height: 3\nholds:\n  - {id: 0, x: 0, y: 1, stability: .nan}\n");
    ASSERT_EQ(nan.size(), 1u) << joined(nan);
    EXPECT_EQ(nan[0].to_string(), "w.yaml:6: holds[0].stability: must be a finite number, got .nan");
}

TEST(HostileWall, ALongFinishListAgainstManyHoldsIsCheckedInOnePass) {
    // Every finish id once against every hold was n^2; now sets. The answer is the same.
    std::string text = "name: f\nwidth: 1.6\nheight: 4\ngoal_height: 3\nfinish: [";
    for (int i = 0; i < 3000; ++i) text += (i ? ", " : "") + std::to_string(i % 2 ? i : 0);
    text += "]\nholds:\n  - {id: 0, x: 0, y: 1, stability: 1}\n";
    const auto issues = wall_issues(text);
    // 1,500 odd ids unknown, 1,499 repeats of 0.
    ASSERT_EQ(issues.size(), 2999u);
    EXPECT_NE(issues[0].message.find("unknown hold 1 "), std::string::npos) << issues[0].message;
    EXPECT_NE(issues[1].message.find("hold 0 listed twice"), std::string::npos) << issues[1].message;
}

// --- robot files -------------------------------------------------------------------------

TEST(HostileRobot, SubstepsAndLinksAreBounded) {
    std::ifstream in(kSource + "/codegen/robots/patent10.yaml");
    std::ostringstream text;
    text << in.rdbuf();
    std::string robot = text.str();
    ASSERT_NO_THROW(climb::codegen::parse_robot(robot, "r.yaml"));
    const std::size_t at = robot.find("dynamics:");
    ASSERT_NE(at, std::string::npos);
    robot.insert(robot.find('\n', at) + 1, "  substeps: 1000000000\n");
    const std::string err = robot_error(robot);
    EXPECT_NE(err.find("dynamics.substeps"), std::string::npos) << err;
    EXPECT_NE(err.find("must be <= 1000, got 1000000000"), std::string::npos) << err;
}

// --- sweeps and parameters ---------------------------------------------------------------

TEST(HostileSweep, ACrossProductOverTheLimitIsRefusedBeforeItIsMade) {
    // Three lists of 100 values: a million runs per wall (each a parameter map), refused when read.
    std::string values = "[";
    for (int i = 0; i < 100; ++i) values += (i ? ", " : "") + std::to_string(0.01 + 0.001 * i);
    values += "]";
    const std::string per_wall = sweep_error("walls: x.yaml\nparameters:\n  dt_ctrl: " + values + "\n  sigma: " + values +
                                             "\n  v_ref: " + values + "\n");
    EXPECT_EQ(per_wall, "s.yaml:1: 1000000 runs (1 wall x 1 robot x 1 solvers x 1 integrators x 100 dt_ctrl x 100 sigma x "
                        "100 v_ref x 1 seeds x 1 repeats), more than the 100000 a sweep may have");
    // Counts that overflow 64 bits saturate.
    EXPECT_NE(sweep_error("walls: x.yaml\nrepeats: 2000000000\nseeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\nsweeps:\n"
                          "  - parameters: {dt_ctrl: " + values + ", sigma: " + values + ", v_ref: " + values +
                          ", Sm: " + values + ", Smf: " + values + "}\n")
                  .find("s.yaml:5: more than 10^18 runs"),
              std::string::npos);
    // Within a wall's limit, the walls multiply it: two walls of 60,000 runs each.
    std::string seeds = "[";
    for (int i = 0; i < 600; ++i) seeds += (i ? ", " : "") + std::to_string(i);
    seeds += "]";
    const std::string two_walls = sweep_error("walls: [" + kSource + "/walls/grid.yaml, " + kSource +
                                              "/walls/ladder.yaml]\nrepeats: 100\nseeds: " + seeds + "\n");
    EXPECT_EQ(two_walls, "s.yaml:1: 120000 runs (2 walls x 1 robot x 1 solvers x 1 integrators x 600 seeds x 100 repeats), "
                         "more than the 100000 a sweep may have");
}

TEST(HostileSweep, BadKeysAndUnknownParametersNameTheirLine) {
    EXPECT_EQ(sweep_error("walls: x.yaml\n[a]: 1\n"), "s.yaml:2: <root>: keys must be plain names");
    EXPECT_EQ(sweep_error("walls: " + kSource + "/walls/grid.yaml\nparameters:\n  dt_ctrl: 0.01\n  dt_ctlr: 0.02\n"),
              "s.yaml:4: parameters.dt_ctlr: unknown parameter (climb run --help lists them)");
}

TEST(HostileParameters, ARunLengthBeyondTheLimitIsRefusedBeforeAnySolverRuns) {
    using climb::cli::make_run_options;
    auto error_of = [](const std::map<std::string, std::string>& values) {
        try {
            make_run_options("rti", 3.0, nullptr, values);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    // 1e300 / 0.01 updates overflowed the loop's int: a run of 0 updates, reported as a result.
    EXPECT_EQ(error_of({{"time_limit", "1e300"}}),
              "parameters 'time_limit' (1e+300 s) / 'dt_ctrl' (0.01 s): 1e+302 control updates, more than the 1000000 a run may have");
    EXPECT_EQ(error_of({{"dt_ctrl", "120"}}),
              "parameters 'dt_ctrl' (120 s) / 'time_limit' (60 s): the update period is longer than the whole run");
    EXPECT_EQ(error_of({{"stages", "100000000"}}), "parameter 'stages': 100000000 must be <= 1000");
    EXPECT_EQ(error_of({{"max_iterations", "1e9"}}), "parameter 'max_iterations': 1e9 must be <= 100000");
    EXPECT_EQ(error_of({{"dt_ctrl", "nan"}}), "parameter 'dt_ctrl': 'nan' is not a finite number");
    EXPECT_EQ(error_of({{"time_limit", "1e4"}}), "accepted");  // 10^6 updates: the limit itself
    // The closed loop checks the length in floating point too, whoever calls it.
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    climb::solver::ClimbOptions o;
    o.time_limit = 1e300;
    const std::vector<climb::solver::WallHold> wall = {{0, 0.0, 1.0, 1.0, ~0u}};
    EXPECT_THROW(climb::solver::climb(*m, wall, o), std::invalid_argument);
}

TEST(HostileParameters, AGoalBelowTheStartIsRefusedNotClimbedAtZeroSeconds) {
    climb::cli::RunSpec spec;
    // Four holds at the nominal tips (the planner's verdict, which every run takes first, is quick).
    spec.wall = std::make_shared<const climb::walls::Wall>(climb::walls::parse_wall(
        "name: four\nwidth: 1\nheight: 2\ngoal_height: 1.5\nholds:\n  - {id: 0, x: -0.16, y: 0.03, stability: 1}\n"
        "  - {id: 1, x: 0.16, y: 0.03, stability: 1}\n  - {id: 2, x: -0.21, y: 1.76, stability: 1}\n"
        "  - {id: 3, x: 0.21, y: 1.76, stability: 1}\n",
        "four.yaml"));
    spec.wall_file = "four.yaml";
    spec.robot = "patent10";
    spec.solver = "rti";
    spec.integrator = "discrete";
    spec.parameters = {{"goal_height", "0.2"}, {"time_limit", "1"}};
    const climb::cli::RunRecord r = climb::cli::run_climb(spec);
    EXPECT_EQ(r.status, "error");
    EXPECT_NE(r.error.find("goal_height 0.2"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("nothing to climb"), std::string::npos) << r.error;
    EXPECT_EQ(r.result.updates, 0);
}

// --- results folders (report, compare) -------------------------------------------------

namespace {

const char* const kRunsHeader =
    "run_id,wall,wall_file,wall_hash,robot,solver,integrator,dt_ctrl,seed,repeat,climbed,climb_time_s,best_height_m,"
    "n_grasps,limbs,hold_sequences,updates,solve_ms_median,solve_ms_p95,rt_factor,status,error\n";

// Two runs, their grasps, solve times and meta.json: a folder that reads.
struct Folder {
    fs::path dir;
    explicit Folder(const std::string& name) : dir(scratch("results_" + name)) {
        write(dir / "runs.csv", std::string(kRunsHeader) +
                                    "r1,tiny,tiny.yaml,00000000000000aa,patent10,rti,discrete,0.01,0,0,true,1.5,1.2,2,hand;foot,2 1;0,150,0.25,0.5,2,climbed,\n"
                                    "r2,tiny,tiny.yaml,00000000000000aa,patent10,sqp,discrete,0.01,0,0,false,,0.7,1,hand;foot,2;,300,0.3,0.6,1.6,not_climbed,\"a, \"\"quoted\"\"\nerror\"\n");
        write(dir / "grasps.csv", "run_id,limb,limb_name,hold_id,start_s,end_s\nr1,0,hand,2,0,1\nr1,0,hand,1,1,1.5\nr1,1,foot,0,0,1.5\n"
                                  "r2,0,hand,2,0.5,2\n");
        write(dir / "solve_times/r1.csv", "update,solve_ms\n0,0.25\n1,0.5\n2,0.25\n");
        write(dir / "solve_times/r2.csv", "update,solve_ms\n0,0.3\n1,0.6\n");
        write(dir / "meta.json", R"({"climbmpc_version": "0.1.0", "jobs": 2, "runs": {"total": 2, "finished": 2}})");
    }
    ~Folder() { fs::remove_all(dir); }
    std::string path(const std::string& file) const { return (dir / file).string(); }
    void append(const std::string& file, const std::string& text) const {
        std::ofstream(dir / file, std::ios::app | std::ios::binary) << text;
    }
    std::string read_error() const {
        try {
            climb::reports::read_results(dir.string());
            for (const char* id : {"r1", "r2"}) climb::reports::read_solve_times(dir.string(), id);
        } catch (const climb::reports::ResultsReadError& e) {
            return e.what();
        }
        return "read";
    }
};

// `climb report` / `climb compare` through their command lines: the exit code and stderr.
int command(const std::vector<std::string>& args) {
    CLI::App app{"climb"};
    int code = -1;
    climb::reports::add_report_commands(app, &code);
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
    return code;
}

}  // namespace

TEST(HostileResults, AnIntactFolderReads) {
    const Folder f("intact");
    EXPECT_EQ(f.read_error(), "read");
    const auto res = climb::reports::read_results(f.dir.string());
    ASSERT_EQ(res.runs.size(), 2u);
    EXPECT_EQ(res.runs[1].error, "a, \"quoted\"\nerror");
    EXPECT_EQ(res.runs[0].hold_sequences, (std::vector<std::vector<int>>{{2, 1}, {0}}));
}

TEST(HostileResults, ACutLastRowIsRefusedWithItsLine) {
    const Folder f("cut");
    f.append("runs.csv", "r3,tiny,tiny.yaml,aa,patent10,rti");  // a sweep killed mid-write
    // Line 5: the quoted error of r2 spans lines 3 and 4.
    EXPECT_EQ(f.read_error(), f.path("runs.csv") + ":5: the last row is cut short (no line end: a sweep stopped while "
                                                   "writing it? climb sweep --resume moves the cut line aside)");
    const Folder g("cut_grasps");
    g.append("grasps.csv", "r2,1,foot,0,0");
    EXPECT_EQ(g.read_error().rfind(g.path("grasps.csv") + ":6: the last row is cut short", 0), 0u) << g.read_error();
}

TEST(HostileResults, ShortRowsDuplicatesAndHeadersAgainAreRefused) {
    {
        const Folder f("short");
        f.append("runs.csv", "r3,tiny\n");
        EXPECT_EQ(f.read_error(), f.path("runs.csv") + ":5: has 2 fields, the header 22 (a row cut short or joined?)");
    }
    {
        const Folder f("duplicate_row");
        f.append("runs.csv", "r1,tiny,tiny.yaml,00000000000000aa,patent10,rti,discrete,0.01,0,0,true,1.5,1.2,2,hand;foot,2 1;0,150,0.25,0.5,2,climbed,\n");
        EXPECT_EQ(f.read_error(), f.path("runs.csv") + ":5: run_id: r1 again (also line 2)");
    }
    {
        const Folder f("header_again");
        f.append("runs.csv", kRunsHeader);
        EXPECT_EQ(f.read_error(), f.path("runs.csv") + ":5: the header again (two files joined?)");
    }
    {
        // Ids name files of the folder: one that leads out of it is damage.
        const Folder f("run_id_path");
        f.append("runs.csv", "../../etc/x,tiny,tiny.yaml,00000000000000aa,patent10,rti,discrete,0.01,0,0,false,,0.7,1,hand;foot,2;,1,0.3,0.6,1.6,not_climbed,\n");
        EXPECT_EQ(f.read_error(), f.path("runs.csv") + ":5: run_id: '../../etc/x' is not a run id (letters, digits, '_', '.', '-')");
    }
    {
        const Folder f("grasp_twice");
        f.append("grasps.csv", "r1,0,hand,2,0,1\n");
        EXPECT_EQ(f.read_error(), f.path("grasps.csv") + ":6: the same grasp again (also line 2)");
    }
}

TEST(HostileResults, NonNumericFiguresAreRefusedWithTheirColumn) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"0.25,0.5,2,climbed", "0.25,0.5,fast,climbed"},  // rt_factor
        {"true,1.5,1.2", "true,1.5e,1.2"},                 // climb_time_s
        {",150,", ",1e300,"},                              // updates: no int
        {"2 1;0", "2 x;0"},                                // a hold id
        {"true,1.5", "yes,1.5"},                           // climbed
    };
    const std::vector<std::string> expected = {
        ":2: rt_factor: 'fast' is not a finite number", ":2: climb_time_s: '1.5e' is not a finite number",
        ":2: updates: '1e300' is not an integer", ":2: hold_sequences: 'x' is not a hold id (an integer)",
        ":2: climbed: 'yes' is not true or false"};
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Folder f("figure" + std::to_string(i));
        std::ifstream in(f.path("runs.csv"));
        std::ostringstream text;
        text << in.rdbuf();
        std::string s = text.str();
        const std::size_t at = s.find(cases[i].first);
        ASSERT_NE(at, std::string::npos) << cases[i].first;
        s.replace(at, cases[i].first.size(), cases[i].second);
        write(f.dir / "runs.csv", s);
        EXPECT_EQ(f.read_error(), f.path("runs.csv") + expected[i]);
    }
    const Folder g("grasp_figure");
    g.append("grasps.csv", "r2,1,foot,0,soon,2\n");
    EXPECT_EQ(g.read_error(), g.path("grasps.csv") + ":6: start_s: 'soon' is not a finite number");
}

// Found by fuzz_results on the reader before these checks (90 s from the seed folder): an
// integer column beyond int, cast from a double (undefined behaviour, UBSan's report).
TEST(HostileResults, AnIntegerBeyondIntFoundByTheFuzzerIsRefused) {
    const Folder f("int_overflow");
    write(f.dir / "runs.csv",
          "run_id,wall,wall_hash,robot,solver,climbed,plannable,planned_moves,status\n"
          "r1,tiny,00000000000000aa,patent10,rti,true,true,366666666666666666666666666666666666666666666666666666666666666666666666666666,climbed\n");
    EXPECT_EQ(f.read_error(), f.path("runs.csv") + ":2: planned_moves: '3666666666666666666666666666666666666666666666666666666666666"
                                                   "66666666666666666' is not an integer");
}

TEST(HostileResults, ANanSolveTimeIsRefusedAndTheRankLoopEndsOnOne) {
    const Folder f("nan_time");
    f.append("solve_times/r2.csv", "2,nan\n");
    EXPECT_EQ(f.read_error(), f.path("solve_times/r2.csv") + ":4: solve_ms: 'nan' is not a finite number");
    // compare's Mann-Whitney test span for ever on a NaN (a NaN equals nothing, not even
    // itself); whoever calls it now gets an answer.
    const auto u = climb::reports::mann_whitney_u({0.25, NAN, 0.5}, {NAN, 0.3, 0.6});
    EXPECT_TRUE(std::isfinite(u.u));
    EXPECT_TRUE(std::isfinite(climb::reports::quantile({NAN, 1.0, 2.0}, 0.5)));
}

TEST(HostileResults, AMistypedMetaJsonIsRefusedNotAborted) {
    const Folder f("meta");
    write(f.dir / "meta.json", R"({"climbmpc_version": "0.1.0", "runs": {"total": 2, "finished": "two"}})");
    EXPECT_EQ(f.read_error(), f.path("meta.json") + ": 'runs.finished' must be an integer >= 0, got \"two\"");
    write(f.dir / "meta.json", R"({"jobs": "2"})");
    EXPECT_EQ(f.read_error(), f.path("meta.json") + ": 'jobs' must be an integer, got \"2\"");
    write(f.dir / "meta.json", "[1, 2]");
    EXPECT_NE(f.read_error().find("meta.json: not a JSON object"), std::string::npos);
}

TEST(HostileResults, ReportAndCompareExit2OnADamagedFolder) {
    const Folder base("cmd_base"), cand("cmd_cand");
    cand.append("runs.csv", "r3,tiny");
    testing::internal::CaptureStderr();
    const int compare_code = command({"compare", base.dir.string(), cand.dir.string(), "--out", scratch("cmd_out").string()});
    const int report_code = command({"report", cand.dir.string(), "--out", scratch("cmd_out").string()});
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(compare_code, 2);
    EXPECT_EQ(report_code, 2);
    EXPECT_NE(err.find("climb compare: " + cand.path("runs.csv") + ":5: the last row is cut short"), std::string::npos) << err;
    EXPECT_NE(err.find("climb report: " + cand.path("runs.csv") + ":5: the last row is cut short"), std::string::npos) << err;
    // A NaN solve time on one side: compare ends, with exit 2 (it looped for ever).
    const Folder nan("cmd_nan");
    nan.append("solve_times/r1.csv", "3,nan\n");
    testing::internal::CaptureStderr();
    EXPECT_EQ(command({"compare", base.dir.string(), nan.dir.string(), "--out", scratch("cmd_out").string()}), 2);
    const std::string nan_err = testing::internal::GetCapturedStderr();
    EXPECT_NE(nan_err.find(nan.path("solve_times/r1.csv") + ":5: solve_ms: 'nan'"), std::string::npos) << nan_err;
    fs::remove_all(scratch("cmd_out"));
}

// --- render ------------------------------------------------------------------------------

TEST(HostileRender, AnAbsurdlyTallWallCopyIsRefusedNotDrawnForEver) {
    const fs::path dir = scratch("render_tall");
    write(dir / "walls/aa.yaml",
          "name: tall\nwidth: 1\nheight: 1e300\ngoal_height: 1\nholds:\n  - {id: 0, x: 0, y: 0.5, stability: 1}\n");
    write(dir / "runs.csv", "run_id,wall,wall_hash,robot,limbs,climbed,status\nr1,tall,aa,patent10,a;b;c;d,false,not_climbed\n");
    write(dir / "trace/r1.csv", "t_s,tip0_x,tip0_y\n0,0,0\n");
    std::string err;
    EXPECT_FALSE(climb::render::render_run(dir.string(), "r1", {}, &err));
    EXPECT_NE(err.find("aa.yaml:3: height: 1e+300 m is more than the 100 m a wall may have"), std::string::npos) << err;
    fs::remove_all(dir);
}
