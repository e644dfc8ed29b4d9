// The report's Robustness section (reports/robustness.*): on a runs.csv written by hand
// (no sweep), figures worked out by hand in the comments.
#include "reports/report.h"
#include "reports/robustness.h"
#include "reports_test_util.h"

using namespace climb::reports;
using namespace reports_test;

namespace {

const std::vector<std::string> kHeader = {"run_id", "wall", "wall_hash", "robot", "solver", "integrator", "dt_ctrl", "fail",
                                          "fail_probability", "detect_delay", "push", "plant_tau", "seed", "repeat", "climbed",
                                          "climb_time_s", "best_height_m", "status", "error"};

struct Row {
    std::string wall, solver, fail, fail_probability, push, climbed, climb_time, status;
};

std::string write_folder(const std::string& name, const std::vector<Row>& rows) {
    const std::string dir = scratch(name) + "/results";
    fs::create_directories(dir);
    Rows csv = {kHeader};
    int i = 0;
    for (const Row& r : rows)
        csv.push_back({r.wall + "-" + r.solver + "-" + std::to_string(i++), r.wall, r.wall + "hash", "patent10", r.solver,
                       "discrete", "0.02", r.fail, r.fail_probability, "-1", r.push, "0", "0", "0", r.climbed, r.climb_time,
                       r.climbed == "true" ? "3" : "2", r.status, ""});
    write_csv(dir + "/runs.csv", csv);
    return dir;
}

// rti: undisturbed grid 20 s, random60 25 s; push 0.05: grid 22 s (+2), random60 lost
// support; push 0.1: neither; a hold per grasp at 0.1: grid 30 s (+10).
// sqp: undisturbed grid 21 s; push 0.05 grid 21.5 s (+0.5).
std::vector<Row> rows() {
    return {
        {"grid", "rti", "none", "0", "0", "true", "20", "climbed"},
        {"random60", "rti", "none", "0", "0", "true", "25", "climbed"},
        {"grid", "rti", "none", "0", "0.05", "true", "22", "climbed"},
        {"random60", "rti", "none", "0", "0.05", "false", "", "lost_support"},
        {"grid", "rti", "none", "0", "0.1", "false", "", "not_climbed"},
        {"random60", "rti", "none", "0", "0.1", "false", "", "not_climbed"},
        {"grid", "sqp", "none", "0", "0", "true", "21", "climbed"},
        {"grid", "sqp", "none", "0", "0.05", "true", "21.5", "climbed"},
        {"grid", "rti", "random", "0.1", "0", "true", "30", "climbed"},
    };
}

const RobustnessCell* cell(const RobustnessStats& s, const std::string& kind, const std::string& solver, double strength) {
    for (const RobustnessCell& c : s.cells)
        if (c.kind == kind && c.solver == solver && c.strength == strength) return &c;
    return nullptr;
}

}  // namespace

TEST(RobustnessSection, SuccessAgainstStrengthPerSolverAndDisturbance) {
    const Results res = read_results(write_folder("robustness_stats", rows()));
    ASSERT_TRUE(has_disturbances(res));
    const RobustnessStats s = robustness_stats(res);
    const std::string fail = "hold gives way, random per grasp, never told";
    EXPECT_EQ(s.kinds, (std::vector<std::string>{"push", fail}));
    EXPECT_EQ(s.solvers, (std::vector<std::string>{"rti", "sqp"}));
    EXPECT_EQ(s.undisturbed, 3u);
    const RobustnessCell* c = cell(s, "push", "rti", 0.0);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->runs, 2u);
    EXPECT_EQ(c->climbed, 2u);
    c = cell(s, "push", "rti", 0.05);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->runs, 2u);
    EXPECT_EQ(c->climbed, 1u);
    EXPECT_EQ(c->lost_support, 1u);
    EXPECT_EQ(c->time_lost_s, (std::vector<double>{2.0}));
    c = cell(s, "push", "rti", 0.1);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->climbed, 0u);
    c = cell(s, "push", "sqp", 0.05);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->time_lost_s, (std::vector<double>{0.5}));
    // The undisturbed runs are every kind's strength 0.
    c = cell(s, fail, "rti", 0.0);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->runs, 2u);
    c = cell(s, fail, "rti", 0.1);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->time_lost_s, (std::vector<double>{10.0}));
    EXPECT_EQ(cell(s, fail, "sqp", 0.1), nullptr);
}

TEST(RobustnessSection, InTheReportOnlyWhenRunsCarryADisturbance) {
    const std::string dir = write_folder("robustness_report", rows());
    const ReportFiles f = write_report({dir, ""});
    expect_html_sound(f.html);
    const std::string html = slurp(f.html), md = slurp(f.md);
    EXPECT_NE(html.find("id=\"robustness\""), std::string::npos);
    EXPECT_NE(html.find("href=\"#robustness\""), std::string::npos) << "in the contents";
    EXPECT_NE(md.find("1/2 climbed (50%), 1 lost support; time lost +2.0 s | 1/1 climbed (100%); time lost +0.5 s |"),
              std::string::npos) << md;
    EXPECT_TRUE(fs::exists(fs::path(dir) / "report" / "robustness-push.svg"));

    // The undisturbed runs alone: no section.
    std::vector<Row> calm;
    for (const Row& r : rows())
        if (r.push == "0" && r.fail == "none") calm.push_back(r);
    const ReportFiles g = write_report({write_folder("robustness_none", calm), ""});
    EXPECT_EQ(slurp(g.html).find("id=\"robustness\""), std::string::npos);
}
