// No allocation in the control loop: after construction and a first solve, an
// optimiser's update (rti and sqp, with the discrete integrator) and a plant
// step must not touch the heap. Counted by replacing the C allocator of this
// executable (malloc and friends forward to glibc's __libc_* entry points), so
// Eigen's aligned allocations and operator new are both seen. Not built under
// AddressSanitizer, which owns the allocator.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"
#include "solver/integrator_cvodes.h"
#include "solver/optimizer.h"
#include "solver/plant.h"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void count() {
    if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
    count();
    return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
    count();
    return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
    count();
    return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
int posix_memalign(void** p, std::size_t a, std::size_t n) {
    count();
    *p = __libc_memalign(a, n);
    return *p ? 0 : 12;  // ENOMEM
}
void* aligned_alloc(std::size_t a, std::size_t n) {
    count();
    return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) {
    count();
    return __libc_memalign(a, n);
}
}

using namespace climb::solver;

namespace {

// Allocations made by f().
template <class F>
long allocations_in(F&& f) {
    g_allocations = 0;
    g_counting = true;
    f();
    g_counting = false;
    return g_allocations.load();
}

TEST(NoAllocation, TheCounterSeesAllocations) {
    // The test can fail: a vector that grows is counted.
    std::vector<double> v;
    EXPECT_GT(allocations_in([&] { v.assign(1000, 1.0); }), 0);
    EXPECT_GT(allocations_in([&] { void* p = std::malloc(64); std::free(p); }), 0);
}

// States along a real climb (hold phases and escapes, active bounds included),
// replayed through a fresh optimiser on the reference OCP of the grid wall.
class NoAllocationInUpdates : public ::testing::TestWithParam<const char*> {};

TEST_P(NoAllocationInUpdates, UpdatesAlongAClimbDoNotAllocate) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    std::vector<WallHold> wall;
    for (int j = 0; j < 14; ++j)
        for (double x : {-0.6, -0.3, 0.0, 0.3, 0.6}) wall.push_back({static_cast<int>(wall.size()), x, 0.3 * j, 0.8, 15u});
    ClimbOptions o;
    o.dt_ctrl = 0.05;
    o.time_limit = 6.0;
    o.record_trace = true;
    const ClimbResult climb = climb::solver::climb(*m, wall, o);
    ASSERT_GT(climb.trace.size(), 50u);

    Ocp ocp = reference_ocp(*m);
    for (int k = 0; k < m->ntips; ++k) ocp.p[m->p_sm + k] = ocp.p[m->p_smf + k] = 3.0;
    for (int k = 0; k <= m->ntips; ++k) ocp.p[m->p_sh + k] = 10.0;
    for (int i = 0; i < m->nu; ++i) ocp.p[m->p_su + i] = 1.0;
    for (const WallHold& h : wall) ocp.holds.insert(ocp.holds.end(), {h.x, h.y, h.s, 15.0});
    // Tight input bounds, so that the bounded QP (active set, interior point) runs too.
    ocp.u_lower.assign(m->nu, -0.3);
    ocp.u_upper.assign(m->nu, 0.3);
    auto solver = make_optimizer(GetParam(), *m, ocp.stages);
    solver->solve(ocp, climb.trace.front().x.data());  // first use may allocate (lazy members)

    int bounded = 0;
    const long n = allocations_in([&] {
        for (const ClimbTraceRow& row : climb.trace) {
            for (int k = 0; k <= m->ntips; ++k) ocp.p[m->p_qh + k] = row.qh[k];
            const SolveStats st = solver->solve(ocp, row.x.data());
            if (st.qp_iterations > st.iterations) ++bounded;  // a QP with active bounds
        }
    });
    EXPECT_EQ(n, 0) << "allocations in " << climb.trace.size() << " updates";
    EXPECT_GT(bounded, 0) << "no update exercised the bounded QP";
}

INSTANTIATE_TEST_SUITE_P(Optimizers, NoAllocationInUpdates, ::testing::Values("rti", "sqp"));

// The cvodes prediction's stage (CVODES integrating patent10_lag's flow, then the rule
// at its nodes) allocates nothing after its first: one CVODES memory, re-initialised.
TEST(NoAllocation, CvodesPredictionStagesDoNotAllocate) {
    const climb_model* m = climb_model_find("patent10_lag");
    ASSERT_NE(m, nullptr);
    auto cvodes = climb::solver::make_prediction_cvodes(*m);
    std::vector<double> p(m->np, 0.0), holds;
    for (int k = 0; k < m->ntips; ++k) p[m->p_sm + k] = p[m->p_smf + k] = 3.0;
    for (int k = 0; k <= m->ntips; ++k) p[m->p_qh + k] = 0.5, p[m->p_sh + k] = 10.0;
    for (int i = 0; i < m->nu; ++i) p[m->p_su + i] = 1.0;
    p[m->p_sigma] = 100.0;
    for (int j = 0; j < 6; ++j) holds.insert(holds.end(), {0.2 * j - 0.5, 0.3 * j, 0.8, 15.0});
    climb::solver::StageData d;
    d.model = m;
    d.p = p.data();
    d.holds = holds.data();
    d.n_holds = 6;
    d.h = 0.05;
    d.quadrature = climb::solver::Quadrature::Simpson;
    std::vector<double> x(m->x_nominal, m->x_nominal + m->nx), u(m->nu, 0.2);
    climb::solver::StageResult out;
    out.resize(*m);
    cvodes->stage(d, x.data(), u.data(), climb::solver::Hessian::TipSpace, out);  // first use
    const long n = allocations_in([&] {
        for (int r = 0; r < 5; ++r) {
            u[r] = -0.3;
            cvodes->stage(d, x.data(), u.data(), climb::solver::Hessian::TipSpace, out);
        }
    });
    EXPECT_EQ(n, 0);
    EXPECT_GT(cvodes->last_num_steps(), 1) << "CVODES integrated";
}

TEST(NoAllocation, PlantStepsDoNotAllocate) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    for (const double tau : {0.0, 0.05}) {
        Plant plant(*m, PlantOptions{tau});
        plant.reset(m->x_nominal);
        std::vector<double> u(m->nu, 0.3);
        plant.advance(u.data(), 0.01);
        const long n = allocations_in([&] {
            for (int i = 0; i < 50; ++i) {
                u[i % m->nu] = -u[i % m->nu];
                plant.advance(u.data(), 0.01);
            }
        });
        EXPECT_EQ(n, 0) << "tau " << tau;
    }
}

}  // namespace
