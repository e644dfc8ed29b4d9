// The statistics of `climb compare`: the Mann-Whitney U test against scipy 1.10's
// mannwhitneyu(x, y, alternative="two-sided", method="asymptotic") (continuity
// corrected, its default), quantiles against numpy's default, and edit distances.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "reports/statistics.h"

using namespace climb::reports;

TEST(MannWhitney, MatchesScipyOnSeparatedSamples) {
    const auto r = mann_whitney_u({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
    EXPECT_DOUBLE_EQ(r.u, 0.0);
    EXPECT_NEAR(r.p, 0.012185780355344813, 1e-12);
}

TEST(MannWhitney, MatchesScipyWithTies) {
    const auto r = mann_whitney_u({1, 2, 2, 3, 3, 3, 4}, {2, 3, 4, 4, 5, 5, 6});
    EXPECT_DOUBLE_EQ(r.u, 8.5);
    EXPECT_NEAR(r.p, 0.043051432728945134, 1e-12);
}

TEST(MannWhitney, MatchesScipyOnUnequalSizes) {
    const auto r = mann_whitney_u({0.5, 0.7, 0.7, 1.1, 1.3, 0.9, 0.8, 1.0}, {1.2, 1.4, 0.9, 1.5, 1.6, 1.1, 1.3, 1.8, 2.0});
    EXPECT_DOUBLE_EQ(r.u, 6.5);
    EXPECT_NEAR(r.p, 0.0051517134779334025, 1e-12);
}

TEST(MannWhitney, MatchesScipyOnAShiftOfHundreds) {
    std::vector<double> x(100), y(100);
    std::iota(x.begin(), x.end(), 0.0);
    std::iota(y.begin(), y.end(), 10.0);
    const auto r = mann_whitney_u(x, y);
    EXPECT_DOUBLE_EQ(r.u, 4050.0);
    EXPECT_NEAR(r.p, 0.020336763458753827, 1e-12);
}

TEST(MannWhitney, IdenticalSamplesAreNotDifferent) {
    const std::vector<double> x = {0.3, 0.1, 0.4, 0.1, 0.5, 0.9, 0.2, 0.6};
    const auto r = mann_whitney_u(x, x);
    EXPECT_DOUBLE_EQ(r.u, x.size() * x.size() / 2.0);
    EXPECT_DOUBLE_EQ(r.p, 1.0);
}

TEST(MannWhitney, IsSymmetricInItsSamples) {
    const std::vector<double> x = {1.1, 2.5, 0.3, 4.2, 2.2}, y = {3.3, 5.1, 2.2, 6.0, 4.4, 3.9};
    const auto a = mann_whitney_u(x, y), b = mann_whitney_u(y, x);
    EXPECT_DOUBLE_EQ(a.u + b.u, 30.0);
    EXPECT_DOUBLE_EQ(a.p, b.p);
    EXPECT_DOUBLE_EQ(a.z, -b.z);
}

TEST(MannWhitney, DegenerateSamplesGiveNoEvidence) {
    EXPECT_DOUBLE_EQ(mann_whitney_u({}, {1, 2}).p, 1.0);
    EXPECT_DOUBLE_EQ(mann_whitney_u({2, 2, 2}, {2, 2}).p, 1.0);
}

TEST(Quantile, InterpolatesLikeNumpy) {
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.25), 1.75);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.95), 3.85);
    EXPECT_DOUBLE_EQ(median({7}), 7.0);
    EXPECT_TRUE(std::isnan(median({})));
}

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
    // kitten -> sitting, as numbers: k i t t e n / s i t t i n g.
    EXPECT_EQ(edit_distance({1, 2, 3, 3, 4, 5}, {6, 2, 3, 3, 2, 5, 7}), 3u);
    EXPECT_EQ(edit_distance({}, {1, 2}), 2u);
    EXPECT_EQ(edit_distance({1, 2, 3}, {1, 2, 3}), 0u);
    EXPECT_EQ(edit_distance({1, 2, 3}, {1, 3}), 1u);
}

TEST(EditDistance, FirstDifferenceAndMarks) {
    EXPECT_EQ(first_difference({1, 2, 3}, {1, 2, 3}), -1);
    EXPECT_EQ(first_difference({1, 2, 3}, {1, 5, 3}), 1);
    EXPECT_EQ(first_difference({1, 2}, {1, 2, 3}), 2);
    EXPECT_EQ(unmatched_in_b({1, 2, 3, 4}, {1, 2, 9, 3, 4}), (std::vector<bool>{false, false, true, false, false}));
    EXPECT_EQ(unmatched_in_b({1, 2, 3}, {1, 7, 3}), (std::vector<bool>{false, true, false}));
}
