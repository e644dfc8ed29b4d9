#include "cli/results.h"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <algorithm>

#include "cli/csv.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"

namespace climb::cli {

namespace fs = std::filesystem;

namespace {

std::string num(double v) { return std::isfinite(v) ? format_number(v) : std::string(); }
// Times on the simulation clock are k dt_ctrl, summed in floating point: to the
// nanosecond, so 24.49 does not read 24.490000000000002.
std::string time_num(double v) { return num(std::round(v * 1e9) / 1e9); }

std::string join(const std::vector<int>& v, char sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? std::string(1, sep) : std::string()) + std::to_string(v[i]);
    return s;
}

// One line of text never holds a line break: messages are flattened.
std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

void write_all(int fd, const std::string& text, const std::string& path) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw ResultsWriteError(path + ": write failed: " + std::strerror(errno));
        done += static_cast<std::size_t>(n);
    }
}

int open_append(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw ResultsWriteError(path + ": cannot open for writing: " + std::strerror(errno));
    return fd;
}

// A folder made if missing; ResultsWriteError naming it otherwise.
void make_folder(const std::string& path) {
    std::error_code ec;
    fs::create_directories(path, ec);
    if (ec) throw ResultsWriteError(path + ": cannot create the folder: " + ec.message());
}

bool is_temporary_name(const std::string& name) {
    const std::size_t n = name.size();
    return (n > 4 && name.compare(n - 4, 4, ".tmp") == 0) || name.find(".tmp-") != std::string::npos;
}

std::string stamp() {
    return fmt::format("{:%Y%m%dT%H%M%S}", fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
}

// A cut-short last line (a run killed in the middle of a write) is moved to a side
// file and cut from `path`, which then ends in whole lines.
void cut_partial_line(const std::string& path, const CsvFile& f, std::vector<std::string>& notes) {
    if (f.ends_in_newline) return;
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(f.complete_bytes));
    std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string side = path + ".partial-" + stamp();
    write_file_atomically(side, tail);
    std::error_code ec;
    fs::resize_file(path, f.complete_bytes, ec);
    if (ec) throw ResultsWriteError(path + ": cannot cut its cut-short last line (kept in " + side + "): " + ec.message());
    notes.push_back(fmt::format("{}: its last line was cut short; moved to {}", path, side));
}

const std::vector<std::string> kResultFiles = {"runs.csv", "grasps.csv", "meta.json", "solve_times", "trace", "walls", "images",
                                               "report.html", "report.md", "report", "compare.html", "compare.md"};

// Every disturbance event: "kind hold_id t x y", ';'-separated (README "Disturbances").
std::string disturbance_events(const climb::solver::ClimbResult& r) {
    std::string s;
    for (const auto& e : r.disturbances)
        s += (s.empty() ? "" : ";") + fmt::format("{} {} {} {} {}", e.kind, e.hold, time_num(e.t), num(std::round(e.x * 1e4) / 1e4),
                                                  num(std::round(e.y * 1e4) / 1e4));
    return s;
}

}  // namespace

std::vector<std::string> runs_columns() {
    std::vector<std::string> c = {"run_id", "wall", "wall_file", "wall_hash"};
    // The wall's route (walls/README.md `route`), empty for a wall that is no route.
    for (const char* name : {"grade", "grade_index", "problem_id"}) c.push_back(name);
    for (const char* name : {"robot", "solver", "solver_version", "integrator"}) c.push_back(name);
    for (const ParameterInfo& p : parameters()) c.push_back(p.name);
    for (const char* name : {"seed", "repeat", "climbed", "climb_time_s", "best_height_m", "plannable",
                             "planned_moves", "plan_sequences", "n_grasps", "limbs",
                             "hold_sequences", "support_min", "support_ge2_frac", "support_ge3_frac", "downward_regrasps",
                             "max_limbs_in_flight", "lost_support_s", "start_residuals_m", "start_off_holds", "floor_depth_m",
                             "floor_plan_depth_m", "floor_violation_s", "disturbance", "disturbance_events", "injected_at_s",
                             "recovered", "updates", "solver_failures", "first_failure", "iterations_mean",
                             "final_cost", "solve_ms_mean", "solve_ms_median", "solve_ms_p95", "solve_ms_max", "rt_factor",
                             "deadline_misses", "run_s", "status", "error"})
        c.push_back(name);
    return c;
}

const std::set<std::string>& timing_columns() {
    static const std::set<std::string> t = {"solve_ms_mean", "solve_ms_median", "solve_ms_p95", "solve_ms_max",
                                            "rt_factor", "deadline_misses", "run_s"};
    return t;
}

const std::vector<std::string>& grasps_columns() {
    static const std::vector<std::string> c = {"run_id", "limb", "limb_name", "hold_id", "start_s", "end_s"};
    return c;
}

std::vector<std::string> plan_fields(const PlanCell& plan) {
    std::string sequences;  // the same format as hold_sequences: the two read side by side
    for (std::size_t k = 0; k < plan.sequences.size(); ++k) sequences += (k ? ";" : "") + join(plan.sequences[k], ' ');
    return {plan.verdict == "climbable" ? "true" : plan.verdict == "unclimbable" ? "false" : "",
            plan.moves >= 0 ? std::to_string(plan.moves) : "", sequences};
}

void set_plan_columns(RunRows& rows, const PlanCell& plan) {
    static const std::size_t first = [] {
        const std::vector<std::string> c = runs_columns();
        return static_cast<std::size_t>(std::find(c.begin(), c.end(), "plannable") - c.begin());
    }();
    const CsvFile f = parse_csv(rows.runs_line, "runs.csv row of " + rows.run_id);
    if (f.rows.size() != 1 || f.rows[0].size() < first + 3) throw std::runtime_error("runs.csv row of " + rows.run_id + ": not one row");
    CsvRow row = f.rows[0];
    const std::vector<std::string> fields = plan_fields(plan);
    for (std::size_t k = 0; k < 3; ++k) row[first + k] = fields[k];
    rows.runs_line = csv_line(row);
}

std::vector<std::string> runs_row(const RunRecord& r) {
    const RunSpec& s = r.spec;
    const auto& m = r.result.metrics;
    const auto& t = r.result.solve_time;
    const bool error = r.status == "error";
    std::vector<std::string> row = {s.run_id, s.wall ? s.wall->name : "", s.wall_file, s.wall_hash};
    const climb::walls::Route* route = s.wall && s.wall->route ? &*s.wall->route : nullptr;
    row.push_back(route ? route->grade : "");
    row.push_back(route && route->grade_index ? std::to_string(*route->grade_index) : "");
    row.push_back(route ? std::to_string(route->problem_id) : "");
    row.insert(row.end(), {s.robot, s.solver, r.solver_version, s.integrator});
    row.insert(row.end(), r.parameter_values.begin(), r.parameter_values.end());
    std::string limbs, sequences;
    for (std::size_t k = 0; k < r.limb_names.size(); ++k) limbs += (k ? ";" : "") + r.limb_names[k];
    for (std::size_t k = 0; k < m.hold_sequence.size(); ++k) sequences += (k ? ";" : "") + join(m.hold_sequence[k], ' ');
    const std::vector<std::string> plan = plan_fields(r.plan);
    const bool ran = r.result.updates > 0;
    // A run that ended at its start (a start in the floor) has a plant depth but no plans.
    const bool started = ran || r.result.status == "floor_violated";
    std::string residuals;  // per limb, in metres to 0.1 mm
    for (std::size_t k = 0; k < r.result.start_residuals.size(); ++k)
        residuals += (k ? ";" : "") + num(std::round(r.result.start_residuals[k] * 1e4) / 1e4);
    const std::vector<std::string> rest = {
        std::to_string(s.seed), std::to_string(s.repeat), m.climbed ? "true" : "false",
        m.climbed ? time_num(m.climb_time) : "", ran ? num(m.best_height) : "",
        plan[0], plan[1], plan[2], ran ? std::to_string(m.grasps.size()) : "",
        limbs, sequences, ran ? std::to_string(m.support_min) : "", ran ? num(m.share_support_ge2) : "",
        ran ? num(m.share_support_ge3) : "", ran ? std::to_string(m.downward_regrasps) : "",
        ran ? std::to_string(m.max_limbs_in_flight) : "", time_num(r.result.lost_support_time), residuals,
        ran ? std::to_string(r.result.start_off_holds) : "", started ? num(r.result.floor_depth) : "",
        ran ? num(r.result.predicted_floor_depth) : "",
        r.result.floor_violation_time >= 0 ? time_num(r.result.floor_violation_time) : "", r.result.disturbance,
        disturbance_events(r.result), time_num(r.result.injected_at),
        std::isnan(r.result.injected_at) ? "" : m.climbed ? "true" : "false", std::to_string(r.result.updates),
        std::to_string(r.result.solver_failures), r.first_failure, ran ? num(r.result.mean_iterations) : "",
        ran ? num(r.result.final_cost) : "", num(t.mean), num(t.median), num(t.p95), num(t.max), num(t.realtime_factor),
        t.count ? std::to_string(t.deadline_misses) : "", num(r.run_seconds), r.status, error ? one_line(r.error) : ""};
    row.insert(row.end(), rest.begin(), rest.end());
    return row;
}

void write_file_atomically(const std::string& path, const std::string& text) {
    static std::atomic<unsigned> counter{0};
    const std::string tmp = fmt::format("{}.tmp-{}-{}", path, ::getpid(), counter++);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw ResultsWriteError(path + ": cannot write: " + std::strerror(errno));
    try {
        write_all(fd, text, path);
    } catch (...) {
        ::close(fd);
        ::unlink(tmp.c_str());
        throw;
    }
    if (::close(fd) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        throw ResultsWriteError(path + ": write failed: " + std::strerror(e));
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        throw ResultsWriteError(path + ": cannot replace: " + std::strerror(e));
    }
}

ResultsFolder::ResultsFolder(const std::string& dir, Mode mode) : dir_(dir) {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec || !fs::is_directory(dir_))
        throw ResultsWriteError(dir_ + ": cannot create the results folder: " + (ec ? ec.message() : "not a folder"));
    const std::string runs = dir_ + "/runs.csv", grasps = dir_ + "/grasps.csv";
    bool has_results = false;
    for (const std::string& f : kResultFiles) has_results |= fs::exists(dir_ + "/" + f);

    if (has_results && mode == Mode::New)
        throw ResultsError(dir_ + " already holds results (runs.csv); --resume continues that sweep, --force starts "
                                  "again (moving the old results into " + dir_ + "/previous-<time>/)");
    if (has_results && mode == Mode::Force) {
        // A fresh folder: two --force runs within a second get previous-<time>-2, ...
        std::string prev = dir_ + "/previous-" + stamp();
        for (int n = 2; fs::exists(prev); ++n) prev = dir_ + "/previous-" + stamp() + "-" + std::to_string(n);
        std::error_code ec2;
        fs::create_directories(prev, ec2);
        if (ec2) throw ResultsError(prev + ": cannot create it: " + ec2.message());
        for (const std::string& f : kResultFiles) {
            if (!fs::exists(dir_ + "/" + f)) continue;
            fs::rename(dir_ + "/" + f, prev + "/" + f, ec2);
            if (ec2) throw ResultsError(dir_ + "/" + f + ": cannot move it into " + prev + ": " + ec2.message());
        }
        notes_.push_back("earlier results moved to " + prev);
    }
    if (mode == Mode::Resume && fs::exists(runs)) {
        const CsvFile f = read_csv(runs);
        if (!f.rows.empty() && f.rows[0] != runs_columns())
            throw ResultsError(runs + ": its columns are not this version's (written by another climbmpc?); resume "
                                      "into a new folder");
        cut_partial_line(runs, f, notes_);
        for (std::size_t i = 1; i < f.rows.size(); ++i)
            if (!f.rows[i].empty()) done_.insert(f.rows[i][0]);
        if (fs::exists(grasps)) {
            const CsvFile g = read_csv(grasps);
            cut_partial_line(grasps, g, notes_);
            // Grasps of a run whose runs.csv row never made it: that run is run again.
            std::string kept;
            std::size_t dropped = 0;
            for (std::size_t i = 0; i < g.rows.size(); ++i) {
                if (i > 0 && (g.rows[i].empty() || !done_.count(g.rows[i][0]))) {
                    ++dropped;
                    continue;
                }
                kept += csv_line(g.rows[i]);
            }
            if (dropped) {
                write_file_atomically(grasps, kept);
                notes_.push_back(fmt::format("{}: {} grasp rows of unfinished runs dropped", grasps, dropped));
            }
        }
    }
    make_folder(dir_ + "/solve_times");
    const bool runs_new = !fs::exists(runs) || fs::file_size(runs) == 0;
    const bool grasps_new = !fs::exists(grasps) || fs::file_size(grasps) == 0;
    runs_fd_ = open_append(runs);
    grasps_fd_ = open_append(grasps);
    if (runs_new) write_all(runs_fd_, csv_line(runs_columns()), runs);
    if (grasps_new) write_all(grasps_fd_, csv_line(grasps_columns()), grasps);
}

ResultsFolder::~ResultsFolder() {
    if (runs_fd_ >= 0) ::close(runs_fd_);
    if (grasps_fd_ >= 0) ::close(grasps_fd_);
}

void write_run_files(const std::string& dir_, const RunRecord& r) {
    const std::string& id = r.spec.run_id;
    // The wall itself, by its content hash: the folder is enough to render and
    // report a run without the wall files it was made from.
    if (r.spec.wall && !r.spec.wall_hash.empty()) {
        const std::string path = dir_ + "/walls/" + r.spec.wall_hash + ".yaml";
        if (!fs::exists(path)) {
            make_folder(dir_ + "/walls");
            write_file_atomically(path, climb::walls::write_wall(*r.spec.wall));
        }
    }
    // Per-update solve times (climb compare's Mann-Whitney test reads them).
    {
        std::string text = "update,solve_ms\n";
        for (std::size_t i = 0; i < r.result.solve_seconds.size(); ++i)
            text += fmt::format("{},{}\n", i, r.result.solve_seconds[i] * 1e3);
        make_folder(dir_ + "/solve_times");
        write_file_atomically(dir_ + "/solve_times/" + id + ".csv", text);
    }
    if (r.spec.trace && !r.result.trace.empty()) {
        const climb_model* m = climb_model_find(r.spec.robot.c_str());
        const auto& first = r.result.trace.front();
        const int nx = static_cast<int>(first.x.size()), nu = static_cast<int>(first.u.size());
        const int nt = static_cast<int>(first.tips.size() / 2), nq = static_cast<int>(first.qh.size());
        const int npoints = m ? m->nlinks + 1 : 0;
        CsvRow head = {"t_s"};
        for (int i = 0; i < nx; ++i) head.push_back(fmt::format("x{}", i));
        for (int i = 0; i < nu; ++i) head.push_back(fmt::format("u{}", i));
        for (int k = 0; k < nt; ++k) head.push_back(fmt::format("tip{}_x", k)), head.push_back(fmt::format("tip{}_y", k));
        for (int k = 0; k < nq; ++k) head.push_back(fmt::format("qh{}", k));
        for (const char* c : {"flying", "cost", "kkt", "iterations", "qp_iterations", "line_search_cuts", "solve_ms", "status"})
            head.push_back(c);
        // The robot's joints (waist, then each link's end): what a picture draws.
        for (int j = 0; j < npoints; ++j) head.push_back(fmt::format("joint{}_x", j)), head.push_back(fmt::format("joint{}_y", j));
        std::string text = csv_line(head);
        std::vector<double> points(2 * npoints);
        for (const auto& row : r.result.trace) {
            CsvRow c = {time_num(row.t)};
            for (double v : row.x) c.push_back(num(v));
            for (double v : row.u) c.push_back(num(v));
            for (double v : row.tips) c.push_back(num(v));
            for (double v : row.qh) c.push_back(num(v));
            c.push_back(std::to_string(row.flying));
            c.push_back(num(row.cost));
            c.push_back(num(row.kkt));
            c.push_back(std::to_string(row.iterations));
            c.push_back(std::to_string(row.qp_iterations));
            c.push_back(std::to_string(row.line_search_cuts));
            c.push_back(num(row.solve_seconds * 1e3));
            c.push_back(row.status ? row.status : "");
            if (m) {
                m->link_points(row.x.data(), points.data());
                for (double v : points) c.push_back(num(v));
            }
            text += csv_line(c);
        }
        make_folder(dir_ + "/trace");
        write_file_atomically(dir_ + "/trace/" + id + ".csv", text);
    }
}

RunRows run_rows(const RunRecord& r) {
    RunRows rows;
    const std::string& id = r.spec.run_id;
    rows.run_id = id;
    rows.status = r.status;
    rows.error = r.error;
    const auto& g = r.result.metrics.grasps;
    for (const auto& x : g)
        rows.grasps_text += csv_line({id, std::to_string(x.limb),
                                      x.limb >= 0 && x.limb < static_cast<int>(r.limb_names.size()) ? r.limb_names[x.limb] : "",
                                      std::to_string(x.hold), time_num(x.start), time_num(x.end)});
    rows.runs_line = csv_line(runs_row(r));
    return rows;
}

void ResultsFolder::write(const RunRecord& r) {
    write_run_files(dir_, r);
    commit(run_rows(r));
}

void ResultsFolder::commit(const RunRows& rows) {
    // Where both files end now: an I/O error cuts them back there (a full disk may
    // take part of a line), so they keep only whole rows and a run's grasps only with its row.
    const off_t runs_end = ::lseek(runs_fd_, 0, SEEK_END), grasps_end = ::lseek(grasps_fd_, 0, SEEK_END);
    try {
        if (!rows.grasps_text.empty()) write_all(grasps_fd_, rows.grasps_text, dir_ + "/grasps.csv");
        // Last: the row that says the run is done.
        write_all(runs_fd_, rows.runs_line, dir_ + "/runs.csv");
    } catch (const ResultsWriteError& e) {
        const bool cut = runs_end >= 0 && grasps_end >= 0 && ::ftruncate(runs_fd_, runs_end) == 0 &&
                         ::ftruncate(grasps_fd_, grasps_end) == 0;
        throw ResultsWriteError(std::string(e.what()) +
                                (cut ? "" : "; the file could not be cut back either: --resume moves its last line aside"));
    }
    done_.insert(rows.run_id);
}

std::vector<std::string> ResultsFolder::remove_stale_temporaries() {
    std::vector<std::string> removed;
    std::vector<std::string> folders = {dir_, dir_ + "/solve_times", dir_ + "/trace", dir_ + "/walls", dir_ + "/images"};
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_ + "/images", ec))
        if (e.is_directory(ec)) folders.push_back(e.path().string());
    for (const std::string& folder : folders) {
        std::error_code ec2;
        for (const auto& e : fs::directory_iterator(folder, ec2)) {
            const std::string name = e.path().filename().string();
            if (!e.is_regular_file(ec2) || !is_temporary_name(name)) continue;
            std::error_code ec3;
            if (fs::remove(e.path(), ec3)) removed.push_back(e.path().string());
            else if (ec3) throw ResultsWriteError(e.path().string() + ": cannot remove the stale temporary file: " + ec3.message());
        }
    }
    std::sort(removed.begin(), removed.end());
    return removed;
}

void ResultsFolder::write_meta(const std::string& json_text) { write_file_atomically(dir_ + "/meta.json", json_text); }

}  // namespace climb::cli
