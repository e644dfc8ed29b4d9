#include "cli/render/scene.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "cli/csv.h"
#include "cli/wall_file.h"
#include "common/yaml_load.h"

namespace fs = std::filesystem;

namespace climb::render {
namespace {

double number(const std::string& text, const std::string& what) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (text.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw SceneError(what + ": not a finite number: '" + text + "'");
    return v;
}

cli::CsvFile read(const std::string& path) {
    try {
        return cli::read_csv(path);
    } catch (const std::exception& e) {
        throw SceneError(e.what());
    }
}

// Column index by name, -1 absent.
int column(const cli::CsvRow& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

std::vector<TraceSample> read_trace(const std::string& path, std::size_t ntips) {
    const cli::CsvFile f = read(path);
    if (f.rows.size() < 2) throw SceneError(path + ": no trace rows");
    const cli::CsvRow& h = f.rows[0];
    const int ct = column(h, "t_s"), cf = column(h, "flying");
    if (ct < 0) throw SceneError(path + ": no t_s column");
    std::vector<std::pair<int, int>> tips, joints;
    for (std::size_t k = 0; k < ntips; ++k) {
        const std::string p = "tip" + std::to_string(k);
        tips.emplace_back(column(h, p + "_x"), column(h, p + "_y"));
        if (tips.back().first < 0 || tips.back().second < 0) throw SceneError(path + ": no " + p + "_x/_y columns");
    }
    for (int j = 0;; ++j) {
        const std::string p = "joint" + std::to_string(j);
        const int cx = column(h, p + "_x"), cy = column(h, p + "_y");
        if (cx < 0 || cy < 0) break;
        joints.emplace_back(cx, cy);
    }
    std::vector<TraceSample> out;
    // A cut-short last line (a crash mid-write) is dropped, not an error.
    const std::size_t n = f.ends_in_newline ? f.rows.size() : f.rows.size() - 1;
    for (std::size_t r = 1; r < n; ++r) {
        const cli::CsvRow& row = f.rows[r];
        if (row.size() != h.size()) throw SceneError(path + ": row " + std::to_string(r + 1) + " has a wrong column count");
        const std::string where = path + ": row " + std::to_string(r + 1);
        TraceSample s;
        s.t = number(row[ct], where + " t_s");
        for (auto [cx, cy] : tips) s.tips.push_back({number(row[cx], where), number(row[cy], where)});
        for (auto [cx, cy] : joints) s.joints.push_back({number(row[cx], where), number(row[cy], where)});
        if (cf >= 0 && !row[cf].empty()) s.flying = static_cast<int>(number(row[cf], where + " flying"));
        out.push_back(std::move(s));
    }
    if (out.empty()) throw SceneError(path + ": no trace rows");
    return out;
}

}  // namespace

std::string Scene::get(const std::string& c) const {
    const auto it = row.find(c);
    return it == row.end() ? std::string() : it->second;
}

std::vector<std::string> list_runs(const std::string& results_dir) {
    const std::string path = results_dir + "/runs.csv";
    if (!fs::exists(path)) throw SceneError(path + ": no such file (not a results folder?)");
    const cli::CsvFile f = read(path);
    std::vector<std::string> ids;
    if (f.rows.empty()) return ids;
    const int c = column(f.rows[0], "run_id");
    if (c < 0) throw SceneError(path + ": no run_id column");
    const std::size_t n = f.ends_in_newline ? f.rows.size() : f.rows.size() - 1;
    for (std::size_t r = 1; r < n; ++r)
        if (static_cast<int>(f.rows[r].size()) > c) ids.push_back(f.rows[r][c]);
    return ids;
}

std::vector<Bone> read_robot_bones(const std::string& robot_file) {
    YAML::Node doc;
    try {
        std::ifstream in(robot_file, std::ios::binary);
        if (!in) throw SceneError(robot_file + ": cannot open");
        climb::common::YamlLimits limits;
        limits.max_bytes = 1u << 20;
        limits.kind = "robot file";
        // Bounded (common/yaml_load.h), the reading too.
        doc = climb::common::load_yaml(climb::common::read_at_most(in, limits.max_bytes), limits).first;
    } catch (const SceneError&) {
        throw;
    } catch (const std::exception& e) {
        throw SceneError(robot_file + ": " + e.what());
    }
    try {
        const std::string base = doc["base"]["name"].as<std::string>();
        std::map<std::string, int> link_index;  // name -> link index (its end is joint index + 1)
        std::vector<int> parent;                 // link -> parent link, -1 the base
        for (const YAML::Node& l : doc["links"]) {
            const std::string name = l["name"].as<std::string>(), p = l["parent"].as<std::string>();
            if (p == base) {
                parent.push_back(-1);
            } else {
                const auto it = link_index.find(p);
                if (it == link_index.end()) throw SceneError(robot_file + ": link " + name + ": unknown parent " + p);
                parent.push_back(it->second);
            }
            link_index[name] = static_cast<int>(parent.size()) - 1;
        }
        // A link is a limb's when exactly one tip hangs below it.
        std::vector<std::set<int>> limbs_below(parent.size());
        int k = 0;
        for (const YAML::Node& t : doc["tips"]) {
            const auto it = link_index.find(t["link"].as<std::string>());
            if (it == link_index.end()) throw SceneError(robot_file + ": tip " + std::to_string(k) + ": unknown link");
            for (int l = it->second; l >= 0; l = parent[l]) limbs_below[l].insert(k);
            ++k;
        }
        std::vector<Bone> bones;
        for (std::size_t l = 0; l < parent.size(); ++l) {
            Bone b;
            b.from = parent[l] + 1;  // joint 0 is the waist, joint i+1 the end of link i
            b.to = static_cast<int>(l) + 1;
            b.limb = limbs_below[l].size() == 1 ? *limbs_below[l].begin() : -1;
            bones.push_back(b);
        }
        return bones;
    } catch (const YAML::Exception& e) {
        throw SceneError(robot_file + ": " + e.what());
    }
}

Scene load_scene(const std::string& results_dir, const std::string& run_id, const std::string& robots_dir) {
    Scene s;
    s.run_id = run_id;
    const std::string runs_path = results_dir + "/runs.csv";
    if (!fs::exists(runs_path)) throw SceneError(runs_path + ": no such file (not a results folder?)");
    const cli::CsvFile runs = read(runs_path);
    if (runs.rows.empty()) throw SceneError(runs_path + ": empty");
    const cli::CsvRow& h = runs.rows[0];
    const int cid = column(h, "run_id");
    bool found = false;
    // The last row of the run wins (a --resume after a cut line may repeat none, but be safe).
    for (std::size_t r = 1; r < runs.rows.size(); ++r) {
        const cli::CsvRow& row = runs.rows[r];
        if (cid < 0 || static_cast<int>(row.size()) <= cid || row[cid] != run_id || row.size() != h.size()) continue;
        s.row.clear();
        s.columns = h;
        for (std::size_t i = 0; i < h.size(); ++i) s.row[h[i]] = row[i];
        found = true;
    }
    if (!found) throw SceneError("no run " + run_id + " in " + runs_path);

    const std::string trace_path = results_dir + "/trace/" + run_id + ".csv";
    if (!fs::exists(trace_path)) throw SceneError("run " + run_id + ": no trace: run with --trace or --images");

    const std::string wall_path = results_dir + "/walls/" + s.get("wall_hash") + ".yaml";
    if (!fs::exists(wall_path)) throw SceneError("run " + run_id + ": no wall copy " + wall_path);
    try {
        s.wall = walls::load_wall(wall_path);
    } catch (const std::exception& e) {
        throw SceneError(e.what());
    }

    s.limbs = cli::split_list(s.get("limbs"), ';');
    if (s.get("limbs").empty()) throw SceneError("run " + run_id + ": no limbs in runs.csv");
    s.sigma = s.get("sigma").empty() ? s.wall.sigma.value_or(100.0) : number(s.get("sigma"), "runs.csv sigma");
    s.goal_height = s.get("goal_height").empty() ? s.wall.goal_height : number(s.get("goal_height"), "runs.csv goal_height");
    s.climbed = s.get("climbed") == "true";
    s.climb_time = s.get("climb_time_s").empty() ? -1.0 : number(s.get("climb_time_s"), "runs.csv climb_time_s");
    if (!s.get("best_height_m").empty()) s.best_height = number(s.get("best_height_m"), "runs.csv best_height_m");
    s.trace = read_trace(trace_path, s.limbs.size());

    const std::string grasps_path = results_dir + "/grasps.csv";
    if (fs::exists(grasps_path)) {
        const cli::CsvFile g = read(grasps_path);
        if (!g.rows.empty()) {
            const cli::CsvRow& gh = g.rows[0];
            const int c_run = column(gh, "run_id"), c_limb = column(gh, "limb"), c_name = column(gh, "limb_name"),
                      c_hold = column(gh, "hold_id"), c_start = column(gh, "start_s"), c_end = column(gh, "end_s");
            if (c_run < 0 || c_limb < 0 || c_hold < 0 || c_start < 0 || c_end < 0)
                throw SceneError(grasps_path + ": missing columns");
            const std::size_t n = g.ends_in_newline ? g.rows.size() : g.rows.size() - 1;
            for (std::size_t r = 1; r < n; ++r) {
                const cli::CsvRow& row = g.rows[r];
                if (row.size() != gh.size() || row[c_run] != run_id) continue;
                Grasp gr;
                gr.limb = static_cast<int>(number(row[c_limb], "grasps.csv limb"));
                gr.limb_name = c_name >= 0 ? row[c_name] : "";
                gr.hold_id = static_cast<int>(number(row[c_hold], "grasps.csv hold_id"));
                gr.start_s = number(row[c_start], "grasps.csv start_s");
                gr.end_s = number(row[c_end], "grasps.csv end_s");
                s.grasps.push_back(gr);
            }
        }
    }

    const std::string robot_file = robots_dir + "/" + s.get("robot") + ".yaml";
    try {
        s.bones = read_robot_bones(robot_file);
        const std::size_t nj = s.trace.front().joints.size();
        for (const Bone& b : s.bones) {
            if (static_cast<std::size_t>(b.to) >= nj) {
                s.bones.clear();
                s.robot_note = robot_file + " does not match the trace's joints; drawing joints only";
                break;
            }
        }
    } catch (const SceneError& e) {
        s.robot_note = std::string(e.what()) + "; drawing joints only";
    }
    return s;
}

}  // namespace climb::render
