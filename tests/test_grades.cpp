// The report's Grades section (reports/grades.*) and Spearman's rank correlation
// (reports/statistics.*): on a runs.csv written by hand in a temp folder (no sweep), with
// figures worked out by hand in the comments.
#include <cmath>

#include "reports/grades.h"
#include "reports/report.h"
#include "reports/statistics.h"
#include "reports_test_util.h"

using namespace climb::reports;
using namespace reports_test;

namespace {

// Columns as runs.csv names them (a subset: the reader keeps what it finds by name).
const std::vector<std::string> kHeader = {"run_id", "wall", "wall_hash", "grade", "grade_index", "problem_id", "robot", "solver",
                                          "integrator", "dt_ctrl", "seed", "climbed", "climb_time_s", "best_height_m",
                                          "plannable", "planned_moves", "plan_sequences", "limbs", "hold_sequences", "status",
                                          "error"};
const std::string kLimbs = "right_hand;left_hand;right_foot;left_foot";

struct Row {
    std::string wall, grade, grade_index, climbed, climb_time, best_height, plannable, moves, plan, holds, status;
};

// One rti run per row; the wall's hash is its name's.
std::string write_folder(const std::string& name, const std::vector<Row>& rows) {
    const std::string dir = scratch(name) + "/results";
    fs::create_directories(dir);
    Rows csv = {kHeader};
    for (const Row& r : rows)
        csv.push_back({r.wall + "-rti-0", r.wall, r.wall + "hash", r.grade, r.grade_index, r.grade.empty() ? "" : "1",
                       "patent10_board", "rti", "discrete", "0.05", "0", r.climbed, r.climb_time, r.best_height, r.plannable,
                       r.moves, r.plan, kLimbs, r.holds, r.status, r.status == "error" ? "boom" : ""});
    write_csv(dir + "/runs.csv", csv);
    return dir;
}

// Seven MoonBoard-like runs and one bundled wall (no grade):
//   mb_1 6B+ (4)  climbed 20.5 s, plannable in 6
//   mb_2 6B+ (4)  failed, best 1.2 m, plannable in 8
//   mb_3 6B+ (4)  failed, best 1.0 m, not plannable
//   mb_4 6C  (6)  climbed 25 s, plannable in 9
//   mb_5 7A  (7)  failed, best 0.9 m, not judged (search limit)
//   mb_6 7A  (7)  failed, best 1.1 m, not plannable
//   mb_7 7A  (7)  errored: left out
//   grid          climbed, no grade: left out
std::vector<Row> mixed_rows() {
    return {
        {"mb_1", "6B+", "4", "true", "20.5", "1.5", "true", "6", "10 20 30;11 21;1;2", "10 20 30;11 22;1;2", "climbed"},
        {"mb_2", "6B+", "4", "false", "", "1.2", "true", "8", "10 40;11 41;1;2", "10;11;1;2", "not_climbed"},
        {"mb_3", "6B+", "4", "false", "", "1.0", "false", "", "", "10;11;1;2", "lost_support"},
        {"mb_4", "6C", "6", "true", "25", "1.6", "true", "9", "12 50;13 51;3;4", "12 50;13 51;3;4", "climbed"},
        {"mb_5", "7A", "7", "false", "", "0.9", "", "", "", "14;15;5;6", "not_climbed"},
        {"mb_6", "7A", "7", "false", "", "1.1", "false", "", "", "14;15;5;6", "not_climbed"},
        {"mb_7", "7A", "7", "false", "", "", "false", "", "", "", "error"},
        {"grid", "", "", "true", "23.2", "3.0", "true", "8", "1 2;3 4;5;6", "1 2;3 4;5;6", "climbed"},
    };
}

std::vector<std::size_t> all_runs(const Results& res) {
    std::vector<std::size_t> v(res.runs.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
    return v;
}

}  // namespace

TEST(Spearman, TiedValuesGetTheirAverageRank) {
    EXPECT_EQ(average_ranks({3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
    EXPECT_EQ(average_ranks({5, 5, 5}), (std::vector<double>{2, 2, 2}));
    EXPECT_TRUE(average_ranks({}).empty());
}

// x = [1, 2, 2, 3, 4] ranks [1, 2.5, 2.5, 4, 5]; y = [1, 3, 2, 2, 5] ranks [1, 4, 2.5, 2.5, 5].
// About the mean rank 3: dx = [-2, -.5, -.5, 1, 2], dy = [-2, 1, -.5, -.5, 2];
// sum dx dy = 4 - .5 + .25 - .5 + 4 = 7.25, sum dx^2 = sum dy^2 = 9.5: rho = 7.25 / 9.5
// = 0.76315789..., scipy.stats.spearmanr([1,2,2,3,4], [1,3,2,2,5]).statistic.
TEST(Spearman, MatchesTheHandComputedValueWithTies) {
    const Spearman s = spearman({1, 2, 2, 3, 4}, {1, 3, 2, 2, 5});
    ASSERT_TRUE(s.rho);
    EXPECT_NEAR(*s.rho, 7.25 / 9.5, 1e-12);
    EXPECT_EQ(s.n, 5u);
    // Grade against success (0/1) with ties on both sides: the section's case below,
    // rho = -3 / sqrt(15 * 12) = -1 / sqrt(20).
    const Spearman g = spearman({4, 4, 4, 6, 7, 7}, {1, 0, 0, 1, 0, 0});
    ASSERT_TRUE(g.rho);
    EXPECT_NEAR(*g.rho, -1 / std::sqrt(20.0), 1e-12);
}

TEST(Spearman, MonotoneGivesPlusOrMinusOne) {
    EXPECT_NEAR(*spearman({1, 2, 3, 4}, {10, 20, 25, 100}).rho, 1.0, 1e-12);
    EXPECT_NEAR(*spearman({1, 2, 3, 4}, {9, 7, 5, 1}).rho, -1.0, 1e-12);
}

TEST(Spearman, NotAvailableForFewerThanThreePairsOrAConstantSide) {
    const Spearman two = spearman({1, 2}, {2, 1});
    EXPECT_FALSE(two.rho);
    EXPECT_EQ(two.n, 2u);
    EXPECT_FALSE(spearman({}, {}).rho);
    const Spearman constant = spearman({4, 5, 6, 7}, {0, 0, 0, 0});  // nothing climbed
    EXPECT_FALSE(constant.rho);
    EXPECT_EQ(constant.n, 4u);
    EXPECT_FALSE(spearman({4, 4, 4}, {1, 2, 3}).rho);  // one grade
}

TEST(GradeSection, HandsAreTheLimbsNamedHandElseTheFirstTwo) {
    EXPECT_EQ(hand_limbs({"right_hand", "left_hand", "right_foot", "left_foot"}), (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(hand_limbs({"foot", "LeftHand", "arm"}), (std::vector<std::size_t>{1}));
    EXPECT_EQ(hand_limbs({"a", "b", "c"}), (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(hand_limbs({"a"}), (std::vector<std::size_t>{0}));
}

TEST(GradeSection, CountsByGradeOnAHandWrittenRunsCsv) {
    const Results res = read_results(write_folder("grades_counts", mixed_rows()));
    ASSERT_TRUE(has_grades(res));
    const GradeStats st = grade_stats(res, all_runs(res));
    EXPECT_EQ(st.errored, 1u);
    EXPECT_EQ(st.ungraded, 1u);
    ASSERT_EQ(st.rows.size(), 3u);
    EXPECT_EQ(st.rows[0].grade, "6B+");
    EXPECT_EQ(st.rows[0].problems, 3u);
    EXPECT_EQ(st.rows[0].runs, 3u);
    EXPECT_EQ(st.rows[0].climbed, 1u);
    EXPECT_EQ(st.rows[0].plannable, 2u);
    EXPECT_EQ(st.rows[0].climbed_plannable, 1u);
    EXPECT_EQ(st.rows[0].climb_times_s, (std::vector<double>{20.5}));
    EXPECT_EQ(st.rows[1].grade, "6C");
    EXPECT_EQ(st.rows[1].climbed, 1u);
    EXPECT_EQ(st.rows[2].grade, "7A");
    EXPECT_EQ(st.rows[2].runs, 2u) << "the errored run is left out";
    EXPECT_EQ(st.rows[2].climbed, 0u);
    EXPECT_EQ(st.rows[2].plannable, 0u);
    EXPECT_EQ(st.rows[2].unjudged, 1u);
    EXPECT_EQ(st.all.runs, 6u);
    EXPECT_EQ(st.all.problems, 6u);
    EXPECT_EQ(st.all.climbed, 2u);
    EXPECT_EQ(st.all.plannable, 3u);

    // Success: the example worked out in Spearman.MatchesTheHandComputedValueWithTies.
    ASSERT_TRUE(st.success.rho);
    EXPECT_NEAR(*st.success.rho, -1 / std::sqrt(20.0), 1e-12);
    EXPECT_EQ(st.success.n, 6u);
    // Climb time: two climbed runs, n/a.
    EXPECT_FALSE(st.climb_time.rho);
    EXPECT_EQ(st.climb_time.n, 2u);
    // Planned moves over plannable runs: grades [4, 4, 6] ranks [1.5, 1.5, 3], moves
    // [6, 8, 9] ranks [1, 2, 3]; about 2: sum dx dy = 1.5, sum dx^2 = 1.5, sum dy^2 = 2:
    // rho = 1.5 / sqrt(3) = 0.866.
    ASSERT_TRUE(st.planned_moves.rho);
    EXPECT_NEAR(*st.planned_moves.rho, 1.5 / std::sqrt(3.0), 1e-12);
    EXPECT_EQ(st.planned_moves.n, 3u);
    // Best height over the six: grades ranks [2, 2, 2, 4, 5.5, 5.5] (dx about 3.5: -1.5 x3, .5,
    // 2, 2), heights [1.5, 1.2, 1.0, 1.6, 0.9, 1.1] ranks [5, 4, 2, 6, 1, 3] (dy: 1.5, .5,
    // -1.5, 2.5, -2.5, -.5): sum dx dy = -5.5, sum dx^2 = 15, sum dy^2 = 17.5.
    ASSERT_TRUE(st.best_height.rho);
    EXPECT_NEAR(*st.best_height.rho, -5.5 / std::sqrt(15 * 17.5), 1e-12);
    EXPECT_EQ(st.best_height.n, 6u);
}

TEST(GradeSection, HardestRelativeToGradeAndTheSequencesInGradeOrder) {
    const Results res = read_results(write_folder("grades_order", mixed_rows()));
    const GradeStats st = grade_stats(res, all_runs(res));
    std::vector<std::string> hardest, sequences;
    for (std::size_t i : st.hardest) hardest.push_back(res.runs[i].wall);
    for (std::size_t i : st.sequences) sequences.push_back(res.runs[i].wall);
    // The plannable failure, the unjudged one, then the unplannable, lowest grade first.
    EXPECT_EQ(hardest, (std::vector<std::string>{"mb_2", "mb_5", "mb_3", "mb_6"}));
    EXPECT_EQ(sequences, (std::vector<std::string>{"mb_1", "mb_2", "mb_4"}));
    EXPECT_EQ(res.runs[0].plan_sequences, (std::vector<std::vector<int>>{{10, 20, 30}, {11, 21}, {1}, {2}}));
}

TEST(GradeSection, InTheReportOnlyWhenRunsCarryAGrade) {
    const std::string dir = write_folder("grades_report", mixed_rows());
    const ReportFiles f = write_report({dir, ""});
    expect_html_sound(f.html);
    const std::string html = slurp(f.html), md = slurp(f.md);
    EXPECT_NE(html.find("id=\"grades\""), std::string::npos);
    EXPECT_NE(html.find("href=\"#grades\""), std::string::npos) << "in the contents";
    EXPECT_NE(md.find("## Grades"), std::string::npos);
    // 6B+: 3 problems, 3 runs, 1 climbed, 2 plannable, 1 of those climbed, median 20.50 s.
    EXPECT_NE(md.find("| 6B+ | 3 | 3 | 1 (33%) | 2 | 1/2 (50%) | 20.50 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| 7A | 2 | 2 | 0 (0%) | 0 (1 not judged) | — | — |"), std::string::npos) << md;
    EXPECT_NE(md.find("Left out: 1 errored run, 1 run on walls without a grade."), std::string::npos);
    EXPECT_NE(md.find("| success (climbed 1, else 0): every graded run | -0.22 | 6 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| climb time: climbed runs | n/a | 2 | fewer than 3 pairs |"), std::string::npos) << md;
    EXPECT_NE(md.find("| planned move count: plannable runs | +0.87 | 3 |"), std::string::npos) << md;
    // Markdown escapes the underscore.
    EXPECT_NE(md.find("left\\_hand: 11 21"), std::string::npos) << "the planner's hand holds";
    EXPECT_EQ(md.find("right\\_foot: 1"), std::string::npos) << "feet are not in the hand sequences";

    // The same runs without grades: no section, no contents entry.
    const std::string plain_dir = write_folder("grades_none", mixed_rows());
    edit_csv(plain_dir + "/runs.csv", [](std::vector<std::string>& row, const std::map<std::string, std::size_t>& col) {
        row[col.at("grade")] = row[col.at("grade_index")] = row[col.at("problem_id")] = "";
    });
    const ReportFiles g = write_report({plain_dir, ""});
    expect_html_sound(g.html);
    EXPECT_EQ(slurp(g.html).find("id=\"grades\""), std::string::npos);
    EXPECT_EQ(slurp(g.html).find("#grades"), std::string::npos);
    EXPECT_EQ(slurp(g.md).find("## Grades"), std::string::npos);
}

// Two configurations: a part each, under its own heading.
TEST(GradeSection, OnePartPerConfiguration) {
    const std::string dir = write_folder("grades_configs", mixed_rows());
    edit_csv(dir + "/runs.csv", [](std::vector<std::string>& row, const std::map<std::string, std::size_t>& col) {
        if (row[col.at("wall")] == "mb_4") row[col.at("solver")] = "sqp", row[col.at("run_id")] = "mb_4-sqp-0";
    });
    const ReportFiles f = write_report({dir, ""});
    expect_html_sound(f.html);
    const std::string md = slurp(f.md);
    EXPECT_NE(md.find("### Grades: rti"), std::string::npos);
    EXPECT_NE(md.find("### Grades: sqp"), std::string::npos);
    EXPECT_NE(md.find("| 6C | 1 | 1 | 1 (100%) | 1 | 1/1 (100%) | 25.00 |"), std::string::npos) << md;
}
