// climb: run one climb or a sweep of them, list what is available (README
// "The climb program"). Exit codes: 0 every run done (climbed or not), 2 bad
// input, 3 some runs errored (they are in runs.csv with their error), 130
// interrupted (Ctrl-C; the rows written are whole, --resume continues).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "build_info.h"
#include "cli/meta.h"
#include "cli/parameters.h"
#include "cli/plan_command.h"
#include "cli/render/render_command.h"
#include "cli/render/render_run.h"
#include "cli/results.h"
#include "cli/run_climb.h"
#include "cli/start_check.h"
#include "cli/sweep_file.h"
#include "cli/sweep_runner.h"
#include "cli/sweep_worker.h"
#include "cli/csv.h"
#include "cli/wall_file.h"
#include "cli/walls_command.h"
#include "climbmpc/model.h"
#include "reports/report_command.h"
#include "solver/optimizer.h"
#include "common/yaml_load.h"

namespace fs = std::filesystem;
using namespace climb::cli;

namespace {

constexpr int kOk = 0, kBadInput = 2, kRunErrors = 3, kWriteFailed = 4, kInterrupted = 130;

std::atomic<bool> g_stop{false};

// First Ctrl-C: start no more runs, finish those under way. Second: leave now
// (every row already written is whole: each is one write()).
extern "C" void on_interrupt(int) {
    if (g_stop.exchange(true)) _exit(kInterrupted);
    const char msg[] = "\nclimb: interrupted; finishing the runs under way (Ctrl-C again to leave at once)\n";
    [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
}

const char* solver_description(const std::string& name) {
    if (name == "rti") return "real-time iteration: one SQP step per update (more on demand), Riccati QP";
    if (name == "sqp") return "SQP to convergence at every update, exact Hessian near the optimum";
    if (name == "nlopt") return "single shooting, adjoint gradients, through NLopt (slsqp; lbfgs, mma)";
    if (name == "ipopt") return "the full multiple-shooting NLP through Ipopt, exact sparse derivatives";
    if (name == "cgmres") return "Ohtsuka's continuation/GMRES: the optimality conditions traced in time";
    return "";
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

ResultsFolder::Mode results_mode(bool resume, bool force) {
    return resume ? ResultsFolder::Mode::Resume : force ? ResultsFolder::Mode::Force : ResultsFolder::Mode::New;
}

void print_summary(const RunRecord& r) {
    const auto& m = r.result.metrics;
    const auto& t = r.result.solve_time;
    std::printf("%s (%s) · %s · %s %s · %s\n", r.spec.wall ? r.spec.wall->name.c_str() : "?", r.spec.wall_file.c_str(),
                r.spec.robot.c_str(), r.spec.solver.c_str(), r.solver_version.c_str(), r.spec.integrator.c_str());
    if (r.status == "error") {
        std::printf("error: %s\n", r.error.c_str());
        if (r.result.updates == 0) return;
    } else if (m.climbed && !r.spec.wall->finish.empty()) {
        std::string ids;
        for (int id : r.spec.wall->finish) ids += (ids.empty() ? "" : " ") + std::to_string(id);
        std::printf("climbed in %.2f s (a hand on finish hold %s)\n", m.climb_time, ids.c_str());
    } else if (m.climbed) {
        std::printf("climbed in %.2f s (goal %.2f m)\n", m.climb_time, r.spec.wall->goal_height);
    } else if (r.status == "lost_support") {
        std::printf("lost support at %.2f s (too few limbs holding): best height %.2f m of %.2f m\n",
                    r.result.lost_support_time, m.best_height, r.spec.wall->goal_height);
    } else if (r.status == "floor_violated") {
        std::printf("floor violated at %.2f s (a joint in the floor or beyond an edge): best height %.2f m of %.2f m\n",
                    r.result.floor_violation_time, m.best_height, r.spec.wall->goal_height);
    } else {
        std::printf("not climbed: best height %.2f m of %.2f m\n", m.best_height, r.spec.wall->goal_height);
    }
    if (r.result.start_off_holds > 0) {
        std::string off;
        for (std::size_t k = 0; k < r.result.start_residuals.size(); ++k)
            off += fmt::format("{}{} {:.0f} mm", k ? ", " : "", k < r.limb_names.size() ? r.limb_names[k] : "?",
                               1e3 * r.result.start_residuals[k]);
        std::printf("warning: the start pose leaves %d tip(s) off their start holds (%s)\n", r.result.start_off_holds,
                    off.c_str());
    }
    std::printf("holds per limb:\n");
    for (std::size_t k = 0; k < m.hold_sequence.size(); ++k) {
        std::string seq;
        for (int h : m.hold_sequence[k]) seq += " " + std::to_string(h);
        std::printf("  %-12s%s\n", k < r.limb_names.size() ? r.limb_names[k].c_str() : "?", seq.empty() ? " (none)" : seq.c_str());
    }
    std::printf("support: min %d, at least 3 limbs %.1f%% of the time; downward regrasps %d\n", m.support_min,
                100 * m.share_support_ge3, m.downward_regrasps);
    if (r.result.floor_violation_time >= 0)
        std::printf("floor_violated: a joint below the floor or beyond an edge from %.2f s, %.1f mm at worst (plans: %.1f mm)\n",
                    r.result.floor_violation_time, 1e3 * r.result.floor_depth, 1e3 * r.result.predicted_floor_depth);
    else
        std::printf("floor and edges kept: %.1f mm out at worst (plans: %.1f mm)\n", 1e3 * r.result.floor_depth,
                    1e3 * r.result.predicted_floor_depth);
    // The reachability planner's verdict on the wall and robot under this run's rules
    // (climb plan --set with the same rules prints the moves).
    if (r.plan.verdict == "climbable")
        std::printf("planner: climbable in %d moves under this run's rules (climb plan shows them)\n", r.plan.moves);
    else if (!r.plan.verdict.empty())
        std::printf("planner: %s\n", r.plan.verdict == "unclimbable" ? "unclimbable under this run's rules"
                                                                       : "search limit, no verdict");
    std::printf("solve time: median %.3f ms, p95 %.3f ms, max %.3f ms (real-time factor %.1f); %d updates, %d failed%s%s\n",
                t.median, t.p95, t.max, t.realtime_factor, r.result.updates, r.result.solver_failures,
                r.first_failure.empty() ? "" : ", first: ", r.first_failure.c_str());
}

// --strict: every start issue printed; whether there was one.
bool refuse_start_issues(const char* command, const std::vector<RunSpec>& runs) {
    const std::vector<climb::walls::WallIssue> issues = strict_start_issues(runs);
    for (const auto& i : issues) std::fprintf(stderr, "climb %s: %s\n", command, i.to_string().c_str());
    return !issues.empty();
}

int run_command(const std::string& wall_file, const std::string& robot, const std::string& solver,
                const std::string& integrator, const std::vector<std::string>& sets, unsigned seed, const std::string& out,
                bool trace, bool images, bool resume, bool force, bool strict) {
    RunSpec spec;
    try {
        // runs.csv, meta.json and the reports are UTF-8 text (a sweep checks its walls' names too).
        if (climb::common::first_invalid_utf8(wall_file).line > 0)
            throw std::invalid_argument(wall_file + ": the file name is not UTF-8: rename it");
        spec.wall = std::make_shared<const climb::walls::Wall>(climb::walls::load_wall(wall_file));
        spec.wall_hash = climb::walls::wall_hash(*spec.wall);
        spec.wall_file = wall_file;
        spec.robot = climb::walls::robot_for(*spec.wall, robot);
        spec.solver = solver;
        spec.integrator = integrator;
        spec.seed = seed;
        spec.trace = trace || images;  // pictures are drawn from the trace
        for (const std::string& s : sets) {
            auto [k, v] = split_assignment(s);
            spec.parameters[k] = v;
        }
        if (!climb_model_find(spec.robot.c_str()))
            throw std::invalid_argument("unknown robot '" + spec.robot + "' (climb robots)");
        if (integrator != "discrete" && integrator != "cvodes")
            throw std::invalid_argument("integrator '" + integrator + "' is not discrete or cvodes");
        make_run_options(solver, spec.wall->goal_height, spec.wall->sigma ? &*spec.wall->sigma : nullptr, spec.parameters);
        spec.run_id = make_run_id(spec);
        if (strict && refuse_start_issues("run", {spec})) return kBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "climb run: %s\n", e.what());
        return kBadInput;
    }
    try {
        ResultsFolder results(out, results_mode(resume, force));
        for (const std::string& n : results.notes()) std::fprintf(stderr, "climb run: %s\n", n.c_str());
        MetaInfo meta{"run", "", "", utc_now(), "", 1, nullptr, ""};
        const RunRecord r = run_climb(spec);
        results.write(r);
        // After the row: a renderer failure is reported and loses nothing.
        bool render_failed = false;
        if (images && r.status != "error") {
            std::string err;
            if (!climb::render::render_run(out, r.spec.run_id, {}, &err)) {
                std::fprintf(stderr, "climb run: images: %s\n", err.c_str());
                render_failed = true;
            }
        }
        SweepSummary sum;
        sum.total = sum.finished = 1;
        sum.climbed = r.status == "climbed";
        sum.errors = r.status == "error";
        meta.end_time = utc_now();
        meta.summary = &sum;
        meta.sweep_text = fmt::format("run --wall {} --robot {} --solver {} --integrator {} --seed {}", wall_file, spec.robot,
                                      solver, integrator, seed);
        for (const std::string& s : sets) meta.sweep_text += " --set " + s;
        results.write_meta(meta_json(meta));
        print_summary(r);
        std::printf("results: %s/runs.csv (run %s)\n", out.c_str(), r.spec.run_id.c_str());
        if (images && !render_failed && r.status != "error")
            std::printf("image: %s/images/%s.png\n", out.c_str(), r.spec.run_id.c_str());
        return r.status == "error" || render_failed ? kRunErrors : kOk;
    } catch (const ResultsError& e) {
        std::fprintf(stderr, "climb run: %s\n", e.what());
        return kBadInput;
    } catch (const std::exception& e) {  // ResultsWriteError: a full disk, an unwritable folder
        std::fprintf(stderr, "climb run: %s\n", e.what());
        return kWriteFailed;
    }
}

// --resume --images: the runs done before whose images a kill left unmade (the GIF is
// written last); those without a trace are named, not rendered.
void render_what_a_kill_left(const std::string& out, climb::render::RenderQueue& pictures) {
    const std::string runs = out + "/runs.csv";
    if (!fs::exists(runs)) return;
    const CsvFile f = read_csv(runs);
    if (f.rows.empty()) return;
    const auto col = [&](const char* name) {
        return std::find(f.rows[0].begin(), f.rows[0].end(), name) - f.rows[0].begin();
    };
    const std::size_t id_col = col("run_id"), status_col = col("status");
    int queued = 0, no_trace = 0;
    for (std::size_t i = 1; i < f.rows.size(); ++i) {
        const CsvRow& row = f.rows[i];
        if (row.size() <= std::max(id_col, status_col) || row[status_col] == "error") continue;
        const std::string& id = row[id_col];
        if (fs::exists(out + "/images/" + id + ".gif")) continue;
        if (!fs::exists(out + "/trace/" + id + ".csv")) {
            ++no_trace;
            continue;
        }
        pictures.submit(id);
        ++queued;
    }
    if (queued) std::fprintf(stderr, "climb sweep: rendering the images of %d run(s) done before but not drawn\n", queued);
    if (no_trace)
        std::fprintf(stderr, "climb sweep: %d run(s) done before have no trace (run without --images or --trace): no images\n",
                     no_trace);
}

int sweep_command(std::string sweep_path, const std::string& out, int jobs, bool resume, bool force, bool trace,
                  bool images, bool strict, double run_timeout) {
    const bool bundled = sweep_path.empty();
    if (bundled) sweep_path = std::string(CLIMB_SOURCE_DIR) + "/sweeps/default.yaml";
    std::vector<RunSpec> runs;
    Sweep sweep;
    try {
        sweep = load_sweep(sweep_path);
        runs = expand_sweep(sweep);
        if (strict && refuse_start_issues("sweep", runs)) return kBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "climb sweep: %s\n", e.what());
        return kBadInput;
    }
    for (RunSpec& r : runs) r.trace = trace || images;  // pictures are drawn from the trace
    if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    try {
        const std::string previous = resume && fs::exists(out + "/meta.json") ? read_text(out + "/meta.json") : "";
        ResultsFolder results(out, results_mode(resume, force));
        for (const std::string& n : results.notes()) std::fprintf(stderr, "climb sweep: %s\n", n.c_str());
        if (resume) {
            // What a killed session was writing when it died (each file is a temporary until renamed).
            const std::vector<std::string> stale = results.remove_stale_temporaries();
            if (!stale.empty())
                std::fprintf(stderr, "climb sweep: removed %zu stale temporary file(s) a killed session left (%s%s)\n",
                             stale.size(), stale.front().c_str(), stale.size() > 1 ? ", ..." : "");
        }
        MetaInfo meta{"sweep", bundled ? "sweeps/default.yaml (bundled)" : sweep_path, sweep.text, utc_now(), "", jobs,
                      nullptr, previous};
        results.write_meta(meta_json(meta));
        std::fprintf(stderr, "climb sweep: %zu runs (%zu already done) on %d threads into %s\n", runs.size(),
                     results.done().size(), jobs, out.c_str());
        std::signal(SIGINT, on_interrupt);
        std::signal(SIGTERM, on_interrupt);
        // Images as runs finish, on a thread of their own (a run's files are all
        // written when on_record sees it); failures are reported, rows stay.
        std::optional<climb::render::RenderQueue> pictures;
        if (images) pictures.emplace(out, climb::render::RenderOptions{}, 1);
        if (pictures && resume) render_what_a_kill_left(out, *pictures);
        SweepOptions options;
        options.jobs = jobs;
        options.run_timeout = run_timeout;
        const SweepSummary sum = run_sweep(runs, options, results, g_stop, [&](const RunRows& rows) {
            if (pictures && rows.status != "error") pictures->submit(rows.run_id);
        });
        int render_failures = 0;
        if (pictures)
            for (const std::string& f : pictures->finish()) {
                std::fprintf(stderr, "climb sweep: images: %s\n", f.c_str());
                ++render_failures;
            }
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        meta.end_time = utc_now();
        meta.summary = &sum;
        results.write_meta(meta_json(meta));
        std::printf("%d runs: %d climbed, %d not climbed, %d errors%s%s\n", sum.finished, sum.climbed,
                    sum.finished - sum.climbed - sum.errors, sum.errors,
                    sum.skipped ? fmt::format(" ({} done before, skipped)", sum.skipped).c_str() : "",
                    sum.interrupted ? "; interrupted: --resume runs the rest" : "");
        std::printf("results: %s (runs.csv, grasps.csv, solve_times/, meta.json%s)\n", out.c_str(),
                    images ? ", images/" : "");
        if (sum.interrupted) return kInterrupted;
        return sum.errors || render_failures ? kRunErrors : kOk;
    } catch (const ResultsError& e) {
        std::fprintf(stderr, "climb sweep: %s\n", e.what());
        return kBadInput;
    } catch (const ResultsWriteError& e) {
        std::fprintf(stderr, "climb sweep: %s\nclimb sweep: the rows written before are kept, whole; once the folder can be "
                             "written, --resume runs the rest\n", e.what());
        return kWriteFailed;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "climb sweep: %s\n", e.what());
        return kRunErrors;
    }
}

int solvers_command() {
    const climb_model* m = climb_model_find("patent10");
    std::printf("%-8s %-28s %s\n", "solver", "version", "what it is");
    for (const std::string& name : climb::solver::optimizer_names()) {
        const auto opt = climb::solver::make_optimizer(name, *m, 20);
        std::printf("%-8s %-28s %s\n", name.c_str(), opt->version(), solver_description(name));
    }
    std::printf("integrators: discrete (the generated fixed-step scheme), cvodes (SUNDIALS CVODES with sensitivities)\n");
    return kOk;
}

int robots_command() {
    std::printf("%-14s %6s %5s %4s %4s %-15s %s\n", "robot", "links", "tips", "nx", "nu", "dynamics", "source hash");
    for (int i = 0; climb_models[i]; ++i) {
        const climb_model& m = *climb_models[i];
        std::printf("%-14s %6d %5d %4d %4d %-15s %s\n", m.name, m.nlinks, m.ntips, m.nx, m.nu,
                    m.dynamics == CLIMB_DYNAMICS_KINEMATIC ? (m.x_qh >= 0 ? "kinematic, Qh" : "kinematic")
                                                          : "actuator lag",
                    m.source_hash);
    }
    return kOk;
}

std::string parameter_help() {
    std::string s = "parameters (--set key=value; a sweep file's parameters:), with unit and default:\n";
    s += fmt::format("  {:<20} {:<11} {:<16} {}\n", "name", "unit", "default", "what");
    const std::vector<std::string> defaults = parameter_defaults();
    for (std::size_t i = 0; i < parameters().size(); ++i) {
        const ParameterInfo& p = parameters()[i];
        s += fmt::format("  {:<20} {:<11} {:<16} {}\n", p.name, p.unit.empty() ? "-" : p.unit, defaults[i], p.help);
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    // A file over RLIMIT_FSIZE is a write error naming it (EFBIG), not a dead process.
    std::signal(SIGXFSZ, SIG_IGN);
    CLI::App app{"climb: NMPC climbs of walls by multi-limbed robots (climbmpc " CLIMB_VERSION ")"};
    app.require_subcommand(1);
    app.set_version_flag("--version", version_text());
    int exit_code = kOk;

    auto* run = app.add_subcommand("run", "one climb: prints a summary and writes the results folder");
    std::string wall, robot, solver = "rti", integrator = "discrete", out;
    std::vector<std::string> sets;
    unsigned seed = 0;
    bool trace = false, resume = false, force = false;
    run->add_option("--wall", wall, "wall file")->required();
    run->add_option("--solver", solver, "optimiser (climb solvers)")->capture_default_str();
    run->add_option("--robot", robot, "robot (climb robots; default: the wall's robot, else patent10)");
    run->add_option("--integrator", integrator, "prediction integrator: discrete or cvodes")->capture_default_str();
    run->add_option("--set", sets, "a parameter, key=value (repeatable; listed below)");
    run->add_option("--seed", seed, "seed (start_perturbation)")->capture_default_str();
    run->add_option("--out", out, "results folder")->required();
    run->add_flag("--trace", trace, "also write trace/<run id>.csv");
    bool images = false;
    run->add_flag("--images", images, "also render images/<run id>.png, frames and GIF (implies --trace)");
    run->add_flag("--resume", resume, "add to a folder that has results");
    run->add_flag("--force", force, "start again in a folder that has results (moving them to previous-<time>/)");
    bool strict = false;
    run->add_flag("--strict", strict, "refuse a start pose that leaves a tip off its start hold (exit 2)");
    run->footer(parameter_help());
    run->callback([&] { exit_code = run_command(wall, robot, solver, integrator, sets, seed, out, trace, images, resume, force, strict); });

    auto* sweep = app.add_subcommand("sweep", "every run of a sweep file (default: the bundled sweeps/default.yaml)");
    std::string sweep_file, sweep_out;
    int jobs = 0;
    bool sweep_resume = false, sweep_force = false, sweep_trace = false, sweep_images = false;
    sweep->add_option("SWEEP", sweep_file, "sweep file (YAML)");
    sweep->add_option("--out", sweep_out, "results folder")->required();
    sweep->add_option("-j,--jobs", jobs, "runs in parallel (default: the cores)");
    sweep->add_flag("--resume", sweep_resume, "skip the runs already in the folder's runs.csv");
    sweep->add_flag("--force", sweep_force, "start again (moving earlier results to previous-<time>/)");
    sweep->add_flag("--trace", sweep_trace, "also write trace/<run id>.csv for every run");
    sweep->add_flag("--images", sweep_images, "also render every run's images as it finishes (implies --trace)");
    bool sweep_strict = false;
    sweep->add_flag("--strict", sweep_strict, "refuse a sweep whose start poses leave a tip off its start hold (exit 2)");
    double run_timeout = 0;
    sweep->add_option("--run-timeout", run_timeout,
                      "wall-clock seconds a run may take before it is killed (an error row); default: 100 x its time_limit")
        ->check(CLI::NonNegativeNumber);
    sweep->callback([&] {
        exit_code = sweep_command(sweep_file, sweep_out, jobs, sweep_resume, sweep_force, sweep_trace, sweep_images,
                                  sweep_strict, run_timeout);
    });

    // The sweep's worker processes (cli/sweep_worker.h): not for people, so not listed.
    auto* worker = app.add_subcommand("sweep-worker", "");
    worker->group("");
    std::string worker_out;
    long worker_parent = 0;
    worker->add_option("--out", worker_out)->required();
    worker->add_option("--parent", worker_parent)->required();
    worker->callback([&] { exit_code = sweep_worker_main(worker_out, 3, 4, worker_parent); });

    app.add_subcommand("solvers", "the optimisers, with versions")->callback([&] { exit_code = solvers_command(); });
    app.add_subcommand("robots", "the generated robots")->callback([&] { exit_code = robots_command(); });
    climb::walls::add_walls_command(app, &exit_code, [](const climb::walls::Wall& w, const std::string& robot) {
        const climb_model* m = climb_model_find(robot.c_str());
        if (!m) throw std::invalid_argument("unknown robot '" + robot + "' (climb robots)");
        return start_issues(w, *m, climb::solver::ClimbOptions{}.start_tolerance);
    });
    add_plan_command(app, &exit_code);
    climb::render::add_render_command(app, &exit_code);
    climb::reports::add_report_commands(app, &exit_code);
    app.footer("exit codes: 0 every run done (climbed or not), 2 bad input, 3 some runs errored, 4 the results could not\n  be written (the path named; rows written before are kept), 130 interrupted;\n  compare: 0 no regression, 1 a regression, 2 bad input");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kOk : kBadInput;
    }
    return exit_code;
}
