#include "reports/robustness.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "reports/statistics.h"

namespace climb::reports {

namespace {

double number(const Run& r, const char* column) { return to_number(r.get(column)).value_or(0.0); }

std::string percent(std::size_t part, std::size_t whole) {
    return whole ? fmt::format("{:.0f}%", 100.0 * static_cast<double>(part) / static_cast<double>(whole)) : "—";
}

}  // namespace

RunDisturbance run_disturbance(const Run& r) {
    std::vector<RunDisturbance> found;
    const std::string fail = r.get("fail");
    if (!fail.empty() && fail != "none") {
        const double detect = to_number(r.get("detect_delay")).value_or(-1.0);
        const std::string told = detect >= 0 ? fmt::format("told after {} s", detect) : "never told";
        if (fail == "random")
            found.push_back({fmt::format("hold gives way, random per grasp, {}", told), "fail_probability", number(r, "fail_probability")});
        else
            found.push_back({fmt::format("hold gives way ({}), {}", fail, told), "holds", 1.0});
    }
    if (const double v = number(r, "slip_offset"); v > 0) found.push_back({"hold slips", "slip_offset (m)", v});
    if (const double v = number(r, "noise_std"); v > 0) found.push_back({"sensing noise", "noise_std (rad, m)", v});
    if (const double v = number(r, "measure_delay"); v > 0) found.push_back({"measurement delay", "measure_delay (s)", v});
    if (const double v = number(r, "gain_error"); v > 0) found.push_back({"speed-gain error", "gain_error", v});
    if (const double v = number(r, "plant_tau"); v > 0) found.push_back({"actuator lag", "plant_tau (s)", v});
    if (const double v = number(r, "push"); v != 0) found.push_back({"push", "push (m)", std::fabs(v)});
    if (found.empty()) return {};
    RunDisturbance d = found.front();
    for (std::size_t i = 1; i < found.size(); ++i) d.kind += " + " + found[i].kind;
    return d;
}

bool has_disturbances(const Results& results) {
    for (const Run& r : results.runs)
        if (!run_disturbance(r).kind.empty()) return true;
    return false;
}

RobustnessStats robustness_stats(const Results& res) {
    RobustnessStats s;
    std::vector<RunDisturbance> d;
    for (const Run& r : res.runs) d.push_back(run_disturbance(r));
    // The undisturbed twin of a run: same wall, robot, solver, integrator, seed, repeat.
    auto twin_key = [](const Run& r) {
        return std::make_tuple(r.wall_hash, r.robot, r.solver, r.integrator, r.get("seed"), r.get("repeat"));
    };
    std::map<decltype(twin_key(res.runs[0])), const Run*> undisturbed;
    for (std::size_t i = 0; i < res.runs.size(); ++i) {
        const Run& r = res.runs[i];
        if (std::find(s.solvers.begin(), s.solvers.end(), r.solver) == s.solvers.end()) s.solvers.push_back(r.solver);
        if (d[i].kind.empty()) {
            ++s.undisturbed;
            undisturbed.emplace(twin_key(r), &r);  // the first, when several
        } else if (std::find(s.kinds.begin(), s.kinds.end(), d[i].kind) == s.kinds.end()) {
            s.kinds.push_back(d[i].kind);
            s.strength_names.push_back(d[i].strength_name);
        }
    }
    std::map<std::tuple<std::size_t, std::size_t, double>, RobustnessCell> cells;
    auto add = [&](std::size_t kind, const Run& r, double strength) {
        const std::size_t solver = static_cast<std::size_t>(std::find(s.solvers.begin(), s.solvers.end(), r.solver) - s.solvers.begin());
        RobustnessCell& c = cells[{kind, solver, strength}];
        c.kind = s.kinds[kind];
        c.solver = r.solver;
        c.strength = strength;
        ++c.runs;
        c.climbed += r.climbed;
        c.lost_support += r.status == "lost_support";
        c.floor_violated += r.status == "floor_violated";
        c.errored += r.status == "error";
        if (strength > 0 && r.climbed && r.climb_time_s) {
            const auto it = undisturbed.find(twin_key(r));
            if (it != undisturbed.end() && it->second->climbed && it->second->climb_time_s)
                c.time_lost_s.push_back(*r.climb_time_s - *it->second->climb_time_s);
        }
    };
    for (std::size_t i = 0; i < res.runs.size(); ++i) {
        if (d[i].kind.empty()) {
            for (std::size_t k = 0; k < s.kinds.size(); ++k) add(k, res.runs[i], 0.0);
        } else {
            const std::size_t k = static_cast<std::size_t>(std::find(s.kinds.begin(), s.kinds.end(), d[i].kind) - s.kinds.begin());
            add(k, res.runs[i], d[i].strength);
        }
    }
    for (auto& [key, c] : cells) s.cells.push_back(std::move(c));
    return s;
}

void add_robustness_section(Document& doc, const Results& res,
                            const std::function<std::string(const std::string& name, const XYPlot& plot)>& plot) {
    const RobustnessStats s = robustness_stats(res);
    doc.heading(2, "Robustness", "robustness");
    doc.paragraph(plain(fmt::format(
        "{} runs carry a disturbance (README \"Disturbances\"), {} do not. Per disturbance and solver: the share of runs that "
        "climbed at each strength, strength 0 being the solver's undisturbed runs; the time lost is the median, over the "
        "climbed runs whose undisturbed twin (same wall, robot, solver, seed) climbed too, of the climb time minus the "
        "twin's (negative: faster). A run with a disturbance drawn at random (a hold per grasp, noise, gains) draws "
        "from its seed.", res.runs.size() - s.undisturbed, s.undisturbed)));
    for (std::size_t k = 0; k < s.kinds.size(); ++k) {
        doc.heading(3, s.kinds[k]);
        std::vector<double> strengths;
        for (const RobustnessCell& c : s.cells)
            if (c.kind == s.kinds[k] && std::find(strengths.begin(), strengths.end(), c.strength) == strengths.end())
                strengths.push_back(c.strength);
        std::sort(strengths.begin(), strengths.end());
        std::vector<std::string> header = {s.strength_names[k]};
        for (const std::string& solver : s.solvers) header.push_back(solver);
        std::vector<std::vector<Cell>> rows;
        XYPlot p;
        p.title = s.kinds[k];
        p.x_label = s.strength_names[k];
        p.y_label = "climbed (%)";
        for (const std::string& solver : s.solvers) p.series.push_back({solver, {}, {}});
        for (double strength : strengths) {
            std::vector<Cell> row = {Cell(strength == 0 ? std::string("0 (undisturbed)") : fmt::format("{}", strength))};
            for (std::size_t j = 0; j < s.solvers.size(); ++j) {
                const RobustnessCell* c = nullptr;
                for (const RobustnessCell& x : s.cells)
                    if (x.kind == s.kinds[k] && x.solver == s.solvers[j] && x.strength == strength) c = &x;
                if (!c) {
                    row.push_back(Cell("—", "muted"));
                    continue;
                }
                std::string text = fmt::format("{}/{} climbed ({})", c->climbed, c->runs, percent(c->climbed, c->runs));
                if (c->lost_support) text += fmt::format(", {} lost support", c->lost_support);
                if (c->floor_violated) text += fmt::format(", {} in the floor", c->floor_violated);
                if (c->errored) text += fmt::format(", {} errored", c->errored);
                if (!c->time_lost_s.empty())
                    text += fmt::format("; time lost {:+.1f} s", quantile(c->time_lost_s, 0.5));
                row.push_back(Cell(text, c->climbed == c->runs ? "" : c->climbed == 0 ? "fail" : "changed"));
                if (c->runs) {
                    p.series[j].x.push_back(strength);
                    p.series[j].y.push_back(100.0 * static_cast<double>(c->climbed) / static_cast<double>(c->runs));
                }
            }
            rows.push_back(row);
        }
        doc.table(header, rows, plain("Climbed of the runs at each strength; lost support and in the floor are how the others ended."));
        const std::string name = "robustness-" + anchor(s.kinds[k]) + ".svg";
        doc.figures({{plot(name, p), s.kinds[k] + ": climbed (%) against " + s.strength_names[k] + ", per solver.", 560, ""}});
    }
}

}  // namespace climb::reports
