#include "reports/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "reports/document.h"
#include "reports/grades.h"
#include "reports/robustness.h"
#include "reports/plots.h"
#include "reports/statistics.h"

namespace fs = std::filesystem;

namespace climb::reports {

namespace {

std::string meta_str(const nlohmann::json& meta, const char* key) {
    const auto it = meta.find(key);
    if (it == meta.end() || it->is_null()) return "?";
    return it->is_string() ? it->get<std::string>() : it->dump();
}

std::string rt(double v) { return v >= 10 ? fmt::format("{:.0f}", v) : fmt::format("{:.2g}", v); }

std::string ms(double v) { return v >= 10 ? fmt::format("{:.1f}", v) : v >= 1 ? fmt::format("{:.2f}", v) : fmt::format("{:.3f}", v); }

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw ResultsReadError(path + ": cannot write");
}

struct WallRow {
    std::string key;  // wall name, or name + hash when a name has several hashes
    std::string hash;
    std::vector<std::size_t> runs;
};

}  // namespace

std::vector<std::string> configuration_labels(const Results& res) {
    // The robot makes a configuration only when some wall is climbed by more than one:
    // a wall that names its robot (a MoonBoard route's patent10_board) is, like its
    // goal_height, the wall's, and its runs share the other walls' columns.
    std::map<std::string, std::set<std::string>> robots_of_wall;
    std::set<std::string> integrators;
    for (const Run& r : res.runs) robots_of_wall[r.wall_hash].insert(r.robot), integrators.insert(r.integrator);
    bool robot_varies = false;
    for (const auto& [wall, robots] : robots_of_wall) robot_varies |= robots.size() > 1;
    // The most common value of each parameter among each solver's runs.
    std::map<std::string, std::map<std::string, std::map<std::string, int>>> counts;
    for (const Run& r : res.runs)
        for (const std::string& p : res.parameter_columns) ++counts[r.solver][p][r.get(p)];
    std::vector<std::string> labels;
    for (const Run& r : res.runs) {
        std::string label = r.solver;
        if (robot_varies) label += " " + r.robot;
        if (integrators.size() > 1) label += " " + r.integrator;
        for (const std::string& p : res.parameter_columns) {
            const auto& c = counts[r.solver][p];
            const auto mode = std::max_element(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
            // goal_height and sigma follow the wall; they do not make a configuration.
            if (p == "goal_height" || p == "sigma") continue;
            if (r.get(p) != mode->first) label += " " + p + "=" + r.get(p);
        }
        labels.push_back(label);
    }
    return labels;
}

ReportFiles write_report(const ReportOptions& opt) {
    const Results res = read_results(opt.results_dir);
    const std::string out_dir = opt.out_dir.empty() ? opt.results_dir : opt.out_dir;
    const fs::path plots_dir = fs::path(out_dir) / "report";
    std::error_code ec;
    fs::create_directories(plots_dir, ec);
    if (ec) throw ResultsReadError(plots_dir.string() + ": cannot create (" + ec.message() + ")");
    // Earlier plots would be referenced by nothing: start clean.
    for (const auto& e : fs::directory_iterator(plots_dir))
        if (e.path().extension() == ".svg") fs::remove(e.path(), ec);

    ReportFiles files;
    files.notes = res.notes;
    // Paths in the documents are relative to out_dir.
    const fs::path results_rel = fs::relative(fs::absolute(opt.results_dir), fs::absolute(out_dir));
    auto rel_results = [&](const std::string& p) { return (results_rel / p).lexically_normal().generic_string(); };
    auto add_svg = [&](const std::string& name) {
        files.images.push_back((plots_dir / name).string());
        return "report/" + name;
    };

    const std::vector<std::string> labels = configuration_labels(res);
    std::vector<std::string> configs;  // summary columns, first appearance order
    for (const std::string& l : labels)
        if (std::find(configs.begin(), configs.end(), l) == configs.end()) configs.push_back(l);

    // Rows: walls by name; a name with two contents (an edited wall) gets its hash.
    std::map<std::string, std::set<std::string>> hashes_by_name;
    for (const Run& r : res.runs) hashes_by_name[r.wall].insert(r.wall_hash);
    std::map<std::string, WallRow> walls;
    for (std::size_t i = 0; i < res.runs.size(); ++i) {
        const Run& r = res.runs[i];
        const std::string key = hashes_by_name[r.wall].size() > 1 ? r.wall + " (" + r.wall_hash.substr(0, 8) + ")" : r.wall;
        WallRow& w = walls[key];
        w.key = key;
        w.hash = r.wall_hash;
        w.runs.push_back(i);
    }

    // Per-update solve times: the box plot's samples.
    std::vector<std::vector<double>> solve_times(res.runs.size());
    std::size_t with_times = 0, with_trace = 0;
    for (std::size_t i = 0; i < res.runs.size(); ++i) {
        solve_times[i] = read_solve_times(res.dir, res.runs[i].run_id);
        with_times += !solve_times[i].empty();
    }

    Document doc;
    doc.title = "climbmpc report: " + fs::path(opt.results_dir).lexically_normal().filename().string();
    if (doc.title == "climbmpc report: ") doc.title = "climbmpc report";
    {
        int climbed = 0, errors = 0, lost = 0, floor = 0;
        for (const Run& r : res.runs)
            climbed += r.climbed, errors += r.status == "error", lost += r.status == "lost_support",
                floor += r.status == "floor_violated";
        doc.paragraph(plain(fmt::format("{} runs on {} walls with {} solver configurations: {} climbed, {} did not ({} of them "
                                        "lost support, {} went into the floor), {} errored. ",
                                        res.runs.size(), walls.size(), configs.size(), climbed,
                                        static_cast<int>(res.runs.size()) - climbed - errors, lost, floor, errors)) +
                      plain("Results folder ") + code(opt.results_dir) + plain("."));
        const nlohmann::json& m = res.meta;
        doc.paragraph(plain(fmt::format("climbmpc {} (git {}), {} {}, on {} ({} cores, {} jobs); {} to {}; sweep file: {}.",
                                        meta_str(m, "climbmpc_version"), meta_str(m, "git_revision"), meta_str(m, "compiler"),
                                        meta_str(m, "build_type"), meta_str(m, "cpu"), meta_str(m, "cores"), meta_str(m, "jobs"),
                                        meta_str(m, "start_time"), meta_str(m, "end_time"), meta_str(m, "sweep_file"))));
        doc.paragraph(plain("Words (docs/method.md): a tip ") + bold("holds") +
                      plain(" a hold from when it comes within r_grasp until it is farther than r_release; a ") + bold("grasp") +
                      plain(" is holding for at least t_grasp_min; a run has ") + bold("climbed") +
                      plain(" when the waist reaches the wall's goal height with support all the way (a run that does not is a "
                            "failure, shown with its best height; one whose support fell below min_support for longer than "
                            "support_grace ends ") + bold("lost support") +
                            plain(", one with a joint more than floor_tolerance in the floor ends ") + bold("floor violated") +
                            plain("); ") +
                      bold("support") + plain(" is how many limbs hold; ") + bold("solve time") +
                      plain(" is one control update's optimisation, and the real-time factor (RT) is dt_ctrl over its median."));
    }

    {
        Text toc = plain("Contents: ") + link("summary", "#summary") + plain(" · ");
        // Real routes (walls with a grade) get their own section.
        if (has_grades(res)) toc = toc + link("grades", "#grades") + plain(" · ");
        if (has_disturbances(res)) toc = toc + link("robustness", "#robustness") + plain(" · ");
        toc = toc + link("runs", "#runs") + plain(" · ") +
                   link("hold choice", "#holds") + plain(" · ") + link("plots", "#plots");
        // `climb compare` may have written its verdict beside this report.
        if (fs::exists(fs::path(out_dir) / "compare.html")) toc = toc + plain(" · ") + link("comparison with the baseline", "compare.html");
        doc.paragraph(toc);
    }

    // --- Summary: walls by solver configurations.
    doc.heading(2, "Summary: walls by solvers", "summary");
    {
        std::vector<std::string> header = {"wall", "holds", "mean stability"};
        header.insert(header.end(), configs.begin(), configs.end());
        std::vector<std::vector<Cell>> rows;
        for (const auto& [key, w] : walls) {
            const WallInfo& info = res.walls.at(w.hash);
            std::vector<Cell> row = {Cell(link(key, "#wall-" + anchor(key))),
                                     Cell(info.found ? std::to_string(info.hold_count) : "?"),
                                     Cell(info.found ? fmt::format("{:.2f}", info.mean_stability) : "?")};
            struct Agg {
                int n = 0, climbed = 0;
                std::vector<double> times, heights, medians, p95s, rts;
                std::string first_run;
            };
            std::vector<Agg> agg(configs.size());
            for (std::size_t i : w.runs) {
                const Run& r = res.runs[i];
                Agg& a = agg[std::find(configs.begin(), configs.end(), labels[i]) - configs.begin()];
                if (a.first_run.empty()) a.first_run = r.run_id;
                ++a.n;
                a.climbed += r.climbed;
                if (r.climb_time_s) a.times.push_back(*r.climb_time_s);
                a.heights.push_back(r.best_height_m);
                a.medians.push_back(r.solve_ms_median);
                a.p95s.push_back(r.solve_ms_p95);
                a.rts.push_back(r.rt_factor);
            }
            // Best per wall: the fastest climb (or, none climbing, the highest reach),
            // and the lowest median solve time.
            double best_time = INFINITY, best_height = -INFINITY, best_median = INFINITY;
            bool any_climbed = false;
            for (const Agg& a : agg) {
                if (!a.n) continue;
                if (!a.times.empty()) any_climbed = true, best_time = std::min(best_time, median(a.times));
                best_height = std::max(best_height, *std::max_element(a.heights.begin(), a.heights.end()));
                best_median = std::min(best_median, median(a.medians));
            }
            for (const Agg& a : agg) {
                if (!a.n) {
                    row.emplace_back("—", "muted");
                    continue;
                }
                Text t;
                std::string tone;
                const double h = *std::max_element(a.heights.begin(), a.heights.end());
                const std::string href = "#run-" + anchor(a.first_run);
                if (a.n == 1) {
                    t = a.climbed ? link(fmt::format("✓ {:.2f} s", a.times.empty() ? NAN : a.times[0]), href)
                                  : link(fmt::format("✗ best {:.2f} m", h), href);
                } else {
                    const auto [lo, hi] = a.times.empty() ? std::pair(0.0, 0.0)
                                                          : std::pair(*std::min_element(a.times.begin(), a.times.end()),
                                                                      *std::max_element(a.times.begin(), a.times.end()));
                    t = link(a.times.empty() ? fmt::format("✗ 0/{} climbed, best {:.2f} m", a.n, h)
                                             : fmt::format("{} {}/{} climbed, {:.2f}-{:.2f} s", a.climbed == a.n ? "✓" : "◐",
                                                           a.climbed, a.n, lo, hi),
                             href);
                }
                // Compared as shown (to 0.01): figures that read the same are equally best.
                auto cs = [](double v) { return std::round(v * 100); };
                if (any_climbed ? (!a.times.empty() && cs(median(a.times)) == cs(best_time)) : cs(h) == cs(best_height)) tone = "best";
                else if (!a.climbed) tone = "fail";
                const double med = median(a.medians);
                const std::string timing = fmt::format("solve {} / {} ms, RT {}×", ms(med), ms(median(a.p95s)), rt(median(a.rts)));
                t = t + line_break() + (med == best_median ? bold(timing) : plain(timing));
                row.emplace_back(t, tone);
            }
            rows.push_back(std::move(row));
        }
        doc.table(header, rows,
                  plain("Each cell: ✓ climbed and its climb time, or ✗ and the best waist height; then the median / p95 solve "
                        "time per update and the real-time factor (medians over the cell's runs when it has several seeds). "
                        "Green: the fastest climb of the wall (the highest reach when none climbed); bold timing: the "
                        "wall's lowest median solve time. Click a cell for its run."));
    }

    // --- Walls that carry a grade.
    if (has_grades(res)) add_grade_section(doc, res, labels, configs);

    // --- Runs with disturbances: success against strength per solver.
    if (has_disturbances(res))
        add_robustness_section(doc, res, [&](const std::string& name, const XYPlot& p) {
            plot_lines((plots_dir / name).string(), p);
            return add_svg(name);
        });

    // --- Every run.
    doc.heading(2, "Runs", "runs");
    {
        std::vector<std::vector<Cell>> rows;
        std::size_t with_images = 0;
        for (std::size_t i = 0; i < res.runs.size(); ++i) {
            const Run& r = res.runs[i];
            const std::string image = "images/" + r.run_id + ".png";
            const bool has_image = fs::exists(fs::path(res.dir) / image);
            if (has_image) {
                ++with_images;
                files.images.push_back((fs::path(res.dir) / image).string());
            }
            Text links = link("holds", "#timeline-" + anchor(r.run_id));
            // The animation beside the image, when the renderer made one.
            const std::string animation = "images/" + r.run_id + ".gif";
            if (fs::exists(fs::path(res.dir) / animation)) links = link("animation", rel_results(animation)) + plain(" · ") + links;
            if (has_image) links = link("climb image", rel_results(image)) + plain(" · ") + links;
            rows.push_back({Cell(target("run-" + anchor(r.run_id)) + code(r.run_id)), Cell(r.wall), Cell(labels[i]),
                            Cell(r.get("seed")),
                            Cell(r.status == "error"          ? "error: " + r.error
                                 : r.climbed                      ? "yes"
                                 : r.status == "lost_support"     ? "no: lost support at " + r.get("lost_support_s") + " s"
                                 : r.status == "floor_violated"   ? "no: in the floor at " + r.get("floor_violation_s") + " s"
                                                                  : "no",
                                 r.status == "error" ? "bad" : r.climbed ? "" : "fail"),
                            Cell(r.climb_time_s ? fmt::format("{:.2f}", *r.climb_time_s) : "", r.climb_time_s ? "" : "muted"),
                            Cell(fmt::format("{:.2f}", r.best_height_m)), Cell(std::to_string(r.n_grasps)),
                            Cell(std::to_string(r.support_min)), Cell(ms(r.solve_ms_median)), Cell(ms(r.solve_ms_p95)),
                            Cell(fmt::format("{:.1f}", r.rt_factor)),
                            Cell(std::to_string(r.deadline_misses), r.deadline_misses ? "changed" : ""),
                            Cell(std::to_string(r.solver_failures), r.solver_failures ? "changed" : ""), Cell(links)});
        }
        doc.table({"run", "wall", "solver", "seed", "climbed", "climb time (s)", "best height (m)", "grasps", "min support",
                   "solve median (ms)", "solve p95 (ms)", "RT factor", "deadline misses", "failed updates", "see"},
                  rows,
                  plain(with_images ? fmt::format("{} of {} runs have a climb image (images/<run id>.png).", with_images, res.runs.size())
                                    : "No climb images in this folder (images/<run id>.png): make them with the sweep's --images."));
        if (!with_images) files.notes.push_back("no climb images (images/)");
    }

    // --- Hold choice, per wall.
    doc.heading(2, "Hold choice", "holds");
    doc.paragraph(plain("Per wall, the hold sequence of every limb side by side across runs (hold ids in time order); ") +
                  mark("marked") +
                  plain(" holds are where a run differs from the first column (insertions and substitutions of the edit "
                        "distance's alignment). Below, one timeline per run: a lane per limb, a bar per grasp labelled with the "
                        "hold id, the dashed line at the climb time."));
    for (const auto& [key, w] : walls) {
        doc.heading(3, "Wall " + key, "wall-" + anchor(key));
        const Run& first = res.runs[w.runs.front()];
        std::vector<std::string> header = {"limb"};
        for (std::size_t i : w.runs)
            header.push_back(labels[i] + (res.runs[i].get("seed") != "0" && !res.runs[i].get("seed").empty()
                                              ? " seed " + res.runs[i].get("seed") : "") +
                             (res.runs[i].get("repeat") != "0" && !res.runs[i].get("repeat").empty()
                                  ? " repeat " + res.runs[i].get("repeat") : ""));
        std::vector<std::vector<Cell>> rows;
        std::size_t lanes = 0;
        for (std::size_t i : w.runs) lanes = std::max(lanes, res.runs[i].hold_sequences.size());
        for (std::size_t k = 0; k < lanes; ++k) {
            std::vector<Cell> row = {Cell(k < first.limbs.size() ? first.limbs[k] : "limb " + std::to_string(k))};
            static const std::vector<int> none;
            const auto& ref = k < first.hold_sequences.size() ? first.hold_sequences[k] : none;
            for (std::size_t i : w.runs) {
                const auto& seq = k < res.runs[i].hold_sequences.size() ? res.runs[i].hold_sequences[k] : none;
                const std::vector<bool> marks = unmatched_in_b(ref, seq);
                Text t;
                for (std::size_t j = 0; j < seq.size(); ++j) {
                    if (j) t = t + plain(" ");
                    t = t + (marks[j] ? mark(std::to_string(seq[j])) : plain(std::to_string(seq[j])));
                }
                const std::size_t dist = edit_distance(ref, seq);
                if (seq.empty()) t = plain("(none)");
                row.emplace_back(t, dist ? "changed" : "");
            }
            rows.push_back(std::move(row));
        }
        doc.table(header, rows);

        std::vector<Figure> figs;
        for (std::size_t i : w.runs) {
            const Run& r = res.runs[i];
            std::vector<GanttBar> bars;
            double t_end = r.climb_time_s.value_or(to_number(r.get("time_limit")).value_or(0));
            for (const Grasp& g : r.grasps) {
                bars.push_back({g.limb, g.start_s, g.end_s, std::to_string(g.hold)});
                t_end = std::max(t_end, g.end_s);
            }
            const std::string name = "holds-" + anchor(r.run_id) + ".svg";
            const std::string seed = r.get("seed").empty() || r.get("seed") == "0" ? "" : " seed " + r.get("seed");
            plot_gantt((plots_dir / name).string(), r.wall + " · " + labels[i] + seed + " — grasps per limb", r.limbs, bars, t_end,
                       r.climb_time_s, "climb time");
            figs.push_back({add_svg(name), r.run_id + ": " + (r.climbed ? fmt::format("climbed in {:.2f} s", *r.climb_time_s)
                                                                        : fmt::format("not climbed, best {:.2f} m", r.best_height_m)) +
                                               (r.has_grasp_rows ? "" : " (no grasps.csv: no timeline)"),
                            660, ""});
        }
        // Two timelines a row on a wide screen; each with its climb image, when there is one.
        std::vector<Figure> row;
        for (std::size_t f = 0; f < figs.size(); ++f) {
            const std::string& id = res.runs[w.runs[f]].run_id;
            figs[f].id = "timeline-" + anchor(id);
            row.push_back(figs[f]);
            if (fs::exists(fs::path(res.dir) / "images" / (id + ".png")))
                row.push_back({rel_results("images/" + id + ".png"), "climb image of " + id, 300, ""});
        }
        doc.figures(row);
    }

    // --- Plots.
    doc.heading(2, "Plots", "plots");
    doc.heading(3, "Waist height against time", "waist");
    {
        std::vector<Figure> figs;
        for (const auto& [key, w] : walls) {
            XYPlot p;
            p.title = "wall " + key + ": waist height";
            p.x_label = "time (s)";
            p.y_label = "waist height (m)";
            for (std::size_t i : w.runs) {
                const auto trace = read_waist_trace(res.dir, res.runs[i].run_id);
                if (!trace) continue;
                ++with_trace;
                p.series.push_back({labels[i] + (w.runs.size() > 1 && res.runs[i].get("seed") != "0" ? " seed " + res.runs[i].get("seed") : ""),
                                    trace->t_s, trace->y_m});
            }
            if (p.series.empty()) continue;
            const WallInfo& info = res.walls.at(w.hash);
            const auto goal = to_number(res.runs[w.runs.front()].get("goal_height"));
            if (goal) p.h_line = *goal;
            else if (info.found) p.h_line = info.goal_height;
            p.h_line_label = "goal height";
            const std::string name = "waist-" + anchor(key) + ".svg";
            plot_lines((plots_dir / name).string(), p);
            figs.push_back({add_svg(name), "Wall " + key + ": waist height (joint 0) from the traces.", 660, ""});
        }
        if (figs.empty()) {
            doc.paragraph(plain("No traces in this folder (trace/<run id>.csv), so no waist-height plots: run the sweep with ") +
                          code("--trace") + plain(" (or --images) to get them."));
            files.notes.push_back("no traces: no waist-height plots (sweep with --trace)");
        } else {
            if (with_trace < res.runs.size())
                doc.paragraph(plain(fmt::format("{} of {} runs have a trace; the others are not plotted.", with_trace, res.runs.size())));
            doc.figures(figs);
        }
    }
    doc.heading(3, "Solve-time distributions", "solve-times");
    if (with_times) {
        std::vector<BoxStats> boxes;
        for (const std::string& c : configs) {
            std::vector<double> pooled;
            for (std::size_t i = 0; i < res.runs.size(); ++i)
                if (labels[i] == c) pooled.insert(pooled.end(), solve_times[i].begin(), solve_times[i].end());
            boxes.push_back(box_stats(c, pooled));
        }
        plot_boxes((plots_dir / "solve-times.svg").string(), "solve time per update, all walls", "solve time (ms, log scale)", boxes);
        std::vector<std::vector<Cell>> rows;
        for (const BoxStats& b : boxes)
            rows.push_back({Cell(b.label), Cell(std::to_string(b.n)), Cell(ms(b.p05)), Cell(ms(b.q1)), Cell(ms(b.median)),
                            Cell(ms(b.q3)), Cell(ms(b.p95)), Cell(ms(b.max))});
        doc.figures({{add_svg("solve-times.svg"), "Every update's solve time (solve_times/), pooled over each solver's runs.", 0, ""}});
        doc.table({"solver", "updates", "p5 (ms)", "p25 (ms)", "median (ms)", "p75 (ms)", "p95 (ms)", "max (ms)"}, rows);
    } else {
        doc.paragraph(plain("No per-update solve times (solve_times/) in this folder."));
        files.notes.push_back("no solve_times/: no solve-time distributions");
    }
    doc.heading(3, "Climb time against wall features", "features");
    {
        XYPlot by_count, by_stability;
        by_count.title = "climb time against hold count";
        by_count.x_label = "holds on the wall";
        by_stability.title = "climb time against mean hold stability";
        by_stability.x_label = "mean hold stability (0-1)";
        by_count.y_label = by_stability.y_label = "climb time (s)";
        std::size_t failed = 0;
        for (const std::string& c : configs) {
            Series a{c, {}, {}}, b{c, {}, {}};
            for (std::size_t i = 0; i < res.runs.size(); ++i) {
                const Run& r = res.runs[i];
                const WallInfo& info = res.walls.at(r.wall_hash);
                if (labels[i] != c || !info.found) continue;
                if (!r.climb_time_s) {
                    ++failed;
                    continue;
                }
                a.x.push_back(info.hold_count), a.y.push_back(*r.climb_time_s);
                b.x.push_back(info.mean_stability), b.y.push_back(*r.climb_time_s);
            }
            if (!a.x.empty()) by_count.series.push_back(a), by_stability.series.push_back(b);
        }
        plot_points((plots_dir / "climb-time-holds.svg").string(), by_count);
        plot_points((plots_dir / "climb-time-stability.svg").string(), by_stability);
        doc.figures({{add_svg("climb-time-holds.svg"), "Climb time of every climbed run against its wall's hold count.", 660, ""},
                     {add_svg("climb-time-stability.svg"), "The same against the wall's mean hold stability.", 660, ""}});
        doc.paragraph(plain(fmt::format("{} runs that did not climb are not in these plots (see the summary for their best heights). "
                                        "Wall features come from walls/<wall hash>.yaml.",
                                        failed)));
    }

    if (!files.notes.empty()) {
        doc.heading(2, "Notes", "notes");
        std::string s;
        for (const std::string& n : files.notes) s += "- " + n + "\n";
        doc.preformatted(s);
    }

    files.html = (fs::path(out_dir) / "report.html").string();
    files.md = (fs::path(out_dir) / "report.md").string();
    write_file(files.html, to_html(doc));
    write_file(files.md, to_markdown(doc));
    return files;
}

}  // namespace climb::reports
