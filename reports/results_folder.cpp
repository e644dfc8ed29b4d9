#include "reports/results_folder.h"


#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/csv.h"
#include "cli/wall_file.h"

namespace fs = std::filesystem;

namespace climb::reports {

namespace {

using Rows = std::vector<std::vector<std::string>>;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ResultsReadError(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A results CSV file read strictly (README "Reports and compare": a damaged folder is
// refused): every row whole, as many fields as the header, no header again, no cut-short
// last line; messages name the file and line.
struct Table {
    std::string path;
    std::vector<std::string> header;
    std::map<std::string, std::size_t> index;
    Rows rows;               // without the header
    std::vector<int> lines;  // each row's line

    [[noreturn]] void fail(std::size_t row, const std::string& column, const std::string& message) const {
        throw ResultsReadError(path + ":" + std::to_string(lines[row]) + ": " + (column.empty() ? "" : column + ": ") +
                               message);
    }
    const std::string& at(std::size_t row, const std::string& column) const {
        static const std::string empty;
        const auto it = index.find(column);
        return it == index.end() ? empty : rows[row][it->second];
    }
    bool has(const std::string& column) const { return index.count(column) > 0; }
};

Table read_table(const std::string& path, std::initializer_list<const char*> required, const char* repair_hint) {
    climb::cli::CsvFile f;
    try {
        f = climb::cli::read_csv(path);
    } catch (const std::runtime_error& e) {
        throw ResultsReadError(e.what());
    }
    Table t;
    t.path = path;
    if (f.rows.empty()) {
        if (!f.ends_in_newline) throw ResultsReadError(path + ":1: the header is cut short (no line end)");
        throw ResultsReadError(path + ": empty (no header)");
    }
    if (f.lines.size() != f.rows.size()) {  // cannot happen with libcsv's rows; numbered by row then
        f.lines.clear();
        for (std::size_t i = 0; i < f.rows.size(); ++i) f.lines.push_back(static_cast<int>(i) + 1);
    }
    t.header = f.rows.front();
    for (std::size_t i = 0; i < t.header.size(); ++i) {
        if (!t.index.emplace(t.header[i], i).second)
            throw ResultsReadError(path + ":" + std::to_string(f.lines[0]) + ": column '" + t.header[i] + "' twice in the header");
    }
    for (const char* c : required)
        if (!t.index.count(c)) throw ResultsReadError(path + ":" + std::to_string(f.lines[0]) + ": no column '" + c + "'");
    if (!f.ends_in_newline)
        throw ResultsReadError(path + ":" + std::to_string(f.cut_line) + ": the last row is cut short (no line end" +
                               (repair_hint ? std::string(": ") + repair_hint : std::string()) + ")");
    t.rows.assign(std::make_move_iterator(f.rows.begin() + 1), std::make_move_iterator(f.rows.end()));
    t.lines.assign(f.lines.begin() + 1, f.lines.end());
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        if (t.rows[i] == t.header) t.fail(i, "", "the header again (two files joined?)");
        if (t.rows[i].size() != t.header.size())
            t.fail(i, "", "has " + std::to_string(t.rows[i].size()) + " fields, the header " + std::to_string(t.header.size()) +
                              " (a row cut short or joined?)");
    }
    return t;
}

// A figure: empty (not measured) or a finite number.
std::optional<double> figure(const Table& t, std::size_t row, const std::string& column) {
    const std::string& text = t.at(row, column);
    if (text.empty()) return std::nullopt;
    const auto v = to_number(text);
    if (!v || !std::isfinite(*v)) t.fail(row, column, "'" + text + "' is not a finite number");
    return v;
}

std::optional<int> integer(const Table& t, std::size_t row, const std::string& column) {
    const auto v = figure(t, row, column);
    if (!v) return std::nullopt;
    if (*v != std::floor(*v) || std::fabs(*v) > 2e9) t.fail(row, column, "'" + t.at(row, column) + "' is not an integer");
    return static_cast<int>(*v);
}

// runs.csv's hold sequences: limbs separated by ';', hold ids by ' '.
std::vector<int> parse_ints(const Table& t, std::size_t row, const std::string& column, const std::string& s) {
    std::vector<int> out;
    std::size_t i = 0;
    while (i < s.size()) {
        const std::size_t j = std::min(s.find(' ', i), s.size());
        if (j > i) {
            const std::string item = s.substr(i, j - i);
            const auto v = to_number(item);
            if (!v || *v != std::floor(*v) || std::fabs(*v) > 2e9)
                t.fail(row, column, "'" + item + "' is not a hold id (an integer)");
            out.push_back(static_cast<int>(*v));
        }
        i = j + 1;
    }
    return out;
}

// meta.json as `climb sweep` writes it (cli/meta.cpp): what the reports read of it must
// have its type, or they would stop on it (nlohmann's type_error) instead of refusing it.
void check_meta(const std::string& path, const nlohmann::json& meta) {
    if (!meta.is_object()) throw ResultsReadError(path + ": not a JSON object (meta.json is {\"climbmpc_version\": ...})");
    const auto fail = [&](const std::string& key, const char* expected, const nlohmann::json& v) {
        throw ResultsReadError(path + ": '" + key + "' must be " + expected + ", got " +
                               v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).substr(0, 80));
    };
    for (const char* k : {"climbmpc_version", "git_revision", "compiler", "build_type", "cxx_flags", "cpu", "command",
                          "start_time", "end_time", "sweep_file", "sweep"}) {
        const auto it = meta.find(k);
        if (it != meta.end() && !it->is_null() && !it->is_string()) fail(k, "a string", *it);
    }
    for (const char* k : {"cores", "jobs"}) {
        const auto it = meta.find(k);
        if (it != meta.end() && !it->is_null() && !it->is_number_integer()) fail(k, "an integer", *it);
    }
    if (const auto it = meta.find("runs"); it != meta.end()) {
        if (!it->is_object()) fail("runs", "an object", *it);
        for (const char* k : {"total", "skipped_resumed", "finished", "climbed", "errors"}) {
            const auto v = it->find(k);
            if (v != it->end() && (!v->is_number_integer() || v->get<long long>() < 0))
                fail(std::string("runs.") + k, "an integer >= 0", *v);
        }
        if (const auto v = it->find("interrupted"); v != it->end() && !v->is_boolean())
            fail("runs.interrupted", "true or false", *v);
    }
}

const char* const kResumeHint = "a sweep stopped while writing it? climb sweep --resume moves the cut line aside";


}  // namespace

std::optional<double> to_number(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') return std::nullopt;
    return v;
}

Rows read_csv_rows(const std::string& path) {
    try {
        return climb::cli::read_csv(path).rows;
    } catch (const std::runtime_error& e) {
        throw ResultsReadError(e.what());
    }
}

const std::string& Run::get(const std::string& column) const {
    static const std::string empty;
    const auto it = columns.find(column);
    return it == columns.end() ? empty : it->second;
}

const Run* Results::find(const std::string& run_id) const {
    for (const Run& r : runs)
        if (r.run_id == run_id) return &r;
    return nullptr;
}

Results read_results(const std::string& dir) {
    Results res;
    res.dir = dir;
    if (!fs::is_directory(dir)) throw ResultsReadError(dir + ": not a folder");
    const std::string runs_path = dir + "/runs.csv";
    if (!fs::exists(runs_path)) throw ResultsReadError(dir + ": no runs.csv (is it a results folder?)");
    const Table t = read_table(runs_path, {"run_id", "wall", "wall_hash", "robot", "solver", "climbed", "status"}, kResumeHint);
    res.header = t.header;
    {
        const auto a = t.index.find("integrator"), b = t.index.find("seed");
        if (a != t.index.end() && b != t.index.end())
            for (std::size_t i = a->second + 1; i < b->second; ++i) res.parameter_columns.push_back(res.header[i]);
    }
    // The figures runs.csv has (README "Results folder"): each empty or a number.
    static const char* const kIntegers[] = {"grade_index", "problem_id", "seed", "repeat", "planned_moves", "n_grasps",
                                            "support_min", "downward_regrasps", "max_limbs_in_flight", "start_off_holds",
                                            "updates", "solver_failures"};
    static const char* const kReals[] = {"climb_time_s", "best_height_m", "support_ge2_frac", "support_ge3_frac",
                                         "lost_support_s", "floor_depth_m", "floor_plan_depth_m", "floor_violation_s",
                                         "iterations_mean", "final_cost", "solve_ms_mean", "solve_ms_median", "solve_ms_p95",
                                         "solve_ms_max", "rt_factor", "run_s"};
    std::map<std::string, std::size_t> row_of_id;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const auto& row = t.rows[i];
        Run r;
        for (std::size_t c = 0; c < row.size(); ++c) r.columns[res.header[c]] = row[c];
        r.run_id = r.get("run_id");
        // Both name files of the folder (solve_times/<run_id>.csv, walls/<wall_hash>.yaml):
        // only what climb writes, so a damaged row cannot point outside it.
        const auto file_name_safe = [](const std::string& v) {
            return !v.empty() && v.front() != '.' && std::all_of(v.begin(), v.end(), [](unsigned char c) {
                       return std::isalnum(c) || c == '_' || c == '.' || c == '-';
                   });
        };
        if (!file_name_safe(r.run_id))
            t.fail(i, "run_id", "'" + r.run_id + "' is not a run id (letters, digits, '_', '.', '-')");
        if (!file_name_safe(r.get("wall_hash")))
            t.fail(i, "wall_hash", "'" + r.get("wall_hash") + "' is not a wall hash (hex digits)");
        if (const auto [it, added] = row_of_id.emplace(r.run_id, i); !added)
            t.fail(i, "run_id", r.run_id + " again (also line " + std::to_string(t.lines[it->second]) + ")");
        for (const char* c : kIntegers) integer(t, i, c);
        for (const char* c : kReals) figure(t, i, c);
        for (const char* c : {"climbed", "plannable"}) {
            const std::string& v = r.get(c);
            if (v != "true" && v != "false" && !(v.empty() && std::string(c) == "plannable"))
                t.fail(i, c, "'" + v + "' is not true or false");
        }
        r.wall = r.get("wall");
        r.wall_hash = r.get("wall_hash");
        r.robot = r.get("robot");
        r.solver = r.get("solver");
        r.integrator = r.get("integrator");
        r.status = r.get("status");
        r.error = r.get("error");
        r.climbed = r.get("climbed") == "true";
        if (r.climbed) r.climb_time_s = figure(t, i, "climb_time_s");
        r.best_height_m = figure(t, i, "best_height_m").value_or(0);
        r.solve_ms_median = figure(t, i, "solve_ms_median").value_or(0);
        r.solve_ms_p95 = figure(t, i, "solve_ms_p95").value_or(0);
        r.rt_factor = figure(t, i, "rt_factor").value_or(0);
        r.n_grasps = integer(t, i, "n_grasps").value_or(0);
        r.support_min = integer(t, i, "support_min").value_or(0);
        r.updates = integer(t, i, "updates").value_or(0);
        r.solver_failures = integer(t, i, "solver_failures").value_or(0);
        r.limbs = climb::cli::split_list(r.get("limbs"), ';');
        for (const std::string& seq : climb::cli::split_list(r.get("hold_sequences"), ';'))
            r.hold_sequences.push_back(parse_ints(t, i, "hold_sequences", seq));
        r.hold_sequences.resize(std::max(r.hold_sequences.size(), r.limbs.size()));
        r.grade = r.get("grade");
        r.grade_index = integer(t, i, "grade_index");
        if (r.get("plannable") == "true") r.plannable = true;
        else if (r.get("plannable") == "false") r.plannable = false;
        r.planned_moves = integer(t, i, "planned_moves");
        for (const std::string& seq : climb::cli::split_list(r.get("plan_sequences"), ';'))
            r.plan_sequences.push_back(parse_ints(t, i, "plan_sequences", seq));
        res.runs.push_back(std::move(r));
    }

    // grasps.csv: the hold choice with times. Its per-limb order is the hold sequence.
    const std::string grasps_path = dir + "/grasps.csv";
    if (fs::exists(grasps_path)) {
        const Table g = read_table(grasps_path, {"run_id", "limb", "hold_id", "start_s", "end_s"}, kResumeHint);
        std::map<std::string, Run*> by_id;
        for (Run& r : res.runs) {
            by_id[r.run_id] = &r;
            r.has_grasp_rows = true;
        }
        std::map<std::vector<std::string>, std::size_t> seen;  // a row given twice is damage
        std::map<std::string, std::vector<std::vector<int>>> seqs;
        for (std::size_t i = 0; i < g.rows.size(); ++i) {
            if (const auto [it, added] = seen.emplace(g.rows[i], i); !added)
                g.fail(i, "", "the same grasp again (also line " + std::to_string(g.lines[it->second]) + ")");
            Grasp gr;
            const auto limb = integer(g, i, "limb"), hold = integer(g, i, "hold_id");
            const auto start = figure(g, i, "start_s"), end = figure(g, i, "end_s");
            if (!limb || *limb < 0 || *limb >= 64) g.fail(i, "limb", "'" + g.at(i, "limb") + "' is not a limb (0..63)");
            if (!hold) g.fail(i, "hold_id", "empty");
            if (!start) g.fail(i, "start_s", "empty");
            if (!end) g.fail(i, "end_s", "empty");
            const auto it = by_id.find(g.at(i, "run_id"));
            if (it == by_id.end()) continue;  // a run without its runs.csv row (the sweep stopped before it)
            gr.limb = *limb;
            gr.limb_name = g.at(i, "limb_name");
            gr.hold = *hold;
            gr.start_s = *start;
            gr.end_s = *end;
            it->second->grasps.push_back(gr);
        }
        // A limb's grasps in time order (the file's order is that of their ends).
        for (Run& r : res.runs) {
            std::stable_sort(r.grasps.begin(), r.grasps.end(), [](const Grasp& a, const Grasp& b) { return a.start_s < b.start_s; });
            auto& s = seqs[r.run_id];
            for (const Grasp& gr : r.grasps) {
                if (static_cast<int>(s.size()) <= gr.limb) s.resize(gr.limb + 1);
                s[gr.limb].push_back(gr.hold);
            }
        }
        // The hold choice is grasps.csv's (what compare reads): runs.csv's hold_sequences
        // column says the same, but a degraded or hand-edited grasps.csv must be seen.
        for (Run& r : res.runs) {
            auto s = seqs[r.run_id];
            s.resize(std::max(s.size(), r.limbs.size()));
            r.hold_sequences = std::move(s);
        }
    } else {
        res.notes.push_back("no grasps.csv: hold choice from runs.csv's hold_sequences, no grasp timelines");
    }

    const std::string meta_path = dir + "/meta.json";
    if (fs::exists(meta_path)) {
        try {
            res.meta = nlohmann::json::parse(slurp(meta_path));
        } catch (const nlohmann::json::exception& e) {
            throw ResultsReadError(meta_path + ": not valid JSON (" + e.what() + ")");
        }
        check_meta(meta_path, res.meta);
    } else {
        res.meta = nlohmann::json::object();
        res.notes.push_back("no meta.json: versions unknown");
    }

    // walls/<hash>.yaml: hold count and mean stability, the wall features plotted.
    for (const Run& r : res.runs) {
        if (res.walls.count(r.wall_hash)) continue;
        WallInfo w;
        const std::string path = dir + "/walls/" + r.wall_hash + ".yaml";
        if (fs::exists(path)) {
            try {
                const climb::walls::Wall wall = climb::walls::load_wall(path);
                w.found = true;
                w.name = wall.name;
                w.hold_count = static_cast<int>(wall.holds.size());
                double s = 0;
                for (const auto& h : wall.holds) s += h.stability;
                w.mean_stability = wall.holds.empty() ? 0 : s / static_cast<double>(wall.holds.size());
                w.goal_height = wall.goal_height;
                w.width = wall.width;
                w.height = wall.height;
            } catch (const std::exception& e) {
                res.notes.push_back("walls/" + r.wall_hash + ".yaml does not read: " + e.what());
            }
        } else {
            res.notes.push_back("no walls/" + r.wall_hash + ".yaml (wall " + r.wall + "): its features are unknown");
        }
        res.walls[r.wall_hash] = w;
    }
    return res;
}

std::vector<double> read_solve_times(const std::string& dir, const std::string& run_id) {
    std::vector<double> out;
    const std::string path = dir + "/solve_times/" + run_id + ".csv";
    if (!fs::exists(path)) return out;
    const Table t = read_table(path, {"solve_ms"}, nullptr);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const auto v = figure(t, i, "solve_ms");
        // A NaN made compare's rank loop spin for ever: every time is a number >= 0.
        if (!v || *v < 0) t.fail(i, "solve_ms", "'" + t.at(i, "solve_ms") + "' is not a solve time (a number >= 0)");
        out.push_back(*v);
    }
    return out;
}

std::optional<WaistTrace> read_waist_trace(const std::string& dir, const std::string& run_id) {
    const std::string path = dir + "/trace/" + run_id + ".csv";
    if (!fs::exists(path)) return std::nullopt;
    const Table t = read_table(path, {}, nullptr);
    if (!t.has("t_s") || !t.has("joint0_y")) return std::nullopt;  // joint 0 is the waist
    WaistTrace w;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const auto tv = figure(t, i, "t_s"), yv = figure(t, i, "joint0_y");
        if (!tv || !yv) t.fail(i, !tv ? "t_s" : "joint0_y", "empty");
        w.t_s.push_back(*tv);
        w.y_m.push_back(*yv);
    }
    return w;
}

}  // namespace climb::reports
