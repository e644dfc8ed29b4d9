#include "reports/results_folder.h"


#include <algorithm>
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

std::vector<int> parse_ints(const std::string& s) {
    std::vector<int> out;
    std::istringstream in(s);
    int v;
    while (in >> v) out.push_back(v);
    return out;
}

int to_int(const std::string& s) {
    const auto v = to_number(s);
    return v ? static_cast<int>(*v) : 0;
}

// Column index by name.
std::map<std::string, std::size_t> index_of(const std::vector<std::string>& header) {
    std::map<std::string, std::size_t> m;
    for (std::size_t i = 0; i < header.size(); ++i) m.emplace(header[i], i);
    return m;
}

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
    Rows rows = read_csv_rows(runs_path);
    if (rows.empty()) throw ResultsReadError(runs_path + ": empty (no header)");
    res.header = rows.front();
    for (const char* required : {"run_id", "wall", "wall_hash", "robot", "solver", "climbed", "status"}) {
        if (std::find(res.header.begin(), res.header.end(), required) == res.header.end())
            throw ResultsReadError(runs_path + ": no column '" + required + "'");
    }
    {
        const auto idx = index_of(res.header);
        const auto a = idx.find("integrator"), b = idx.find("seed");
        if (a != idx.end() && b != idx.end())
            for (std::size_t i = a->second + 1; i < b->second; ++i) res.parameter_columns.push_back(res.header[i]);
    }
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto& row = rows[i];
        if (row.size() != res.header.size())
            throw ResultsReadError(runs_path + ": row " + std::to_string(i + 1) + " has " + std::to_string(row.size()) +
                                   " fields, the header " + std::to_string(res.header.size()));
        Run r;
        for (std::size_t c = 0; c < row.size(); ++c) r.columns[res.header[c]] = row[c];
        r.run_id = r.get("run_id");
        r.wall = r.get("wall");
        r.wall_hash = r.get("wall_hash");
        r.robot = r.get("robot");
        r.solver = r.get("solver");
        r.integrator = r.get("integrator");
        r.status = r.get("status");
        r.error = r.get("error");
        r.climbed = r.get("climbed") == "true";
        if (r.climbed) r.climb_time_s = to_number(r.get("climb_time_s"));
        r.best_height_m = to_number(r.get("best_height_m")).value_or(0);
        r.solve_ms_median = to_number(r.get("solve_ms_median")).value_or(0);
        r.solve_ms_p95 = to_number(r.get("solve_ms_p95")).value_or(0);
        r.rt_factor = to_number(r.get("rt_factor")).value_or(0);
        r.n_grasps = to_int(r.get("n_grasps"));
        r.support_min = to_int(r.get("support_min"));
        r.updates = to_int(r.get("updates"));
        r.solver_failures = to_int(r.get("solver_failures"));
        r.limbs = climb::cli::split_list(r.get("limbs"), ';');
        for (const std::string& seq : climb::cli::split_list(r.get("hold_sequences"), ';')) r.hold_sequences.push_back(parse_ints(seq));
        r.hold_sequences.resize(std::max(r.hold_sequences.size(), r.limbs.size()));
        r.grade = r.get("grade");
        if (const auto g = to_number(r.get("grade_index"))) r.grade_index = static_cast<int>(*g);
        if (r.get("plannable") == "true") r.plannable = true;
        else if (r.get("plannable") == "false") r.plannable = false;
        if (const auto m = to_number(r.get("planned_moves"))) r.planned_moves = static_cast<int>(*m);
        for (const std::string& seq : climb::cli::split_list(r.get("plan_sequences"), ';')) r.plan_sequences.push_back(parse_ints(seq));
        res.runs.push_back(std::move(r));
    }

    // grasps.csv: the hold choice with times. Its per-limb order is the hold sequence.
    const std::string grasps_path = dir + "/grasps.csv";
    if (fs::exists(grasps_path)) {
        Rows g = read_csv_rows(grasps_path);
        std::map<std::string, Run*> by_id;
        for (Run& r : res.runs) {
            by_id[r.run_id] = &r;
            r.has_grasp_rows = true;
        }
        const auto idx = g.empty() ? std::map<std::string, std::size_t>{} : index_of(g.front());
        for (const char* col : {"run_id", "limb", "hold_id", "start_s", "end_s"})
            if (!g.empty() && !idx.count(col)) throw ResultsReadError(grasps_path + ": no column '" + col + "'");
        std::map<std::string, std::vector<std::vector<int>>> seqs;
        for (std::size_t i = 1; i < g.size(); ++i) {
            const auto& row = g[i];
            if (row.size() != g.front().size()) throw ResultsReadError(grasps_path + ": row " + std::to_string(i + 1) + " is short");
            const auto it = by_id.find(row[idx.at("run_id")]);
            if (it == by_id.end()) continue;  // a run without its runs.csv row (cut short)
            Grasp gr;
            gr.limb = to_int(row[idx.at("limb")]);
            if (idx.count("limb_name")) gr.limb_name = row[idx.at("limb_name")];
            gr.hold = to_int(row[idx.at("hold_id")]);
            gr.start_s = to_number(row[idx.at("start_s")]).value_or(0);
            gr.end_s = to_number(row[idx.at("end_s")]).value_or(0);
            if (gr.limb < 0 || gr.limb >= 64) throw ResultsReadError(grasps_path + ": row " + std::to_string(i + 1) + ": bad limb");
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
    const Rows rows = read_csv_rows(path);
    if (rows.empty()) return out;
    const auto idx = index_of(rows.front());
    const auto col = idx.find("solve_ms");
    if (col == idx.end()) throw ResultsReadError(path + ": no column 'solve_ms'");
    for (std::size_t i = 1; i < rows.size(); ++i)
        if (col->second < rows[i].size())
            if (const auto v = to_number(rows[i][col->second])) out.push_back(*v);
    return out;
}

std::optional<WaistTrace> read_waist_trace(const std::string& dir, const std::string& run_id) {
    const std::string path = dir + "/trace/" + run_id + ".csv";
    if (!fs::exists(path)) return std::nullopt;
    const Rows rows = read_csv_rows(path);
    if (rows.empty()) return std::nullopt;
    const auto idx = index_of(rows.front());
    const auto t = idx.find("t_s"), y = idx.find("joint0_y");  // joint 0 is the waist
    if (t == idx.end() || y == idx.end()) return std::nullopt;
    WaistTrace w;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        if (rows[i].size() <= std::max(t->second, y->second)) continue;
        const auto tv = to_number(rows[i][t->second]), yv = to_number(rows[i][y->second]);
        if (!tv || !yv) continue;
        w.t_s.push_back(*tv);
        w.y_m.push_back(*yv);
    }
    return w;
}

}  // namespace climb::reports
