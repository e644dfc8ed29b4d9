#include "cli/sweep_worker.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>

#include "cli/progress.h"
#include "cli/run_climb.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"

namespace climb::cli {

namespace {

// The whole text, or false when the sweep is gone.
bool send(int fd, const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

}  // namespace

std::string json_line(const nlohmann::json& j) {
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

nlohmann::json spec_to_json(const RunSpec& s, const std::string& wall_yaml) {
    return {{"run_id", s.run_id},   {"wall_file", s.wall_file}, {"wall", wall_yaml},     {"wall_hash", s.wall_hash},
            {"robot", s.robot},     {"solver", s.solver},       {"integrator", s.integrator}, {"parameters", s.parameters},
            {"seed", s.seed},       {"repeat", s.repeat},       {"trace", s.trace}};
}

RunSpec spec_from_json(const nlohmann::json& j) {
    RunSpec s;
    s.run_id = j.at("run_id").get<std::string>();
    s.wall_file = j.at("wall_file").get<std::string>();
    s.wall_hash = j.at("wall_hash").get<std::string>();
    s.robot = j.at("robot").get<std::string>();
    s.solver = j.at("solver").get<std::string>();
    s.integrator = j.at("integrator").get<std::string>();
    s.parameters = j.at("parameters").get<std::map<std::string, std::string>>();
    s.seed = j.at("seed").get<unsigned>();
    s.repeat = j.at("repeat").get<int>();
    s.trace = j.at("trace").get<bool>();
    // The canonical YAML reads back as exactly the wall (wall_file.h: write_wall).
    s.wall = std::make_shared<const climb::walls::Wall>(climb::walls::parse_wall(j.at("wall").get<std::string>(), s.wall_file));
    return s;
}

nlohmann::json plan_to_json(const PlanCell& c) { return {{"verdict", c.verdict}, {"moves", c.moves}, {"sequences", c.sequences}}; }

PlanCell plan_from_json(const nlohmann::json& j) {
    PlanCell c;
    c.verdict = j.at("verdict").get<std::string>();
    c.moves = j.at("moves").get<int>();
    c.sequences = j.at("sequences").get<std::vector<std::vector<int>>>();
    return c;
}

nlohmann::json rows_to_json(const RunRows& r) {
    return {{"run_id", r.run_id}, {"status", r.status}, {"error", r.error}, {"runs_line", r.runs_line}, {"grasps", r.grasps_text}};
}

RunRows rows_from_json(const nlohmann::json& j) {
    RunRows r;
    r.run_id = j.at("run_id").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.error = j.at("error").get<std::string>();
    r.runs_line = j.at("runs_line").get<std::string>();
    r.grasps_text = j.at("grasps").get<std::string>();
    return r;
}

RunRecord error_record(const RunSpec& spec, const std::string& message, double seconds) {
    RunRecord rec;
    rec.spec = spec;
    rec.parameter_values.assign(parameters().size(), "");
    try {
        const climb::walls::Wall& w = *spec.wall;
        rec.parameter_values =
            parameter_values(make_run_options(spec.solver, w.goal_height, w.sigma ? &*w.sigma : nullptr, spec.parameters));
    } catch (const std::exception&) {
    }
    if (const climb_model* m = climb_model_find(spec.robot.c_str()))
        for (int k = 0; k < m->ntips; ++k) rec.limb_names.push_back(m->tip_names[k]);
    rec.status = "error";
    rec.error = message;
    rec.run_seconds = seconds;
    return rec;
}

int sweep_worker_main(const std::string& dir, int in_fd, int out_fd, long parent_pid) {
    // Gone with the sweep, even after a SIGKILL of it: no orphan writes into a folder
    // that a --resume may be filling already.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (parent_pid > 0 && ::getppid() != parent_pid) return 1;
    std::signal(SIGINT, SIG_IGN);  // Ctrl-C: the sweep lets the runs under way finish
    std::signal(SIGTERM, SIG_IGN);
    std::FILE* in = ::fdopen(in_fd, "r");
    if (!in) return 1;
    PlanCache plans;  // this worker's; the sweep also hands on the verdicts it knows
    char* line = nullptr;
    std::size_t cap = 0;
    int code = 0;
    while (::getline(&line, &cap, in) > 0) {
        nlohmann::json reply;
        try {
            const nlohmann::json msg = nlohmann::json::parse(line);
            const RunSpec spec = spec_from_json(msg.at("spec"));
            const bool plan_later = msg.value("plan_later", false);
            // plan_later: another worker plans this wall; the sweep fills the columns in.
            PlanCache none;
            if (plan_later) none.put(spec, PlanCell{});
            if (msg.contains("plan")) plans.put(spec, plan_from_json(msg.at("plan")));
            // The verdict first: if the climb dies, its error row still has it.
            if (!plan_later && !msg.contains("plan") && !send(out_fd, json_line({{"plan", plan_to_json(plans.get(spec))}})))
                break;
            const auto begin = std::chrono::steady_clock::now();
            RunRecord rec;
            try {
                rec = run_climb(spec, plan_later ? &none : &plans);
            } catch (...) {  // run_climb catches every std::exception; this is anything else
                rec = error_record(spec, "the run threw something that is not a std::exception",
                                   std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
                if (!plan_later) rec.plan = plans.get(spec);
            }
            try {
                write_run_files(dir, rec);
                reply = {{"rows", rows_to_json(run_rows(rec))}, {"progress", progress_text(rec)}};
            } catch (const std::exception& e) {
                reply = {{"write_error", e.what()}};
            }
        } catch (const std::exception& e) {
            reply = {{"protocol_error", e.what()}};
            code = 1;
        }
        if (!send(out_fd, json_line(reply)) || code) break;
    }
    std::free(line);
    std::fclose(in);
    return code;
}

}  // namespace climb::cli
