// The CVODE plant (solver/plant.h) against closed forms: for tau = 0 the generated exact
// step x + dt u of the kinematic robot (and the lag robot's own closed-form flow); for
// tau > 0 the first-order lag, v(t) = u + (v0 - u) e^{-t/tau},
// q(t) = q0 + u t + (v0 - u) tau (1 - e^{-t/tau}), chained over advances with changing u.
#include "solver/plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using climb::solver::Plant;
using climb::solver::PlantOptions;

const climb_model& robot(const char* name) {
    const climb_model* m = climb_model_find(name);
    if (!m) throw std::runtime_error(std::string("no generated robot ") + name);
    return *m;
}

std::vector<double> random_state(const climb_model& m, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-0.3, 0.3);
    std::vector<double> x(m.x_nominal, m.x_nominal + m.nx);
    for (int i = 0; i < m.nq; ++i) x[i] += d(rng);
    for (int i = m.nq; i < m.nx; ++i) x[i] = 3 * d(rng);  // a lag model's speeds
    return x;
}

std::vector<double> random_input(const climb_model& m, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-2.0, 2.0);
    std::vector<double> u(m.nu);
    for (double& ui : u) ui = d(rng);
    return u;
}

double max_abs_diff(const double* a, const double* b, int n) {
    double e = 0.0;
    for (int i = 0; i < n; ++i) e = std::max(e, std::abs(a[i] - b[i]));
    return e;
}

// The analytic lag over t from (q0, v0) with u held: overwrites q and v.
void lag_flow(double tau, const std::vector<double>& u, double t, std::vector<double>& q, std::vector<double>& v) {
    const double E = std::exp(-t / tau);
    for (std::size_t i = 0; i < q.size(); ++i) {
        const double dv = v[i] - u[i];
        q[i] += u[i] * t + dv * tau * (1.0 - E);
        v[i] = u[i] + dv * E;
    }
}

TEST(Plant, Tau0EqualsExactStep) {
    const climb_model& m = robot("patent10");
    ASSERT_EQ(m.dynamics, CLIMB_DYNAMICS_KINEMATIC);
    Plant plant(m, PlantOptions{});
    std::mt19937 rng(7);
    const double dts[] = {0.01, 0.05, 0.2};
    std::vector<double> xs(m.nx);
    for (int trial = 0; trial < 6; ++trial) {
        const std::vector<double> x0 = random_state(m, rng);
        const std::vector<double> u = random_input(m, rng);
        const double dt = dts[trial % 3];
        plant.reset(x0.data());
        plant.advance(u.data(), dt);
        m.step(x0.data(), u.data(), dt, xs.data());
        EXPECT_LT(max_abs_diff(plant.state(), xs.data(), m.nx), 1e-9) << "trial " << trial << " dt " << dt;
        EXPECT_LT(max_abs_diff(plant.speeds(), u.data(), m.nq), 1e-15) << "speeds = u for tau = 0";
        EXPECT_GT(plant.steps(), 0);
    }
    // Consecutive advances with a changing input against the chained exact step.
    std::vector<double> x = random_state(m, rng);
    plant.reset(x.data());
    for (int k = 0; k < 8; ++k) {
        const std::vector<double> u = random_input(m, rng);
        const double dt = dts[k % 3];
        plant.advance(u.data(), dt);
        m.step(x.data(), u.data(), dt, xs.data());
        x = xs;
        EXPECT_LT(max_abs_diff(plant.state(), x.data(), m.nx), 1e-9) << "advance " << k;
    }
}

TEST(Plant, LagMatchesAnalyticSolutionAcrossAdvances) {
    const climb_model& m = robot("patent10");
    const int nq = m.nq;
    ASSERT_EQ(m.nx, nq);
    // tau from much shorter than dt (stiff) to much longer; dt as in the closed loop and larger.
    const double taus[] = {0.002, 0.05, 0.5};
    const double dts[] = {0.01, 0.05, 0.013, 0.1, 0.01, 0.05};
    std::mt19937 rng(11);
    for (double tau : taus) {
        PlantOptions o;
        o.tau = tau;
        Plant plant(m, o);
        std::vector<double> q = random_state(m, rng), v(nq, 0.0);
        plant.reset(q.data());
        double max_err_q = 0.0, max_err_v = 0.0;
        for (int k = 0; k < 6; ++k) {
            const std::vector<double> u = random_input(m, rng);
            plant.advance(u.data(), dts[k]);
            lag_flow(tau, u, dts[k], q, v);
            max_err_q = std::max(max_err_q, max_abs_diff(plant.state(), q.data(), nq));
            max_err_v = std::max(max_err_v, max_abs_diff(plant.speeds(), v.data(), nq));
            // The lag really acts: the actual speed is not the command (unless fully settled).
            if (tau >= 0.05) {
                EXPECT_GT(max_abs_diff(plant.speeds(), u.data(), nq), 1e-3);
            }
        }
        EXPECT_LT(max_err_q, 1e-8) << "tau " << tau;
        EXPECT_LT(max_err_v, 1e-8) << "tau " << tau;
    }
}

// A wrong Jacobian does not change the result (Newton still converges), only the work: with
// tau 500x shorter than dt, a sign error in the lag block or a zero block was measured at
// 5800-20000 steps per advance, the correct Jacobian (or CVODE's difference quotients) at ~250.
TEST(Plant, StiffLagTakesFewSteps) {
    const climb_model& m = robot("patent10");
    PlantOptions o;
    o.tau = 1e-4;
    Plant plant(m, o);
    std::mt19937 rng(13);
    std::vector<double> q = random_state(m, rng), v(m.nq, 0.0);
    plant.reset(q.data());
    for (int k = 0; k < 3; ++k) {
        const std::vector<double> u = random_input(m, rng);
        plant.advance(u.data(), 0.05);
        lag_flow(o.tau, u, 0.05, q, v);
        EXPECT_LT(plant.steps(), 600) << k;
        EXPECT_LT(max_abs_diff(plant.state(), q.data(), m.nq), 1e-8) << k;
        EXPECT_LT(max_abs_diff(plant.speeds(), v.data(), m.nq), 1e-8) << k;
    }
}

TEST(Plant, ResetClearsSpeeds) {
    const climb_model& m = robot("patent10");
    const int nq = m.nq;
    PlantOptions o;
    o.tau = 0.05;
    Plant plant(m, o);
    std::mt19937 rng(3);
    std::vector<double> x0 = random_state(m, rng);
    plant.reset(x0.data());
    std::vector<double> u = random_input(m, rng);
    plant.advance(u.data(), 0.05);
    double vmax = 0.0;
    for (int i = 0; i < nq; ++i) vmax = std::max(vmax, std::abs(plant.speeds()[i]));
    ASSERT_GT(vmax, 0.1);

    plant.reset(x0.data());
    EXPECT_EQ(plant.steps(), 0);
    for (int i = 0; i < m.nx; ++i) EXPECT_EQ(plant.state()[i], x0[i]);
    for (int i = 0; i < nq; ++i) EXPECT_EQ(plant.speeds()[i], 0.0) << i;
    // ... and the next advance starts from rest.
    std::vector<double> q = x0, v(nq, 0.0);
    plant.advance(u.data(), 0.03);
    lag_flow(o.tau, u, 0.03, q, v);
    EXPECT_LT(max_abs_diff(plant.state(), q.data(), nq), 1e-8);
    EXPECT_LT(max_abs_diff(plant.speeds(), v.data(), nq), 1e-8);

    // tau = 0: no input held after a reset.
    Plant direct(m, PlantOptions{});
    direct.advance(u.data(), 0.01);
    direct.reset(x0.data());
    for (int i = 0; i < nq; ++i) EXPECT_EQ(direct.speeds()[i], 0.0) << i;
}

// tau = 0 on the lag robot: the plant is that model, x = [q, v], whose flow is the same closed form.
TEST(Plant, Tau0OnLagModelIsItsOwnFlow) {
    const climb_model& m = robot("patent10_lag");
    ASSERT_EQ(m.dynamics, CLIMB_DYNAMICS_ACTUATOR_LAG);
    const int nq = m.nq;
    ASSERT_EQ(m.nx, 2 * nq);
    // The model's tau, read off its dynamics: vdot = (u - v) / tau at v = 0, u = 1.
    std::vector<double> z(m.nx, 0.0), one(m.nu, 1.0), xd(m.nx);
    m.dyn(z.data(), one.data(), xd.data());
    const double tau = 1.0 / xd[nq];

    Plant plant(m, PlantOptions{});
    std::mt19937 rng(5);
    const std::vector<double> x0 = random_state(m, rng);
    plant.reset(x0.data());
    std::vector<double> q(x0.begin(), x0.begin() + nq), v(x0.begin() + nq, x0.end());
    for (int k = 0; k < 4; ++k) {
        const std::vector<double> u = random_input(m, rng);
        plant.advance(u.data(), 0.05);
        lag_flow(tau, u, 0.05, q, v);
        EXPECT_LT(max_abs_diff(plant.state(), q.data(), nq), 1e-8) << k;
        EXPECT_LT(max_abs_diff(plant.state() + nq, v.data(), nq), 1e-8) << k;
        EXPECT_LT(max_abs_diff(plant.speeds(), v.data(), nq), 1e-8) << "speeds = the model's speed states";
    }
}

TEST(Plant, LagOnNonKinematicModelThrows) {
    PlantOptions o;
    o.tau = 0.05;
    EXPECT_THROW(Plant(robot("patent10_lag"), o), std::invalid_argument);
    EXPECT_NO_THROW(Plant(robot("patent10_lag"), PlantOptions{}));
    EXPECT_NO_THROW(Plant(robot("patent10"), o));
}

TEST(Plant, RejectsBadArguments) {
    const climb_model& m = robot("patent10");
    PlantOptions o;
    o.tau = -0.1;
    EXPECT_THROW(Plant(m, o), std::invalid_argument);
    o.tau = NAN;
    EXPECT_THROW(Plant(m, o), std::invalid_argument);
    o = PlantOptions{};
    o.rtol = 0.0;
    EXPECT_THROW(Plant(m, o), std::invalid_argument);

    Plant plant(m, PlantOptions{});
    std::vector<double> u(m.nu, 0.5);
    EXPECT_THROW(plant.advance(u.data(), 0.0), std::invalid_argument);
    EXPECT_THROW(plant.advance(u.data(), -0.01), std::invalid_argument);
    u[3] = NAN;
    EXPECT_THROW(plant.advance(u.data(), 0.01), std::invalid_argument);
}

// A CVODE failure surfaces as std::runtime_error naming CVODE's flag: tolerances below the
// unit roundoff make CVode return CV_TOO_MUCH_ACC.
TEST(Plant, CvodeFailureThrowsWithFlagName) {
    const climb_model& m = robot("patent10");
    PlantOptions o;
    o.rtol = 1e-20;
    o.atol = 1e-30;
    Plant plant(m, o);
    std::vector<double> u(m.nu, 0.5);
    try {
        plant.advance(u.data(), 0.01);
        FAIL() << "expected std::runtime_error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_ACC"), std::string::npos) << e.what();
    }
    Plant ok(m, PlantOptions{});
    EXPECT_NO_THROW(ok.advance(u.data(), 0.01));
}

}  // namespace
