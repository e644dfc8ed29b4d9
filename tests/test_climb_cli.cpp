// End-to-end tests of the `climb` program: the built binary is run as a user runs
// it, and its results folder is read back as another program would (libcsv,
// nlohmann-json). No timings are asserted.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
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

// With CLIMB_TEST_FAULTS=1: the test-only solvers that abort, fault, hang or throw.
Result run_climb_with_faults(const std::string& args, const std::string& dir) {
    const std::string out = dir + "/.stdout", err = dir + "/.stderr";
    const std::string cmd = "CLIMB_TEST_FAULTS=1 " + quote(kClimb) + " " + args + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// `climb ARGS` with no file allowed to grow past `max_bytes` (RLIMIT_FSIZE): a write
// beyond it fails with EFBIG, as on a full disk.
Result run_climb_with_file_limit(const std::vector<std::string>& args, const std::string& dir, rlim_t max_bytes) {
    const std::string out = dir + "/.stdout", err = dir + "/.stderr";
    const pid_t pid = ::fork();
    if (pid == 0) {
        const rlimit lim{max_bytes, max_bytes};
        ::setrlimit(RLIMIT_FSIZE, &lim);
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(o, 1), ::dup2(e, 2);
        std::vector<std::string> a = {kClimb};
        a.insert(a.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (auto& x : a) argv.push_back(x.data());
        argv.push_back(nullptr);
        ::execv(kClimb.c_str(), argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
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
                            "solve_ms_p95", "solve_ms_max", "rt_factor", "deadline_misses", "release", "support_min", "support_ge3_frac",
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
                              "solve_ms_median", "solve_ms_p95", "solve_ms_max", "rt_factor", "deadline_misses", "dt_ctrl", "seed"})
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

// The sweep runs its climbs in worker processes (climb sweep-worker) that die with it.
int workers_writing_into(const std::string& out) {
    int n = 0;
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string cmd = slurp((e.path() / "cmdline").string());
        if (cmd.find("sweep-worker") != std::string::npos && cmd.find(out) != std::string::npos) ++n;
    }
    return n;
}

// A sweep killed (SIGKILL: no clean-up) and resumed gives the rows of an uninterrupted
// one: no duplicate, no partial row, no grasps of a run without its row, no worker left
// behind. And a cut-short last line (the machine died mid-write) is moved aside on
// --resume and its run runs again.
TEST(ClimbCli, ResumeAfterAKilledSweepGivesTheRowsOfAnUninterruptedOne) {
    const std::string dir = scratch("resume");
    const std::string sweep = write_sweep(dir), out = dir + "/out", whole = dir + "/whole";
    const Result uninterrupted = run_climb_binary("sweep " + quote(sweep) + " -j 2 --out " + quote(whole), dir);
    ASSERT_EQ(uninterrupted.code, 0) << uninterrupted.err;

    // Start it, kill it once two rows are in.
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
    EXPECT_EQ(workers_writing_into(out), 1) << "-j 1: one worker process";
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_GE(lines, 3u) << "two runs finished before the kill";
    const std::size_t before = rows_of(runs).size();
    ASSERT_LT(before, 6u) << "killed before the end";
    int left = 1;
    for (int i = 0; i < 100 && (left = workers_writing_into(out)) > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(left, 0) << "the worker died with the sweep";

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
    EXPECT_EQ(untimed(runs), untimed(whole + "/runs.csv")) << "the rows of the uninterrupted sweep, in its order";
    EXPECT_EQ(slurp(out + "/grasps.csv"), slurp(whole + "/grasps.csv"));
    // The resumed folder's meta.json keeps the killed session's.
    const nlohmann::json meta = nlohmann::json::parse(slurp(out + "/meta.json"));
    EXPECT_TRUE(meta.contains("earlier_sessions"));

    // Cut the uninterrupted sweep's last row in half, as a crash in the middle of a write would.
    const std::string whole_runs = whole + "/runs.csv";
    std::string text = slurp(whole_runs);
    const std::size_t last = text.rfind('\n', text.size() - 2);
    text.resize(last + 1 + (text.size() - last - 1) / 2);
    std::ofstream(whole_runs, std::ios::binary | std::ios::trunc) << text;
    const Result r = run_climb_binary("sweep " + quote(sweep) + " --resume --out " + quote(whole), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("cut short"), std::string::npos) << r.err;
    EXPECT_EQ(untimed(whole_runs), untimed(runs)) << "its run ran again";
    bool side_file = false;
    for (const auto& e : fs::directory_iterator(whole)) side_file |= e.path().filename().string().rfind("runs.csv.partial-", 0) == 0;
    EXPECT_TRUE(side_file) << "the cut line is kept, not thrown away";
}

// A run whose process aborts (an assertion in a library), faults, hangs or throws
// something that is no std::exception is an error row with its signal or limit, in
// its place; the sweep finishes the other runs (exit 3). The fault solvers exist only
// with CLIMB_TEST_FAULTS=1.
TEST(ClimbCli, ACrashingRunIsAnErrorRowAndTheSweepFinishes) {
    const std::string dir = scratch("faults");
    const std::string sweep = dir + "/sweep.yaml";
    std::ofstream(sweep) << "walls: [" << wall("ladder") << "]\n"
                         << "solvers: [fault_abort, rti, fault_segv, fault_throw]\n"
                         << "parameters: {dt_ctrl: 0.05, time_limit: 5}\n";
    const Result hidden = run_climb_binary("sweep " + quote(sweep) + " --out " + quote(dir + "/refused"), dir);
    EXPECT_EQ(hidden.code, 2) << "no fault solver without CLIMB_TEST_FAULTS=1";
    EXPECT_NE(hidden.err.find("unknown solver 'fault_abort'"), std::string::npos) << hidden.err;

    const std::string out = dir + "/out";
    const Result r = run_climb_with_faults("sweep " + quote(sweep) + " -j 2 --out " + quote(out), dir);
    EXPECT_EQ(r.code, 3) << r.err;
    const auto rows = rows_of(out + "/runs.csv");
    ASSERT_EQ(rows.size(), 4u) << r.err;
    const std::vector<std::string> order = {"fault_abort", "rti", "fault_segv", "fault_throw"};
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& row = rows[i];
        EXPECT_EQ(row.at("solver"), order[i]) << "sweep order";
        // Every row has what is known before the run: its parameters and the planner's verdict.
        EXPECT_EQ(row.at("dt_ctrl"), "0.05") << row.at("run_id");
        EXPECT_EQ(row.at("plannable"), rows[1].at("plannable")) << row.at("run_id");
        EXPECT_TRUE(fs::exists(out + "/solve_times/" + row.at("run_id") + ".csv")) << row.at("run_id");
        if (row.at("solver") == "rti") {
            EXPECT_EQ(row.at("status"), "not_climbed") << row.at("error");
            continue;
        }
        EXPECT_EQ(row.at("status"), "error") << row.at("solver");
        EXPECT_EQ(row.at("climbed"), "false");
    }
    EXPECT_NE(rows[0].at("error").find("killed by signal SIGABRT"), std::string::npos) << rows[0].at("error");
    const std::string& segv = rows[2].at("error");
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's own SEGV handler ends the process instead (exit 1, or SIGABRT with
    // abort_on_error=1, as scripts/test.sh sets): the process died all the same.
    EXPECT_NE(segv.find("the run's process"), std::string::npos) << segv;
#else
    EXPECT_NE(segv.find("killed by signal SIGSEGV"), std::string::npos) << segv;
#endif
    EXPECT_NE(rows[3].at("error").find("not a std::exception"), std::string::npos) << rows[3].at("error");
    EXPECT_NE(r.out.find("4 runs: 0 climbed, 1 not climbed, 3 errors"), std::string::npos) << r.out;

    // A run that never returns is killed at its wall-clock limit (alone in its sweep: a
    // limit this short could catch a working run on a loaded machine).
    const std::string hang = dir + "/hang.yaml";
    std::ofstream(hang) << "walls: [" << wall("ladder") << "]\nsolvers: [fault_hang]\nparameters: {dt_ctrl: 0.05, time_limit: 5}\n";
    const Result h = run_climb_with_faults("sweep " + quote(hang) + " --run-timeout 2 --out " + quote(dir + "/hang"), dir);
    EXPECT_EQ(h.code, 3) << h.err;
    const auto hung = rows_of(dir + "/hang/runs.csv");
    ASSERT_EQ(hung.size(), 1u);
    EXPECT_EQ(hung[0].at("status"), "error");
    EXPECT_NE(hung[0].at("error").find("wall-clock limit of 2 s"), std::string::npos) << hung[0].at("error");
}

// A full disk (here: no file may grow past 4 kB, RLIMIT_FSIZE, so write() fails with
// EFBIG) is exit 4 with the path and the reason; the rows before it are kept, whole,
// and --resume, with room again, gives the rows of a sweep that never failed.
TEST(ClimbCli, AFullDiskNamesThePathAndLosesNothing) {
    const std::string dir = scratch("full_disk");
    const std::string sweep = dir + "/sweep.yaml";
    // The second wall's copy (random60, 6 kB) is the first file over the limit.
    std::ofstream(sweep) << "walls: [" << wall("ladder") << ", " << wall("random60") << "]\nsolvers: [rti, sqp]\n"
                         << "parameters: {dt_ctrl: 0.05, time_limit: 5}\n";
    const std::string whole = dir + "/whole", out = dir + "/out";
    ASSERT_EQ(run_climb_binary("sweep " + quote(sweep) + " --out " + quote(whole), dir).code, 0);
    const Result full = run_climb_with_file_limit({"sweep", sweep, "-j", "2", "--out", out}, dir, 4096);
    EXPECT_EQ(full.code, 4) << full.err;
    EXPECT_NE(full.err.find(out + "/walls/"), std::string::npos) << full.err;
    EXPECT_NE(full.err.find("File too large"), std::string::npos) << full.err;
    const auto kept = rows_of(out + "/runs.csv");
    EXPECT_EQ(kept.size(), 2u) << "the runs before the failure";
    const Result resumed = run_climb_binary("sweep " + quote(sweep) + " --resume --out " + quote(out), dir);
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_EQ(untimed(out + "/runs.csv"), untimed(whole + "/runs.csv"));
    EXPECT_EQ(slurp(out + "/grasps.csv"), slurp(whole + "/grasps.csv"));
}

// A row that does not fit (the disk fills in the middle of it) is cut back off: the
// files keep their whole rows, the error names the file, and the next row still goes in.
TEST(ClimbCli, AWriteThatFailsMidRowLeavesNoHalfRow) {
    const std::string dir = scratch("half_row");
    climb::cli::ResultsFolder results(dir + "/out", climb::cli::ResultsFolder::Mode::New);
    const std::string runs = dir + "/out/runs.csv", grasps = dir + "/out/grasps.csv";
    const auto runs_size = fs::file_size(runs), grasps_size = fs::file_size(grasps);
    climb::cli::RunRows row;
    row.run_id = "big";
    row.grasps_text = "big,0,right_hand,1,0,1\n";
    row.runs_line = std::string(runs_size + 4000, 'x') + "\n";
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    const rlimit lim{runs_size + 2000, old.rlim_max};
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lim), 0);
    std::string message;
    try {
        results.commit(row);
    } catch (const climb::cli::ResultsWriteError& e) {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    EXPECT_NE(message.find(runs + ": write failed: File too large"), std::string::npos) << message;
    EXPECT_EQ(fs::file_size(runs), runs_size) << "the part written is cut off";
    EXPECT_EQ(fs::file_size(grasps), grasps_size) << "and the run's grasps with it";
    EXPECT_EQ(results.done().count("big"), 0u);
    row.runs_line = "small\n";
    results.commit(row);
    EXPECT_EQ(slurp(runs).substr(runs_size), "small\n");
}

// A folder that cannot be made or written is exit 4 naming the path, for run and sweep
// (it was an uncaught exception, exit 134, for run).
TEST(ClimbCli, AnUnwritableFolderIsAnErrorThatNamesThePath) {
    const std::string dir = scratch("unwritable");
    std::ofstream(dir + "/file") << "not a folder\n";
    const std::string bad = dir + "/file/out";
    const Result run = run_climb_binary("run --wall " + quote(wall("ladder")) + " --set time_limit=1 --out " + quote(bad), dir);
    EXPECT_EQ(run.code, 4) << run.err;
    EXPECT_NE(run.err.find(bad), std::string::npos) << run.err;
    const std::string sweep = dir + "/sweep.yaml";
    std::ofstream(sweep) << "walls: [" << wall("ladder") << "]\nsolvers: [sqp]\nparameters: {dt_ctrl: 0.05, time_limit: 2}\n";
    const Result sw = run_climb_binary("sweep " + quote(sweep) + " --out " + quote(bad), dir);
    EXPECT_EQ(sw.code, 4) << sw.err;
    EXPECT_NE(sw.err.find(bad), std::string::npos) << sw.err;
    // Mid-sweep: trace/ cannot be made (a file is in its way); the rows before stay.
    const std::string out = dir + "/out";
    ASSERT_EQ(run_climb_binary("run --wall " + quote(wall("ladder")) + " --set dt_ctrl=0.05 --set time_limit=2 --out " + quote(out), dir).code, 0);
    const std::string before = slurp(out + "/runs.csv");
    std::ofstream(out + "/trace") << "in the way\n";
    const Result traced = run_climb_binary("sweep " + quote(sweep) + " --trace --resume --out " + quote(out), dir);
    EXPECT_EQ(traced.code, 4) << traced.err;
    EXPECT_NE(traced.err.find(out + "/trace"), std::string::npos) << traced.err;
    EXPECT_EQ(slurp(out + "/runs.csv"), before) << "nothing written before is lost, no row added";
}

// --resume --images after a kill: the runs done whose images were not finished (no
// GIF, which is written last) are rendered, and the temporary files the killed
// session left are removed and said so.
TEST(ClimbCli, ResumeImagesRendersWhatAKillLeftAndClearsTemporaries) {
    const std::string dir = scratch("resume_images");
    const std::string sweep = dir + "/sweep.yaml";
    std::ofstream(sweep) << "walls: [" << wall("ladder") << "]\nparameters: {dt_ctrl: 0.05, time_limit: 3}\n";
    const std::string out = dir + "/out";
    ASSERT_EQ(run_climb_binary("sweep " + quote(sweep) + " --trace --out " + quote(out), dir).code, 0);
    const std::string id = rows_of(out + "/runs.csv").at(0).at("run_id");
    // What a kill in the middle of rendering and of writing leaves.
    fs::create_directories(out + "/images/" + id);
    const std::vector<std::string> stale = {out + "/images/" + id + ".gif.tmp", out + "/images/" + id + "/frame_0001.png.tmp",
                                            out + "/trace/" + id + ".csv.tmp-99999-0", out + "/meta.json.tmp-99999-3"};
    for (const std::string& f : stale) std::ofstream(f) << "half";
    std::ofstream(out + "/images/" + id + ".png") << "a stale overview";
    const Result r = run_climb_binary("sweep " + quote(sweep) + " --resume --images --out " + quote(out), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("removed 4 stale temporary file(s)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("rendering the images of 1 run(s)"), std::string::npos) << r.err;
    for (const std::string& f : stale) EXPECT_FALSE(fs::exists(f)) << f;
    EXPECT_TRUE(fs::exists(out + "/images/" + id + ".gif"));
    EXPECT_EQ(slurp(out + "/images/" + id + ".png").substr(1, 3), "PNG") << "the stale overview drawn again";
    EXPECT_TRUE(fs::exists(out + "/images/" + id + "/frame_0000.png"));
    // Once drawn, a resume leaves them be.
    const Result again = run_climb_binary("sweep " + quote(sweep) + " --resume --images --out " + quote(out), dir);
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(again.err.find("rendering the images"), std::string::npos) << again.err;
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

// The plannable column is planned under the run's own rules: the bundled MoonBoard
// 29901 is unclimbable for patent10_board with feet below the waist (matching or not)
// and climbable when a foot may step 0.5 m above it (in 12 moves, 11 with matching);
// runs of one sweep that differ in those rules get a verdict each, and the cache
// keeps them apart.
TEST(ClimbCli, PlannableIsPlannedUnderTheRunsOwnRules) {
    const std::string dir = scratch("plannable_rules");
    std::ofstream(dir + "/rules.yaml") << "name: rules\nwalls: [" << wall("moonboard_29901")
                                       << "]\nsolvers: [rti]\nparameters:\n  time_limit: 0.2\n  dt_ctrl: 0.05\n"
                                          "  match_hands: [false, true]\n  foot_above: [0, 0.5]\n";
    const std::string env = "CLIMB_PLAN_CACHE=" + quote(dir + "/cache") + " ";
    const std::string cmd = env + quote(kClimb) + " sweep " + quote(dir + "/rules.yaml") + " --out " + quote(dir + "/out") +
                            " -j 2 >/dev/null 2>&1 </dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto rows = rows_of(dir + "/out/runs.csv");
    ASSERT_EQ(rows.size(), 4u);
    for (const auto& row : rows) {
        const bool high_feet = row.at("foot_above") == "0.5";
        EXPECT_EQ(row.at("plannable"), high_feet ? "true" : "false") << row.at("match_hands") << " " << row.at("foot_above");
        if (high_feet) {
            EXPECT_EQ(row.at("planned_moves"), row.at("match_hands") == "true" ? "11" : "12");
        } else {
            EXPECT_EQ(row.at("planned_moves"), "");
        }
    }
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir + "/cache")) files += e.path().extension() == ".plan";
    EXPECT_EQ(files, 4u) << "one plan per rule set";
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
