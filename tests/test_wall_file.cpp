// Wall files: every broken case is refused with its file, line and field; every error of
// a file is reported; walls round-trip exactly through write/load; the content hash ignores
// layout and provenance but sees every change to what a climb depends on; the shipped walls
// validate and the reference walls hold exactly docs/method.md §6's holds; `climb walls`.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/wall_families.h"
#include "cli/wall_file.h"
#include "cli/walls_command.h"
#include "walls_command_run.h"

using namespace climb::walls;
namespace fs = std::filesystem;

namespace {

const std::string kSource = CLIMB_SOURCE_DIR;
const std::string kBroken = kSource + "/tests/walls_broken/";

std::vector<WallIssue> issues_of(const std::string& path) {
    try {
        load_wall(path);
    } catch (const WallError& e) {
        return e.issues();
    }
    return {};
}

struct BrokenCase {
    const char* file;
    int line;
    const char* field;
    const char* message;  // a part of the message
};

std::ostream& operator<<(std::ostream& o, const BrokenCase& c) { return o << c.file; }

class BrokenWall : public ::testing::TestWithParam<BrokenCase> {};

}  // namespace

TEST_P(BrokenWall, IsRefusedWithFileLineAndField) {
    const BrokenCase& c = GetParam();
    const std::string path = kBroken + c.file;
    ASSERT_TRUE(fs::exists(path)) << path;
    const std::vector<WallIssue> issues = issues_of(path);
    ASSERT_EQ(issues.size(), 1u) << "expected exactly one problem in " << c.file;
    const WallIssue& i = issues.front();
    EXPECT_EQ(i.file, path);
    EXPECT_EQ(i.line, c.line);
    EXPECT_EQ(i.field, c.field);
    EXPECT_NE(i.message.find(c.message), std::string::npos) << i.message;
    // what() says it in the form an editor can jump to.
    try {
        load_wall(path);
    } catch (const WallError& e) {
        EXPECT_EQ(std::string(e.what()), path + ":" + std::to_string(c.line) + ": " + c.field + ": " + i.message);
    }
}

const BrokenCase kBrokenCases[] = {
        BrokenCase{"missing_name.yaml", 2, "name", "missing required key"},
        BrokenCase{"missing_holds.yaml", 2, "holds", "missing required key"},
        BrokenCase{"holds_empty.yaml", 6, "holds", "at least one hold"},
        BrokenCase{"width_string.yaml", 3, "width", "expected a number, got the quoted string '1.6'"},
        BrokenCase{"width_zero.yaml", 3, "width", "0 must be > 0"},
        BrokenCase{"height_nan.yaml", 4, "height", "finite number, got .nan"},
        BrokenCase{"x_inf.yaml", 8, "holds[1].x", "finite number, got .inf"},
        BrokenCase{"id_fraction.yaml", 8, "holds[1].id", "expected an integer, got '1.5'"},
        BrokenCase{"stability_high.yaml", 10, "holds[3].stability", "1.4 is outside (0, 1]"},
        BrokenCase{"stability_zero.yaml", 7, "holds[0].stability", "0 is outside (0, 1]"},
        BrokenCase{"same_spot.yaml", 9, "holds[2]", "hold 9 is at the same spot as hold 4"},
        BrokenCase{"duplicate_id.yaml", 9, "holds[2].id", "duplicate id 3 (also holds[0])"},
        BrokenCase{"hold_outside.yaml", 8, "holds[1].x", "0.81 is outside the wall (x in [-0.8, 0.8])"},
        BrokenCase{"hold_below.yaml", 7, "holds[0].y", "-0.1 is outside the wall"},
        BrokenCase{"goal_above.yaml", 5, "goal_height", "4.5 is above the wall (height 4.2)"},
        BrokenCase{"unknown_top_key.yaml", 6, "goal_hieght", "unknown key 'goal_hieght' (did you mean 'goal_height'?)"},
        BrokenCase{"unknown_far_key.yaml", 6, "colour", "unknown key 'colour' (known: name, description"},
        BrokenCase{"start_unknown_hold.yaml", 6, "start.1", "unknown hold 99"},
        BrokenCase{"start_unknown_limb.yaml", 8, "start.40", "unknown limb 40"},
        BrokenCase{"start_wrong_limb.yaml", 6, "start.0", "hold 1 is not for limb 0"},
        BrokenCase{"limbs_bad.yaml", 7, "holds[0].limbs[1]", "unknown limb 32"},
        BrokenCase{"generator_scalar.yaml", 6, "generator", "expected a map"},
        BrokenCase{"syntax_error.yaml", 8, "<yaml>", "end of map flow not found"},
        BrokenCase{"empty.yaml", 1, "<root>", "empty file"},
        BrokenCase{"finish_unknown_hold.yaml", 6, "finish[1]", "unknown hold 7 (no hold has this id)"},
        BrokenCase{"finish_scalar.yaml", 6, "finish", "expected a list of hold ids"},
        BrokenCase{"finish_twice.yaml", 8, "finish[1]", "hold 1 listed twice"},
        BrokenCase{"route_unknown_key.yaml", 5, "route.grdae", "unknown route key 'grdae' (did you mean 'grade'?)"},
        BrokenCase{"route_no_problem_id.yaml", 4, "route.problem_id", "missing required key"},
        BrokenCase{"route_grade_index.yaml", 6, "route.grade_index", "-4 must be >= 0"},
        BrokenCase{"label_empty.yaml", 8, "holds[1].label", "must not be empty"},
        BrokenCase{"robot_empty.yaml", 3, "robot", "must not be empty (leave the key out for patent10)"}};

INSTANTIATE_TEST_SUITE_P(EachCase, BrokenWall, ::testing::ValuesIn(kBrokenCases));

TEST(WallFile, EveryBrokenFileHasATest) {
    // A new file in tests/walls_broken/ without a case above would test nothing.
    std::set<std::string> tested = {"many_errors.yaml", "unknown_hold_key.yaml", "duplicate_key.yaml"};
    for (const BrokenCase& c : kBrokenCases) tested.insert(c.file);
    for (const auto& e : fs::directory_iterator(kBroken)) {
        EXPECT_TRUE(tested.count(e.path().filename().string())) << e.path() << " has no test";
    }
}

TEST(WallFile, AMisspeltHoldKeyIsNamedAndTheMissingKeyToo) {
    const auto issues = issues_of(kBroken + "unknown_hold_key.yaml");
    ASSERT_EQ(issues.size(), 2u);
    EXPECT_EQ(issues[0].line, 8);
    EXPECT_EQ(issues[0].field, "holds[1].stabilty");
    EXPECT_NE(issues[0].message.find("did you mean 'stability'?"), std::string::npos);
    EXPECT_EQ(issues[1].line, 8);
    EXPECT_EQ(issues[1].field, "holds[1].stability");
    EXPECT_EQ(issues[1].message, "missing required key");
}

TEST(WallFile, AKeyGivenTwiceIsRefusedAtEveryLevel) {
    const auto issues = issues_of(kBroken + "duplicate_key.yaml");
    ASSERT_EQ(issues.size(), 2u);
    EXPECT_EQ(issues[0].line, 5);
    EXPECT_EQ(issues[0].field, "width");
    EXPECT_EQ(issues[0].message, "key 'width' given twice");
    EXPECT_EQ(issues[1].line, 8);
    EXPECT_EQ(issues[1].field, "holds[0].x");
}

TEST(WallFile, EveryErrorOfAFileIsReportedInLineOrder) {
    const auto issues = issues_of(kBroken + "many_errors.yaml");
    std::vector<std::pair<int, std::string>> got;
    for (const auto& i : issues) got.emplace_back(i.line, i.field);
    const std::vector<std::pair<int, std::string>> expected = {
        {5, "goal_height"},      {6, "sigma"},      {9, "holds[1].x"},   {9, "holds[1].stability"},
        {9, "holds[1].id"},      {10, "holds[2].grip"}, {10, "holds[2].x"}};
    std::multiset<std::pair<int, std::string>> a(got.begin(), got.end()), b(expected.begin(), expected.end());
    EXPECT_EQ(a, b);
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end(),
                               [](const auto& p, const auto& q) { return p.first < q.first; }));
    try {
        load_wall(kBroken + "many_errors.yaml");
        FAIL() << "accepted";
    } catch (const WallError& e) {
        const std::string what = e.what();
        EXPECT_EQ(static_cast<std::size_t>(std::count(what.begin(), what.end(), '\n')), expected.size() - 1);
    }
}

TEST(WallFile, MissingFileAndFolderAreErrors) {
    EXPECT_EQ(issues_of(kBroken + "no_such_wall.yaml").at(0).message, "cannot open for reading");
    EXPECT_EQ(issues_of(kBroken).at(0).field, "<file>");
}

TEST(WallFile, ParseNamesTheGivenPath) {
    try {
        parse_wall("name: x\nwidth: 1\nheight: 1\ngoal_height: 1\nholds: [{id: 0, x: 0, y: 0, stability: 3}]\n",
                   "walls/bad.yaml");
        FAIL() << "accepted";
    } catch (const WallError& e) {
        EXPECT_EQ(std::string(e.what()), "walls/bad.yaml:5: holds[0].stability: 3 is outside (0, 1]");
    }
}

namespace {

Wall tricky_wall() {
    Wall w;
    w.name = "tricky: name # not a comment";
    w.description = "quotes \" and ' and\nnew lines, a tab\t, unicode \xc3\xa9, leading: colon";
    w.width = 1.7;
    w.height = 4.25;
    w.goal_height = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
    w.sigma = 1.0 / 3.0;
    w.start = {{0, 7}, {1, 3}, {3, 2}};
    w.generator = "family: by_hand\nnote: \"a: b\"\nparams: {a: 1, b: [1, 2]}";
    w.holds = {{7, 0.85, 4.25, 1.0, kAllLimbs, "top: #1"},
               {3, -0.85, 0.0, 1e-300, 0x3u, ""},
               {2, -1.0 / 7.0, std::nextafter(1.0, 2.0), 0.123456789012345678, 0x8u, "null"},
               {-4, 5e-324, 2.0 / 3.0, 0.5, 0x80000001u, ""}};
    w.finish = {7, -4};
    Route r;
    r.board = "MoonBoard 2016";
    r.problem_id = 35590;
    r.name = "Coax me, you bast***";
    r.setter = "\"quoted\" setter: yes";
    r.grade = "6B+";
    r.grade_index = 4;
    w.route = r;
    w.robot = "patent10_board";
    return w;
}

}  // namespace

TEST(WallFile, RoundTripsExactly) {
    Wall w = tricky_wall();
    // The writer's canonical provenance is what the reader makes of it.
    w = parse_wall(write_wall(w), "tricky.yaml");
    const std::string text = write_wall(w);
    const Wall back = parse_wall(text, "tricky.yaml");
    EXPECT_EQ(back, w);
    EXPECT_EQ(back.goal_height, 0.1 + 0.2);
    EXPECT_EQ(*back.sigma, 1.0 / 3.0);
    EXPECT_EQ(back.holds[2].y, std::nextafter(1.0, 2.0));
    EXPECT_EQ(back.holds[3].x, 5e-324);
    EXPECT_EQ(back.holds[3].limb_mask, 0x80000001u);
    EXPECT_EQ(back.description, tricky_wall().description);
    EXPECT_EQ(back.name, tricky_wall().name);
    EXPECT_EQ(back.route, tricky_wall().route);
    EXPECT_EQ(back.finish, (std::vector<int>{7, -4}));
    EXPECT_EQ(back.robot, "patent10_board");
    EXPECT_EQ(back.holds[2].label, "null") << "a label that YAML would read as null stays a string";
    EXPECT_EQ(back.holds[0].label, "top: #1");
    EXPECT_EQ(write_wall(back), text) << "the canonical form is a fixed point";
    // Every-limb holds carry no limbs key, the others list theirs.
    EXPECT_NE(text.find("limbs: [0, 1]}"), std::string::npos) << text;
    EXPECT_NE(text.find("limbs: [0, 31]}"), std::string::npos) << text;
}

TEST(WallFile, ShippedWallsRoundTripExactly) {
    for (const auto& e : fs::directory_iterator(kSource + "/walls")) {
        if (e.path().extension() != ".yaml") continue;
        const Wall w = load_wall(e.path().string());
        EXPECT_EQ(parse_wall(write_wall(w), e.path().string()), w) << e.path();
    }
}

TEST(WallHash, IgnoresLayoutCommentsAndProvenance) {
    const std::string base =
        "name: h\nwidth: 1.6\nheight: 4.2\ngoal_height: 3.0\nsigma: 100\nstart: {0: 1, 2: 0}\nholds:\n"
        "  - {id: 0, x: 0.0, y: 0.0, stability: 0.8}\n  - {id: 1, x: 0.3, y: 0.3, stability: 0.5, limbs: [0, 1]}\n";
    const std::string hash = wall_hash(parse_wall(base, "a.yaml"));
    EXPECT_EQ(hash.size(), 16u);
    EXPECT_EQ(hash.find_first_not_of("0123456789abcdef"), std::string::npos);
    const std::string same[] = {
        // comments, other key order, block style, other spellings of the same numbers
        "# a comment\nholds:\n  - id: 0   # first\n    x: 0\n    y: 0.00\n    stability: 8e-1\n"
        "  - {stability: 0.50, limbs: [1, 0], id: 1, y: .3, x: 3.0e-1}\n"
        "start:\n  2: 0\n  0: 1\nsigma: 1.0e2\ngoal_height: 3\nheight: 4.20\nwidth: 1.6\nname: h\n",
        // provenance and names are not content, nor a route's metadata or hold labels
        base + "description: other words\ngenerator: {family: by_hand}\nroute: {problem_id: 7, grade: 6C}\n",
    };
    for (const std::string& text : same) EXPECT_EQ(wall_hash(parse_wall(text, "b.yaml")), hash) << text;
    const Wall renamed = [&] {
        Wall w = parse_wall(base, "a.yaml");
        w.name = "other";
        return w;
    }();
    EXPECT_EQ(wall_hash(renamed), hash);
    Wall labelled = parse_wall(base, "a.yaml");
    labelled.holds[0].label = "E6";
    EXPECT_EQ(wall_hash(labelled), hash);
    Wall with_robot = parse_wall(base, "a.yaml");  // the run id carries the robot, not the wall's hash
    with_robot.robot = "patent10_board";
    EXPECT_EQ(wall_hash(with_robot), hash);
    // -0 and 0 compare equal, so they are one wall.
    std::string negative_zero = base;
    negative_zero.replace(negative_zero.find("x: 0.0"), 6, "x: -0.0");
    EXPECT_EQ(wall_hash(parse_wall(negative_zero, "c.yaml")), hash);
}

TEST(WallHash, ChangesWithEveryContentChange) {
    const Wall w = parse_wall(write_wall(tricky_wall()), "t.yaml");
    const std::string hash = wall_hash(w);
    std::vector<std::pair<std::string, Wall>> changed;
    const auto change = [&](const std::string& what, auto edit) {
        Wall c = w;
        edit(c);
        changed.emplace_back(what, c);
    };
    change("width", [](Wall& c) { c.width = std::nextafter(c.width, 9.0); });
    change("height", [](Wall& c) { c.height += 0.1; });
    change("goal", [](Wall& c) { c.goal_height = 0.3; });
    change("sigma", [](Wall& c) { c.sigma = 100.0; });
    change("no sigma", [](Wall& c) { c.sigma.reset(); });
    change("start hold", [](Wall& c) { c.start[0] = 3; });
    change("start limb", [](Wall& c) { c.start.erase(3); });
    change("hold x", [](Wall& c) { c.holds[1].x = std::nextafter(c.holds[1].x, 1.0); });
    change("hold y", [](Wall& c) { c.holds[1].y += 1e-9; });
    change("hold stability", [](Wall& c) { c.holds[0].stability = 0.999; });
    change("hold id", [](Wall& c) { c.holds[0].id = 8; });
    change("hold mask", [](Wall& c) { c.holds[1].limb_mask = 0x1u; });
    change("hold order", [](Wall& c) { std::swap(c.holds[0], c.holds[1]); });
    change("hold removed", [](Wall& c) { c.holds.pop_back(); });
    change("finish hold", [](Wall& c) { c.finish = {7}; });
    change("no finish", [](Wall& c) { c.finish.clear(); });
    std::set<std::string> hashes = {hash};
    for (const auto& [what, c] : changed) {
        const std::string h = wall_hash(c);
        EXPECT_NE(h, hash) << what;
        hashes.insert(h);
    }
    EXPECT_EQ(hashes.size(), changed.size() + 1) << "no two changes collide";
}

TEST(ShippedWalls, EveryOneValidatesWithAUniqueNameAndContent) {
    std::set<std::string> names, hashes;
    int count = 0;
    for (const auto& e : fs::directory_iterator(kSource + "/walls")) {
        if (e.path().extension() != ".yaml") continue;
        ++count;
        Wall w;
        ASSERT_NO_THROW(w = load_wall(e.path().string())) << e.path();
        EXPECT_EQ(w.name + ".yaml", e.path().filename().string()) << "file named after its wall";
        EXPECT_TRUE(names.insert(w.name).second) << w.name;
        EXPECT_TRUE(hashes.insert(wall_hash(w)).second) << w.name << " has the content of another wall";
        EXPECT_FALSE(w.description.empty()) << w.name;
        // Holds within a leg's reach of the floor: the robot starts on the holds nearest its
        // tips, feet near y = 0 (random60's lowest is 0.46 m).
        const auto lowest = std::min_element(w.holds.begin(), w.holds.end(),
                                             [](const Hold& a, const Hold& b) { return a.y < b.y; });
        EXPECT_LE(lowest->y, 0.5) << w.name;
    }
    EXPECT_GE(count, 12);
}

TEST(ShippedWalls, GridIsSpecSection6sGrid) {
    const Wall w = load_wall(kSource + "/walls/grid.yaml");
    EXPECT_EQ(w.goal_height, 3.0);
    EXPECT_GE(w.width, 1.2);
    EXPECT_GE(w.height, 3.9);
    ASSERT_EQ(w.holds.size(), 70u);
    const double xs[] = {-0.6, -0.3, 0.0, 0.3, 0.6};
    for (int row = 0; row < 14; ++row) {
        for (int col = 0; col < 5; ++col) {
            const Hold& h = w.holds[5 * row + col];
            EXPECT_EQ(h.id, 5 * row + col);
            EXPECT_NEAR(h.x, xs[col], 1e-15);
            EXPECT_NEAR(h.y, 0.3 * row, 1e-15);
            EXPECT_EQ(h.stability, 0.8);
            EXPECT_EQ(h.limb_mask, kAllLimbs);
        }
    }
}

TEST(ShippedWalls, Random60IsSpecSection6sRecipe) {
    const Wall w = load_wall(kSource + "/walls/random60.yaml");
    EXPECT_EQ(w.goal_height, 3.0);
    EXPECT_NE(w.description.find("seed 60"), std::string::npos);
    // The recipe the tests and benchmarks use in code.
    std::mt19937_64 rng(60);
    std::uniform_real_distribution<double> X(-0.8, 0.8), Y(0.0, 4.0), S(0.3, 1.0);
    ASSERT_EQ(w.holds.size(), 60u);
    for (int i = 0; i < 60; ++i) {
        const double x = X(rng), y = Y(rng), s = S(rng);
        const Hold& h = w.holds[i];
        EXPECT_EQ(h.id, i);
        EXPECT_NEAR(h.x, x, 1e-15);
        EXPECT_NEAR(h.y, y, 1e-15);
        EXPECT_NEAR(h.stability, s, 1e-15);
        EXPECT_EQ(h.limb_mask, kAllLimbs);
    }
}

TEST(ShippedWalls, TooSparseHasNothingBetweenItsLowAndHighRows) {
    const Wall w = load_wall(kSource + "/walls/too_sparse.yaml");
    for (const Hold& h : w.holds) EXPECT_FALSE(h.y > 0.6 + 1e-9 && h.y < 3.0 - 1e-9) << "hold " << h.id;
}

TEST(ShippedWalls, NearWorstPairsPutThePoorHoldNearest) {
    const Wall w = load_wall(kSource + "/walls/near_worst.yaml");
    ASSERT_EQ(w.holds.size() % 2, 0u);
    for (std::size_t i = 0; i < w.holds.size(); i += 2) {
        const Hold& poor = w.holds[i];
        const Hold& good = w.holds[i + 1];
        EXPECT_LT(poor.stability, good.stability);
        // Seen from straight below the poor hold, it is the nearer of the two.
        EXPECT_LT(std::abs(poor.x) , std::abs(good.x));
        EXPECT_LT(poor.y, good.y);
    }
}

// ---- the command -------------------------------------------------------------------------

namespace {

using climb::walls::test_support::CommandRun;
using climb::walls::test_support::run_command;

}  // namespace

TEST(WallsCommand, ValidateGoodFiles) {
    const CommandRun r = run_command({"walls", "validate", kSource + "/walls/grid.yaml", kSource + "/walls/random60.yaml"});
    EXPECT_EQ(r.code, 0);
    const std::string hash = wall_hash(load_wall(kSource + "/walls/grid.yaml"));
    EXPECT_NE(r.out.find("ok  " + kSource + "/walls/grid.yaml (70 holds, " + hash + ")"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("random60.yaml (60 holds, "), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "");
}

TEST(WallsCommand, ValidateABadFileReturns2AndPrintsItsErrors) {
    const CommandRun r = run_command({"walls", "validate", kSource + "/walls/grid.yaml", kBroken + "many_errors.yaml"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.out.find("grid.yaml"), std::string::npos);
    EXPECT_NE(r.err.find(kBroken + "many_errors.yaml:6: sigma: -1 must be > 0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("holds[2].grip"), std::string::npos) << r.err;
}

TEST(WallsCommand, ListsTheShippedWalls) {
    const CommandRun r = run_command({"walls", "list"});
    EXPECT_EQ(r.code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header.rfind("name", 0), 0u);
    int rows = 0;
    const std::size_t hash_column = header.find("hash");
    for (std::string line; std::getline(lines, line); ++rows) {
        // Aligned: every hash starts under the header's "hash".
        EXPECT_EQ(line.substr(hash_column, 16).find_first_not_of("0123456789abcdef"), std::string::npos) << line;
    }
    EXPECT_GE(rows, 12);
    EXPECT_NE(r.out.find("random60"), std::string::npos);
}

TEST(WallsCommand, ListReportsABadFolderEntry) {
    const CommandRun r = run_command({"walls", "list", kBroken + "duplicate_id.yaml", kSource + "/walls/grid.yaml"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.out.find("grid"), std::string::npos);
    EXPECT_NE(r.err.find("duplicate id 3"), std::string::npos);
}

TEST(WallsCommand, GenerateWritesAFileAndWillNotOverwriteIt) {
    const fs::path dir = fs::temp_directory_path() / ("climb_walls_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string out = (dir / "p.yaml").string();
    fs::remove(out);
    const CommandRun first = run_command({"walls", "generate", "poisson", "--seed", "4", "--min_distance", "0.25",
                                   "--name", "p", "-o", out});
    EXPECT_EQ(first.code, 0) << first.err;
    const Wall w = load_wall(out);
    FamilyParams p;
    p.min_distance = 0.25;
    const Wall expected = generate_wall("poisson", p, 4);
    EXPECT_EQ(w.holds, expected.holds);
    EXPECT_EQ(w.name, "p");
    EXPECT_NE(w.generator.find("command: climb walls generate poisson --seed 4 --min_distance 0.25 --name p"),
              std::string::npos)
        << w.generator;

    const CommandRun again = run_command({"walls", "generate", "grid", "--seed", "1", "-o", out});
    EXPECT_EQ(again.code, 2);
    EXPECT_NE(again.err.find("exists"), std::string::npos);
    EXPECT_EQ(load_wall(out).holds, expected.holds) << "left as it was";

    const CommandRun forced = run_command({"walls", "generate", "grid", "--seed", "1", "-o", out, "--force"});
    EXPECT_EQ(forced.code, 0) << forced.err;
    EXPECT_EQ(load_wall(out).holds.size(), 70u);
    fs::remove_all(dir);
}

TEST(WallsCommand, GenerateToStdout) {
    const CommandRun r = run_command({"walls", "generate", "ladder", "--seed", "2", "--spacing", "0.3"});
    EXPECT_EQ(r.code, 0) << r.err;
    FamilyParams p;
    p.spacing = 0.3;
    EXPECT_EQ(parse_wall(r.out, "<stdout>").holds, generate_wall("ladder", p, 2).holds);
}

TEST(WallsCommand, GenerateRefusesBadInput) {
    const CommandRun unknown = run_command({"walls", "generate", "spiral", "--seed", "1"});
    EXPECT_EQ(unknown.code, 2);
    EXPECT_NE(unknown.err.find("unknown family 'spiral'"), std::string::npos) << unknown.err;
    const CommandRun foreign = run_command({"walls", "generate", "grid", "--seed", "1", "--min_distance", "0.2"});
    EXPECT_EQ(foreign.code, 2);
    EXPECT_NE(foreign.err.find("no parameter --min_distance"), std::string::npos) << foreign.err;
    EXPECT_EQ(foreign.out, "");
    const CommandRun impossible = run_command({"walls", "generate", "uniform", "--seed", "1", "--goal", "9"});
    EXPECT_EQ(impossible.code, 2);
    EXPECT_NE(impossible.err.find("goal"), std::string::npos) << impossible.err;
}
