// End-to-end tests of the `climb` program: the built binary is run as a user runs
// it, and its results folder is read back as another program would (libcsv,
// nlohmann-json). No timings are asserted.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "cli/csv.h"
#include "cli/results.h"
#include "cli/wall_file.h"

extern char** environ;

namespace fs = std::filesystem;
using climb::cli::CsvFile;
using climb::cli::read_csv;

namespace {

const std::string kClimb = CLIMB_BINARY;
const std::string kSource = CLIMB_SOURCE_DIR;

struct Result {
    int code;
    std::string out, err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// This process's folder of scratch folders.
fs::path scratch_root() { return fs::temp_directory_path() / ("climb_cli_test_" + std::to_string(::getpid())); }

// A fresh folder per test.
std::string scratch(const std::string& name) {
    const fs::path p = scratch_root() / name;
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

// The scratch folders go when every test of the process passed (kept to look at otherwise).
class RemoveScratchWhenPassed : public ::testing::Environment {
public:
    void TearDown() override {
        std::error_code ec;
        if (::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(scratch_root(), ec);
    }
};
const auto* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratchWhenPassed);

std::string quote(const std::string& s) { return "'" + s + "'"; }

Result run_climb_binary(const std::string& args, const std::string& dir) {
    const std::string out = dir + "/.stdout", err = dir + "/.stderr";
    const std::string cmd = quote(kClimb) + " " + args + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string wall(const std::string& name) { return kSource + "/walls/" + name + ".yaml"; }

// The rows of a CSV as maps column -> value, checking every row has the header's width.
std::vector<std::map<std::string, std::string>> rows_of(const std::string& path) {
    const CsvFile f = read_csv(path);
    EXPECT_TRUE(f.ends_in_newline) << path;
    EXPECT_FALSE(f.rows.empty()) << path;
    std::vector<std::map<std::string, std::string>> rows;
    if (f.rows.empty()) return rows;
    for (std::size_t i = 1; i < f.rows.size(); ++i) {
        EXPECT_EQ(f.rows[i].size(), f.rows[0].size()) << path << " row " << i;
        std::map<std::string, std::string> r;
        for (std::size_t c = 0; c < f.rows[0].size() && c < f.rows[i].size(); ++c) r[f.rows[0][c]] = f.rows[i][c];
        rows.push_back(std::move(r));
    }
    return rows;
}

bool is_number(const std::string& s) {
    if (s.empty()) return false;
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    return *end == '\0' && std::isfinite(d);
}

// A sweep over three walls and two solvers at dt_ctrl 0.05 (quick climbs).
std::string write_sweep(const std::string& dir, const std::string& extra = "") {
    const std::string path = dir + "/sweep.yaml";
    std::ofstream(path) << "name: test\n"
                        << "walls: [" << wall("grid") << ", " << wall("random60") << ", " << wall("ladder") << "]\n"
                        << "solvers: [rti, sqp]\n"
                        << "parameters: {dt_ctrl: 0.05}\n"
                        << extra;
    return path;
}

// runs.csv without its timing columns, row by row.
std::vector<std::string> untimed(const std::string& runs) {
    const CsvFile f = read_csv(runs);
    const auto& timing = climb::cli::timing_columns();
    std::vector<std::string> lines;
    for (const auto& row : f.rows) {
        std::string line;
        for (std::size_t c = 0; c < row.size(); ++c)
            if (!timing.count(f.rows[0][c])) line += row[c] + "\x1f";
        lines.push_back(line);
    }
    return lines;
}

}  // namespace

// The key columns the issue fixes, by name, all present in the documented schema.
TEST(ClimbCli, RunsCsvHasTheDocumentedKeyColumns) {
    const std::vector<std::string> cols = climb::cli::runs_columns();
    for (const char* key : {"run_id", "wall", "wall_hash", "grade", "grade_index", "problem_id", "robot", "solver",
                            "solver_version", "integrator", "seed",
                            "climbed", "climb_time_s", "best_height_m", "n_grasps", "solve_ms_mean", "solve_ms_median",
                            "solve_ms_p95", "solve_ms_max", "rt_factor", "release", "support_min", "support_ge3_frac",
                            "downward_regrasps", "plannable", "planned_moves", "plan_sequences", "status", "error"})
        EXPECT_NE(std::find(cols.begin(), cols.end(), key), cols.end()) << key;
    EXPECT_EQ(std::set<std::string>(cols.begin(), cols.end()).size(), cols.size()) << "a column name twice";
}

TEST(ClimbCli, RunClimbsTheGridWall) {
    const std::string dir = scratch("run");
    const Result r = run_climb_binary("run --wall " + quote(wall("grid")) + " --solver rti --trace --out " + quote(dir + "/out"), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("climbed in"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("right_hand"), std::string::npos) << "holds per limb";
    const auto runs = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(runs.size(), 1u);
    const auto& row = runs[0];
    EXPECT_EQ(row.at("climbed"), "true");
    EXPECT_EQ(row.at("status"), "climbed");
    EXPECT_EQ(row.at("wall"), "grid");
    EXPECT_EQ(row.at("solver"), "rti");
    EXPECT_EQ(row.at("release"), "arbitrated");
    EXPECT_TRUE(is_number(row.at("climb_time_s")));
    EXPECT_LT(std::stod(row.at("climb_time_s")), 60.0);
    EXPECT_GE(std::stod(row.at("best_height_m")), 3.0);
    EXPECT_EQ(row.at("support_min"), "3");
    EXPECT_EQ(row.at("downward_regrasps"), "0");
    EXPECT_EQ(row.at("error"), "");
    // The reachability planner's yardstick for the wall and robot.
    EXPECT_EQ(row.at("plannable"), "true");
    EXPECT_TRUE(is_number(row.at("planned_moves")));
    EXPECT_FALSE(row.at("plan_sequences").empty());
    // Its grasps, per-update solve times and trace.
    const auto grasps = rows_of(dir + "/out/grasps.csv");
    EXPECT_EQ(std::to_string(grasps.size()), row.at("n_grasps"));
    for (const auto& g : grasps) EXPECT_EQ(g.at("run_id"), row.at("run_id"));
    const auto times = rows_of(dir + "/out/solve_times/" + row.at("run_id") + ".csv");
    EXPECT_EQ(std::to_string(times.size()), row.at("updates"));
    const auto trace = rows_of(dir + "/out/trace/" + row.at("run_id") + ".csv");
    EXPECT_EQ(std::to_string(trace.size()), row.at("updates"));
    ASSERT_FALSE(trace.empty());
    EXPECT_TRUE(is_number(trace.back().at("joint0_y"))) << "the waist";
    EXPECT_TRUE(fs::exists(dir + "/out/walls/" + row.at("wall_hash") + ".yaml")) << "the wall travels with the results";
    const nlohmann::json meta = nlohmann::json::parse(slurp(dir + "/out/meta.json"));
    for (const char* k : {"climbmpc_version", "git_revision", "compiler", "cxx_flags", "cpu", "start_time", "end_time"})
        EXPECT_TRUE(meta.contains(k)) << k;
}

TEST(ClimbCli, PlanPrintsTheVerdictAndExitsZeroEitherWay) {
    const std::string dir = scratch("plan");
    const Result ok = run_climb_binary("plan " + quote(wall("ladder")) + " " + quote(wall("too_sparse")), dir);
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_NE(ok.out.find("climbable in"), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("unclimbable"), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("right_foot"), std::string::npos) << "limb names in the sequence";
    EXPECT_NE(ok.out.find("highest waist"), std::string::npos) << ok.out;
    EXPECT_EQ(run_climb_binary("plan " + quote(dir + "/no_such_wall.yaml"), dir).code, 2);
    EXPECT_EQ(run_climb_binary("plan " + quote(wall("ladder")) + " --robot no_such_robot", dir).code, 2);
}

// runs.csv plan_sequences: the planner's holds per limb, start hold first, formatted as
// hold_sequences. A climbable wall and a short run (the plan is the wall's, not the run's).
TEST(ClimbCli, RunWritesThePlannersHoldSequencesForAClimbableWall) {
    const std::string dir = scratch("plan_sequences");
    const Result r = run_climb_binary("run --wall " + quote(wall("ladder")) +
                                          " --set time_limit=0.5 --set dt_ctrl=0.05 --out " + quote(dir + "/out"),
                                      dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const CsvFile f = read_csv(dir + "/out/runs.csv");
    const auto& cols = f.rows.at(0);
    const auto at = std::find(cols.begin(), cols.end(), "plan_sequences");
    ASSERT_NE(at, cols.end());
    EXPECT_EQ(*(at - 1), "planned_moves") << "right after planned_moves";
    const auto runs = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(runs.size(), 1u);
    const auto& row = runs[0];
    ASSERT_EQ(row.at("plannable"), "true");
    const std::vector<std::string> limbs = climb::cli::split_list(row.at("limbs"), ';');
    const std::vector<std::string> seqs = climb::cli::split_list(row.at("plan_sequences"), ';');
    ASSERT_EQ(seqs.size(), limbs.size()) << row.at("plan_sequences");
    // Per limb its start hold and one hold per move it makes, each strictly higher (the
    // planner's rule): as many holds as limbs plus moves.
    const climb::walls::Wall w = climb::walls::load_wall(wall("ladder"));
    std::map<int, double> height;
    for (const auto& h : w.holds) height[h.id] = h.y;
    std::size_t holds = 0;
    for (const std::string& s : seqs) {
        std::istringstream in(s);
        std::vector<int> ids;
        for (int id; in >> id;) ids.push_back(id);
        ASSERT_FALSE(ids.empty()) << "every limb has its start hold";
        for (std::size_t j = 0; j < ids.size(); ++j) {
            ASSERT_TRUE(height.count(ids[j])) << "hold " << ids[j] << " is on the wall";
            if (j) {
                EXPECT_GT(height[ids[j]], height[ids[j - 1]]) << s;
            }
        }
        holds += ids.size();
    }
    EXPECT_EQ(std::to_string(holds - limbs.size()), row.at("planned_moves"));
}

TEST(ClimbCli, SweepCsvParsesWithTypedColumns) {
    const std::string dir = scratch("sweep");
    const Result r = run_climb_binary("sweep " + quote(write_sweep(dir)) + " -j 2 --out " + quote(dir + "/out"), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const CsvFile f = read_csv(dir + "/out/runs.csv");
    ASSERT_FALSE(f.rows.empty());
    EXPECT_EQ(f.rows[0], climb::cli::runs_columns());
    const auto runs = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(runs.size(), 6u);
    std::set<std::string> ids, pairs;
    for (const auto& row : runs) {
        ids.insert(row.at("run_id"));
        pairs.insert(row.at("wall") + "/" + row.at("solver"));
        EXPECT_TRUE(row.at("climbed") == "true" || row.at("climbed") == "false");
        EXPECT_EQ(row.at("climb_time_s").empty(), row.at("climbed") == "false");
        for (const char* c : {"best_height_m", "n_grasps", "support_min", "support_ge3_frac", "solve_ms_mean",
                              "solve_ms_median", "solve_ms_p95", "solve_ms_max", "rt_factor", "dt_ctrl", "seed"})
            EXPECT_TRUE(is_number(row.at(c))) << c << " = '" << row.at(c) << "'";
        EXPECT_EQ(row.at("dt_ctrl"), "0.05");
        EXPECT_TRUE(row.at("plannable") == "true" || row.at("plannable") == "false" || row.at("plannable").empty());
        EXPECT_EQ(row.at("planned_moves").empty(), row.at("plannable") != "true");
        EXPECT_EQ(row.at("plan_sequences").empty(), row.at("plannable") != "true");
        EXPECT_EQ(row.at("wall_hash").size(), 16u);
        EXPECT_NE(row.at("status"), "error") << row.at("error");
    }
    EXPECT_EQ(ids.size(), 6u);
    EXPECT_EQ(pairs.size(), 6u) << "every wall with every solver";
    EXPECT_NE(r.out.find("results:"), std::string::npos) << "says where the results are";
}

TEST(ClimbCli, SameSweepGivesTheSameCsvWithOneOrTwoJobs) {
    const std::string dir = scratch("determinism");
    const std::string sweep = write_sweep(dir, "seeds: [0, 1]\n" "sweeps:\n  - {parameters: {start_perturbation: 0.001}}\n");
    const Result one = run_climb_binary("sweep " + quote(sweep) + " -j 1 --out " + quote(dir + "/j1"), dir);
    ASSERT_EQ(one.code, 0) << one.err;
    const Result two = run_climb_binary("sweep " + quote(sweep) + " -j 2 --out " + quote(dir + "/j2"), dir);
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_EQ(untimed(dir + "/j1/runs.csv"), untimed(dir + "/j2/runs.csv"));
    EXPECT_EQ(untimed(dir + "/j1/runs.csv").size(), 13u) << "header and 3 walls x 2 solvers x 2 seeds";
    EXPECT_EQ(slurp(dir + "/j1/grasps.csv"), slurp(dir + "/j2/grasps.csv"));
}

// Disturbances that draw from the seed (a hold per grasp, noise, gains) and their columns:
// the same CSV with one or two jobs. Short climbs: the draws are the point.
TEST(ClimbCli, DisturbedRunsGiveTheSameCsvWithOneOrTwoJobs) {
    const std::string dir = scratch("disturbed");
    const std::string path = dir + "/sweep.yaml";
    std::ofstream(path) << "name: disturbed\nwalls: [" << wall("grid") << "]\nsolvers: [rti]\nseeds: [0, 1]\n"
                        << "parameters: {dt_ctrl: 0.05, time_limit: 6}\nsweeps:\n"
                        << "  - parameters: {fail: random, fail_probability: 0.3, noise_std: 0.003}\n"
                        << "  - parameters: {gain_error: 0.3, slip_offset: 0.05, slip_probability: 0.5}\n";
    const Result one = run_climb_binary("sweep " + quote(path) + " -j 1 --out " + quote(dir + "/j1"), dir);
    ASSERT_EQ(one.code, 0) << one.err;
    const Result two = run_climb_binary("sweep " + quote(path) + " -j 2 --out " + quote(dir + "/j2"), dir);
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_EQ(untimed(dir + "/j1/runs.csv"), untimed(dir + "/j2/runs.csv"));
    EXPECT_EQ(slurp(dir + "/j1/grasps.csv"), slurp(dir + "/j2/grasps.csv"));
    const CsvFile f = read_csv(dir + "/j1/runs.csv");
    ASSERT_EQ(f.rows.size(), 5u);
    const auto& h = f.rows[0];
    const auto col = [&](const char* name) { return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin()); };
    ASSERT_LT(col("disturbance_events"), h.size());
    for (std::size_t i = 1; i < f.rows.size(); ++i) {
        EXPECT_EQ(f.rows[i][col("injected_at_s")], "0") << "noise and gains act from the start";
        EXPECT_NE(f.rows[i][col("recovered")], "") << f.rows[i][col("disturbance")];
    }
    EXPECT_NE(f.rows[1][col("disturbance")].find("sensing noise 0.003"), std::string::npos);
    EXPECT_NE(f.rows[3][col("disturbance")].find("speed gains "), std::string::npos);
    EXPECT_NE(f.rows[1][col("disturbance")], f.rows[2][col("disturbance")]) << "seeds 0 and 1 draw differently";
}

TEST(ClimbCli, ResumeAfterAKilledSweepLeavesNoDuplicateOrPartialRow) {
    const std::string dir = scratch("resume");
    const std::string sweep = write_sweep(dir), out = dir + "/out";
    // Start it, kill it (SIGKILL: no clean-up) once two rows are in.
    const std::string runs = out + "/runs.csv";
    std::vector<std::string> argv_s = {kClimb, "sweep", sweep, "-j", "1", "--out", out};
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 2, (dir + "/.killed_stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid;
    ASSERT_EQ(posix_spawn(&pid, kClimb.c_str(), &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    std::size_t lines = 0;
    while (std::chrono::steady_clock::now() < deadline) {
        const std::string text = fs::exists(runs) ? slurp(runs) : "";
        lines = std::count(text.begin(), text.end(), '\n');
        if (lines >= 3) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_GE(lines, 3u) << "two runs finished before the kill";
    const std::size_t before = rows_of(runs).size();
    ASSERT_LT(before, 6u) << "killed before the end";

    // A second sweep into it refuses without --resume.
    const Result refused = run_climb_binary("sweep " + quote(sweep) + " --out " + quote(out), dir);
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;

    const Result resumed = run_climb_binary("sweep " + quote(sweep) + " -j 2 --resume --out " + quote(out), dir);
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    const auto rows = rows_of(runs);
    EXPECT_EQ(rows.size(), 6u);
    std::map<std::string, int> grasps_per_run;
    for (const auto& g : rows_of(out + "/grasps.csv")) ++grasps_per_run[g.at("run_id")];
    std::set<std::string> ids;
    for (const auto& r : rows) {
        EXPECT_TRUE(ids.insert(r.at("run_id")).second) << "duplicate " << r.at("run_id");
        EXPECT_EQ(std::to_string(grasps_per_run[r.at("run_id")]), r.at("n_grasps")) << r.at("run_id");
    }
    EXPECT_EQ(grasps_per_run.size(), rows.size()) << "no grasps of a run without its row";
    // The resumed folder's meta.json keeps the killed session's.
    const nlohmann::json meta = nlohmann::json::parse(slurp(out + "/meta.json"));
    EXPECT_TRUE(meta.contains("earlier_sessions"));
}

TEST(ClimbCli, ResumeMovesACutShortLineAsideAndRunsThatRunAgain) {
    const std::string dir = scratch("partial");
    const std::string sweep = write_sweep(dir), out = dir + "/out";
    ASSERT_EQ(run_climb_binary("sweep " + quote(sweep) + " --out " + quote(out), dir).code, 0);
    const std::string runs = out + "/runs.csv";
    std::string text = slurp(runs);
    // Cut the last row in half, as a crash in the middle of a write would.
    const std::size_t last = text.rfind('\n', text.size() - 2);
    text.resize(last + 1 + (text.size() - last - 1) / 2);
    std::ofstream(runs, std::ios::binary | std::ios::trunc) << text;
    const Result r = run_climb_binary("sweep " + quote(sweep) + " --resume --out " + quote(out), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("cut short"), std::string::npos) << r.err;
    EXPECT_EQ(rows_of(runs).size(), 6u);
    bool side_file = false;
    for (const auto& e : fs::directory_iterator(out)) side_file |= e.path().filename().string().rfind("runs.csv.partial-", 0) == 0;
    EXPECT_TRUE(side_file) << "the cut line is kept, not thrown away";
}

TEST(ClimbCli, ForceMovesEarlierResultsAside) {
    const std::string dir = scratch("force");
    const std::string out = dir + "/out";
    const std::string args = "run --wall " + quote(wall("grid")) + " --set dt_ctrl=0.05 --out " + quote(out);
    ASSERT_EQ(run_climb_binary(args, dir).code, 0);
    EXPECT_EQ(run_climb_binary(args, dir).code, 2) << "a folder with results is not overwritten";
    ASSERT_EQ(run_climb_binary(args + " --force", dir).code, 0);
    int previous = 0;
    for (const auto& e : fs::directory_iterator(out))
        if (e.path().filename().string().rfind("previous-", 0) == 0) {
            ++previous;
            EXPECT_EQ(rows_of((e.path() / "runs.csv").string()).size(), 1u);
        }
    EXPECT_EQ(previous, 1);
}

// Every broken wall of tests/walls_broken: exit code 2, the file and line named, no results.
TEST(ClimbCli, BadWallFilesAreBadInput) {
    const std::string dir = scratch("bad_walls");
    int n = 0;
    for (const auto& e : fs::directory_iterator(kSource + "/tests/walls_broken")) {
        const std::string path = e.path().string();
        const Result r = run_climb_binary("run --wall " + quote(path) + " --out " + quote(dir + "/out"), dir);
        EXPECT_EQ(r.code, 2) << path;
        EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir + "/out/runs.csv")) << path;
        ++n;
    }
    EXPECT_GE(n, 10);
    const Result v = run_climb_binary("walls validate " + quote(wall("grid")) + " " + quote(kSource + "/tests/walls_broken/same_spot.yaml"), dir);
    EXPECT_EQ(v.code, 2);
    EXPECT_EQ(run_climb_binary("walls validate " + quote(wall("grid")) + " " + quote(wall("random60")), dir).code, 0);
}

TEST(ClimbCli, BadSweepFilesAndParametersAreBadInput) {
    const std::string dir = scratch("bad_sweep");
    const std::string path = dir + "/bad.yaml";
    std::ofstream(path) << "walls: [" << wall("grid") << "]\nsolvers: [rti]\nparameter: {v_ref: 0.2}\n";
    Result r = run_climb_binary("sweep " + quote(path) + " --out " + quote(dir + "/out"), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(path + ":3: parameter"), std::string::npos) << r.err;
    std::ofstream(path, std::ios::trunc) << "walls: [" << wall("grid") << "]\nsolvers: [rti, simplex]\n";
    r = run_climb_binary("sweep " + quote(path) + " --out " + quote(dir + "/out"), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("simplex"), std::string::npos) << r.err;
    std::ofstream(path, std::ios::trunc) << "walls: [" << dir << "/nothing*.yaml]\n";
    EXPECT_EQ(run_climb_binary("sweep " + quote(path) + " --out " + quote(dir + "/out"), dir).code, 2);
    r = run_climb_binary("run --wall " + quote(wall("grid")) + " --set v_ref=fast --out " + quote(dir + "/out"), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("v_ref"), std::string::npos) << r.err;
    EXPECT_EQ(run_climb_binary("run --wall " + quote(wall("grid")) + " --set speed=1 --out " + quote(dir + "/out"), dir).code, 2);
    EXPECT_FALSE(fs::exists(dir + "/out/runs.csv"));
}

// A MoonBoard route's row carries its grade and problem id (a wall without a route: empty).
// Two seconds of it: the columns are the point, not the climb.
TEST(ClimbCli, RunsCsvCarriesTheRoutesGradeAndProblemId) {
    const std::string dir = scratch("route_columns");
    std::ofstream(dir + "/sweep.yaml") << "walls: [" << wall("moonboard_29901") << ", " << wall("too_sparse")
                                       << "]\nsolvers: [rti]\nparameters: {dt_ctrl: 0.05, time_limit: 1}\n";
    const Result r = run_climb_binary("sweep " + quote(dir + "/sweep.yaml") + " -j 1 --out " + quote(dir + "/out"), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto runs = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0].at("wall"), "moonboard_29901");
    EXPECT_EQ(runs[0].at("grade"), "6C");
    EXPECT_EQ(runs[0].at("grade_index"), "5");
    EXPECT_EQ(runs[0].at("problem_id"), "29901");
    EXPECT_EQ(runs[0].at("status"), "not_climbed");
    for (const char* c : {"grade", "grade_index", "problem_id"}) EXPECT_EQ(runs[1].at(c), "") << c;
    // A sweep that names no robot runs each wall with its own: the MoonBoard route's
    // patent10_board, the wall that names none patent10.
    EXPECT_EQ(runs[0].at("robot"), "patent10_board");
    EXPECT_EQ(runs[1].at("robot"), "patent10");
    // So does `climb run`, unless told otherwise.
    const std::string args = " --wall " + quote(wall("moonboard_29901")) + " --set dt_ctrl=0.1 --set time_limit=0.2 --out ";
    ASSERT_EQ(run_climb_binary("run" + args + quote(dir + "/own"), dir).code, 0);
    EXPECT_EQ(rows_of(dir + "/own/runs.csv")[0].at("robot"), "patent10_board");
    ASSERT_EQ(run_climb_binary("run --robot patent10" + args + quote(dir + "/told"), dir).code, 0);
    EXPECT_EQ(rows_of(dir + "/told/runs.csv")[0].at("robot"), "patent10");
}

// The wall too sparse to climb: a failure within its time limit, not a hang or an error.
TEST(ClimbCli, TheUnclimbableWallFailsWithinItsTimeLimit) {
    const std::string dir = scratch("too_sparse");
    const Result r = run_climb_binary("run --wall " + quote(wall("too_sparse")) + " --set dt_ctrl=0.05 --set time_limit=20 --out " +
                               quote(dir + "/out"),
                           dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto runs = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].at("climbed"), "false");
    EXPECT_EQ(runs[0].at("status"), "not_climbed");
    EXPECT_EQ(runs[0].at("climb_time_s"), "");
    EXPECT_LT(std::stod(runs[0].at("best_height_m")), 3.0);
    EXPECT_EQ(runs[0].at("updates"), "400") << "20 s at 0.05 s, then it stops";
}

// A run that fails is a row with status "error" and its message; the sweep goes on
// and exits 3.
TEST(ClimbCli, AnErroredRunIsARowAndTheSweepGoesOn) {
    const std::string dir = scratch("errored");
    const std::string bad_wall = dir + "/eight_limbs.yaml";
    std::string text = slurp(wall("grid"));
    // Start limb 6 on a hold: patent10 has four limbs, so this run cannot start.
    text.replace(text.find("holds:"), 6, "start: {6: 12}\nholds:");
    std::ofstream(bad_wall) << text;
    const std::string sweep = dir + "/sweep.yaml";
    std::ofstream(sweep) << "walls: [" << bad_wall << ", " << wall("grid") << "]\nparameters: {dt_ctrl: 0.05}\n";
    const Result r = run_climb_binary("sweep " + quote(sweep) + " --out " + quote(dir + "/out"), dir);
    EXPECT_EQ(r.code, 3) << r.err;
    const auto runs = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(runs.size(), 2u);
    int errors = 0;
    for (const auto& row : runs)
        if (row.at("status") == "error") {
            ++errors;
            EXPECT_NE(row.at("error").find("limb 6"), std::string::npos) << row.at("error");
        } else {
            EXPECT_EQ(row.at("climbed"), "true");
        }
    EXPECT_EQ(errors, 1);
}

TEST(ClimbCli, ListsSolversRobotsAndWalls) {
    const std::string dir = scratch("lists");
    const Result s = run_climb_binary("solvers", dir);
    EXPECT_EQ(s.code, 0);
    for (const char* name : {"rti", "sqp", "nlopt", "ipopt", "cgmres", "Ipopt 3", "NLopt 2"})
        EXPECT_NE(s.out.find(name), std::string::npos) << name;
    const Result r = run_climb_binary("robots", dir);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("patent10"), std::string::npos);
    const Result w = run_climb_binary("walls list", dir);
    EXPECT_EQ(w.code, 0);
    EXPECT_NE(w.out.find("random60"), std::string::npos);
    EXPECT_EQ(run_climb_binary("fly", dir).code, 2) << "an unknown command is bad input";
}

// The whole pipeline through the binary: a run with images, its report, and a
// comparison of the folder with itself (nothing regressed: exit 0).
TEST(ClimbCli, ImagesReportAndCompareThroughTheBinary) {
    const std::string dir = scratch("pipeline");
    const std::string out = dir + "/out";
    const Result r = run_climb_binary("run --wall " + quote(wall("grid")) + " --set dt_ctrl=0.05 --images --out " + quote(out), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto runs = rows_of(out + "/runs.csv");
    ASSERT_EQ(runs.size(), 1u);
    const std::string id = runs[0].at("run_id");
    for (const std::string& f : {"/images/" + id + ".png", "/images/" + id + ".gif", "/trace/" + id + ".csv"})
        EXPECT_TRUE(fs::exists(out + f)) << f;
    const Result report = run_climb_binary("report " + quote(out), dir);
    EXPECT_EQ(report.code, 0) << report.err;
    EXPECT_TRUE(fs::exists(out + "/report.html"));
    EXPECT_NE(slurp(out + "/report.html").find("images/" + id + ".png"), std::string::npos) << "the image is linked";
    const Result same = run_climb_binary("compare " + quote(out) + " " + quote(out), dir);
    EXPECT_EQ(same.code, 0) << same.out << same.err;
    EXPECT_EQ(run_climb_binary("compare " + quote(out) + " " + quote(dir + "/nothing"), dir).code, 2);
}

// The start pose: the grid's start holds are out of patent10's reach. A run warns
// and records the residuals; --strict refuses it (and `walls validate --strict`
// names the file, the hold's line and field); a wall whose start fits passes.
TEST(ClimbCli, StartOffItsHoldsIsAWarningAndAStrictError) {
    const std::string dir = scratch("start");
    const std::string args = " --wall " + quote(wall("grid")) + " --set dt_ctrl=0.05 --set time_limit=0.5 --out ";
    const Result r = run_climb_binary("run" + args + quote(dir + "/out"), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("warning: the start pose leaves 4 tip(s) off their start holds"), std::string::npos) << r.out;
    const auto runs = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].at("start_off_holds"), "4");
    EXPECT_EQ(std::count(runs[0].at("start_residuals_m").begin(), runs[0].at("start_residuals_m").end(), ';'), 3);
    EXPECT_EQ(runs[0].at("lost_support_s"), "");

    const Result strict = run_climb_binary("run --strict" + args + quote(dir + "/strict"), dir);
    EXPECT_EQ(strict.code, 2);
    EXPECT_NE(strict.err.find(wall("grid") + ":"), std::string::npos) << strict.err;
    EXPECT_NE(strict.err.find("right_hand of robot patent10 starts 41 mm from its start hold 33"), std::string::npos) << strict.err;
    EXPECT_FALSE(fs::exists(dir + "/strict/runs.csv")) << "nothing run";
    const Result loose = run_climb_binary("run --strict --set start_tolerance=0.05" + args + quote(dir + "/loose"), dir);
    EXPECT_EQ(loose.code, 0) << loose.err;

    const Result v = run_climb_binary("walls validate --strict " + quote(wall("grid")), dir);
    EXPECT_EQ(v.code, 2);
    // The nearest hold of the right hand in the nominal pose is hold 33 (x 0.3, y 1.8),
    // listed at line 13 + 33 of walls/grid.yaml.
    EXPECT_NE(v.err.find(wall("grid") + ":46: holds[33]:"), std::string::npos) << v.err;
    EXPECT_EQ(run_climb_binary("walls validate " + quote(wall("grid")), dir).code, 0);
    EXPECT_EQ(run_climb_binary("walls validate --strict " + quote(wall("random60")), dir).code, 0);
}

// The low start on the grid without the floor penalty (and so without the lifted start)
// has its knees in the floor: the run ends floor_violated at once, says so, and the row
// carries the time and the depth; with the default weight it starts out of the floor.
TEST(ClimbCli, AStartInTheFloorEndsTheRunFloorViolated) {
    const std::string dir = scratch("floor");
    // grid_low's start and its lowest five rows (the whole wall takes the planner half a
    // minute, which every run pays once; this one a fraction of a second).
    {
        std::ifstream in(wall("grid_low"));
        std::ofstream out(dir + "/low.yaml");
        for (std::string line; std::getline(in, line);) {
            if (line.find("{id: 25,") != std::string::npos) break;  // row y = 1.5 and above
            if (line.rfind("goal_height:", 0) == 0) line = "goal_height: 1.0";
            out << line << "\n";
        }
    }
    const std::string args = " --wall " + quote(dir + "/low.yaml") + " --set dt_ctrl=0.05 --set time_limit=0.5 --out ";
    const Result r = run_climb_binary("run --set floor_weight=0" + args + quote(dir + "/off"), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("floor violated at 0.00 s"), std::string::npos) << r.out;
    const auto runs = rows_of(dir + "/off/runs.csv");
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].at("status"), "floor_violated");
    EXPECT_EQ(runs[0].at("climbed"), "false");
    EXPECT_EQ(runs[0].at("floor_violation_s"), "0");
    EXPECT_GT(std::stod(runs[0].at("floor_depth_m")), 0.1);

    const Result on = run_climb_binary("run" + args + quote(dir + "/on"), dir);
    ASSERT_EQ(on.code, 0) << on.err;
    const auto lifted = rows_of(dir + "/on/runs.csv");
    ASSERT_EQ(lifted.size(), 1u);
    EXPECT_EQ(lifted[0].at("status"), "not_climbed");  // 0.5 s is no climb, but nothing in the floor
    EXPECT_EQ(lifted[0].at("floor_violation_s"), "");
    EXPECT_LT(std::stod(lifted[0].at("floor_depth_m")), 0.005);
}

// CLIMB_PLAN_CACHE keeps a wall's plan across processes: the second run reads the file
// the first wrote (here doctored, to show that it is read and not planned again); a file
// that does not read is planned again and rewritten.
TEST(ClimbCli, ThePlanCacheIsReadAcrossRunsAndAnUnreadableEntryIsPlannedAgain) {
    const std::string dir = scratch("plan_cache");
    const std::string cache = dir + "/cache";
    const std::string args = " --wall " + quote(wall("ladder")) + " --set dt_ctrl=0.1 --set time_limit=0.2 --out ";
    const std::string env = "CLIMB_PLAN_CACHE=" + quote(cache) + " ";
    auto run = [&](const std::string& out) {
        const std::string cmd = env + quote(kClimb) + " run" + args + quote(dir + "/" + out) + " >/dev/null 2>&1 </dev/null";
        EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
        return rows_of(dir + "/" + out + "/runs.csv").at(0);
    };
    const auto first = run("first");
    EXPECT_EQ(first.at("plannable"), "true");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(cache)) files.push_back(e.path());
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0].filename().string().rfind("patent10-" + first.at("wall_hash") + "-", 0), 0u) << files[0];
    EXPECT_EQ(slurp(files[0].string()).rfind("climbmpc plan 2\nclimbable " + first.at("planned_moves") + "\n", 0), 0u);
    std::ofstream(files[0], std::ios::trunc) << "climbmpc plan 2\nunclimbable -1\n";
    const auto doctored = run("second");
    EXPECT_EQ(doctored.at("plannable"), "false") << "read from the cache";
    EXPECT_EQ(doctored.at("planned_moves"), "");
    EXPECT_EQ(doctored.at("plan_sequences"), "");
    std::ofstream(files[0], std::ios::trunc) << "not a plan\n";
    const auto again = run("third");
    EXPECT_EQ(again.at("plannable"), "true");
    EXPECT_EQ(again.at("planned_moves"), first.at("planned_moves"));
    EXPECT_EQ(again.at("plan_sequences"), first.at("plan_sequences"));
    EXPECT_FALSE(first.at("plan_sequences").empty());
    EXPECT_EQ(slurp(files[0].string()).rfind("climbmpc plan 2\nclimbable ", 0), 0u) << "rewritten";
    // Read back from the cache, the sequences are the planner's own.
    EXPECT_EQ(run("fourth").at("plan_sequences"), first.at("plan_sequences"));
}
