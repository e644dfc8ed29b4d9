// `climb compare`: a folder against itself, against copies degraded on purpose, with
// runs on one side only, with changed run ids, and on bad input. The folders come from
// the built `climb` binary (a quick sweep); the degradations edit its CSV files.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "reports/compare.h"
#include "reports/report.h"
#include "reports/report_command.h"
#include "reports_test_util.h"

using namespace climb::reports;
using namespace reports_test;

namespace {

struct Outcome {
    int code;
    std::string out, err;
    Comparison cmp;
};

Outcome compare(const std::string& base, const std::string& cand, CompareOptions o = {}) {
    o.baseline_dir = base;
    o.candidate_dir = cand;
    o.out_dir = fs::path(cand).parent_path().string();
    std::ostringstream out, err;
    const int code = run_compare(o, out, err);
    Outcome r{code, out.str(), err.str(), {}};
    if (code != 2) r.cmp = compare_results(o);
    return r;
}

std::set<std::string> with_verdict(const Comparison& c, Verdict v) {
    std::set<std::string> ids;
    for (const RunComparison& r : c.matched)
        if (r.verdict == v) ids.insert(r.cand->run_id);
    return ids;
}

std::vector<std::string> run_ids(const std::string& dir) {
    std::vector<std::string> ids;
    for (const Run& r : read_results(dir).runs) ids.push_back(r.run_id);
    return ids;
}

}  // namespace

TEST(Compare, FolderAgainstItselfHasNoRegression) {
    const std::string dir = small_sweep();
    const std::string self = copy_folder(dir, "self");
    const Outcome o = compare(dir, self);
    EXPECT_EQ(o.code, 0) << o.out << o.err;
    EXPECT_EQ(o.cmp.matched.size(), 6u);
    EXPECT_EQ(with_verdict(o.cmp, Verdict::Same).size(), 6u);
    EXPECT_TRUE(o.cmp.only_base.empty() && o.cmp.only_cand.empty());
    EXPECT_NE(o.out.find("verdict: no regression"), std::string::npos) << o.out;
    for (const RunComparison& r : o.cmp.matched) {
        EXPECT_EQ(r.hold_distance, 0u);
        ASSERT_TRUE(r.median_ratio && r.u_test);
        EXPECT_DOUBLE_EQ(*r.median_ratio, 1.0);
        EXPECT_DOUBLE_EQ(r.u_test->p, 1.0);
    }
    expect_html_sound(fs::path(self).parent_path().string() + "/compare.html");
}

TEST(Compare, DegradedCopyFlagsExactlyTheDegradedRows) {
    const std::string dir = small_sweep();
    const std::string cand = copy_folder(dir, "degraded");
    const std::vector<std::string> ids = run_ids(dir);
    const std::string no_climb = ids[0], slower = ids[1];
    // The changed hold goes to the next run whose first limb grasps at least three holds.
    const Rows grasps = climb::reports::read_csv_rows(dir + "/grasps.csv");
    const auto column = [&](const char* name) {
        return std::find(grasps[0].begin(), grasps[0].end(), name) - grasps[0].begin();
    };
    std::map<std::string, int> first_limb_grasps;
    for (std::size_t r = 1; r < grasps.size(); ++r)
        if (grasps[r][column("limb")] == "0") ++first_limb_grasps[grasps[r][column("run_id")]];
    std::string new_hold;
    for (std::size_t i = 2; i < ids.size() && new_hold.empty(); ++i)
        if (first_limb_grasps[ids[i]] >= 3) new_hold = ids[i];
    ASSERT_FALSE(new_hold.empty());
    edit_csv(cand + "/runs.csv", [&](std::vector<std::string>& row, const std::map<std::string, std::size_t>& c) {
        const std::string& id = row[c.at("run_id")];
        if (id == no_climb) {
            row[c.at("climbed")] = "false";
            row[c.at("climb_time_s")] = "";
            row[c.at("status")] = "not_climbed";
        }
        if (id == slower) row[c.at("climb_time_s")] = std::to_string(1.3 * std::stod(row[c.at("climb_time_s")]));
    });
    // One hold of one run: the third grasp of its first limb takes another hold.
    int seen = 0;
    edit_csv(cand + "/grasps.csv", [&](std::vector<std::string>& row, const std::map<std::string, std::size_t>& c) {
        if (row[c.at("run_id")] == new_hold && row[c.at("limb")] == "0" && ++seen == 3) row[c.at("hold_id")] = "999";
    });
    ASSERT_GE(seen, 3);

    const Outcome o = compare(dir, cand);
    EXPECT_EQ(o.code, 1) << o.out << o.err;
    EXPECT_EQ(with_verdict(o.cmp, Verdict::Regressed), (std::set<std::string>{no_climb, slower})) << o.out;
    EXPECT_EQ(with_verdict(o.cmp, Verdict::Changed), (std::set<std::string>{new_hold})) << o.out;
    EXPECT_EQ(with_verdict(o.cmp, Verdict::Same).size(), 3u);
    for (const RunComparison& r : o.cmp.matched) {
        if (r.cand->run_id == slower) {
            ASSERT_TRUE(r.climb_time_change_rel);
            EXPECT_NEAR(*r.climb_time_change_rel, 0.3, 1e-4);
        }
        if (r.cand->run_id == new_hold) {
            EXPECT_EQ(r.hold_distance, 1u);
            EXPECT_NE(r.first_parting.find("grasp 3"), std::string::npos) << r.first_parting;
            EXPECT_NE(r.first_parting.find("→ 999"), std::string::npos) << r.first_parting;
        }
    }
    EXPECT_NE(o.out.find("verdict: REGRESSED"), std::string::npos);
    EXPECT_NE(o.out.find(no_climb), std::string::npos);
    // A changed hold choice fails only when asked to.
    CompareOptions strict;
    strict.holds_fail = true;
    EXPECT_EQ(with_verdict(compare(dir, cand, strict).cmp, Verdict::Regressed).size(), 3u);
    const std::string html = fs::path(cand).parent_path().string() + "/compare.html";
    expect_html_sound(html);
    const std::string text = slurp(html);
    EXPECT_NE(text.find("REGRESSED"), std::string::npos);
    EXPECT_NE(text.find("0.1.0"), std::string::npos);  // the meta.json heading
    EXPECT_TRUE(fs::exists(fs::path(cand).parent_path() / "compare.md"));
}

TEST(Compare, SolveTimeRegressionNeedsSizeAndSignificance) {
    const std::string dir = small_sweep();
    const std::string id = run_ids(dir)[0];
    auto scaled = [&](const std::string& name, double factor) {
        const std::string cand = copy_folder(dir, name);
        edit_csv(cand + "/solve_times/" + id + ".csv", [&](std::vector<std::string>& row, const auto& c) {
            row[c.at("solve_ms")] = std::to_string(factor * std::stod(row[c.at("solve_ms")]));
        });
        return cand;
    };
    const Outcome slow = compare(dir, scaled("slow", 1.5));
    EXPECT_EQ(slow.code, 1) << slow.out;
    EXPECT_EQ(with_verdict(slow.cmp, Verdict::Regressed), (std::set<std::string>{id}));
    // 5% slower is timing noise by the default threshold, however significant.
    const Outcome noise = compare(dir, scaled("noise", 1.05));
    EXPECT_EQ(noise.code, 0) << noise.out;
    const Outcome fast = compare(dir, scaled("fast", 0.5));
    EXPECT_EQ(fast.code, 0) << fast.out;
    EXPECT_EQ(with_verdict(fast.cmp, Verdict::Improved), (std::set<std::string>{id}));
}

TEST(Compare, RunsOnOneSideOnlyAreListed) {
    const std::string dir = small_sweep();
    const std::string cand = copy_folder(dir, "fewer");
    const std::string gone = run_ids(dir)[4];
    Rows rows = read_csv_rows(cand + "/runs.csv");
    rows.erase(rows.begin() + 5);
    write_csv(cand + "/runs.csv", rows);
    const Outcome o = compare(dir, cand);
    EXPECT_EQ(o.code, 0) << o.out;
    ASSERT_EQ(o.cmp.only_base.size(), 1u);
    EXPECT_EQ(o.cmp.only_base[0]->run_id, gone);
    EXPECT_NE(o.out.find("only in baseline:  " + gone), std::string::npos) << o.out;
    EXPECT_NE(slurp(fs::path(cand).parent_path().string() + "/compare.html").find(gone), std::string::npos);
    // And the other way round.
    const Outcome back = compare(cand, dir, {});
    ASSERT_EQ(back.cmp.only_cand.size(), 1u);
    CompareOptions strict;
    strict.missing_fail = true;
    EXPECT_EQ(compare(dir, cand, strict).code, 1);
}

TEST(Compare, MatchesByColumnsWhenRunIdsDiffer) {
    const std::string dir = small_sweep();
    const std::string cand = copy_folder(dir, "renamed");
    const std::string id = run_ids(dir)[3];
    for (const char* f : {"/runs.csv", "/grasps.csv"})
        edit_csv(cand + f, [&](std::vector<std::string>& row, const auto& c) {
            if (row[c.at("run_id")] == id) row[c.at("run_id")] = "renamed-" + id;
        });
    fs::rename(cand + "/solve_times/" + id + ".csv", cand + "/solve_times/renamed-" + id + ".csv");
    const Outcome o = compare(dir, cand);
    EXPECT_EQ(o.code, 0) << o.out;
    EXPECT_TRUE(o.cmp.only_base.empty() && o.cmp.only_cand.empty());
    int by_columns = 0;
    for (const RunComparison& r : o.cmp.matched) by_columns += r.matched_by == "columns";
    EXPECT_EQ(by_columns, 1);
    EXPECT_EQ(with_verdict(o.cmp, Verdict::Same).size(), 6u);
}

TEST(Compare, BadInputExits2) {
    const std::string dir = small_sweep();
    const std::string empty = scratch("empty");
    EXPECT_EQ(compare(dir, empty + "/nothing").code, 2);
    EXPECT_EQ(compare(empty, dir).code, 2);  // a folder without runs.csv
    const std::string broken = copy_folder(dir, "broken");
    std::ofstream(broken + "/runs.csv", std::ios::app) << "a,b,c\n";
    const Outcome o = compare(dir, broken);
    EXPECT_EQ(o.code, 2);
    EXPECT_NE(o.err.find("runs.csv"), std::string::npos) << o.err;
}

TEST(Compare, CommandLineExitCodes) {
    const std::string dir = small_sweep();
    auto run = [](std::vector<std::string> args) {
        CLI::App app{"climb"};
        int code = -1;
        add_report_commands(app, &code);
        std::reverse(args.begin(), args.end());
        try {
            app.parse(args);
        } catch (const CLI::ParseError& e) {
            return 2;
        }
        return code;
    };
    EXPECT_EQ(run({"compare", dir, dir, "--out", scratch("cli")}), 0);
    EXPECT_EQ(run({"compare", dir, scratch("cli2")}), 2);
    EXPECT_EQ(run({"compare", dir}), 2);
    EXPECT_EQ(run({"compare", dir, dir, "--alpha", "7"}), 2);
}

// A folder from a version that kept no per-update times: ratios from runs.csv's columns,
// no U test, so no timing verdict, and nothing else changes.
TEST(Compare, WithoutSolveTimesJudgesNoTiming) {
    const std::string dir = small_sweep();
    const std::string old = copy_folder(dir, "old_version");
    fs::remove_all(old + "/solve_times");
    const Outcome o = compare(old, dir);
    EXPECT_EQ(o.code, 0) << o.out;
    for (const RunComparison& r : o.cmp.matched) {
        EXPECT_FALSE(r.u_test);
        ASSERT_TRUE(r.median_ratio);
        EXPECT_NEAR(*r.median_ratio, 1.0, 1e-3);  // runs.csv's median is the same sample's
        EXPECT_EQ(r.verdict, Verdict::Same);
    }
    EXPECT_NE(slurp(fs::path(dir).parent_path().string() + "/compare.html").find("no solve_times/"), std::string::npos);
}

// A run that climbed and now loses support is a regression that says so; the report
// names the time it lost support.
TEST(Compare, LostSupportIsARegressionAndTheReportSaysWhen) {
    const std::string dir = small_sweep();
    const std::string cand = copy_folder(dir, "lost");
    const std::string lost = run_ids(dir)[0];
    edit_csv(cand + "/runs.csv", [&](std::vector<std::string>& row, const std::map<std::string, std::size_t>& c) {
        if (row[c.at("run_id")] != lost) return;
        row[c.at("climbed")] = "false";
        row[c.at("climb_time_s")] = "";
        row[c.at("status")] = "lost_support";
        row[c.at("lost_support_s")] = "4.25";
    });
    const Outcome o = compare(dir, cand);
    EXPECT_EQ(o.code, 1) << o.out << o.err;
    EXPECT_EQ(with_verdict(o.cmp, Verdict::Regressed), (std::set<std::string>{lost})) << o.out;
    for (const RunComparison& r : o.cmp.matched)
        if (r.cand->run_id == lost) {
            EXPECT_NE(std::find(r.regressions.begin(), r.regressions.end(), "no longer climbs: loses support (best " +
                                                                                  fmt::format("{:.2f}", r.cand->best_height_m) + " m)"),
                      r.regressions.end());
        }
    ReportOptions ro;
    ro.results_dir = cand;
    const ReportFiles files = write_report(ro);
    EXPECT_NE(slurp(files.html).find("no: lost support at 4.25 s"), std::string::npos);
}

// A run that climbed and now goes into the floor is a regression that says so; the
// report names the time of the violation.
TEST(Compare, FloorViolatedIsARegressionAndTheReportSaysWhen) {
    const std::string dir = small_sweep();
    const std::string cand = copy_folder(dir, "floor");
    const std::string violated = run_ids(dir)[0];
    edit_csv(cand + "/runs.csv", [&](std::vector<std::string>& row, const std::map<std::string, std::size_t>& c) {
        if (row[c.at("run_id")] != violated) return;
        row[c.at("climbed")] = "false";
        row[c.at("climb_time_s")] = "";
        row[c.at("status")] = "floor_violated";
        row[c.at("floor_violation_s")] = "3.5";
    });
    const Outcome o = compare(dir, cand);
    EXPECT_EQ(o.code, 1) << o.out << o.err;
    EXPECT_EQ(with_verdict(o.cmp, Verdict::Regressed), (std::set<std::string>{violated})) << o.out;
    for (const RunComparison& r : o.cmp.matched)
        if (r.cand->run_id == violated) {
            EXPECT_NE(std::find(r.regressions.begin(), r.regressions.end(),
                                "no longer climbs: goes into the floor (best " + fmt::format("{:.2f}", r.cand->best_height_m) + " m)"),
                      r.regressions.end());
        }
    ReportOptions ro;
    ro.results_dir = cand;
    const ReportFiles files = write_report(ro);
    EXPECT_NE(slurp(files.html).find("no: in the floor at 3.5 s"), std::string::npos);
}
