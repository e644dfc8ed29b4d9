// Climb metrics (docs/method.md §5) on hand-built histories with known answers.
#include "solver/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace {

using climb::solver::climb_metrics;
using climb::solver::ClimbMetrics;
using climb::solver::ClimbSample;
using climb::solver::HoldPoint;
using climb::solver::MetricsOptions;
using climb::solver::quantile_linear;
using climb::solver::solve_time_stats;
using climb::solver::SolveTimeStats;

constexpr double kDt = 0.01;
constexpr double kFar = 100.0;  // a coordinate far from every hold

// n samples at t = i * kDt; tip positions and waist height from callbacks.
std::vector<ClimbSample> history(int n, int ntips,
                                 const std::function<std::pair<double, double>(int i, int k)>& tip,
                                 const std::function<double(int i)>& waist = [](int) { return 0.0; }) {
  std::vector<ClimbSample> s(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& si = s[static_cast<std::size_t>(i)];
    si.t = i * kDt;
    si.waist_y = waist(i);
    for (int k = 0; k < ntips; ++k) {
      const auto p = tip(i, k);
      si.tip_xy.push_back(p.first);
      si.tip_xy.push_back(p.second);
    }
  }
  return s;
}

std::pair<double, double> at(const HoldPoint& h) { return {h.x, h.y}; }
std::pair<double, double> away() { return {kFar, kFar}; }

TEST(ClimbMetrics, SingleLimbMovesFromHoldAToHoldB) {
  const HoldPoint A{7, 0.0, 0.0}, B{12, 0.0, 0.3};
  const std::vector<HoldPoint> holds{A, {3, 0.3, 0.0}, B};
  // At A for samples 0..49, in flight 50..99, at B (within r_grasp) 100..199.
  const auto s = history(200, 1, [&](int i, int) {
    if (i < 50) return at(A);
    if (i < 100) return std::pair<double, double>{0.15, 0.15};
    return std::pair<double, double>{B.x + 0.03, B.y - 0.03};
  });
  const ClimbMetrics m = climb_metrics(s, holds, 1, MetricsOptions{});
  ASSERT_EQ(m.grasps.size(), 2u);
  EXPECT_EQ(m.grasps[0].limb, 0);
  EXPECT_EQ(m.grasps[0].hold, 7);
  EXPECT_NEAR(m.grasps[0].start, 0.0, 1e-12);
  EXPECT_NEAR(m.grasps[0].end, 0.5, 1e-12);
  EXPECT_EQ(m.grasps[1].hold, 12);
  EXPECT_NEAR(m.grasps[1].start, 1.0, 1e-12);
  EXPECT_NEAR(m.grasps[1].end, 2.0, 1e-12);  // last sample 1.99 + previous period
  ASSERT_EQ(m.hold_sequence.size(), 1u);
  EXPECT_EQ(m.hold_sequence[0], (std::vector<int>{7, 12}));
  EXPECT_EQ(m.downward_regrasps, 0);
  EXPECT_NEAR(m.duration, 2.0, 1e-12);
  EXPECT_EQ(m.support_min, 0);
  EXPECT_EQ(m.max_limbs_in_flight, 1);
  EXPECT_EQ(m.share_support_ge2, 0.0);
}

TEST(ClimbMetrics, TooShortTouchIsNotAGrasp) {
  const HoldPoint A{1, 0.0, 0.0}, B{2, 0.0, 0.3}, C{3, 0.0, 0.6};
  // A touched for 5 samples (0.05 s), B held 9 samples (0.09 s), C held exactly 10 (0.1 s).
  const auto s = history(60, 1, [&](int i, int) {
    if (i < 5) return at(A);
    if (i >= 10 && i < 19) return at(B);
    if (i >= 30 && i < 40) return at(C);
    return away();
  });
  const ClimbMetrics m = climb_metrics(s, {A, B, C}, 1, MetricsOptions{});
  ASSERT_EQ(m.grasps.size(), 1u);
  EXPECT_EQ(m.grasps[0].hold, 3);
  EXPECT_NEAR(m.grasps[0].end - m.grasps[0].start, 0.1, 1e-12);
  EXPECT_EQ(m.hold_sequence[0], (std::vector<int>{3}));

  MetricsOptions shorter;
  shorter.t_grasp_min = 0.05;
  const ClimbMetrics m2 = climb_metrics(s, {A, B, C}, 1, shorter);
  EXPECT_EQ(m2.hold_sequence[0], (std::vector<int>{1, 2, 3}));
}

TEST(ClimbMetrics, TwoHoldsWithinReachChooseTheNearest) {
  const HoldPoint H1{1, 0.0, 0.0}, H2{2, 0.04, 0.0};
  // 0..19 at x = 0.01 (nearer H1), 20..39 at x = 0.03 (nearer H2), 40..59 at x = 0.02 (tie).
  const auto s = history(60, 1, [&](int i, int) {
    const double x = i < 20 ? 0.01 : (i < 40 ? 0.03 : 0.02);
    return std::pair<double, double>{x, 0.0};
  });
  const ClimbMetrics m = climb_metrics(s, {H1, H2}, 1, MetricsOptions{});
  // A holding tip moves only to a strictly nearer hold: at the tie it stays on H2,
  // whichever is listed first, and samples 20..59 are one interval on H2.
  EXPECT_EQ(m.hold_sequence[0], (std::vector<int>{1, 2}));
  ASSERT_EQ(m.grasps.size(), 2u);
  EXPECT_NEAR(m.grasps[1].start, 0.2, 1e-12);
  EXPECT_NEAR(m.grasps[1].end, 0.6, 1e-12);
  const ClimbMetrics swapped = climb_metrics(s, {H2, H1}, 1, MetricsOptions{});
  EXPECT_EQ(swapped.hold_sequence[0], (std::vector<int>{1, 2}));
  // A tip that starts holding at a tie takes the hold listed first.
  const auto tie = history(20, 1, [&](int, int) { return std::pair<double, double>{0.02, 0.0}; });
  EXPECT_EQ(climb_metrics(tie, {H1, H2}, 1, MetricsOptions{}).hold_sequence[0], std::vector<int>{1});
  EXPECT_EQ(climb_metrics(tie, {H2, H1}, 1, MetricsOptions{}).hold_sequence[0], std::vector<int>{2});
}

TEST(ClimbMetrics, GraspRadiusBoundaryIsIncluded) {
  const HoldPoint H{5, 0.0, 0.0};
  MetricsOptions o;
  o.r_grasp = 5.0;  // a 3-4-5 triangle, exact in floating point
  const auto on = history(20, 1, [](int, int) { return std::pair<double, double>{3.0, 4.0}; });
  EXPECT_EQ(climb_metrics(on, {H}, 1, o).hold_sequence[0], (std::vector<int>{5}));
  const auto off = history(20, 1, [](int, int) { return std::pair<double, double>{3.0, 4.0001}; });
  EXPECT_TRUE(climb_metrics(off, {H}, 1, o).grasps.empty());
}

std::vector<HoldPoint> four_holds() {
  return {{0, -0.3, 1.2}, {1, 0.3, 1.2}, {2, -0.3, 0.0}, {3, 0.3, 0.0}};
}

TEST(ClimbMetrics, SupportWithOneLimbInFlight30Percent) {
  const auto holds = four_holds();
  // Limb 2 lets go for samples 30..59 of 100 (30 % of the time).
  const auto s = history(100, 4, [&](int i, int k) {
    if (k == 2 && i >= 30 && i < 60) return away();
    return at(holds[static_cast<std::size_t>(k)]);
  });
  const ClimbMetrics m = climb_metrics(s, holds, 4, MetricsOptions{});
  EXPECT_EQ(m.support_min, 3);
  EXPECT_EQ(m.share_support_ge3, 1.0);
  EXPECT_EQ(m.share_support_ge2, 1.0);
  EXPECT_EQ(m.max_limbs_in_flight, 1);
  // Limb 2 grasps its hold twice; grasps sorted by (start, limb).
  ASSERT_EQ(m.grasps.size(), 5u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(m.grasps[static_cast<std::size_t>(k)].limb, k);
  EXPECT_EQ(m.grasps[4].limb, 2);
  EXPECT_NEAR(m.grasps[4].start, 0.6, 1e-12);
  EXPECT_EQ(m.hold_sequence[2], (std::vector<int>{2, 2}));
  EXPECT_EQ(m.downward_regrasps, 0);
}

TEST(ClimbMetrics, SupportWithTwoLimbsInFlightTogether) {
  const auto holds = four_holds();
  // Limbs 0 and 1 let go together for samples 20..49 of 100.
  const auto s = history(100, 4, [&](int i, int k) {
    if (k <= 1 && i >= 20 && i < 50) return away();
    return at(holds[static_cast<std::size_t>(k)]);
  });
  const ClimbMetrics m = climb_metrics(s, holds, 4, MetricsOptions{});
  EXPECT_EQ(m.support_min, 2);
  EXPECT_NEAR(m.share_support_ge3, 0.7, 1e-12);
  EXPECT_EQ(m.share_support_ge2, 1.0);
  EXPECT_EQ(m.max_limbs_in_flight, 2);
}

TEST(ClimbMetrics, SupportSharesAreTimeWeighted) {
  const std::vector<HoldPoint> holds{{0, 0.0, 0.0}, {1, 1.0, 0.0}};
  // Times 0, 1, 3 -> periods 1, 2, 2 (the last takes the previous one). Support 2, 1, 2.
  std::vector<ClimbSample> s{{0.0, {0.0, 0.0, 1.0, 0.0}, 0.0},
                             {1.0, {0.0, 0.0, kFar, kFar}, 0.0},
                             {3.0, {0.0, 0.0, 1.0, 0.0}, 0.0}};
  const ClimbMetrics m = climb_metrics(s, holds, 2, MetricsOptions{});
  EXPECT_NEAR(m.duration, 5.0, 1e-12);
  EXPECT_NEAR(m.share_support_ge2, 0.6, 1e-12);
  EXPECT_EQ(m.share_support_ge3, 0.0);
  EXPECT_EQ(m.support_min, 1);
  EXPECT_EQ(m.hold_sequence[0], (std::vector<int>{0}));
  EXPECT_EQ(m.hold_sequence[1], (std::vector<int>{1, 1}));
  ASSERT_EQ(m.grasps.size(), 3u);
  EXPECT_EQ(m.grasps[2].limb, 1);
  EXPECT_EQ(m.grasps[2].start, 3.0);
  EXPECT_EQ(m.grasps[2].end, 5.0);
}

TEST(ClimbMetrics, DownwardRegraspIsCounted) {
  const HoldPoint low{1, 0.0, 0.3}, mid{2, 0.0, 0.6}, high{3, 0.0, 0.9}, mid_side{4, 0.3, 0.6};
  const std::vector<HoldPoint> holds{low, mid, high, mid_side};
  // Limb 0: mid -> low (down) -> high.  Limb 1: mid -> mid_side (same height, not down)
  // -> touch on high (too short, ignored) -> low (down from mid_side).
  const auto s = history(100, 2, [&](int i, int k) {
    if (k == 0) {
      if (i < 20) return at(mid);
      if (i >= 30 && i < 50) return at(low);
      if (i >= 60) return at(high);
      return away();
    }
    if (i < 20) return at(mid);
    if (i >= 30 && i < 50) return at(mid_side);
    if (i >= 55 && i < 58) return at(high);
    if (i >= 70) return at(low);
    return away();
  });
  const ClimbMetrics m = climb_metrics(s, holds, 2, MetricsOptions{});
  EXPECT_EQ(m.hold_sequence[0], (std::vector<int>{2, 1, 3}));
  EXPECT_EQ(m.hold_sequence[1], (std::vector<int>{2, 4, 1}));
  EXPECT_EQ(m.downward_regrasps, 2);
}

TEST(ClimbMetrics, SlidingToALowerNeighbourWithoutLettingGoIsNotARegrasp) {
  // Two holds 6 cm apart: a tip that slides from the upper to the lower one stays
  // within r_grasp of one of them throughout, so it never let go; the same move with
  // a sample in between that holds nothing is a downward regrasp.
  const HoldPoint upper{1, 0.0, 0.80}, lower{2, -0.06, 0.78};
  const std::vector<HoldPoint> holds{upper, lower};
  const auto slide = history(60, 1, [&](int i, int) {
    if (i < 20) return at(upper);
    if (i < 25) return std::pair<double, double>{-0.02, 0.795};  // still within 5 cm of upper
    return at(lower);
  });
  const ClimbMetrics m = climb_metrics(slide, holds, 1, MetricsOptions{});
  EXPECT_EQ(m.hold_sequence[0], (std::vector<int>{1, 2}));
  EXPECT_EQ(m.downward_regrasps, 0);

  const auto release = history(60, 1, [&](int i, int) {
    if (i < 20) return at(upper);
    if (i < 25) return away();
    return at(lower);
  });
  const ClimbMetrics r = climb_metrics(release, holds, 1, MetricsOptions{});
  EXPECT_EQ(r.hold_sequence[0], (std::vector<int>{1, 2}));
  EXPECT_EQ(r.downward_regrasps, 1);
}

// Hysteresis: a foot hovering at the edge of r_grasp (4.5 to 6.5 cm from its hold,
// back and forth every 0.15 s) re-enters r_grasp again and again. Without a release
// radius every re-entry is a new grasp of the same hold; with r_release = 8 cm the
// foot holds on and its sequence reads the hold once.
TEST(ClimbMetrics, HoveringTipGraspsItsHoldOnceWithHysteresis) {
  const HoldPoint H{5, 0.0, 0.0};
  const auto s = history(300, 1, [&](int i, int) {
    const double d = (i / 15) % 2 == 0 ? 0.045 : 0.065;
    return std::pair<double, double>{0.0, d};
  });
  MetricsOptions plain;  // r_release NaN: no hysteresis
  const ClimbMetrics m0 = climb_metrics(s, {H}, 1, plain);
  EXPECT_EQ(m0.hold_sequence[0], (std::vector<int>(10, 5))) << "every re-entry counted without hysteresis";
  EXPECT_EQ(m0.support_min, 0);
  MetricsOptions o;
  o.r_release = 0.08;
  const ClimbMetrics m = climb_metrics(s, {H}, 1, o);
  EXPECT_EQ(m.hold_sequence[0], std::vector<int>{5});
  ASSERT_EQ(m.grasps.size(), 1u);
  EXPECT_DOUBLE_EQ(m.grasps[0].start, 0.0);
  EXPECT_NEAR(m.grasps[0].end, 3.0, 1e-12);
  EXPECT_EQ(m.support_min, 1);
  // Beyond r_release it lets go; a tip never within r_grasp never holds.
  const auto leaves = history(100, 1, [&](int i, int) { return std::pair<double, double>{0.0, i < 50 ? 0.0 : 0.081}; });
  const ClimbMetrics ml = climb_metrics(leaves, {H}, 1, o);
  ASSERT_EQ(ml.grasps.size(), 1u);
  EXPECT_NEAR(ml.grasps[0].end, 0.5, 1e-12);
  const auto outside = history(100, 1, [&](int, int) { return std::pair<double, double>{0.0, 0.06}; });
  EXPECT_TRUE(climb_metrics(outside, {H}, 1, o).grasps.empty());
}

// With hysteresis a tip still moves straight from one hold to a nearer one without
// letting go: within r_grasp of the new hold and nearer to it than to the old.
TEST(ClimbMetrics, HysteresisStillMovesOntoANearerHold) {
  const HoldPoint A{1, 0.0, 0.0}, B{2, 0.0, 0.07};
  MetricsOptions o;
  o.r_release = 0.08;
  const auto s = history(100, 1, [&](int i, int) { return std::pair<double, double>{0.0, i < 50 ? 0.0 : 0.066}; });
  const ClimbMetrics m = climb_metrics(s, {A, B}, 1, o);
  EXPECT_EQ(m.hold_sequence[0], (std::vector<int>{1, 2}));
  EXPECT_EQ(m.support_min, 1);
  MetricsOptions bad;
  bad.r_release = 0.04;  // below r_grasp
  EXPECT_THROW(climb_metrics(s, {A, B}, 1, bad), std::invalid_argument);
}

TEST(ClimbMetrics, ClimbTimeIsTheFirstCrossing) {
  const std::vector<HoldPoint> holds{{0, 0.0, 0.0}};
  // Waist rises 0.01 per sample up to sample 60, falls back, rises again.
  const auto waist = [](int i) {
    if (i <= 60) return 0.01 * i;
    if (i <= 80) return 0.6 - 0.01 * (i - 60);
    return 0.4 + 0.02 * (i - 80);
  };
  const auto s = history(100, 1, [](int, int) { return away(); }, waist);
  MetricsOptions o;
  o.goal_height = 0.495;  // first reached at sample 50 (0.50), again at 85 (0.50)
  const ClimbMetrics m = climb_metrics(s, holds, 1, o);
  EXPECT_TRUE(m.climbed);
  EXPECT_NEAR(m.climb_time, 0.5, 1e-12);
  EXPECT_NEAR(m.best_height, 0.78, 1e-12);  // sample 99: 0.4 + 0.38

  o.goal_height = 1.0;
  const ClimbMetrics fail = climb_metrics(s, holds, 1, o);
  EXPECT_FALSE(fail.climbed);
  EXPECT_TRUE(std::isnan(fail.climb_time));
  EXPECT_NEAR(fail.best_height, 0.78, 1e-12);

  const ClimbMetrics no_goal = climb_metrics(s, holds, 1, MetricsOptions{});  // goal NaN
  EXPECT_FALSE(no_goal.climbed);
}

// The MoonBoard rule: a hand's grasp of a finish hold ends the climb at its start; a
// foot's grasp, a hand's touch, a hand on another hold and the waist at goal_height do not.
TEST(ClimbMetrics, FinishHoldGraspedByAHandClimbsAtTheGraspsStart) {
  const HoldPoint low{0, 0.0, 0.0}, finish{5, 0.0, 1.0}, other{6, 0.5, 1.0};
  const std::vector<HoldPoint> holds{low, finish, other};
  // Tip 0 (a hand) touches the finish hold at samples 20..24 (0.05 s < t_grasp_min), sits
  // on `other` 30..59, grasps the finish hold from sample 70; tip 1 (a foot) grasps it
  // from sample 10. The waist passes goal_height at sample 5.
  const auto s = history(100, 2, [&](int i, int k) {
    if (k == 1) return i >= 10 ? at(finish) : at(low);
    if (i >= 20 && i < 25) return at(finish);
    if (i >= 30 && i < 60) return at(other);
    if (i >= 70) return std::pair<double, double>{finish.x + 0.02, finish.y};
    return at(low);
  }, [](int i) { return 0.1 * i; });
  MetricsOptions o;
  o.goal_height = 0.5;
  o.finish_holds = {1};     // index of `finish`
  o.finish_limbs = 1u << 0;  // tip 0 is the only hand
  const ClimbMetrics m = climb_metrics(s, holds, 2, o);
  EXPECT_TRUE(m.climbed);
  EXPECT_NEAR(m.climb_time, 70 * kDt, 1e-12);

  o.finish_limbs = 0x3u;  // the foot counted too: its grasp from sample 10
  EXPECT_NEAR(climb_metrics(s, holds, 2, o).climb_time, 10 * kDt, 1e-12);

  o.finish_limbs = 1u << 0;
  o.finish_holds = {2};  // `other`: grasped from sample 30
  EXPECT_NEAR(climb_metrics(s, holds, 2, o).climb_time, 30 * kDt, 1e-12);

  o.finish_holds = {0};  // the hand left `low` for good at 70 but held it from 0
  EXPECT_NEAR(climb_metrics(s, holds, 2, o).climb_time, 0.0, 1e-12);

  // Only samples up to 69: no hand ever grasped the finish hold, goal_height or not.
  o.finish_holds = {1};
  const ClimbMetrics early = climb_metrics(std::vector<ClimbSample>(s.begin(), s.begin() + 70), holds, 2, o);
  EXPECT_FALSE(early.climbed);
  EXPECT_TRUE(std::isnan(early.climb_time));

  o.finish_holds = {3};
  EXPECT_THROW(climb_metrics(s, holds, 2, o), std::invalid_argument);
}

// What the closed loop asks at each update: has a hand held a finish hold long enough?
TEST(ClimbMetrics, FinishReachedOnceTheGraspLastsTGraspMin) {
  const std::vector<HoldPoint> holds{{0, 0.0, 0.0}, {1, 0.0, 1.0}};
  MetricsOptions o;
  o.finish_holds = {1};
  climb::solver::HoldingTracker tracker(holds, 1, o);
  const double on[] = {0.0, 1.0}, off[] = {0.0, 0.0};
  tracker.update(0.0, off);
  EXPECT_FALSE(climb::solver::finish_reached(tracker, o, 0.0, kDt));
  int reached_at = -1;
  for (int i = 1; i < 30 && reached_at < 0; ++i) {
    tracker.update(i * kDt, on);
    if (climb::solver::finish_reached(tracker, o, i * kDt, kDt)) reached_at = i;
  }
  // Held from sample 1; samples 1..10 span 0.1 s with the last one's period.
  EXPECT_EQ(reached_at, 10);
  EXPECT_NEAR(tracker.holding_since(0), kDt, 1e-12);
  o.finish_limbs = 0;  // a foot's grasp does not finish
  EXPECT_FALSE(climb::solver::finish_reached(tracker, o, 10 * kDt, kDt));
}

TEST(ClimbMetrics, EmptyAndSingleSampleHistoriesAreDefined) {
  const std::vector<HoldPoint> holds{{0, 0.0, 0.0}, {1, 1.0, 0.0}};
  MetricsOptions o;
  o.goal_height = 0.5;
  const ClimbMetrics e = climb_metrics({}, holds, 4, o);
  EXPECT_FALSE(e.climbed);
  EXPECT_TRUE(std::isnan(e.climb_time));
  EXPECT_TRUE(std::isnan(e.best_height));
  EXPECT_EQ(e.duration, 0.0);
  EXPECT_TRUE(e.grasps.empty());
  ASSERT_EQ(e.hold_sequence.size(), 4u);
  for (const auto& seq : e.hold_sequence) EXPECT_TRUE(seq.empty());
  EXPECT_EQ(e.support_min, 0);
  EXPECT_EQ(e.share_support_ge2, 0.0);
  EXPECT_EQ(e.share_support_ge3, 0.0);
  EXPECT_EQ(e.downward_regrasps, 0);
  EXPECT_EQ(e.max_limbs_in_flight, 0);

  // No holds at all, no tips at all.
  EXPECT_EQ(climb_metrics(history(10, 2, [](int, int) { return std::pair<double, double>{0, 0}; }), {}, 2, o)
                .support_min,
            0);
  const ClimbMetrics no_tips = climb_metrics(history(10, 0, [](int, int) { return away(); }), holds, 0, o);
  EXPECT_EQ(no_tips.support_min, 0);
  EXPECT_EQ(no_tips.max_limbs_in_flight, 0);

  // A single sample has zero duration: no grasp, shares by sample count.
  const std::vector<ClimbSample> one{{2.0, {0.0, 0.0, 1.0, 0.0}, 0.7}};
  const ClimbMetrics s1 = climb_metrics(one, holds, 2, o);
  EXPECT_TRUE(s1.climbed);
  EXPECT_EQ(s1.climb_time, 2.0);
  EXPECT_EQ(s1.best_height, 0.7);
  EXPECT_EQ(s1.duration, 0.0);
  EXPECT_TRUE(s1.grasps.empty());
  EXPECT_EQ(s1.support_min, 2);
  EXPECT_EQ(s1.share_support_ge2, 1.0);
  EXPECT_EQ(s1.share_support_ge3, 0.0);
}

TEST(ClimbMetrics, InvalidInputThrows) {
  const std::vector<HoldPoint> holds{{0, 0.0, 0.0}};
  const std::vector<ClimbSample> bad_size{{0.0, {0.0, 0.0, 0.0}, 0.0}};
  EXPECT_THROW(climb_metrics(bad_size, holds, 2, MetricsOptions{}), std::invalid_argument);
  EXPECT_THROW(climb_metrics({}, holds, -1, MetricsOptions{}), std::invalid_argument);
  const std::vector<ClimbSample> backwards{{1.0, {0.0, 0.0}, 0.0}, {0.5, {0.0, 0.0}, 0.0}};
  EXPECT_THROW(climb_metrics(backwards, holds, 1, MetricsOptions{}), std::invalid_argument);
  const std::vector<ClimbSample> nan_time{{std::nan(""), {0.0, 0.0}, 0.0}};
  EXPECT_THROW(climb_metrics(nan_time, holds, 1, MetricsOptions{}), std::invalid_argument);
  MetricsOptions neg;
  neg.r_grasp = -0.1;
  EXPECT_THROW(climb_metrics({}, holds, 1, neg), std::invalid_argument);
  // A NaN tip holds nothing (no throw).
  const std::vector<ClimbSample> nan_tip{{0.0, {std::nan(""), 0.0}, 0.0}, {1.0, {std::nan(""), 0.0}, 0.0}};
  EXPECT_EQ(climb_metrics(nan_tip, holds, 1, MetricsOptions{}).support_min, 0);
}

TEST(ClimbMetrics, SolveTimeStatsOddAndEvenCounts) {
  const SolveTimeStats odd = solve_time_stats({0.003, 0.001, 0.002}, 0.01);
  EXPECT_EQ(odd.count, 3);
  EXPECT_NEAR(odd.mean, 2.0, 1e-12);
  EXPECT_NEAR(odd.median, 2.0, 1e-12);
  EXPECT_NEAR(odd.max, 3.0, 1e-12);
  EXPECT_NEAR(odd.p95, 2.9, 1e-12);  // h = 0.95 * 2 = 1.9 -> 2 + 0.9 (3 - 2)
  EXPECT_NEAR(odd.realtime_factor, 5.0, 1e-12);
  EXPECT_NEAR(odd.realtime_factor_p95, 10.0 / 2.9, 1e-12);

  const SolveTimeStats even = solve_time_stats({0.004, 0.001, 0.003, 0.002}, 0.01);
  EXPECT_NEAR(even.median, 2.5, 1e-12);
  EXPECT_NEAR(even.mean, 2.5, 1e-12);
  EXPECT_NEAR(even.realtime_factor, 4.0, 1e-12);
}

TEST(ClimbMetrics, SolveTimeStatsP95ByLinearInterpolation) {
  std::vector<double> ten, twentyone;
  for (int i = 1; i <= 10; ++i) ten.push_back(i * 1e-3);
  for (int i = 21; i >= 1; --i) twentyone.push_back(i * 1e-3);
  // n = 10: h = 0.95 * 9 = 8.55 -> 9 + 0.55 (10 - 9).
  EXPECT_NEAR(solve_time_stats(ten, 0.01).p95, 9.55, 1e-12);
  EXPECT_NEAR(solve_time_stats(ten, 0.01).median, 5.5, 1e-12);
  // n = 21: h = 19 exactly -> the 20th smallest.
  const SolveTimeStats s21 = solve_time_stats(twentyone, 0.01);
  EXPECT_NEAR(s21.p95, 20.0, 1e-12);
  EXPECT_NEAR(s21.median, 11.0, 1e-12);
  EXPECT_NEAR(s21.max, 21.0, 1e-12);
  EXPECT_NEAR(s21.mean, 11.0, 1e-12);
  // quantile_linear agrees.
  EXPECT_NEAR(quantile_linear(ten, 0.95), 9.55e-3, 1e-15);
  EXPECT_NEAR(quantile_linear(ten, 0.5), 5.5e-3, 1e-15);
  EXPECT_DOUBLE_EQ(quantile_linear(ten, 0.0), 1e-3);
  EXPECT_DOUBLE_EQ(quantile_linear(ten, 1.0), 10e-3);
  // One value: every statistic is that value.
  const SolveTimeStats one = solve_time_stats({0.004}, 0.01);
  EXPECT_NEAR(one.p95, 4.0, 1e-12);
  EXPECT_NEAR(one.median, 4.0, 1e-12);
}

TEST(ClimbMetrics, SolveTimeStatsEdgeCases) {
  const SolveTimeStats e = solve_time_stats({}, 0.01);
  EXPECT_EQ(e.count, 0);
  EXPECT_TRUE(std::isnan(e.mean));
  EXPECT_TRUE(std::isnan(e.median));
  EXPECT_TRUE(std::isnan(e.p95));
  EXPECT_TRUE(std::isnan(e.max));
  EXPECT_TRUE(std::isnan(e.realtime_factor));
  EXPECT_TRUE(std::isnan(quantile_linear({}, 0.5)));
  const SolveTimeStats zero = solve_time_stats({0.0, 0.0}, 0.01);
  EXPECT_TRUE(std::isinf(zero.realtime_factor));
  EXPECT_THROW(solve_time_stats({-1e-3}, 0.01), std::invalid_argument);
  EXPECT_THROW(solve_time_stats({std::nan("")}, 0.01), std::invalid_argument);
  EXPECT_THROW(solve_time_stats({1e-3}, 0.0), std::invalid_argument);
  EXPECT_THROW(quantile_linear({1.0}, 1.5), std::invalid_argument);
}

}  // namespace

// A deadline miss is an update whose solve took longer than dt_ctrl; one exactly at
// dt_ctrl made its deadline. The real-time factor (dt / median) hides them.
TEST(ClimbMetrics, DeadlineMissesCountTheUpdatesSlowerThanTheirPeriod) {
  const SolveTimeStats s = solve_time_stats({0.001, 0.003, 0.010, 0.0101, 0.002, 0.05}, 0.01);
  EXPECT_EQ(s.deadline_misses, 2);
  EXPECT_GT(s.realtime_factor, 1.0);
  EXPECT_EQ(solve_time_stats({}, 0.01).deadline_misses, 0);
}
