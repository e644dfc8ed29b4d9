// climb-bench-solvers: per-update solve time of every optimiser and prediction
// integrator, measured over closed-loop climbs of the grid wall of spec section 6
// (hold phases and escapes both), and how rti's time grows with the number of
// stages and of holds. Prints a table; --csv FILE also writes the rows.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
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
    std::string solver, integrator;
    int stages, holds;
    double median_ms, p95_ms, max_ms, iterations;
    int updates;
};

Row measure(const climb_model& m, const std::string& solver, Integrator integrator, int stages, int holds,
            double seconds, double dt) {
    ClimbOptions o;
    o.optimizer = solver;
    o.integrator = integrator;
    o.stages = stages;
    o.dt_ctrl = dt;
    o.time_limit = seconds;
    const ClimbResult r = climb::solver::climb(m, grid_wall(holds), o);
    return {solver, integrator == Integrator::Discrete ? "discrete" : "cvodes", stages, holds, r.solve_time.median,
            r.solve_time.p95, r.solve_time.max, r.mean_iterations, r.updates};
}

void print(const Row& r) {
    std::printf("%-6s %-9s %6d %6d %10.3f %10.3f %10.3f %10.2f %8d\n", r.solver.c_str(), r.integrator.c_str(), r.stages,
                r.holds, r.median_ms, r.p95_ms, r.max_ms, r.iterations, r.updates);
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
    double seconds = 10.0, dt = 0.01;
    bool quick = false;
    app.add_option("--csv", csv, "also write the rows to this CSV file");
    app.add_option("--robot", robot, "robot")->capture_default_str();
    app.add_option("--seconds", seconds, "simulated seconds of climbing per measurement (rti)")->capture_default_str();
    app.add_option("--dt", dt, "control period (s)")->capture_default_str();
    app.add_flag("--quick", quick, "short runs (a smoke test of the program)");
    CLI11_PARSE(app, argc, argv);
    const climb_model* m = climb_model_find(robot.c_str());
    if (!m) {
        std::fprintf(stderr, "climb-bench-solvers: unknown robot '%s'\n", robot.c_str());
        return 2;
    }
    if (quick) seconds = 0.5;

    std::vector<Row> rows;
    std::printf("%-6s %-9s %6s %6s %10s %10s %10s %10s %8s\n", "solver", "integr.", "stages", "holds", "median_ms",
                "p95_ms", "max_ms", "iters", "updates");
    // Every solver and integrator on the reference scenario. Converged SQP and the
    // CVODES integrator are slow: they run over a shorter stretch of the climb.
    rows.push_back(measure(*m, "rti", Integrator::Discrete, 20, 70, seconds, dt));
    print(rows.back());
    rows.push_back(measure(*m, "sqp", Integrator::Discrete, 20, 70, std::min(seconds, 2.0), dt));
    print(rows.back());
    rows.push_back(measure(*m, "rti", Integrator::Cvodes, 20, 70, std::min(seconds, quick ? 0.05 : 0.3), dt));
    print(rows.back());
    // sqp with cvodes is not measured: one converged solve (hundreds of iterations,
    // 20 CVODES stages each plus line searches) takes minutes with Debian's SUNDIALS.
    std::printf("%-6s %-9s %6d %6d %10s   (not measured: a converged solve takes minutes)\n", "sqp", "cvodes", 20, 70, "-");

    std::printf("\nrti: growth with the number of stages (70 holds) and of holds (20 stages)\n");
    std::vector<double> xs, ys;
    for (int stages : {10, 20, 40, 80}) {
        rows.push_back(measure(*m, "rti", Integrator::Discrete, stages, 70, std::min(seconds, 3.0), dt));
        print(rows.back());
        xs.push_back(stages);
        ys.push_back(rows.back().median_ms);
    }
    double a, b;
    fit(xs, ys, a, b);
    std::printf("  fit: median_ms = %.4f + %.5f * stages\n", a, b);
    xs.clear();
    ys.clear();
    for (int holds : {20, 70, 200, 400}) {
        rows.push_back(measure(*m, "rti", Integrator::Discrete, 20, holds, std::min(seconds, 3.0), dt));
        print(rows.back());
        xs.push_back(holds);
        ys.push_back(rows.back().median_ms);
    }
    fit(xs, ys, a, b);
    std::printf("  fit: median_ms = %.4f + %.6f * holds\n", a, b);

    if (!csv.empty()) {
        std::ofstream out(csv);
        out << "solver,integrator,stages,holds,median_ms,p95_ms,max_ms,iterations\n";
        for (const Row& r : rows)
            out << r.solver << ',' << r.integrator << ',' << r.stages << ',' << r.holds << ',' << r.median_ms << ','
                << r.p95_ms << ',' << r.max_ms << ',' << r.iterations << '\n';
        if (!out) {
            std::fprintf(stderr, "climb-bench-solvers: cannot write %s\n", csv.c_str());
            return 2;
        }
    }
    return 0;
}
