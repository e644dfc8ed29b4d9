// The reference scenario of spec section 6 built in code, as the solver tests use it:
// the walls (WallHold arrays; every limb may use every hold; walls/grid.yaml and
// walls/random60.yaml hold exactly these holds, tests/test_wall_file.cpp checks it),
// and the reference climbing OCP at a sample state.
#pragma once

#include <random>
#include <vector>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"
#include "solver/ocp.h"

namespace climb::test_scenario {

using climb::solver::WallHold;

// 5 columns x in {-0.6, -0.3, 0, 0.3, 0.6}, rows y = 0, 0.3, ..., 3.9, all s = 0.8.
inline std::vector<WallHold> grid_wall() {
    std::vector<WallHold> wall;
    int id = 0;
    for (int j = 0; j < 14; ++j)
        for (double x : {-0.6, -0.3, 0.0, 0.3, 0.6}) wall.push_back({id++, x, 0.3 * j, 0.8, 15u});
    return wall;
}

// 60 holds uniform in [-0.8, 0.8] x [0, 4], stabilities uniform in [0.3, 1], seed 60.
inline std::vector<WallHold> random60_wall() {
    std::mt19937_64 rng(60);
    std::uniform_real_distribution<double> X(-0.8, 0.8), Y(0.0, 4.0), S(0.3, 1.0);
    std::vector<WallHold> wall;
    for (int i = 0; i < 60; ++i) {
        const double x = X(rng), y = Y(rng), s = S(rng);
        wall.push_back({i, x, y, s, 15u});
    }
    return wall;
}

// The reference OCP on the grid wall's 70 holds, every limb sees every hold, nonzero
// Qh and speed rewards, Sm = Smf = Su = 1: the sample problem on which the solvers
// are compared with one another (from the nominal pose).
inline climb::solver::Ocp climbing_ocp(const climb_model& m) {
    climb::solver::Ocp ocp = climb::solver::reference_ocp(m);
    for (int k = 0; k <= m.ntips; ++k) {
        ocp.p[m.p_qh + k] = 0.3 + 0.1 * k;
        ocp.p[m.p_sh + k] = 10.0;
    }
    for (int k = 0; k < m.ntips; ++k) ocp.p[m.p_sm + k] = ocp.p[m.p_smf + k] = 1.0;
    for (int i = 0; i < m.nu; ++i) ocp.p[m.p_su + i] = 1.0;
    for (double x : {-0.6, -0.3, 0.0, 0.3, 0.6})
        for (int j = 0; j < 14; ++j) ocp.holds.insert(ocp.holds.end(), {x, 0.3 * j, 0.8, 15.0});
    return ocp;
}

}  // namespace climb::test_scenario
