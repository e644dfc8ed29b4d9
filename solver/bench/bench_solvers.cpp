// climb-bench-solvers: per-update solve time of every optimiser and prediction
// integrator, measured over closed-loop climbs of the grid wall of docs/method.md §6
// (hold phases and escapes both), and how rti's time grows with the number of
// stages and of holds. Prints a table; --csv FILE also writes the rows.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"

using namespace climb::solver;

namespace {

// The grid wall, extended upwards (and sideways) to `holds` holds.
std::vector<WallHold> grid_wall(int holds) {
    std::vector<WallHold> wall;
    const int columns = holds <= 70 ? 5 : holds / 14;
    for (int i = 0; i < holds; ++i) {
        const int row = i / columns, col = i % columns;
        const double x = -0.6 + 1.2 * col / std::max(1, columns - 1);
        wall.push_back({i, x, 0.3 * row, 0.8, 15u});
    }
    return wall;
}

struct Row {
    std::string solver, integrator, warm_start, robot;
    int stages, holds;
    double median_ms, p95_ms, max_ms, iterations;
    int updates, failures;
    bool climbed;
    int over_dt, over_half_dt;  // updates slower than dt_ctrl, than dt_ctrl / 2 (missed deadlines)
    std::string workload;       // "default" or "acados" (the acados anchor's: patent rule, Sm = Smf = 1, 20 s)
    std::string quadrature;     // the discrete integrator's cost rule
};

struct Setup {
    std::string solver;
    Integrator integrator;
    WarmStart warm_start;
    int stages, holds;
    double seconds;          // time limit of the climb
    std::string algorithm;   // nlopt: "slsqp" (its default), "lbfgs", "mma"; empty: the default
    int repetitions;         // 0: --repetitions
    bool acados_workload = false;  // ../shared/anchors/acados: the patent's rule, Sm = Smf = 1
    Quadrature quadrature = ClimbOptions{}.quadrature;  // the climbs' default unless a row says
    Setup(std::string solver_, Integrator integrator_, WarmStart warm_start_, int stages_, int holds_,
          double seconds_, std::string algorithm_ = "", int repetitions_ = 0)
        : solver(std::move(solver_)), integrator(integrator_), warm_start(warm_start_), stages(stages_),
          holds(holds_), seconds(seconds_), algorithm(std::move(algorithm_)), repetitions(repetitions_) {}
};

int g_repetitions = 1;

Row measure(const climb_model& m, const Setup& s, double dt) {
    ClimbOptions o;
    o.optimizer = s.solver;
    OptimizerOptions oo = default_options(s.solver);
    oo.warm_start = s.warm_start;
    if (!s.algorithm.empty()) oo.nlopt.algorithm = s.algorithm;
    o.optimizer_options = oo;
    o.integrator = s.integrator;
    o.quadrature = s.quadrature;
    o.stages = s.stages;
    o.dt_ctrl = dt;
    o.time_limit = s.seconds;
    if (s.acados_workload) {
        // The anchor's closed loop (its README): the patent's release rule, no
        // arbitration, Sm = Smf = 1 (every tip sums all the holds at every stage).
        o.release = "patent";
        o.Sm = o.Smf = 1.0;
    }
    ClimbResult r = climb::solver::climb(m, grid_wall(s.holds), o);
    // The climb is deterministic, so repetitions make the same updates: each update's
    // time is its fastest repetition (what this shared machine's noise did not add).
    const int repetitions = s.repetitions > 0 ? s.repetitions
                            : s.integrator == Integrator::Cvodes ? 1  // CVODES: seconds per update
                                                                 : g_repetitions;
    for (int rep = 1; rep < repetitions; ++rep) {
        const ClimbResult again = climb::solver::climb(m, grid_wall(s.holds), o);
        if (again.solve_seconds.size() != r.solve_seconds.size()) continue;
        for (std::size_t i = 0; i < r.solve_seconds.size(); ++i)
            r.solve_seconds[i] = std::min(r.solve_seconds[i], again.solve_seconds[i]);
    }
    r.solve_time = solve_time_stats(r.solve_seconds, dt);
    const int over_dt = r.solve_time.deadline_misses;
    int over_half = 0;
    for (double t : r.solve_seconds) over_half += t > dt / 2;
    const std::string label = s.solver == "nlopt" ? "nlopt/" + (s.algorithm.empty() ? oo.nlopt.algorithm : s.algorithm)
                                                  : s.solver;
    return {label, s.integrator == Integrator::Discrete ? "discrete" : "cvodes", to_string(s.warm_start), m.name,
            s.stages, s.holds, r.solve_time.median, r.solve_time.p95, r.solve_time.max, r.mean_iterations, r.updates,
            r.solver_failures, r.metrics.climbed, over_dt, over_half, s.acados_workload ? "acados" : "default",
            to_string(s.quadrature)};
}

void header() {
    std::printf("%-12s %-9s %-10s %-13s %6s %6s %10s %10s %10s %7s %8s %8s %7s %6s %6s %-8s %s\n", "solver", "integr.", "warm",
                "robot", "stages", "holds", "median_ms", "p95_ms", "max_ms", "iters", "updates", "failures", "climbed",
                ">dt", ">dt/2", "workload", "quadrature");
}

void print(const Row& r) {
    std::printf("%-12s %-9s %-10s %-13s %6d %6d %10.3f %10.3f %10.3f %7.2f %8d %8d %7s %6d %6d %-8s %s\n", r.solver.c_str(),
                r.integrator.c_str(), r.warm_start.c_str(), r.robot.c_str(), r.stages, r.holds, r.median_ms, r.p95_ms,
                r.max_ms, r.iterations, r.updates, r.failures, r.climbed ? "yes" : "no", r.over_dt, r.over_half_dt,
                r.workload.c_str(), r.quadrature.c_str());
    std::fflush(stdout);
}

// Least-squares line through (x, y): y = a + b x.
void fit(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b) {
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    a = (sy - b * sx) / n;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"climb-bench-solvers: per-update solve times over closed-loop climbs"};
    std::string csv, robot = "patent10";
    double seconds = 60.0, dt = 0.01;
    bool quick = false;
    std::vector<std::string> only, solvers, quadratures;
    app.add_option("--csv", csv, "also write the rows to this CSV file");
    app.add_option("--robot", robot, "robot")->capture_default_str();
    app.add_option("--seconds", seconds, "time limit of the whole-climb measurements (s)")->capture_default_str();
    app.add_option("--dt", dt, "control period (s)")->capture_default_str();
    app.add_flag("--quick", quick, "short runs (a smoke test of the program)");
    app.add_option("--repetitions", g_repetitions, "runs of each climb; each update's time is its fastest run")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--only", only,
                   "measure only these groups: solvers (every optimiser, discrete), cvodes, acados (the anchor's "
                   "workload), quadrature (rti's default climb by each cost rule), warm (warm starts and predicted Qh), growth; every group when not given")
        ->delimiter(',')
        ->check(CLI::IsMember({"solvers", "cvodes", "acados", "quadrature", "warm", "growth"}));
    app.add_option("--solver", solvers, "in the solvers, cvodes and acados groups, only these optimisers")
        ->delimiter(',')
        ->check(CLI::IsMember(optimizer_names()));
    app.add_option("--quadrature", quadratures, "in the acados and quadrature groups, only these cost rules")
        ->delimiter(',')
        ->check(CLI::IsMember({"simpson", "gauss2", "rectangle"}));
    CLI11_PARSE(app, argc, argv);
    auto rule_picked = [&](Quadrature q) {
        return quadratures.empty() || std::find(quadratures.begin(), quadratures.end(), to_string(q)) != quadratures.end();
    };
    auto picked = [&](const std::string& name) {
        return solvers.empty() || std::find(solvers.begin(), solvers.end(), name) != solvers.end();
    };
    auto wanted = [&](const char* group) { return only.empty() || std::find(only.begin(), only.end(), group) != only.end(); };
    const climb_model* m = climb_model_find(robot.c_str());
    if (!m) {
        std::fprintf(stderr, "climb-bench-solvers: unknown robot '%s'\n", robot.c_str());
        return 2;
    }

    std::vector<Row> rows;
    auto run = [&](const climb_model& model, const Setup& setup) {
        rows.push_back(measure(model, setup, dt));
        print(rows.back());
    };
    const climb_model* predicted = climb_model_find((robot + "_qhp").c_str());
    const double whole = quick ? 0.5 : seconds;  // until the goal, or the time limit
    if (wanted("solvers") || wanted("cvodes")) header();
    // Every registered optimiser and integrator on the reference scenario, with its own
    // defaults (warm start included), over a whole climb; except:
    //  * nlopt's default SLSQP, ~0.3-1 s per update (its dense subproblem over 240
    //    inputs): the first 3 s of the climb, one run; L-BFGS beside it, a whole climb;
    //  * the CVODES integrator (Debian's SUNDIALS, tolerances 1e-10, 0.4-5 s per
    //    update): a short stretch, one run.
    for (const std::string& name : optimizer_names()) {
        if (!wanted("solvers")) break;
        if (!picked(name)) continue;
        Setup s{name, Integrator::Discrete, default_options(name).warm_start, 20, 70, whole};
        if (name == "nlopt") {
            s.seconds = std::min(whole, 3.0);
            s.repetitions = 1;
        }
        run(*m, s);
        if (name == "nlopt") run(*m, {name, Integrator::Discrete, default_options(name).warm_start, 20, 70, whole, "lbfgs"});
    }
    // CVODES prediction: whole climbs for the fast optimisers where the flow needs no
    // integration (xdot = u: the generated exact step, solver/cvodes_flow.h); where
    // CVODES integrates (patent10_lag: 0.1-0.3 s per update) and for the slow ones, a
    // short stretch.
    const bool exact_flow = m->dynamics == CLIMB_DYNAMICS_KINEMATIC && m->x_qh < 0;
    for (const std::string& name : optimizer_names())
        if (wanted("cvodes") && picked(name)) {
            const bool fast = exact_flow && (name == "rti" || name == "sqp" || name == "cgmres");
            run(*m, {name, Integrator::Cvodes, default_options(name).warm_start, 20, 70,
                     quick ? 0.02 : fast ? whole : (name == "rti" ? 0.3 : 0.1)});
        }

    if (wanted("acados")) {
        std::printf("\nthe acados anchor's workload (../shared/anchors/acados: patent rule, Sm = Smf = 1, 20 s, warm start keep)\n");
        header();
        for (const std::string& name : {std::string("rti"), std::string("sqp")}) {
            if (!picked(name)) continue;
            // Simpson (ours: 3 cost nodes per stage) and the rectangle rule (acados': 1).
            for (Quadrature q : {Quadrature::Simpson, Quadrature::Rectangle}) {
                if (!rule_picked(q)) continue;
                Setup s{name, Integrator::Discrete, WarmStart::Keep, 20, 70, quick ? 0.5 : std::min(seconds, 20.0)};
                s.acados_workload = true;
                s.quadrature = q;
                run(*m, s);
            }
        }
    }

    if (wanted("quadrature")) {
        std::printf("\nrti: the default climb with each rule for the stage cost integral\n");
        header();
        for (Quadrature q : {Quadrature::Simpson, Quadrature::Gauss2, Quadrature::Rectangle}) {
            if (!rule_picked(q)) continue;
            Setup s{"rti", Integrator::Discrete, WarmStart::Keep, 20, 70, whole};
            s.quadrature = q;
            run(*m, s);
        }
    }

    if (wanted("warm")) {
        std::printf("\nrti: warm starts (docs/method.md section 7), and Qh predicted as states (%s)\n",
                    predicted ? predicted->name : "no such robot");
        header();
        run(*m, {"rti", Integrator::Discrete, WarmStart::Shift, 20, 70, whole});
        run(*m, {"rti", Integrator::Discrete, WarmStart::Fractional, 20, 70, whole});
        if (predicted) {
            run(*predicted, {"rti", Integrator::Discrete, WarmStart::Keep, 20, 70, whole});
            run(*predicted, {"sqp", Integrator::Discrete, WarmStart::Keep, 20, 70, whole});
        }
    }

    if (wanted("growth")) {
        std::printf("\nrti: growth with the number of stages (70 holds) and of holds (20 stages), first %.0f s\n",
                    std::min(seconds, 10.0));
        header();
        std::vector<double> xs, ys;
        for (int stages : {10, 20, 40, 80}) {
            run(*m, {"rti", Integrator::Discrete, WarmStart::Keep, stages, 70, std::min(whole, 10.0)});
            xs.push_back(stages);
            ys.push_back(rows.back().median_ms);
        }
        double a, b;
        fit(xs, ys, a, b);
        std::printf("  fit: median_ms = %.4f + %.5f * stages\n", a, b);
        xs.clear();
        ys.clear();
        for (int holds : {20, 70, 200, 400}) {
            run(*m, {"rti", Integrator::Discrete, WarmStart::Keep, 20, holds, std::min(whole, 10.0)});
            xs.push_back(holds);
            ys.push_back(rows.back().median_ms);
        }
        fit(xs, ys, a, b);
        std::printf("  fit: median_ms = %.4f + %.6f * holds\n", a, b);
    }

    if (!csv.empty()) {
        std::ofstream out(csv);
        out << "solver,integrator,stages,holds,median_ms,p95_ms,max_ms,iterations,warm_start,robot,updates,failures,climbed,"
               "over_dt,over_half_dt,workload,quadrature\n";
        for (const Row& r : rows)
            out << r.solver << ',' << r.integrator << ',' << r.stages << ',' << r.holds << ',' << r.median_ms << ','
                << r.p95_ms << ',' << r.max_ms << ',' << r.iterations << ',' << r.warm_start << ',' << r.robot << ','
                << r.updates << ',' << r.failures << ',' << (r.climbed ? "true" : "false") << ',' << r.over_dt << ','
                << r.over_half_dt << ',' << r.workload << ',' << r.quadrature << '\n';
        if (!out) {
            std::fprintf(stderr, "climb-bench-solvers: cannot write %s\n", csv.c_str());
            return 2;
        }
    }
    return 0;
}
