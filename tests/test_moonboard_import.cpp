// `climb walls import moonboard`: a hand-written holds + problems pair imports its good
// problems with the right holds, roles, start, finish and route, and skips the bad ones by
// problem id; the command's exit code says so; the real dataset imports whole, round-trips
// and reproduces the bundled MoonBoard walls byte for byte, the same on every run.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/csv.h"
#include "cli/moonboard_import.h"
#include "cli/wall_file.h"
#include "cli/walls_command.h"
#include "walls_command_run.h"

using namespace climb::walls;
namespace fs = std::filesystem;

namespace {

const std::string kSource = CLIMB_SOURCE_DIR;
const std::string kSmall = kSource + "/tests/data/moonboard_small/";
const std::string kDataset = CLIMB_MOONBOARD_DATA;  // tests/CMakeLists.txt
constexpr unsigned kFeet = (1u << 2) | (1u << 3);

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const Wall* wall_of(const MoonboardImport& imp, int problem_id) {
    for (const Wall& w : imp.walls)
        if (w.route && w.route->problem_id == problem_id) return &w;
    return nullptr;
}

const SkippedProblem* skipped_of(const MoonboardImport& imp, const std::string& problem_id) {
    for (const SkippedProblem& s : imp.skipped)
        if (s.problem_id == problem_id) return &s;
    return nullptr;
}

using climb::walls::test_support::CommandRun;
using climb::walls::test_support::run_command;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("climb_moonboard_" + name);
    fs::remove_all(dir);
    return dir;
}

bool have_dataset() {
    return fs::exists(kDataset + "/holds_moonboard2016.csv") && fs::exists(kDataset + "/problems_moonboard2016.csv");
}

}  // namespace

TEST(MoonboardImport, AGoodProblemBecomesAWallWithItsHoldsRolesStartFinishAndRoute) {
    const MoonboardImport imp = import_moonboard(kSmall + "holds.csv", kSmall + "problems.csv");
    const Wall* w = wall_of(imp, 1001);
    ASSERT_NE(w, nullptr);
    EXPECT_EQ(w->name, "moonboard_1001");
    EXPECT_EQ(moonboard_file_name(*w), "moonboard_1001.yaml");
    ASSERT_TRUE(w->route);
    EXPECT_EQ(w->route->board, "MoonBoard 2016");
    EXPECT_EQ(w->route->name, "Commas, and \"quotes\"") << "a quoted CSV field with a comma and quotes";
    EXPECT_EQ(w->route->setter, "A. Setter");
    EXPECT_EQ(w->route->grade, "6B+");
    EXPECT_EQ(w->route->grade_index, 4);
    EXPECT_EQ(w->width, 2.44);
    EXPECT_EQ(w->height, 3.9);

    // 12 kickboard footholds for the feet (A, C, E, G, I, K at y = 0 and 0.2), then the
    // problem's holds in the file's order: start F5 E6, mid G8 B7, finish D18.
    ASSERT_EQ(w->holds.size(), 17u);
    const double kick_x[] = {-1.0, -0.6, -0.2, 0.2, 0.6, 1.0};
    for (int i = 0; i < 12; ++i) {
        const Hold& h = w->holds[static_cast<std::size_t>(i)];
        EXPECT_EQ(h.id, i);
        EXPECT_EQ(h.x, kick_x[i % 6]) << i;
        EXPECT_EQ(h.y, i < 6 ? 0.0 : 0.2) << i;
        EXPECT_EQ(h.stability, 0.5);
        EXPECT_EQ(h.limb_mask, kFeet) << "kickboard holds are for the feet only";
    }
    EXPECT_EQ(w->holds[0].label, "kickboard A1");
    EXPECT_EQ(w->holds[11].label, "kickboard K2");
    struct Expected {
        const char* label;
        double x, y, stability;
    };
    // x = x_m - 1.2, y = y_m + 0.27, stability = (mean ease + 1) / 10.
    const Expected route[] = {{"F5", 0.0, 1.17, 0.85}, {"E6", -0.2, 1.37, 0.45}, {"G8", 0.2, 1.77, 1.0},
                              {"B7", -0.8, 1.57, 0.1}, {"D18", -0.4, 3.77, 0.6}};
    for (int i = 0; i < 5; ++i) {
        const Hold& h = w->holds[static_cast<std::size_t>(12 + i)];
        EXPECT_EQ(h.id, 12 + i);
        EXPECT_EQ(h.label, route[i].label);
        EXPECT_EQ(h.x, route[i].x) << h.label << " rounded to 0.1 mm: no 0.4 - 1.2 round-off";
        EXPECT_EQ(h.y, route[i].y) << h.label;
        EXPECT_EQ(h.stability, route[i].stability) << h.label;
        EXPECT_EQ(h.limb_mask, kAllLimbs) << h.label;
    }
    // Right hand on the right-most start hold (F5, x = 0), left on E6; feet on the kickboard
    // at x = +-0.2, y = 0.
    EXPECT_EQ(w->start, (std::map<int, int>{{0, 12}, {1, 13}, {2, 3}, {3, 2}}));
    EXPECT_EQ(w->finish, std::vector<int>{16});
    EXPECT_EQ(w->goal_height, 3.37) << "the finish row - 0.4 m";
    EXPECT_NE(w->generator.find("family: moonboard"), std::string::npos) << w->generator;
    EXPECT_EQ(w->generator.find(kSource), std::string::npos) << "no paths in the provenance";
}

TEST(MoonboardImport, OneStartHoldTakesBothHandsAndEveryFinishHoldIsKept) {
    const MoonboardImport imp = import_moonboard(kSmall + "holds.csv", kSmall + "problems.csv");
    const Wall* w = wall_of(imp, 1004);
    ASSERT_NE(w, nullptr);
    // start E6, mid G8, finish H18 D18
    EXPECT_EQ(w->holds.at(12).label, "E6");
    EXPECT_EQ(w->start.at(0), 12);
    EXPECT_EQ(w->start.at(1), 12);
    EXPECT_EQ(w->finish, (std::vector<int>{14, 15}));
    EXPECT_EQ(w->route->grade, "7A");
}

TEST(MoonboardImport, BadProblemsAreSkippedByProblemIdAndTheRestImport) {
    const MoonboardImport imp = import_moonboard(kSmall + "holds.csv", kSmall + "problems.csv");
    ASSERT_EQ(imp.walls.size(), 2u);
    EXPECT_EQ(imp.walls[0].name, "moonboard_1001");
    EXPECT_EQ(imp.walls[1].name, "moonboard_1004");
    ASSERT_EQ(imp.skipped.size(), 2u);
    const SkippedProblem* unknown = skipped_of(imp, "1002");
    ASSERT_NE(unknown, nullptr);
    EXPECT_EQ(unknown->field, "mid_holds");
    EXPECT_EQ(unknown->to_string(), "problems.csv: row 2: problem 1002: mid_holds: unknown hold Z99 (not in holds.csv)");
    const SkippedProblem* no_finish = skipped_of(imp, "1003");
    ASSERT_NE(no_finish, nullptr);
    EXPECT_EQ(no_finish->to_string(), "problems.csv: row 3: problem 1003: finish_holds: no finish hold");
}

TEST(MoonboardImport, MalformedRowsAreSkippedWithTheirField) {
    const std::string header = "problem_id,name,setter,grade_font,grade_index,start_holds,mid_holds,finish_holds\n";
    const auto holds = climb::cli::read_csv(kSmall + "holds.csv");
    const auto problems = climb::cli::parse_csv(header +
                                                    "x7,a,b,6C,5,F5,,D18\n"          // id not an integer
                                                    "8,a,b,6C,five,F5,,D18\n"        // grade_index
                                                    "9,a,b,6C,5,F5;E6;G8,,D18\n"     // three start holds
                                                    "10,a,b,6C,5,F5,F5,D18\n"        // a hold twice
                                                    "11,a,b,6C,5,F5;;E6,,D18\n"      // an empty hold id
                                                    "12,a,b,6C,5,F5,,D18,extra\n"    // a field too many
                                                    "13,a,b,6C,5,F5,,D18\n"
                                                    "13,a,b,6C,5,E6,,D18\n",         // the id again
                                                "p.csv");
    const MoonboardImport imp = import_moonboard(holds, "holds.csv", problems, "p.csv");
    ASSERT_EQ(imp.walls.size(), 1u);
    EXPECT_EQ(imp.walls[0].name, "moonboard_13");
    const std::vector<std::pair<std::string, std::string>> expected = {
        {"problem_id", "'x7' is not a non-negative integer"},
        {"grade_index", "'five' is not a non-negative integer"},
        {"start_holds", "3 start holds (two hands: at most 2)"},
        {"mid_holds", "hold F5 named twice (also in start_holds)"},
        {"start_holds", "an empty hold id in 'F5;;E6'"},
        {"<row>", "has 9 fields, the header 8"},
        {"problem_id", "given twice (also row 7)"}};
    ASSERT_EQ(imp.skipped.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(imp.skipped[i].field, expected[i].first) << i;
        EXPECT_EQ(imp.skipped[i].message, expected[i].second) << i;
    }
}

TEST(MoonboardImport, ABadHoldsFileOrAMissingColumnIsAnErrorNamingTheFile) {
    const auto problems = climb::cli::read_csv(kSmall + "problems.csv");
    const auto bad_holds = climb::cli::parse_csv(
        "hold_id,x_m,y_m,ease_left_0_9,ease_right_0_9\nA1,0.2,0.1,3,3\nB1,0.4,0.1,11,3\n", "h.csv");
    try {
        import_moonboard(bad_holds, "h.csv", problems, "problems.csv");
        FAIL() << "accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "h.csv: row 2: hold B1: ease_left_0_9: '11' is not a number in [0, 9]");
    }
    const auto no_ease = climb::cli::parse_csv("hold_id,x_m,y_m\nA1,0.2,0.1\n", "h.csv");
    EXPECT_THROW(import_moonboard(no_ease, "h.csv", problems, "problems.csv"), std::runtime_error);
}

TEST(MoonboardImport, TheCommandWritesTheGoodOnesAndExitsThreeWhenSomeAreSkipped) {
    const fs::path out = scratch("command");
    const CommandRun r = run_command({"walls", "import", "moonboard", "--holds", kSmall + "holds.csv", "--problems",
                                      kSmall + "problems.csv", "--out", out.string()});
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.out.find("imported 2 of 4 problems"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("problem 1002: mid_holds: unknown hold Z99"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("problem 1003: finish_holds: no finish hold"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out / "moonboard_1001.yaml"));
    EXPECT_TRUE(fs::exists(out / "moonboard_1004.yaml"));
    EXPECT_FALSE(fs::exists(out / "moonboard_1002.yaml"));
    const Wall back = load_wall((out / "moonboard_1001.yaml").string());
    EXPECT_EQ(back.finish, std::vector<int>{16});

    // Again: the same bytes, nothing refused. A file edited since is kept unless --force.
    const std::string first = read_text((out / "moonboard_1001.yaml").string());
    EXPECT_EQ(run_command({"walls", "import", "moonboard", "--holds", kSmall + "holds.csv", "--problems",
                           kSmall + "problems.csv", "--out", out.string()}).code, 3);
    EXPECT_EQ(read_text((out / "moonboard_1001.yaml").string()), first);
    std::ofstream(out / "moonboard_1001.yaml", std::ios::app) << "# edited\n";
    const CommandRun edited = run_command({"walls", "import", "moonboard", "--holds", kSmall + "holds.csv",
                                           "--problems", kSmall + "problems.csv", "--out", out.string()});
    EXPECT_EQ(edited.code, 2);
    EXPECT_NE(edited.err.find("exists with other content"), std::string::npos) << edited.err;
    EXPECT_EQ(run_command({"walls", "import", "moonboard", "--holds", kSmall + "holds.csv", "--problems",
                           kSmall + "problems.csv", "--out", out.string(), "--force"}).code, 3);
    EXPECT_EQ(read_text((out / "moonboard_1001.yaml").string()), first);
    fs::remove_all(out);
}

TEST(MoonboardImport, TheDatasetImportsWholeAndReproducesTheBundledWalls) {
    if (!have_dataset()) GTEST_SKIP() << "no MoonBoard dataset at " << kDataset << " (CLIMB_MOONBOARD_DATA)";
    const fs::path out = scratch("dataset");
    const std::string holds = kDataset + "/holds_moonboard2016.csv", problems = kDataset + "/problems_moonboard2016.csv";
    const CommandRun r = run_command({"walls", "import", "moonboard", "--holds", holds, "--problems", problems, "--out",
                                      out.string()});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    int files = 0;
    for (const auto& e : fs::directory_iterator(out)) files += e.path().extension() == ".yaml";
    EXPECT_EQ(files, 262);
    for (const char* name : {"moonboard_29901.yaml", "moonboard_34383.yaml"})
        EXPECT_EQ(read_text((out / name).string()), read_text(kSource + "/walls/" + name)) << name << " byte for byte";

    // Every wall reads back as itself, and keeps its CSV row's words (names with commas
    // and quotes included).
    const MoonboardImport imp = import_moonboard(holds, problems);
    const climb::cli::CsvFile csv = climb::cli::read_csv(problems);
    ASSERT_EQ(imp.walls.size() + 1, csv.rows.size());
    for (std::size_t i = 0; i < imp.walls.size(); ++i) {
        const Wall& w = imp.walls[i];
        EXPECT_EQ(load_wall((out / moonboard_file_name(w)).string()), w) << w.name;
        EXPECT_EQ(std::to_string(w.route->problem_id), csv.rows[i + 1][0]);
        EXPECT_EQ(w.route->name, csv.rows[i + 1][4]) << w.name;
        EXPECT_EQ(w.route->setter, csv.rows[i + 1][5]) << w.name;
        EXPECT_FALSE(w.finish.empty()) << w.name;
    }
    fs::remove_all(out);
}
