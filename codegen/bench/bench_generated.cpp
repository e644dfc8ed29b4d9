// climb-bench-codegen: ns per call of each generated function of patent10 for
// 20, 60 and 200 holds, beside the hand-written Eigen reference of the same
// quantity (tests/reference). Run: build/release/codegen/bench/climb-bench-codegen
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <random>
#include <string>
#include <vector>

#include "climbmpc/model.h"
#include "reference_model.h"

namespace {

// A grid-like wall around the nominal pose, every limb seeing every hold: the
// reference scenario's shape at any hold count.
struct Scene {
    const climb_model* m = climb_model_find("patent10");
    std::vector<double> x, u, p, lambda, holds;
    int n_holds;
    climbref::Model ref;
    climbref::Params params;
    std::vector<climbref::Hold> ref_holds;
    Eigen::VectorXd ex, eu, elambda;

    explicit Scene(int n) : n_holds(n), ref(tree()) {
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> d(-0.1, 0.1);
        x.assign(m->x_nominal, m->x_nominal + m->nx);
        for (double& v : x) v += d(rng);
        for (int i = 0; i < m->nu; ++i) u.push_back(10 * d(rng));
        for (int i = 0; i < m->nx; ++i) lambda.push_back(d(rng));
        p.assign(m->np, 1.0);
        p[m->p_sigma] = 100;
        // The closed loop's boundary on the grid wall: floor y = 0, edges at +-0.8 m.
        p[m->p_floor] = 1e4;
        p[m->p_floor_y] = 0.0;
        p[m->p_wall_xmin] = -0.8;
        p[m->p_wall_xmax] = 0.8;
        const int columns = 5;
        for (int j = 0; j < n; ++j) {
            const double hx = -0.6 + 0.3 * (j % columns), hy = 0.3 * (j / columns) * 15.0 / std::max(15, n / columns);
            holds.insert(holds.end(), {hx, hy, 0.8, 15.0});
            ref_holds.push_back({hx, hy, 0.8, 15u});
        }
        auto block = [&](int off, int len) { return Eigen::Map<const Eigen::VectorXd>(p.data() + off, len).eval(); };
        params = {block(m->p_qh, 5), block(m->p_sm, 4), block(m->p_smf, 4), block(m->p_sh, 5), block(m->p_su, m->nu), 100.0,
                  1e4, 0.0, -0.8, 0.8, CLIMB_BOUNDARY_EPS};
        ex = Eigen::Map<const Eigen::VectorXd>(x.data(), m->nx);
        eu = Eigen::Map<const Eigen::VectorXd>(u.data(), m->nu);
        elambda = Eigen::Map<const Eigen::VectorXd>(lambda.data(), m->nx);
    }
    climbref::Tree tree() const {
        return {std::vector<int>(m->link_parent, m->link_parent + m->nlinks),
                std::vector<double>(m->link_length, m->link_length + m->nlinks),
                std::vector<int>(m->tip_link, m->tip_link + m->ntips)};
    }
};

const int nz = 24;

// The call under test, chosen once, outside the timed loop.
std::function<void()> generated_call(Scene& s, const std::string& fn, std::vector<double>& a,
                                     std::vector<double>& b, std::vector<double>& c, double& l) {
    const climb_model& m = *s.m;
    const double *x = s.x.data(), *u = s.u.data(), *p = s.p.data(), *h = s.holds.data();
    const int n = s.n_holds;
    if (fn == "tips") return [&m, x, &a] { m.tips(x, a.data()); };
    if (fn == "tips_jac") return [&m, x, &a] { m.tips_jac(x, a.data()); };
    if (fn == "step_sens") return [&m, x, u, &a, &b, &c] { m.step_sens(x, u, 0.05, a.data(), b.data(), c.data()); };
    if (fn == "stage_cost") return [=, &m, &l] { m.stage_cost(x, u, p, h, n, &l); };
    if (fn == "stage_cost_grad") return [=, &m, &l, &a] { m.stage_cost_grad(x, u, p, h, n, &l, a.data()); };
    if (fn == "stage_cost_hess") return [=, &m, &l, &a, &b] { m.stage_cost_hess(x, u, p, h, n, &l, a.data(), b.data()); };
    if (fn == "stage_cost_hess_tipspace")
        return [=, &m, &l, &a, &b] { m.stage_cost_hess_tipspace(x, u, p, h, n, &l, a.data(), b.data()); };
    if (fn == "terminal_cost_hess") return [=, &m, &l, &a, &b] { m.terminal_cost_hess(x, p, h, n, &l, a.data(), b.data()); };
    if (fn == "hamiltonian_grad") {
        const double* lam = s.lambda.data();
        return [=, &m, &a, &b] { m.hamiltonian_grad(x, u, lam, p, h, n, a.data(), b.data()); };
    }
    throw std::invalid_argument(fn);
}

std::function<void()> eigen_call(Scene& s, const std::string& fn, Eigen::VectorXd& a, Eigen::VectorXd& b,
                                 Eigen::MatrixXd& M, double& l) {
    if (fn == "tips") return [&] { s.ref.tips(s.ex, a); };
    if (fn == "tips_jac") return [&] { s.ref.tips_jacobian(s.ex, M); };
    if (fn == "stage_cost") return [&] { l = s.ref.stage_cost(s.ex, s.eu, s.params, s.ref_holds, nullptr, nullptr); };
    if (fn == "stage_cost_grad") return [&] { l = s.ref.stage_cost(s.ex, s.eu, s.params, s.ref_holds, &a, nullptr); };
    if (fn == "stage_cost_hess") return [&] { l = s.ref.stage_cost(s.ex, s.eu, s.params, s.ref_holds, &a, &M); };
    if (fn == "stage_cost_hess_tipspace")
        return [&] { l = s.ref.stage_cost_tipspace(s.ex, s.eu, s.params, s.ref_holds, &a, &M); };
    if (fn == "terminal_cost_hess") return [&] { l = s.ref.terminal_cost(s.ex, s.params, s.ref_holds, &a, &M); };
    if (fn == "hamiltonian_grad") return [&] { s.ref.hamiltonian_grad(s.ex, s.eu, s.elambda, s.params, s.ref_holds, a, b); };
    throw std::invalid_argument(fn);
}

void generated(benchmark::State& st, const std::string& fn) {
    Scene s(static_cast<int>(st.range(0)));
    std::vector<double> a(nz * nz), b(nz * nz), c(nz * nz);
    double l = 0;
    const auto call = generated_call(s, fn, a, b, c, l);
    for (auto _ : st) {
        call();
        benchmark::DoNotOptimize(a.data());
        benchmark::DoNotOptimize(l);
        benchmark::ClobberMemory();
    }
}

void eigen(benchmark::State& st, const std::string& fn) {
    Scene s(static_cast<int>(st.range(0)));
    // Outputs sized once, as the reference expects, so no call allocates.
    const bool terminal = fn == "terminal_cost_hess", kin = fn == "tips" || fn == "tips_jac";
    const int n = terminal || kin ? s.m->nx : nz;
    Eigen::VectorXd a(fn == "tips" ? 2 * s.m->ntips : n), b(s.m->nu);
    Eigen::MatrixXd M(fn == "tips_jac" ? 2 * s.m->ntips : n, n);
    if (fn == "hamiltonian_grad") a.resize(s.m->nx);
    double l = 0;
    const auto call = eigen_call(s, fn, a, b, M, l);
    for (auto _ : st) {
        call();
        benchmark::DoNotOptimize(a.data());
        benchmark::DoNotOptimize(M.data());
        benchmark::DoNotOptimize(l);
        benchmark::ClobberMemory();
    }
}

const bool registered = [] {
    const char* with_holds[] = {"stage_cost", "stage_cost_grad", "stage_cost_hess", "stage_cost_hess_tipspace",
                                "terminal_cost_hess", "hamiltonian_grad"};
    const char* kinematic[] = {"tips", "tips_jac"};
    for (const char* fn : kinematic) {
        benchmark::RegisterBenchmark((std::string(fn) + "/generated").c_str(), generated, std::string(fn))->Arg(20);
        benchmark::RegisterBenchmark((std::string(fn) + "/eigen").c_str(), eigen, std::string(fn))->Arg(20);
    }
    benchmark::RegisterBenchmark("step_sens/generated", generated, std::string("step_sens"))->Arg(20);
    for (const char* fn : with_holds)
        for (int n : {20, 60, 200}) {
            benchmark::RegisterBenchmark((std::string(fn) + "/generated").c_str(), generated, std::string(fn))->Arg(n)->ArgName("holds");
            benchmark::RegisterBenchmark((std::string(fn) + "/eigen").c_str(), eigen, std::string(fn))->Arg(n)->ArgName("holds");
        }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
