#include "reports/grades.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace climb::reports {

namespace {

// Lists a reader scans on 262 problems: the first ones, and how many more there are.
constexpr std::size_t kMaxHardest = 10;
constexpr std::size_t kMaxSequences = 12;

bool graded(const Run& r) { return !r.grade.empty() || r.grade_index.has_value(); }

// A grade's place: its ordinal; a grade text without one after every ordinal.
std::pair<int, std::string> grade_key(const Run& r) { return {r.grade_index.value_or(INT_MAX), r.grade}; }

std::string grade_text(const Run& r) { return !r.grade.empty() ? r.grade : "index " + std::to_string(*r.grade_index); }

std::string percent(std::size_t part, std::size_t whole) {
    return whole ? fmt::format("{:.0f}%", 100.0 * static_cast<double>(part) / static_cast<double>(whole)) : "—";
}

void count(GradeRow& row, const Run& r) {
    ++row.runs;
    row.climbed += r.climbed;
    if (r.climbed && r.climb_time_s) row.climb_times_s.push_back(*r.climb_time_s);
    if (r.plannable.value_or(false)) {
        ++row.plannable;
        row.climbed_plannable += r.climbed;
    }
    // An empty `plannable` in a folder that has the column: the search hit its limit.
    if (!r.plannable && r.columns.count("plannable")) ++row.unjudged;
}

// 0: plannable, 1: not judged, 2: not plannable (a plannable failure is the surprise).
int plannable_rank(const Run& r) { return r.plannable ? (*r.plannable ? 0 : 2) : 1; }

std::string plannable_text(const Run& r) {
    if (!r.plannable) return r.columns.count("plannable") ? "not judged" : "?";
    if (!*r.plannable) return "no";
    return r.planned_moves ? fmt::format("yes, {} moves", *r.planned_moves) : "yes";
}

Cell outcome(const Run& r) {
    const Text t = link(r.climbed && r.climb_time_s ? fmt::format("✓ {:.2f} s", *r.climb_time_s)
                                                    : fmt::format("✗ best {:.2f} m", r.best_height_m),
                        "#run-" + anchor(r.run_id));
    return Cell(t, r.climbed ? "" : "fail");
}

Cell rho_cell(const Spearman& s) {
    if (!s.rho) return Cell("n/a", "muted");
    return Cell(fmt::format("{:+.2f}", *s.rho));
}

std::string rho_note(const Spearman& s) {
    if (s.rho) return "";
    return s.n < 3 ? "fewer than 3 pairs" : "one side constant";
}

std::string more(std::size_t shown, std::size_t all) {
    return all > shown ? fmt::format(" {} more not shown ({} in all).", all - shown, all) : "";
}

// A limb's holds as text; `marks` (when given) marks some of them.
Text holds_text(const std::vector<int>& seq, const std::vector<bool>* marks) {
    if (seq.empty()) return plain("(none)");
    Text t;
    for (std::size_t j = 0; j < seq.size(); ++j) {
        if (j) t = t + plain(" ");
        t = t + (marks && (*marks)[j] ? mark(std::to_string(seq[j])) : plain(std::to_string(seq[j])));
    }
    return t;
}

void by_grade_table(Document& doc, const GradeStats& st) {
    std::vector<std::vector<Cell>> rows;
    auto row_of = [](const GradeRow& g, bool total) {
        const std::string name = total ? "all" : g.grade;
        const std::string plannable =
            g.unjudged ? fmt::format("{} ({} not judged)", g.plannable, g.unjudged) : std::to_string(g.plannable);
        return std::vector<Cell>{
            total ? Cell(bold(name)) : Cell(name), Cell(std::to_string(g.problems)), Cell(std::to_string(g.runs)),
            Cell(fmt::format("{} ({})", g.climbed, percent(g.climbed, g.runs)), g.climbed ? "" : "fail"), Cell(plannable),
            g.plannable ? Cell(fmt::format("{}/{} ({})", g.climbed_plannable, g.plannable, percent(g.climbed_plannable, g.plannable)))
                        : Cell("—", "muted"),
            g.climb_times_s.empty() ? Cell("—", "muted") : Cell(fmt::format("{:.2f}", median(g.climb_times_s)))};
    };
    for (const GradeRow& g : st.rows) rows.push_back(row_of(g, false));
    rows.push_back(row_of(st.all, true));
    const std::size_t climbed_unplannable = st.all.climbed - st.all.climbed_plannable;
    doc.table({"grade", "problems", "runs", "climbed", "plannable", "climbed / plannable", "median climb time (s)"}, rows,
              plain("By grade, easiest first. Climbed: runs that climbed, and their share of the grade's runs; plannable: "
                    "runs whose wall the reachability planner found a sequence of moves for (geometry only; not judged: "
                    "its search hit the limit); climbed / plannable: the plannable runs that climbed. Median climb time "
                    "over the climbed runs.") +
                  plain(climbed_unplannable
                            ? fmt::format(" {} climbed runs are on walls the planner did not call plannable.", climbed_unplannable)
                            : ""));
}

void correlation_table(Document& doc, const GradeStats& st) {
    std::vector<std::vector<Cell>> rows = {
        {Cell("success (climbed 1, else 0): every graded run"), rho_cell(st.success), Cell(std::to_string(st.success.n)),
         Cell(rho_note(st.success))},
        {Cell("climb time: climbed runs"), rho_cell(st.climb_time), Cell(std::to_string(st.climb_time.n)),
         Cell(rho_note(st.climb_time))},
        {Cell("planned move count: plannable runs"), rho_cell(st.planned_moves), Cell(std::to_string(st.planned_moves.n)),
         Cell(rho_note(st.planned_moves))},
        {Cell("best height: graded runs that ran"), rho_cell(st.best_height), Cell(std::to_string(st.best_height.n)),
         Cell(rho_note(st.best_height))}};
    doc.table({"grade_index against", "Spearman ρ", "n (pairs)", "n/a because"}, rows,
              plain("Spearman's rank correlation of the grade's ordinal with each: ties get their average rank; n/a with "
                    "fewer than 3 pairs or when one side is constant (nothing climbed, one grade). Negative with success "
                    "and height, positive with time and moves, would say harder grades are harder for the robot too (best "
                    "height is the one figure left when nothing climbs); a weak ρ is "
                    "a finding (the grade is a human's difficulty), not a fault."));
}

void hardest_table(Document& doc, const Results& res, const GradeStats& st) {
    if (st.hardest.empty()) {
        doc.paragraph(plain("Hardest relative to grade: no graded run failed."));
        return;
    }
    std::vector<std::vector<Cell>> rows;
    for (std::size_t k = 0; k < std::min(kMaxHardest, st.hardest.size()); ++k) {
        const Run& r = res.runs[st.hardest[k]];
        // Climbed runs at this grade or a harder one: a failure below them stands out.
        std::string above = "—";
        if (r.grade_index) {
            std::size_t n = 0;
            for (const GradeRow& g : st.rows)
                if (g.grade_index && *g.grade_index >= *r.grade_index) n += g.climbed;
            above = std::to_string(n);
        }
        rows.push_back({Cell(link(r.wall, "#run-" + anchor(r.run_id))), Cell(grade_text(r)),
                        Cell(plannable_text(r), r.plannable.value_or(false) ? "changed" : ""),
                        Cell(fmt::format("{:.2f}", r.best_height_m)), Cell(r.status), Cell(above)});
    }
    doc.table({"problem", "grade", "plannable", "best height (m)", "status", "climbed at this grade or harder"}, rows,
              plain("Hardest relative to grade: the runs that did not climb, first those whose wall the planner found "
                    "a sequence for (the geometry allows the climb; the controller did not make it), then those it could "
                    "not judge, then the rest; in each the lowest grade first, then fewer planned moves, then the lower "
                    "best height. The last column counts the runs at this grade or a harder one that climbed.") +
                  plain(more(rows.size(), st.hardest.size())));
}

void sequences_table(Document& doc, const Results& res, const GradeStats& st) {
    if (st.sequences.empty()) {
        doc.paragraph(plain("Hand sequences: no graded run climbed or was plannable."));
        return;
    }
    std::vector<std::vector<Cell>> rows;
    for (std::size_t k = 0; k < std::min(kMaxSequences, st.sequences.size()); ++k) {
        const Run& r = res.runs[st.sequences[k]];
        std::vector<std::string> names = r.limbs;
        for (std::size_t j = names.size(); j < r.hold_sequences.size(); ++j) names.push_back("limb " + std::to_string(j));
        static const std::vector<int> none;
        Text nmpc, planner;
        std::size_t distance = 0;
        const bool planned = !r.plan_sequences.empty();
        for (std::size_t h : hand_limbs(names)) {
            const auto& seq = h < r.hold_sequences.size() ? r.hold_sequences[h] : none;
            const auto& plan = h < r.plan_sequences.size() ? r.plan_sequences[h] : none;
            const std::vector<bool> marks = unmatched_in_b(plan, seq);
            if (!nmpc.empty()) nmpc = nmpc + line_break(), planner = planner + line_break();
            nmpc = nmpc + plain(names[h] + ": ") + holds_text(seq, planned ? &marks : nullptr);
            planner = planner + plain(names[h] + ": ") + holds_text(plan, nullptr);
            distance += edit_distance(plan, seq);
        }
        if (!planned) planner = plain(r.plannable.value_or(false) ? "(no plan_sequences in runs.csv)" : "(not plannable)");
        rows.push_back({Cell(link(r.wall, "#run-" + anchor(r.run_id))), Cell(grade_text(r)), outcome(r),
                        Cell(r.planned_moves ? std::to_string(*r.planned_moves) : "—", r.planned_moves ? "" : "muted"),
                        Cell(nmpc), Cell(planner, planned ? "" : "muted"),
                        planned ? Cell(std::to_string(distance), distance ? "changed" : "") : Cell("—", "muted")});
    }
    doc.table({"problem", "grade", "outcome", "planned moves", "NMPC's hand holds", "planner's hand holds", "edit distance"},
              rows,
              plain("Runs that climbed or whose wall is plannable, by grade: the hands' hold ids in grasp order (the "
                    "closed loop's grasps) beside the planner's fewest-move sequence (runs.csv plan_sequences, the start "
                    "hold first). ") +
                  mark("Marked") +
                  plain(" holds are where the NMPC's differ from the planner's (the edit distance's alignment); the edit "
                        "distance is summed over the hands. Hands: the limbs whose name contains \"hand\", else the first "
                        "two.") +
                  plain(more(rows.size(), st.sequences.size())));
}

}  // namespace

bool has_grades(const Results& res) {
    return std::any_of(res.runs.begin(), res.runs.end(), [](const Run& r) { return graded(r); });
}

std::vector<std::size_t> hand_limbs(const std::vector<std::string>& limbs) {
    std::vector<std::size_t> hands;
    for (std::size_t k = 0; k < limbs.size(); ++k) {
        std::string lower = limbs[k];
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lower.find("hand") != std::string::npos) hands.push_back(k);
    }
    if (hands.empty())
        for (std::size_t k = 0; k < std::min<std::size_t>(2, limbs.size()); ++k) hands.push_back(k);
    return hands;
}

GradeStats grade_stats(const Results& res, const std::vector<std::size_t>& runs) {
    GradeStats st;
    st.all.grade = "all";
    std::map<std::pair<int, std::string>, GradeRow> rows;
    std::map<std::pair<int, std::string>, std::set<std::string>> walls;
    std::set<std::string> all_walls;
    std::vector<double> g_success, success, g_time, time, g_moves, moves, g_height, height;
    std::vector<std::size_t> graded_runs;
    for (std::size_t i : runs) {
        const Run& r = res.runs[i];
        if (r.status == "error") {
            ++st.errored;
            continue;
        }
        if (!graded(r)) {
            ++st.ungraded;
            continue;
        }
        const auto key = grade_key(r);
        GradeRow& row = rows[key];
        row.grade = grade_text(r);
        row.grade_index = r.grade_index;
        count(row, r);
        count(st.all, r);
        walls[key].insert(r.wall_hash);
        all_walls.insert(r.wall_hash);
        graded_runs.push_back(i);
        if (!r.grade_index) continue;  // in the table, not in the correlations
        const double g = *r.grade_index;
        g_success.push_back(g), success.push_back(r.climbed ? 1 : 0);
        if (r.climbed && r.climb_time_s) g_time.push_back(g), time.push_back(*r.climb_time_s);
        if (r.plannable.value_or(false) && r.planned_moves) g_moves.push_back(g), moves.push_back(*r.planned_moves);
        // Empty for a run that never made an update.
        if (to_number(r.get("best_height_m"))) g_height.push_back(g), height.push_back(r.best_height_m);
    }
    for (auto& [key, row] : rows) {
        row.problems = walls[key].size();
        st.rows.push_back(row);
    }
    st.all.problems = all_walls.size();
    st.success = spearman(g_success, success);
    st.climb_time = spearman(g_time, time);
    st.planned_moves = spearman(g_moves, moves);
    st.best_height = spearman(g_height, height);

    for (std::size_t i : graded_runs) {
        const Run& r = res.runs[i];
        if (!r.climbed) st.hardest.push_back(i);
        if (r.climbed || r.plannable.value_or(false)) st.sequences.push_back(i);
    }
    auto hardness = [&](std::size_t i) {
        const Run& r = res.runs[i];
        return std::make_tuple(plannable_rank(r), grade_key(r), r.planned_moves.value_or(INT_MAX), r.best_height_m, r.wall,
                               r.run_id);
    };
    std::sort(st.hardest.begin(), st.hardest.end(), [&](std::size_t a, std::size_t b) { return hardness(a) < hardness(b); });
    auto by_grade = [&](std::size_t i) { return std::make_tuple(grade_key(res.runs[i]), res.runs[i].wall, res.runs[i].run_id); };
    std::sort(st.sequences.begin(), st.sequences.end(), [&](std::size_t a, std::size_t b) { return by_grade(a) < by_grade(b); });
    return st;
}

void add_grade_section(Document& doc, const Results& res, const std::vector<std::string>& labels,
                       const std::vector<std::string>& configs) {
    doc.heading(2, "Grades", "grades");
    doc.paragraph(plain("Walls that carry a grade (runs.csv grade and grade_index: real routes, such as MoonBoard problems), "
                        "per solver configuration: success and climb time by grade, climbed / plannable (the reachability "
                        "planner's verdict, geometry only), the grade's rank correlation with success, climb time, the "
                        "planned move count and best height, the problems hardest relative to their grade, and the hands' hold sequences "
                        "beside the planner's. Runs that errored and runs on walls without a grade are left out."));
    for (const std::string& c : configs) {
        std::vector<std::size_t> runs;
        for (std::size_t i = 0; i < res.runs.size(); ++i)
            if (labels[i] == c) runs.push_back(i);
        const GradeStats st = grade_stats(res, runs);
        if (configs.size() > 1) doc.heading(3, "Grades: " + c, "grades-" + anchor(c));
        std::string left_out;
        if (st.errored) left_out += fmt::format(" Left out: {} errored run{}", st.errored, st.errored == 1 ? "" : "s");
        if (st.ungraded)
            left_out += fmt::format("{} {} run{} on walls without a grade", st.errored ? "," : " Left out:", st.ungraded,
                                    st.ungraded == 1 ? "" : "s");
        if (!left_out.empty()) left_out += ".";
        if (!st.all.runs) {
            doc.paragraph(plain("No graded runs in this configuration." + left_out));
            continue;
        }
        doc.paragraph(plain(fmt::format("{} graded runs on {} problems: {} climbed ({}), {} plannable, {} of those climbed.",
                                        st.all.runs, st.all.problems, st.all.climbed, percent(st.all.climbed, st.all.runs),
                                        st.all.plannable, st.all.climbed_plannable) +
                            left_out));
        by_grade_table(doc, st);
        correlation_table(doc, st);
        hardest_table(doc, res, st);
        sequences_table(doc, res, st);
    }
}

}  // namespace climb::reports
