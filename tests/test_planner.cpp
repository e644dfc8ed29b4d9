// The reachability planner (solver/planner/, cli/plan_wall.*, cli/plan_cache.*):
// walls whose answer is known by hand, and the bundled walls it must solve or refuse.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "cli/moonboard_import.h"
#include "cli/plan_cache.h"
#include "cli/plan_wall.h"
#include "cli/run_climb.h"
#include "cli/start_check.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"
#include "solver/planner/reachability.h"
#include "solver/planner/stance_ik.h"
#include "solver/start_pose.h"

namespace {

using namespace climb::solver::planner;
using climb::solver::WallHold;

const climb_model& patent10() { return *climb_model_find("patent10"); }

climb::walls::Wall bundled(const std::string& name) {
    return climb::walls::load_wall(std::string(CLIMB_SOURCE_DIR) + "/walls/" + name + ".yaml");
}

// Limb masks of patent10: 0 right hand, 1 left hand, 2 right foot, 3 left foot.
constexpr unsigned RH = 1, LH = 2, RF = 4, LF = 8;

// Each limb has holds of its own (masks): the hands one each at 1.7 m, the feet
// a rung every `rung` metres from the floor (`rungs` of them each). The waist
// stays within 0.95 m (pelvis 0.1 + leg 0.8 + r_grasp) of a foot's hold, and a
// foot may only take a hold below the waist.
std::vector<WallHold> foot_rungs(double rung, int rungs) {
    std::vector<WallHold> w = {{0, 0.2, 1.7, 0.8, RH}, {1, -0.2, 1.7, 0.8, LH}};
    for (int i = 0; i < rungs; ++i) {
        w.push_back({10 + 2 * i, 0.15, rung * i, 0.8, RF});
        w.push_back({11 + 2 * i, -0.15, rung * i, 0.8, LF});
    }
    return w;
}

PlanOptions from_start(double goal) {
    PlanOptions o;
    o.goal_height = goal;
    o.start = {0, 1, 2, 3};  // indices: the hands, then both feet on the floor rung
    return o;
}

// One problem of the MoonBoard 2016 benchmark, imported from the dataset.
climb::walls::Wall moonboard(const std::string& id) {
    static const climb::walls::MoonboardImport imp =
        climb::walls::import_moonboard(std::string(CLIMB_MOONBOARD_DATA) + "/holds_moonboard2016.csv",
                                       std::string(CLIMB_MOONBOARD_DATA) + "/problems_moonboard2016.csv");
    for (const climb::walls::Wall& w : imp.walls)
        if (w.name == "moonboard_" + id) return w;
    throw std::runtime_error("no MoonBoard problem " + id);
}

PlanResult plan_with(const climb::walls::Wall& wall, bool match_hands, double foot_above) {
    const climb_model& m = *climb_model_find("patent10_board");
    climb::solver::ClimbOptions rules;
    rules.match_hands = match_hands;
    rules.foot_above = foot_above;
    return plan(m, climb::cli::solver_wall(wall), climb::cli::plan_options(wall, m, {}, rules));
}

}  // namespace

// Rungs 0, 0.6, 1.2 m, goal 1.6 m: the goal needs both feet above 1.6 - 0.95 m, so on
// the 1.2 m rung; a foot cannot skip the 0.6 m rung (1.2 m is above every waist the
// other foot on the floor allows), so exactly two moves per foot, alternating.
TEST(Planner, FootRungsNeedExactlyFourMoves) {
    const std::vector<WallHold> wall = foot_rungs(0.6, 3);
    const PlanResult r = plan(patent10(), wall, from_start(1.6));
    ASSERT_EQ(r.verdict, Verdict::Climbable);
    EXPECT_TRUE(r.start_feasible);
    EXPECT_EQ(r.moves, 4);
    ASSERT_EQ(r.sequence.size(), 4u);
    for (const PlanMove& m : r.sequence) EXPECT_TRUE(m.limb == 2 || m.limb == 3) << "the hands have nowhere to go";
    EXPECT_EQ(r.goal_stance, (std::vector<int>{0, 1, 14, 15}));
    EXPECT_GE(r.highest_waist, 1.6);
}

// The feet's second rung 0.97 m up: just above 0.95 m, the highest the waist can be
// while the other foot is on the floor, so no foot may take it. Refused.
TEST(Planner, RefusesAGapJustBeyondTheWaist) {
    std::vector<WallHold> wall = foot_rungs(0.97, 2);
    const PlanResult r = plan(patent10(), wall, from_start(1.05));
    EXPECT_TRUE(r.start_feasible);
    EXPECT_EQ(r.verdict, Verdict::Unclimbable);
    EXPECT_EQ(r.moves, -1);
    EXPECT_TRUE(r.sequence.empty());
    EXPECT_LT(r.highest_waist, 0.951);
    // The same rung at 0.5 m: one move per foot.
    wall = foot_rungs(0.5, 2);
    const PlanResult near = plan(patent10(), wall, from_start(1.05));
    ASSERT_EQ(near.verdict, Verdict::Climbable);
    EXPECT_EQ(near.moves, 2);
}

// The waist's raise finds (within about 3 cm) the highest waist of a stance whose
// bound is the legs' reach: moonboard_29901's start on patent10_board, the feet on
// the kickboard at (+-0.2, 0), the hands at (-0.2, 1.37) and (-0.6, 1.17). With the
// tips within the IK's dead zone (r_grasp / 2) of the feet's holds the hips are at
// most sqrt(1.025^2 - 0.2^2) = 1.005 m up, the waist 0.125 m above: 1.13 m. The
// raise before (a linear pull against a penalty, 60 iterations) stopped at 0.98 m,
// so no foot could take the freed start hold C5 at 1.17 m.
TEST(Planner, RaiseFindsTheHighestWaist) {
    const climb_model& m = *climb_model_find("patent10_board");
    StanceIk ik(m, StanceIkOptions{});
    const double targets[] = {-0.2, 1.37, -0.6, 1.17, 0.2, 0.0, -0.2, 0.0};
    const std::vector<double> all(m.ntips, 1.0);
    std::vector<double> x(m.x_nominal, m.x_nominal + m.nx);
    ASSERT_TRUE(ik.solve(targets, all.data(), x));
    const double y = ik.raise_waist(targets, x);
    EXPECT_TRUE(ik.holds(targets, all.data(), x));
    EXPECT_DOUBLE_EQ(y, x[m.nlinks + 1]);
    EXPECT_GT(y, 1.10);
    EXPECT_LT(y, 1.175) << "the tips' bound: a foot's hold + its path to the waist + r_grasp";
}

// A start low on the wall: both hands on one hold 0.57 m up, the feet on the floor
// (MoonBoard problem 133992's start on patent10_board). The pose exists with the
// waist well below the holds' centroid; the IK from the closed loop's fit and
// from the nominal pose over the centroid misses it.
TEST(Planner, LowStartHasAPose) {
    const std::vector<WallHold> wall = {{0, 0.2, 0.57, 0.8, 0xF}, {1, -0.2, 0.0, 0.5, RF | LF}, {2, 0.2, 0.0, 0.5, RF | LF}};
    PlanOptions o;
    o.start = {0, 0, 2, 1};
    o.finish = {0};
    const PlanResult r = plan(*climb_model_find("patent10_board"), wall, o);
    EXPECT_TRUE(r.start_feasible);
}

// Finish holds: the goal is a hand on one of them, not the waist's height.
TEST(Planner, FinishHoldIsAHandGoal) {
    std::vector<WallHold> wall = foot_rungs(0.6, 3);
    wall.push_back({99, 0.2, 1.75, 0.8, RH});
    PlanOptions o = from_start(10.0);  // a waist goal out of reach: only the finish counts
    o.finish = {static_cast<int>(wall.size()) - 1};
    const PlanResult r = plan(patent10(), wall, o);
    ASSERT_EQ(r.verdict, Verdict::Climbable);
    ASSERT_FALSE(r.sequence.empty());
    EXPECT_EQ(r.sequence.back().limb, 0);
    EXPECT_EQ(r.sequence.back().to, 99);
    // A foot on a finish hold does not finish.
    o.finish = {4};  // the right foot's 0.6 m rung (index 4: id 12)
    EXPECT_EQ(plan(patent10(), wall, o).verdict, Verdict::Unclimbable);
}

TEST(Planner, LadderWallIsClimbable) {
    const climb::walls::Wall w = bundled("ladder");
    const PlanResult r = climb::cli::plan_wall(w, patent10());
    ASSERT_EQ(r.verdict, Verdict::Climbable);
    EXPECT_GT(r.moves, 0);
    ASSERT_EQ(static_cast<int>(r.sequence.size()), r.moves);
    for (const PlanMove& m : r.sequence) {
        EXPECT_GT(w.find_hold(m.to)->y, w.find_hold(m.from)->y) << "upward only";
        EXPECT_TRUE(m.limb >= 0 && m.limb < 4);
    }
    EXPECT_GE(r.highest_waist, w.goal_height);
    // Deterministic: the same plan again.
    const PlanResult again = climb::cli::plan_wall(w, patent10());
    EXPECT_EQ(again.moves, r.moves);
    EXPECT_EQ(again.goal_stance, r.goal_stance);
    EXPECT_EQ(again.expanded, r.expanded);
}

TEST(Planner, TooSparseWallIsRefused) {
    const climb::walls::Wall w = bundled("too_sparse");
    const PlanResult r = climb::cli::plan_wall(w, patent10());
    EXPECT_EQ(r.verdict, Verdict::Unclimbable);
    EXPECT_LT(r.highest_waist, 1.5) << "nothing between 0.6 m and 3 m";
}

TEST(Planner, GridWallIsClimbable) {
    const PlanResult r = climb::cli::plan_wall(bundled("grid"), patent10());
    ASSERT_EQ(r.verdict, Verdict::Climbable);
    EXPECT_GE(r.moves, 6) << "each foot needs three moves of at most 0.95 m";
}

TEST(Planner, SearchLimitIsAVerdict) {
    climb::walls::Wall w = bundled("grid");
    PlanOptions o = climb::cli::plan_options(w, patent10());
    o.max_expanded = 3;
    const PlanResult r = plan(patent10(), climb::cli::solver_wall(w), o);
    EXPECT_EQ(r.verdict, Verdict::SearchLimit);
    EXPECT_EQ(r.expanded, 3);
    EXPECT_STREQ(verdict_name(r.verdict), "search_limit");
}

// The sweep's cache: one plan per wall hash and robot, the same from every thread.
TEST(Planner, CacheGivesEveryThreadTheSamePlan) {
    climb::cli::RunSpec spec;
    spec.wall = std::make_shared<const climb::walls::Wall>(bundled("ladder"));
    spec.wall_hash = climb::walls::wall_hash(*spec.wall);
    climb::cli::PlanCache cache;
    std::vector<climb::cli::PlanCell> cells(4);
    std::vector<std::thread> threads;
    for (int i = 0; i < 4; ++i) threads.emplace_back([&, i] { cells[i] = cache.get(spec); });
    for (auto& t : threads) t.join();
    const climb::cli::PlanCell direct = climb::cli::plan_cell(spec);
    for (const auto& c : cells) {
        EXPECT_EQ(c.verdict, "climbable");
        EXPECT_EQ(c.moves, direct.moves);
    }
    spec.robot = "no_such_robot";
    EXPECT_EQ(climb::cli::plan_cell(spec).verdict, "") << "not computed";
}

// The rules people climb by (ClimbOptions::match_hands, foot_above), in the planner as
// in the arbitration, on real problems whose answer changes with one of them:
// MoonBoard 127086 needs both hands on one hold at some point, 102018 a foot on a hold
// above the waist. Each rule opens its problem and nothing else changes the verdict.
TEST(Planner, MatchingHandsOpensAProblemThatNeedsIt) {
    const climb::walls::Wall wall = moonboard("127086");
    EXPECT_NE(plan_with(wall, false, 0.0).verdict, Verdict::Climbable);
    const PlanResult r = plan_with(wall, true, 0.0);
    ASSERT_EQ(r.verdict, Verdict::Climbable);
    // Some hand moves onto the hold the other hand holds at that moment.
    std::vector<int> stance = r.start_stance;
    bool matched = false;
    for (const PlanMove& mv : r.sequence) {
        const int other = mv.limb == 0 ? 1 : 0;
        if (mv.limb < 2 && stance[other] == mv.to) matched = true;
        stance[mv.limb] = mv.to;
    }
    EXPECT_TRUE(matched);
}

TEST(Planner, AFootAboveTheWaistOpensAProblemThatNeedsIt) {
    const climb::walls::Wall wall = moonboard("102018");
    EXPECT_NE(plan_with(wall, false, 0.0).verdict, Verdict::Climbable);
    EXPECT_NE(plan_with(wall, true, 0.0).verdict, Verdict::Climbable) << "matching alone does not";
    const PlanResult r = plan_with(wall, false, 0.3);
    ASSERT_EQ(r.verdict, Verdict::Climbable);
    EXPECT_GT(r.moves, 0);
}

namespace {

// A MoonBoard route set up for release = planned under the MoonBoard sweep's rules
// (matching, a foot up to foot_above above the waist, the guide well, 4 s in flight):
// its plan, which must be climbable, and the options with the planner's moves and poses.
struct PlannedRoute {
    climb::walls::Wall wall;
    std::vector<WallHold> holds;
    PlanResult plan;
    climb::solver::ClimbOptions o;
};

PlannedRoute planned_route(const std::string& id, const climb_model& m, double foot_above, double time_limit) {
    PlannedRoute r{moonboard(id), {}, {}, {}};
    r.o.match_hands = true;
    r.o.foot_above = foot_above;
    r.o.guide_step = 0.15;
    r.o.regrasp_timeout = 4.0;
    r.o.release = "planned";
    r.o.time_limit = time_limit;
    r.holds = climb::cli::solver_wall(r.wall);
    r.plan = climb::solver::planner::plan(m, r.holds, climb::cli::plan_options(r.wall, m, {}, r.o));
    r.o.planned_moves = climb::cli::planned_moves(r.plan, r.wall);
    r.o.start_holds = climb::cli::wall_start_holds(r.wall, m);
    r.o.finish_holds = climb::cli::wall_finish_holds(r.wall);
    return r;
}

}  // namespace

// release = planned: the closed loop takes the planner's holds in the planner's order
// (and its poses, pose_weight's default). On MoonBoard 185773 (6C+, 9 moves under
// matching and a foot up to 0.3 m above the waist) the NMPC carries the plan out to
// the finish, hold by hold, with the guide well drawing each limb across the 0.4-0.8 m gaps.
TEST(Planner, PlannedReleaseClimbsTheRouteItsPlanGives) {
    const climb_model& m = *climb_model_find("patent10_board");
    const PlannedRoute route = planned_route("185773", m, 0.3, 30.0);
    const PlanResult& plan = route.plan;
    ASSERT_EQ(plan.verdict, Verdict::Climbable);
    const climb::solver::ClimbResult r = climb::solver::climb(m, route.holds, route.o);
    EXPECT_TRUE(r.metrics.climbed) << r.status << ", best height " << r.metrics.best_height;
    EXPECT_GE(r.metrics.support_min, 2);
    EXPECT_EQ(r.metrics.downward_regrasps, 0);
    // The planner's holds, limb by limb, are taken in its order: each limb's planned
    // holds are a subsequence of the holds it was seen on (a tip that passes slowly
    // over another hold on its way is seen grasping it for a moment: the metrics
    // count it, the arbitration does not take it).
    for (int k = 0; k < m.ntips; ++k) {
        std::vector<int> planned = {plan.start_stance[k]};
        for (const PlanMove& mv : plan.sequence)
            if (mv.limb == k) planned.push_back(mv.to);
        std::size_t found = 0;
        for (int id : r.metrics.hold_sequence[k])
            if (found < planned.size() && id == planned[found]) ++found;
        EXPECT_EQ(found, planned.size()) << m.tip_names[k];
    }
}

// The planner's poses as the cost's reference (pose_weight): on MoonBoard 104439 (7A+,
// 11 moves under matching and a foot up to 0.5 m above the waist) the NMPC given only
// the planner's holds leaves the body crouched below the stances the planner raised it
// to and stops short of a hold the plan reaches from higher; pulled towards the
// planner's pose of each move it climbs the route to the finish hold, hold by hold.
TEST(Planner, PlannersPosesCarryARouteItsHoldsAloneDoNot) {
    const climb_model& m = *climb_model_find("patent10_board");
    PlannedRoute route = planned_route("104439", m, 0.5, 40.0);
    ASSERT_EQ(route.plan.verdict, Verdict::Climbable);
    climb::solver::ClimbOptions& o = route.o;
    ASSERT_EQ(o.planned_moves.size(), route.plan.sequence.size());
    for (const auto& mv : o.planned_moves) {
        ASSERT_EQ(mv.before.size(), static_cast<std::size_t>(m.nq));
        ASSERT_EQ(mv.reach.size(), static_cast<std::size_t>(m.nq));
    }
    o.start_pose = route.plan.start_pose;

    o.pose_weight = 0.0;
    const climb::solver::ClimbResult holds_only = climb::solver::climb(m, route.holds, o);
    EXPECT_FALSE(holds_only.metrics.climbed) << "best height " << holds_only.metrics.best_height;

    o.pose_weight = 0.5;
    const climb::solver::ClimbResult posed = climb::solver::climb(m, route.holds, o);
    EXPECT_TRUE(posed.metrics.climbed) << posed.status << ", best height " << posed.metrics.best_height;
    EXPECT_EQ(posed.start_off_holds, 0);
    EXPECT_GE(posed.metrics.support_min, 2);
    EXPECT_GE(posed.metrics.share_support_ge3, 0.85);
    EXPECT_EQ(posed.metrics.downward_regrasps, 0);
}

// The closed loop's start fit, local from the nominal pose, tries the planner's other
// seeds when it leaves a tip off its hold: MoonBoard 260849 (start 0.57 m up, the feet
// on the kickboard) left both feet about 0.2 m off their holds once lifted out of the
// floor; from a seed moved under the holds every tip is on its hold and no joint is
// in the floor.
TEST(Planner, StartFitTriesThePlannersSeeds) {
    const climb::walls::Wall wall = moonboard("260849");
    const climb_model& m = *climb_model_find("patent10_board");
    const climb::solver::StartPose s =
        climb::solver::fit_start_pose(m, climb::cli::solver_wall(wall), climb::cli::wall_start_holds(wall, m), true,
                                      climb::solver::WallBounds{0.0}, climb::solver::start_lift_weight);
    ASSERT_EQ(s.residuals.size(), 4u);
    for (double r : s.residuals) EXPECT_LE(r, 0.01);
    std::vector<double> points(2 * (m.nlinks + 1));
    m.link_points(s.x.data(), points.data());
    for (int i = 0; i <= m.nlinks; ++i) EXPECT_GE(points[2 * i + 1], -0.005) << "joint " << i;
}
