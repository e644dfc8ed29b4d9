#include "reports/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "reports/document.h"
#include "reports/report.h"

namespace fs = std::filesystem;

namespace climb::reports {

namespace {

// Numbers compare by value ("1e-08" and "0.00000001" are the same parameter).
std::string normalise(const std::string& v) {
    if (const auto d = to_number(v)) return fmt::format("{}", *d);
    return v;
}

// The fallback match key: everything that defines a run, by column, over the columns
// both sides have (a parameter only one version knows cannot tell runs apart).
std::string column_key(const Run& r, const std::vector<std::string>& parameters) {
    std::string k = r.wall_hash + "|" + r.robot + "|" + r.solver + "|" + r.integrator;
    for (const std::string& p : parameters) k += "|" + p + "=" + normalise(r.get(p));
    return k + "|seed=" + normalise(r.get("seed")) + "|repeat=" + normalise(r.get("repeat"));
}

std::string pct(double rel) { return fmt::format("{:+.1f}%", 100 * rel); }

std::string limb_name(const Run& r, std::size_t k) { return k < r.limbs.size() ? r.limbs[k] : "limb " + std::to_string(k); }

// Hold choice: per limb (the spec's "list of grasps per limb, in time order"), so two
// limbs grasping at nearly the same instant in another order is no change.
void compare_holds(RunComparison& c) {
    const Run& a = *c.base;
    const Run& b = *c.cand;
    static const std::vector<int> none;
    const std::size_t limbs = std::max(a.hold_sequences.size(), b.hold_sequences.size());
    double first_t = INFINITY;
    for (std::size_t k = 0; k < limbs; ++k) {
        const auto& sa = k < a.hold_sequences.size() ? a.hold_sequences[k] : none;
        const auto& sb = k < b.hold_sequences.size() ? b.hold_sequences[k] : none;
        c.hold_distance += edit_distance(sa, sb);
        const long i = first_difference(sa, sb);
        if (i < 0) continue;
        // When the limbs part: the baseline's grasp time there (the candidate's if the
        // baseline has no grasp i), so the earliest parting across limbs is named.
        auto grasp_time = [&](const Run& r, long idx) {
            long n = 0;
            for (const Grasp& g : r.grasps)
                if (static_cast<std::size_t>(g.limb) == k && n++ == idx) return g.start_s;
            return static_cast<double>(INFINITY);
        };
        double t = std::min(grasp_time(a, i), grasp_time(b, i));
        if (!std::isfinite(t)) t = 1e9 + static_cast<double>(k);  // no times (no grasps.csv): limb order
        if (t < first_t) {
            first_t = t;
            const std::string ha = static_cast<std::size_t>(i) < sa.size() ? std::to_string(sa[i]) : "none";
            const std::string hb = static_cast<std::size_t>(i) < sb.size() ? std::to_string(sb[i]) : "none";
            c.first_parting = fmt::format("{} grasp {}: {} → {}", limb_name(a, k), i + 1, ha, hb) +
                              (t < 1e9 ? fmt::format(" (at {:.2f} s)", t) : "");
        }
    }
}

RunComparison compare_run(const Run& a, const Run& b, const Results& base, const Results& cand, const CompareOptions& o) {
    RunComparison c;
    c.base = &a;
    c.cand = &b;
    const bool a_err = a.status == "error", b_err = b.status == "error";
    if (b_err && !a_err) c.regressions.push_back("errored: " + b.error);
    if (a_err && !b_err) c.improvements.push_back("no longer errors");
    if (a.climbed && !b.climbed && !b_err)
        c.regressions.push_back(b.status == "lost_support"
                                    ? fmt::format("no longer climbs: loses support (best {:.2f} m)", b.best_height_m)
                                : b.status == "floor_violated"
                                    ? fmt::format("no longer climbs: goes into the floor (best {:.2f} m)", b.best_height_m)
                                    : fmt::format("no longer climbs (best {:.2f} m)", b.best_height_m));
    if (a.status != "lost_support" && b.status == "lost_support" && !a.climbed)
        c.regressions.push_back("loses support now");
    if (a.status == "lost_support" && b.status != "lost_support" && !b_err && !b.climbed)
        c.improvements.push_back("no longer loses support");
    if (a.status != "floor_violated" && b.status == "floor_violated" && !a.climbed)
        c.regressions.push_back("goes into the floor now");
    if (a.status == "floor_violated" && b.status != "floor_violated" && !b_err && !b.climbed)
        c.improvements.push_back("no longer goes into the floor");
    if (!a.climbed && b.climbed) c.improvements.push_back("climbs now");
    c.best_height_change_m = b.best_height_m - a.best_height_m;
    if (a.climb_time_s && b.climb_time_s) {
        const double d = *b.climb_time_s - *a.climb_time_s;
        c.climb_time_change_s = d;
        c.climb_time_change_rel = *a.climb_time_s > 0 ? d / *a.climb_time_s : 0;
        if (d > o.climb_time_abs_s && *c.climb_time_change_rel > o.climb_time_rel)
            c.regressions.push_back(fmt::format("climbs slower: {:.2f} s → {:.2f} s ({})", *a.climb_time_s, *b.climb_time_s,
                                                pct(*c.climb_time_change_rel)));
        else if (-d > o.climb_time_abs_s && -*c.climb_time_change_rel > o.climb_time_rel)
            c.improvements.push_back(fmt::format("climbs faster: {:.2f} s → {:.2f} s ({})", *a.climb_time_s, *b.climb_time_s,
                                                 pct(*c.climb_time_change_rel)));
    }
    compare_holds(c);
    if (c.hold_distance) {
        const std::string why = fmt::format("hold choice changed (edit distance {}; first at {})", c.hold_distance, c.first_parting);
        (o.holds_fail ? c.regressions : c.changes).push_back(why);
    }
    // Solve times: the per-update samples when both sides kept them.
    const std::vector<double> ta = read_solve_times(base.dir, a.run_id), tb = read_solve_times(cand.dir, b.run_id);
    double ma = a.solve_ms_median, mb = b.solve_ms_median, pa = a.solve_ms_p95, pb = b.solve_ms_p95;
    if (!ta.empty() && !tb.empty()) {
        ma = median(ta), mb = median(tb), pa = quantile(ta, 0.95), pb = quantile(tb, 0.95);
        c.u_test = mann_whitney_u(ta, tb);
    }
    if (ma > 0) c.median_ratio = mb / ma;
    if (pa > 0) c.p95_ratio = pb / pa;
    if (c.u_test && c.median_ratio && c.u_test->p < o.alpha) {
        if (*c.median_ratio >= 1 + o.min_time_change)
            c.regressions.push_back(fmt::format("solves slower: median ×{:.2f}, p95 ×{:.2f} (U test p = {:.2g})", *c.median_ratio,
                                                c.p95_ratio.value_or(NAN), c.u_test->p));
        else if (*c.median_ratio <= 1 / (1 + o.min_time_change))
            c.improvements.push_back(fmt::format("solves faster: median ×{:.2f} (U test p = {:.2g})", *c.median_ratio, c.u_test->p));
    }
    c.verdict = !c.regressions.empty()   ? Verdict::Regressed
                : !c.changes.empty()     ? Verdict::Changed
                : !c.improvements.empty() ? Verdict::Improved
                                          : Verdict::Same;
    return c;
}

std::string meta_str(const nlohmann::json& meta, const char* key) {
    const auto it = meta.find(key);
    if (it == meta.end() || it->is_null()) return "?";
    return it->is_string() ? it->get<std::string>() : it->dump();
}

std::string run_counts(const nlohmann::json& meta) {
    const auto it = meta.find("runs");
    if (it == meta.end() || !it->is_object()) return "?";
    return fmt::format("{} finished, {} climbed, {} errors", it->value("finished", 0), it->value("climbed", 0), it->value("errors", 0));
}

std::string ratio(const std::optional<double>& r) { return r ? fmt::format("×{:.2f}", *r) : ""; }

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw ResultsReadError(path + ": cannot write");
}

}  // namespace

const char* verdict_name(Verdict v) {
    switch (v) {
        case Verdict::Same: return "same";
        case Verdict::Improved: return "improved";
        case Verdict::Changed: return "changed";
        case Verdict::Regressed: return "REGRESSED";
    }
    return "?";
}

Comparison compare_results(const CompareOptions& o) {
    Comparison c;
    c.base = read_results(o.baseline_dir);
    c.cand = read_results(o.candidate_dir);
    std::vector<std::string> shared_params;
    for (const std::string& p : c.cand.parameter_columns)
        if (std::find(c.base.parameter_columns.begin(), c.base.parameter_columns.end(), p) != c.base.parameter_columns.end())
            shared_params.push_back(p);
    std::map<std::string, const Run*> base_by_id, base_by_key;
    for (const Run& r : c.base.runs) {
        base_by_id.emplace(r.run_id, &r);
        base_by_key.emplace(column_key(r, shared_params), &r);
    }
    std::set<const Run*> used;
    const std::vector<std::string> labels = configuration_labels(c.cand);
    for (std::size_t i = 0; i < c.cand.runs.size(); ++i) {
        const Run& r = c.cand.runs[i];
        const Run* b = nullptr;
        std::string by = "run id";
        if (const auto it = base_by_id.find(r.run_id); it != base_by_id.end() && !used.count(it->second)) {
            b = it->second;
        } else if (const auto k = base_by_key.find(column_key(r, shared_params)); k != base_by_key.end() && !used.count(k->second)) {
            // Ids differ (an id scheme changed between versions) but every defining column agrees.
            b = k->second;
            by = "columns";
        }
        if (!b) {
            c.only_cand.push_back(&r);
            continue;
        }
        used.insert(b);
        RunComparison rc = compare_run(*b, r, c.base, c.cand, o);
        rc.label = labels[i];
        rc.matched_by = by;
        c.regressed += rc.verdict == Verdict::Regressed;
        c.improved += rc.verdict == Verdict::Improved;
        c.changed += rc.verdict == Verdict::Changed;
        c.matched.push_back(std::move(rc));
    }
    for (const Run& r : c.base.runs)
        if (!used.count(&r)) c.only_base.push_back(&r);
    if (o.missing_fail) c.regressed += static_cast<int>(c.only_base.size() + c.only_cand.size());
    return c;
}

std::string verdict_text(const Comparison& c) {
    std::string s = fmt::format("{} runs matched; {} only in the baseline, {} only in the candidate\n", c.matched.size(),
                                c.only_base.size(), c.only_cand.size());
    const auto same = std::count_if(c.matched.begin(), c.matched.end(), [](const RunComparison& r) { return r.verdict == Verdict::Same; });
    s += fmt::format("{} regressed, {} changed hold choice, {} improved, {} the same\n", c.regressed, c.changed, c.improved, same);
    for (const RunComparison& r : c.matched) {
        if (r.verdict != Verdict::Regressed && r.verdict != Verdict::Changed) continue;
        std::string why;
        for (const auto& v : {r.regressions, r.changes})
            for (const std::string& w : v) why += (why.empty() ? "" : "; ") + w;
        s += fmt::format("  {:<9} {}  {}\n", verdict_name(r.verdict), r.cand->run_id, why);
    }
    for (const Run* r : c.only_base) s += "  only in baseline:  " + r->run_id + "\n";
    for (const Run* r : c.only_cand) s += "  only in candidate: " + r->run_id + "\n";
    s += c.failed() ? "verdict: REGRESSED\n" : "verdict: no regression\n";
    return s;
}

std::vector<std::string> write_compare(const Comparison& c, const CompareOptions& o) {
    const std::string out_dir = o.out_dir.empty() ? o.candidate_dir : o.out_dir;
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    Document doc;
    doc.title = "climbmpc compare: " + fs::path(o.candidate_dir).lexically_normal().filename().string() + " against " +
                fs::path(o.baseline_dir).lexically_normal().filename().string();
    {
        std::vector<std::vector<Cell>> rows;
        auto row = [&](const std::string& what, const std::string& a, const std::string& b) {
            rows.push_back({Cell(what), Cell(a), Cell(b, a == b ? "" : "changed")});
        };
        row("folder", o.baseline_dir, o.candidate_dir);
        for (const char* k : {"climbmpc_version", "git_revision", "compiler", "build_type", "cxx_flags", "cpu", "cores", "jobs",
                              "start_time", "sweep_file"})
            row(k, meta_str(c.base.meta, k), meta_str(c.cand.meta, k));
        row("runs", run_counts(c.base.meta), run_counts(c.cand.meta));
        doc.table({"", "baseline", "candidate"}, rows);
    }
    doc.paragraph(bold(c.failed() ? fmt::format("REGRESSED: {} of {} matched runs", c.regressed, c.matched.size())
                                  : fmt::format("No regression in {} matched runs", c.matched.size())) +
                  plain(fmt::format(" ({} changed hold choice, {} improved; {} only in the baseline, {} only in the candidate).",
                                    c.changed, c.improved, c.only_base.size(), c.only_cand.size())));
    doc.paragraph(plain(fmt::format(
        "What counts as a regression: a run that climbed no longer climbs (or errors); a climb slower by more than {:.0f}% and "
        "{:.2f} s; a median solve time at least {:.0f}% slower with a two-sided Mann-Whitney U test on the two runs' per-update "
        "solve times below p = {:.2g}{}{}. Hold choice is compared per limb: the edit distance sums each limb's Levenshtein "
        "distance between its hold sequences, and the first parting is the earliest grasp where a limb's sequences differ. "
        "Runs are matched by run id, else by wall hash, robot, solver, integrator, parameters, seed and repeat.",
        100 * o.climb_time_rel, o.climb_time_abs_s, 100 * o.min_time_change, o.alpha,
        o.holds_fail ? "; a changed hold choice (--holds-fail)" : " (a changed hold choice is reported, not a regression)",
        o.missing_fail ? "; a run on one side only (--missing-fail)" : "")));

    // Each run links to its row in the candidate's report, when there is one.
    const fs::path cand_report = fs::path(o.candidate_dir) / "report.html";
    const std::string report_href =
        fs::exists(cand_report) ? fs::relative(fs::absolute(cand_report), fs::absolute(out_dir)).generic_string() : "";
    const std::vector<std::string> header = {"run", "wall", "solver", "climbed", "climb time (s)", "change", "holds: edit distance",
                                             "first parting", "solve median", "solve p95", "U test p", "verdict"};
    // GCC 12 at -O2 reports a temporary string of this lambda's long initializer list as
    // maybe uninitialized (-Wmaybe-uninitialized), a false positive that comes and goes with
    // the size of Run; the list is well-formed.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
    auto row_of = [&](const RunComparison& r) {
        const Run& a = *r.base;
        const Run& b = *r.cand;
        const bool flip = a.climbed != b.climbed;
        std::string why;
        for (const auto& v : {r.regressions, r.changes, r.improvements})
            for (const std::string& w : v) why += (why.empty() ? "" : "; ") + w;
        const std::string tone = r.verdict == Verdict::Regressed ? "bad"
                                 : r.verdict == Verdict::Changed  ? "changed"
                                 : r.verdict == Verdict::Improved ? "good"
                                                                  : "";
        const bool slower = std::any_of(r.regressions.begin(), r.regressions.end(), [](const std::string& s) { return s.rfind("climbs slower", 0) == 0; });
        const bool solves_slower = std::any_of(r.regressions.begin(), r.regressions.end(), [](const std::string& s) { return s.rfind("solves slower", 0) == 0; });
        auto t = [](const Run& x) { return x.climb_time_s ? fmt::format("{:.2f}", *x.climb_time_s) : std::string("—"); };
        return std::vector<Cell>{
            Cell((report_href.empty() ? code(b.run_id) : Text{Span{b.run_id, Span::Style::Code, report_href + "#run-" + anchor(b.run_id), ""}}) +
                 (r.matched_by == "run id" ? Text{} : plain(" (matched by columns; baseline " + a.run_id + ")"))),
            Cell(b.wall), Cell(r.label),
            Cell(std::string(a.climbed ? "yes" : "no") + " → " + (b.climbed ? "yes" : "no"), flip ? (b.climbed ? "good" : "bad") : ""),
            Cell(t(a) + " → " + t(b)),
            Cell(r.climb_time_change_s ? fmt::format("{:+.2f} s ({})", *r.climb_time_change_s, pct(*r.climb_time_change_rel))
                                       : fmt::format("best height {:+.2f} m", r.best_height_change_m),
                 slower ? "bad" : ""),
            Cell(std::to_string(r.hold_distance), r.hold_distance ? "changed" : ""),
            Cell(r.first_parting.empty() ? "—" : r.first_parting, r.first_parting.empty() ? "muted" : "changed"),
            Cell(ratio(r.median_ratio), solves_slower ? "bad" : ""), Cell(ratio(r.p95_ratio)),
            Cell(r.u_test ? fmt::format("{:.2g}", r.u_test->p) : "no solve_times/", r.u_test ? "" : "muted"),
            Cell(std::string(verdict_name(r.verdict)) + (why.empty() ? "" : ": " + why), tone)};
    };
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
    auto section = [&](const std::string& title, const std::string& id, auto pred, const std::string& empty) {
        doc.heading(2, title, id);
        std::vector<std::vector<Cell>> rows;
        for (const RunComparison& r : c.matched)
            if (pred(r)) rows.push_back(row_of(r));
        if (rows.empty()) doc.paragraph(plain(empty));
        else doc.table(header, rows, plain("Solve median, p95: candidate over baseline, from every update's solve time."));
    };
    section("Regressions", "regressions", [](const RunComparison& r) { return r.verdict == Verdict::Regressed; }, "None.");
    section("Changed hold choice and improvements", "changes",
            [](const RunComparison& r) { return r.verdict == Verdict::Changed || r.verdict == Verdict::Improved; }, "None.");
    section("Every matched run", "all", [](const RunComparison&) { return true; }, "No runs matched.");
    doc.heading(2, "Runs on one side only", "unmatched");
    if (c.only_base.empty() && c.only_cand.empty()) {
        doc.paragraph(plain("None: every run is on both sides."));
    } else {
        std::vector<std::vector<Cell>> rows;
        for (const Run* r : c.only_base) rows.push_back({Cell("baseline only", o.missing_fail ? "bad" : "changed"), Cell(code(r->run_id)), Cell(r->wall), Cell(r->solver), Cell(r->status)});
        for (const Run* r : c.only_cand) rows.push_back({Cell("candidate only", o.missing_fail ? "bad" : "changed"), Cell(code(r->run_id)), Cell(r->wall), Cell(r->solver), Cell(r->status)});
        doc.table({"side", "run", "wall", "solver", "status"}, rows);
    }
    const std::string html = (fs::path(out_dir) / "compare.html").string(), md = (fs::path(out_dir) / "compare.md").string();
    write_text(html, to_html(doc));
    write_text(md, to_markdown(doc));
    return {html, md};
}

int run_compare(const CompareOptions& o, std::ostream& out, std::ostream& err) {
    try {
        const Comparison c = compare_results(o);
        const auto files = write_compare(c, o);
        out << verdict_text(c) << "written: " << files[0] << ", " << files[1] << "\n";
        return c.failed() ? 1 : 0;
    } catch (const ResultsReadError& e) {
        err << "climb compare: " << e.what() << "\n";
        return 2;
    }
}

}  // namespace climb::reports
