// Wall families: a seed gives one wall, on every standard library (golden values pin the
// integer-to-double map); each family keeps its own promise (Poisson minimum distance and
// coverage, ladder rails and spacing, one hold in the crux band, the grid's sites), and every
// wall it makes is valid: inside the wall, unique ids, stabilities in range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "cli/wall_families.h"
#include "cli/wall_file.h"

using namespace climb::walls;

namespace {

void expect_valid(const Wall& w, const FamilyParams& p) {
    std::set<int> ids;
    for (const Hold& h : w.holds) {
        EXPECT_TRUE(ids.insert(h.id).second) << "duplicate id " << h.id;
        EXPECT_LE(std::abs(h.x), 0.5 * w.width) << h.id;
        EXPECT_GE(h.y, 0.0) << h.id;
        EXPECT_LE(h.y, w.height) << h.id;
        EXPECT_GT(h.stability, 0.0);
        EXPECT_LE(h.stability, 1.0);
        EXPECT_EQ(h.limb_mask, kAllLimbs);
    }
    EXPECT_EQ(w.width, p.width);
    EXPECT_EQ(w.height, p.height);
    EXPECT_EQ(w.goal_height, p.goal);
    // Ids grow with height.
    for (std::size_t i = 1; i < w.holds.size(); ++i) EXPECT_LE(w.holds[i - 1].y, w.holds[i].y);
    // The wall is what its file holds.
    EXPECT_EQ(parse_wall(write_wall(w), "w.yaml"), w);
}

double min_distance(const Wall& w) {
    double d = INFINITY;
    for (std::size_t i = 0; i < w.holds.size(); ++i)
        for (std::size_t j = i + 1; j < w.holds.size(); ++j)
            d = std::min(d, std::hypot(w.holds[i].x - w.holds[j].x, w.holds[i].y - w.holds[j].y));
    return d;
}

class EachFamily : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(EachFamily, IsDeterministicValidAndSeedDependent) {
    const std::string family = GetParam();
    FamilyParams p;  // default stabilities [0.5, 1]: even the grid draws them from the seed
    const Wall a = generate_wall(family, p, 17);
    const Wall b = generate_wall(family, p, 17);
    EXPECT_EQ(a, b);
    EXPECT_FALSE(a.holds.empty());
    expect_valid(a, p);
    EXPECT_NE(generate_wall(family, p, 18).holds, a.holds) << "another seed, another wall";
    EXPECT_EQ(a.name, family + "_17");
    // Provenance: family, seed and the parameters the family reads.
    EXPECT_NE(a.generator.find("family: " + family), std::string::npos) << a.generator;
    EXPECT_NE(a.generator.find("seed: 17"), std::string::npos) << a.generator;
    for (const FamilyParam& q : family_parameters(family))
        EXPECT_NE(a.generator.find(std::string(q.name) + ": "), std::string::npos) << q.name;
}

INSTANTIATE_TEST_SUITE_P(Families, EachFamily, ::testing::ValuesIn(family_names()));

TEST(WallFamilies, ParametersBelongToTheirFamilies) {
    EXPECT_EQ(family_names().size(), 5u);
    EXPECT_TRUE(family_parameters("spiral").empty());
    const auto has = [](const std::string& family, const std::string& name) {
        const auto ps = family_parameters(family);
        return std::any_of(ps.begin(), ps.end(), [&](const FamilyParam& q) { return name == q.name; });
    };
    EXPECT_TRUE(has("poisson", "min_distance"));
    EXPECT_FALSE(has("grid", "min_distance"));
    EXPECT_TRUE(has("crux", "dx"));
    EXPECT_TRUE(has("ladder", "rail_gap"));
    EXPECT_FALSE(has("uniform", "rail_gap"));
    for (const auto& f : family_names()) EXPECT_TRUE(has(f, "width") && has(f, "goal")) << f;
    for (const FamilyParam& q : all_family_parameters()) EXPECT_NE(q.real == nullptr, q.integer == nullptr) << q.name;
}

TEST(WallFamilies, GoldenValuesPinTheSameWallOnEveryLibrary) {
    // std::mt19937_64's stream is fixed by the standard; the map to doubles is ours. Any
    // change here changes every generated wall file's holds.
    FamilyParams p;
    p.count = 3;
    const Wall w = generate_wall("uniform", p, 1);
    ASSERT_EQ(w.holds.size(), 3u);
    const double expected[3][3] = {{-0.0409, 0.3051, 0.785}, {-0.5126, 0.5593, 0.726}, {-0.6706, 1.4387, 0.956}};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(w.holds[i].x, expected[i][0]) << i;
        EXPECT_EQ(w.holds[i].y, expected[i][1]) << i;
        EXPECT_EQ(w.holds[i].stability, expected[i][2]) << i;
    }
}

TEST(WallFamilies, GridDefaultsAreSpecSection6sGrid) {
    FamilyParams p;
    p.s_min = p.s_max = 0.8;
    const Wall w = generate_wall("grid", p, 0);
    ASSERT_EQ(w.holds.size(), 70u);
    const double xs[] = {-0.6, -0.3, 0.0, 0.3, 0.6};
    for (int i = 0; i < 70; ++i) {
        EXPECT_EQ(w.holds[i].id, i);
        EXPECT_EQ(w.holds[i].x, xs[i % 5]);
        EXPECT_NEAR(w.holds[i].y, 0.3 * (i / 5), 1e-15);
        EXPECT_EQ(w.holds[i].stability, 0.8);
    }
    EXPECT_EQ(w.holds, load_wall(std::string(CLIMB_SOURCE_DIR) + "/walls/grid.yaml").holds);
}

TEST(WallFamilies, UniformHasItsCountInsideTheField) {
    FamilyParams p;
    p.count = 200;
    p.s_min = 0.3;
    p.s_max = 0.4;
    const Wall w = generate_wall("uniform", p, 3);
    ASSERT_EQ(w.holds.size(), 200u);
    for (const Hold& h : w.holds) {
        EXPECT_LE(std::abs(h.x), 0.5 * p.width - p.margin);
        EXPECT_LE(h.y, p.height - p.margin);
        EXPECT_GE(h.stability, 0.3);
        EXPECT_LE(h.stability, 0.4);
    }
    EXPECT_GE(min_distance(w), 1e-3);
}

TEST(WallFamilies, PoissonKeepsItsMinimumDistanceAndCoversTheField) {
    for (double r : {0.12, 0.3, 0.45}) {
        FamilyParams p;
        p.min_distance = r;
        const Wall w = generate_wall("poisson", p, 9);
        EXPECT_GE(min_distance(w), r) << r;
        // Bridson's samples are maximal: no point of the field lies 2r from every hold.
        double worst = 0.0;
        for (double x = -0.5 * p.width + p.margin; x <= 0.5 * p.width - p.margin; x += 0.05) {
            for (double y = 0.0; y <= p.height - p.margin; y += 0.05) {
                double nearest = INFINITY;
                for (const Hold& h : w.holds) nearest = std::min(nearest, std::hypot(h.x - x, h.y - y));
                worst = std::max(worst, nearest);
            }
        }
        EXPECT_LT(worst, 2.0 * r) << r;
        // Hence about one hold per (1.5..4) r^2 of field, far more than a random draw with the same spacing.
        const double area = (p.width - 2 * p.margin) * (p.height - p.margin);
        EXPECT_GT(static_cast<double>(w.holds.size()), area / (4.0 * r * r)) << r;
    }
}

TEST(WallFamilies, LadderHasTwoRailsAtItsSpacing) {
    FamilyParams p;
    p.rail_gap = 0.7;
    p.spacing = 0.22;
    p.stagger = 0.5;
    const Wall w = generate_wall("ladder", p, 5);
    std::vector<double> left, right;
    for (const Hold& h : w.holds) {
        if (h.x == -0.35) left.push_back(h.y);
        else if (h.x == 0.35) right.push_back(h.y);
        else ADD_FAILURE() << "hold " << h.id << " off the rails at x = " << h.x;
    }
    ASSERT_GE(left.size(), 10u);
    ASSERT_GE(right.size(), 10u);
    EXPECT_EQ(left.front(), 0.0);
    EXPECT_NEAR(right.front(), 0.11, 1e-12);
    for (const auto* rail : {&left, &right}) {
        for (std::size_t i = 1; i < rail->size(); ++i) EXPECT_NEAR((*rail)[i] - (*rail)[i - 1], 0.22, 1e-9);
        EXPECT_LE(rail->back(), p.height - p.margin);
        EXPECT_GT(rail->back() + 0.22, p.height - p.margin) << "rails run to the top";
    }
}

TEST(WallFamilies, CruxHasExactlyOneHoldInItsBand) {
    FamilyParams p;
    p.s_min = 0.6;
    p.s_max = 0.8;
    p.band_low = 1.4;
    p.band_high = 2.2;
    p.crux_x = -0.45;
    p.crux_stability = 0.97;
    const Wall w = generate_wall("crux", p, 2);
    int in_band = 0;
    for (const Hold& h : w.holds) {
        if (h.y > p.band_low && h.y < p.band_high) {
            ++in_band;
            EXPECT_EQ(h.x, -0.45);
            EXPECT_EQ(h.y, 1.8);
            EXPECT_EQ(h.stability, 0.97);
        } else {
            EXPECT_GE(h.stability, 0.6);
            EXPECT_LE(h.stability, 0.8);
        }
    }
    EXPECT_EQ(in_band, 1);
    EXPECT_EQ(w.holds.size(), 70u - 3 * 5 + 1) << "rows 1.5, 1.8 and 2.1 removed, one hold added";
    // The grid's other holds are where the grid's are, with the same draws.
    const Wall grid = generate_wall("grid", p, 2);
    for (const Hold& h : w.holds) {
        if (h.y > p.band_low && h.y < p.band_high) continue;
        EXPECT_TRUE(std::any_of(grid.holds.begin(), grid.holds.end(), [&](const Hold& g) {
            return g.x == h.x && g.y == h.y && g.stability == h.stability;
        })) << h.id;
    }
}

TEST(WallFamilies, RefusesParametersThatMakeNoWall) {
    FamilyParams p;
    EXPECT_THROW(generate_wall("spiral", p, 1), std::invalid_argument);
    FamilyParams bad_s = p;
    bad_s.s_min = 0.9;
    bad_s.s_max = 0.5;
    EXPECT_THROW(generate_wall("uniform", bad_s, 1), std::invalid_argument);
    FamilyParams high_goal = p;
    high_goal.goal = 5.0;
    EXPECT_THROW(generate_wall("grid", high_goal, 1), std::invalid_argument);
    FamilyParams crowded = p;
    crowded.count = 1000000;
    crowded.width = 0.21;
    crowded.height = 0.11;
    EXPECT_THROW(generate_wall("uniform", crowded, 1), std::invalid_argument);
    FamilyParams narrow = p;
    narrow.width = 1.0;  // the grid's columns reach x = 0.6: holds outside the wall
    EXPECT_THROW(generate_wall("grid", narrow, 1), WallError);
    FamilyParams no_band = p;
    no_band.band_low = 2.0;
    no_band.band_high = 1.0;
    EXPECT_THROW(generate_wall("crux", no_band, 1), std::invalid_argument);
}
