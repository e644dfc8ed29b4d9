// The release rules (solver/release/) on their own, one update at a time: what they
// write into the OCP (hold masks, the guide well) for a given measured state.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "reference_scenario.h"
#include "solver/climb_options.h"
#include "solver/ocp.h"
#include "solver/release/release_rule.h"
#include "solver/start_pose.h"

namespace {

using namespace climb::solver;
using climb::test_scenario::grid_wall;

struct RuleAtStart {
    const climb_model* m = climb_model_find("patent10");
    std::vector<WallHold> wall = grid_wall();
    ClimbOptions o;
    Ocp ocp;
    std::vector<double> x, tips, qh;

    explicit RuleAtStart(double guide_step) {
        o.guide_step = guide_step;
        ocp = reference_ocp(*m);
        for (const WallHold& h : wall) ocp.holds.insert(ocp.holds.end(), {h.x, h.y, h.s, static_cast<double>(h.mask)});
        x = fit_start_pose(*m, wall, {}, true).x;
        tips.resize(2 * m->ntips);
        m->tips(x.data(), tips.data());
        qh.assign(m->ntips + 1, 0.0);
    }
};

// With guide_step, the limb that lets go gets one more well in the OCP, for it alone:
// guide_step from its tip on the way to the nearest hold its field offers (0.3 m off on
// the grid, beyond the reach of that hold's own 0.1 m well); without, no extra hold.
TEST(ArbitratedRelease, GuideWellLiesGuideStepTowardsTheNearestOfferedHold) {
    RuleAtStart s(0.1);
    ASSERT_NE(s.m, nullptr);
    const auto rule = make_release_rule("arbitrated", *s.m, s.wall, s.o);
    rule->start({0.0, s.x.data(), s.tips.data(), s.qh.data()}, s.ocp);
    ASSERT_EQ(s.ocp.n_holds(), static_cast<int>(s.wall.size()) + 1);
    // Every Qh equal: the lowest tip lets go (a foot), from the start on.
    rule->update({0.01, s.x.data(), s.tips.data(), s.qh.data()}, s.ocp);
    const int k = rule->flying();
    ASSERT_GE(k, 2) << "a foot";
    const double* g = &s.ocp.holds[s.wall.size() * CLIMB_HOLD_STRIDE];
    EXPECT_EQ(static_cast<unsigned>(g[3]), 1u << k) << "the guide is the moving limb's only";
    const double tx = s.tips[2 * k], ty = s.tips[2 * k + 1];
    EXPECT_NEAR(std::hypot(g[0] - tx, g[1] - ty), s.o.guide_step, 1e-12);
    // On the segment from the tip to the nearest hold in the limb's field.
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < s.wall.size(); ++j) {
        if (!((static_cast<unsigned>(s.ocp.holds[j * CLIMB_HOLD_STRIDE + 3]) >> k) & 1u)) continue;
        const double d = std::hypot(s.wall[j].x - tx, s.wall[j].y - ty);
        if (d < best) best = d, nearest = static_cast<int>(j);
    }
    ASSERT_GE(nearest, 0);
    EXPECT_GT(best, s.o.guide_step);
    const double f = s.o.guide_step / best;
    EXPECT_NEAR(g[0], tx + f * (s.wall[nearest].x - tx), 1e-12);
    EXPECT_NEAR(g[1], ty + f * (s.wall[nearest].y - ty), 1e-12);
    EXPECT_EQ(g[2], s.wall[nearest].s);

    RuleAtStart off(0.0);
    const auto plain = make_release_rule("arbitrated", *off.m, off.wall, off.o);
    plain->start({0.0, off.x.data(), off.tips.data(), off.qh.data()}, off.ocp);
    EXPECT_EQ(off.ocp.n_holds(), static_cast<int>(off.wall.size()));
}

// A small wall of one stance for patent10 (0 right hand, 1 left hand, 2 right foot,
// 3 left foot) plus `extra`, the rule started on it with limb `k`'s Qh the largest:
// which limb it lets go, and whether hold `j` is in that limb's field.
struct OneStance {
    const climb_model* m = climb_model_find("patent10");
    std::vector<WallHold> wall;
    ClimbOptions o;
    Ocp ocp;
    std::vector<double> x, tips, qh;
    std::unique_ptr<ReleaseRule> rule;

    OneStance(std::vector<WallHold> holds, const ClimbOptions& opts, int k) : wall(std::move(holds)), o(opts) {
        ocp = reference_ocp(*m);
        for (const WallHold& h : wall) ocp.holds.insert(ocp.holds.end(), {h.x, h.y, h.s, static_cast<double>(h.mask)});
        x = fit_start_pose(*m, wall, {0, 1, 2, 3}, true).x;
        tips.resize(2 * m->ntips);
        m->tips(x.data(), tips.data());
        qh.assign(m->ntips + 1, 0.0);
        qh[k] = 1.0;
        rule = make_release_rule("arbitrated", *m, wall, o);
        rule->start({0.0, x.data(), tips.data(), qh.data()}, ocp);
    }
    bool offered(int k, int j) const { return (static_cast<unsigned>(ocp.holds[j * CLIMB_HOLD_STRIDE + 3]) >> k) & 1u; }
};

constexpr unsigned kRH = 1, kLH = 2, kFeet = 12;

// match_hands: the right hand, lower than the left, may take the left hand's hold
// (people match); without it that hold is the left hand's alone and the right hand,
// with nowhere else to go, is not let go. A foot never takes a hand's hold this way.
TEST(ArbitratedRelease, MatchingOffersAHandTheOtherHandsHold) {
    const std::vector<WallHold> wall = {{0, 0.15, 1.25, 0.8, kRH | kLH}, {1, -0.1, 1.45, 0.8, kRH | kLH},
                                        {2, 0.15, 0.0, 0.8, kFeet}, {3, -0.15, 0.0, 0.8, kFeet}};
    ClimbOptions o;
    OneStance plain(wall, o, 0);
    EXPECT_EQ(plain.rule->flying(), -1);
    EXPECT_FALSE(plain.offered(0, 1));
    o.match_hands = true;
    OneStance match(wall, o, 0);
    EXPECT_EQ(match.rule->flying(), 0);
    EXPECT_TRUE(match.offered(0, 1));
    EXPECT_TRUE(match.offered(1, 1)) << "the left hand keeps its hold";
}

// foot_above: a foot may take a hold up to that far above the waist (a high step);
// by default only holds below the waist.
TEST(ArbitratedRelease, FootAboveOffersAFootAHoldAboveTheWaist) {
    std::vector<WallHold> wall = {{0, 0.2, 1.7, 0.8, kRH}, {1, -0.2, 1.7, 0.8, kLH},
                                  {2, 0.15, 0.0, 0.8, kFeet}, {3, -0.15, 0.0, 0.8, kFeet}};
    ClimbOptions o;
    const double waist = OneStance(wall, o, 2).x[climb_model_find("patent10")->nlinks + 1];
    wall.push_back({4, 0.15, waist + 0.1, 0.8, kFeet});
    OneStance plain(wall, o, 2);
    EXPECT_EQ(plain.rule->flying(), -1);
    EXPECT_FALSE(plain.offered(2, 4));
    o.foot_above = 0.2;
    OneStance high(wall, o, 2);
    EXPECT_EQ(high.rule->flying(), 2);
    EXPECT_TRUE(high.offered(2, 4));
}

// lookahead: of the holds a moving hand may take, its field offers only those the
// fewest moves from the goal: here the finish hold itself (0 moves) and not the hold
// beside it (one move more); without lookahead both.
TEST(ArbitratedRelease, LookaheadOffersOnlyTheHoldsNearestTheGoal) {
    const std::vector<WallHold> wall = {{0, 0.15, 1.25, 0.8, kRH}, {1, -0.15, 1.25, 0.8, kLH},
                                        {2, 0.15, 0.0, 0.8, kFeet}, {3, -0.15, 0.0, 0.8, kFeet},
                                        {4, 0.45, 1.35, 0.8, kRH}, {5, 0.2, 1.4, 0.8, kRH}};
    ClimbOptions o;
    o.finish_holds = {5};
    OneStance plain(wall, o, 0);
    ASSERT_EQ(plain.rule->flying(), 0);
    EXPECT_TRUE(plain.offered(0, 4));
    EXPECT_TRUE(plain.offered(0, 5));
    o.lookahead = true;
    OneStance ahead(wall, o, 0);
    ASSERT_EQ(ahead.rule->flying(), 0);
    EXPECT_FALSE(ahead.offered(0, 4));
    EXPECT_TRUE(ahead.offered(0, 5));
}

}  // namespace

// release = planned follows the plan's moves; without any (the planner found no plan:
// an unclimbable wall) it is the arbitration, choosing holds itself, rather than a
// robot standing on its start holds for the whole time limit. With a plan, the first
// update lets the plan's first limb go, towards its hold alone (and writes the pose).
TEST(PlannedRelease, WithoutAPlanItIsTheArbitration) {
    RuleAtStart s(0.0);
    ASSERT_NE(s.m, nullptr);
    EXPECT_STREQ(make_release_rule("planned", *s.m, s.wall, s.o)->name(), "arbitrated");
    s.o.planned_moves.push_back({2, 8, {}, {}});  // right foot to hold 8
    const auto rule = make_release_rule("planned", *s.m, s.wall, s.o);
    EXPECT_STREQ(rule->name(), "planned");
    rule->start({0.0, s.x.data(), s.tips.data(), s.qh.data()}, s.ocp);
    EXPECT_EQ(rule->flying(), 2);
    for (int j = 0; j < static_cast<int>(s.wall.size()); ++j) {
        const unsigned mask = static_cast<unsigned>(s.ocp.holds[j * CLIMB_HOLD_STRIDE + 3]);
        EXPECT_EQ((mask >> 2) & 1u, j == 8 ? 1u : 0u) << "hold " << j;
    }
}
