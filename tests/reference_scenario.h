// The reference scenario of docs/method.md §6 built in code, as the solver tests use it:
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

// walls/moonboard_29901.yaml (MoonBoard 2016 problem 29901, Font 6C): a real route,
// 0.4-0.8 m between holds; kickboard footholds for the feet only (mask 12), hands
// start on 13 and 12, feet on 3 and 2 (indices = ids); goal 3.37 m.
inline std::vector<WallHold> moonboard_29901_wall() {
    std::vector<WallHold> wall;
    int id = 0;
    for (double y : {0.0, 0.2})
        for (double x : {-1.0, -0.6, -0.2, 0.2, 0.6, 1.0}) wall.push_back({id++, x, y, 0.5, 12u});
    const double route[][3] = {{-0.6, 1.17, 0.6}, {-0.2, 1.37, 0.5}, {-0.2, 1.77, 0.9}, {0.6, 2.17, 0.7}, {0.4, 2.57, 0.5},
                               {0.6, 2.97, 0.6},  {-0.2, 2.97, 0.5}, {-0.2, 3.37, 0.5}, {-1.0, 3.77, 0.6}};
    for (const auto& h : route) wall.push_back({id++, h[0], h[1], h[2], 15u});
    return wall;
}
inline const std::vector<int> kMoonboard29901Start = {13, 12, 3, 2};
inline constexpr double kMoonboard29901Goal = 3.37;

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
