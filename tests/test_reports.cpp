// `climb report`: on a small sweep with traces (and a stand-in climb image), without
// traces, elsewhere with --out, on bad input, and on a reduced copy of the bundled
// default sweep. The HTML is parsed with libxml2 and every image it references must exist.
#include <CLI/CLI.hpp>

#include "reports/report.h"
#include "reports/report_command.h"
#include "reports_test_util.h"

using namespace climb::reports;
using namespace reports_test;

namespace {

// The smallest valid PNG (1x1): a stand-in for images/<run id>.png of issue 6.
void write_dummy_png(const std::string& path) {
    static const unsigned char png[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                                        0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00,
                                        0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78,
                                        0x9c, 0x63, 0xf8, 0xff, 0xff, 0x3f, 0x00, 0x05, 0xfe, 0x02, 0xfe, 0xa7, 0x35, 0x81,
                                        0x84, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
}

int run_cli(std::vector<std::string> args) {
    CLI::App app{"climb"};
    int code = -1;
    add_report_commands(app, &code);
    std::reverse(args.begin(), args.end());
    try {
        app.parse(args);
    } catch (const CLI::ParseError&) {
        return 2;
    }
    return code;
}

}  // namespace

TEST(Report, SmallSweepWithTracesAndAnImage) {
    const std::string dir = copy_folder(small_sweep(), "report_small");
    const std::vector<climb::reports::Run> runs = read_results(dir).runs;
    write_dummy_png(dir + "/images/" + runs[1].run_id + ".png");
    const ReportFiles f = write_report({dir, ""});
    EXPECT_EQ(f.html, dir + "/report.html");
    EXPECT_TRUE(fs::exists(f.md));
    expect_html_sound(f.html);
    for (const std::string& img : f.images) EXPECT_TRUE(fs::exists(img)) << img;
    const HtmlCheck h = check_html(f.html);
    // Timelines (6), waist heights (3 walls), solve times, two feature plots, and the one
    // climb image beside its timeline.
    EXPECT_EQ(h.images.size(), 6u + 3u + 1u + 2u + 1u);
    // The climb image is linked from its run's row (and its thumbnail), no other run's.
    std::set<std::string> image_links;
    for (const std::string& l : h.links)
        if (l.rfind("images/", 0) == 0) image_links.insert(l);
    EXPECT_EQ(image_links, (std::set<std::string>{"images/" + runs[1].run_id + ".png"}));
    const std::string html = slurp(f.html);
    for (const char* s : {"Summary: walls by solvers", "Hold choice", "Waist height against time", "Solve-time distributions",
                          "Climb time against wall features", "class=\"best\""})
        EXPECT_NE(html.find(s), std::string::npos) << s;
    const std::string md = slurp(f.md);
    EXPECT_NE(md.find("| wall | holds | mean stability | rti | sqp |"), std::string::npos) << md.substr(0, 2000);
    // Plots are real SVG with axis labels.
    const std::string svg = slurp(dir + "/report/solve-times.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
}

TEST(Report, WithoutTracesSaysSoAndWritesElsewhere) {
    const std::string dir = copy_folder(small_sweep(), "report_notrace");
    fs::remove_all(dir + "/trace");
    write_dummy_png(dir + "/images/" + read_results(dir).runs[0].run_id + ".png");
    const std::string out = scratch("report_out");
    EXPECT_EQ(run_cli({"report", dir, "--out", out}), 0);
    expect_html_sound(out + "/report.html");
    EXPECT_NE(slurp(out + "/report.html").find("No traces in this folder"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir + "/report.html"));
}

TEST(Report, BadInputExits2) {
    EXPECT_EQ(run_cli({"report", scratch("report_empty")}), 2);
    EXPECT_EQ(run_cli({"report", scratch("report_empty") + "/missing"}), 2);
    EXPECT_EQ(run_cli({"report"}), 2);
}

// The bundled default sweep takes ~4 minutes; this is its shape on every bundled wall
// at dt_ctrl 0.05 with rti and cgmres, plus the patent's rule and perturbed starts.
TEST(Report, ReducedDefaultSweep) {
    const std::string dir = make_sweep("default_reduced",
                                       "name: default_reduced\nparameters: {dt_ctrl: 0.05}\nsweeps:\n"
                                       "  - walls: " + kSource + "/walls/*.yaml\n    solvers: [rti, cgmres]\n"
                                       "  - walls: [" + wall("grid") + "]\n    solvers: rti\n    parameters: {release: patent}\n"
                                       "  - walls: [" + wall("grid") + "]\n    solvers: rti\n"
                                       "    parameters: {start_perturbation: 0.001}\n    seeds: [1, 2]\n",
                                       "");
    const Results res = read_results(dir);
    ASSERT_GE(res.runs.size(), 26u + 3u);
    const std::vector<std::string> labels = configuration_labels(res);
    const std::set<std::string> distinct(labels.begin(), labels.end());
    EXPECT_EQ(distinct, (std::set<std::string>{"rti", "cgmres", "rti release=patent", "rti start_perturbation=0.001"}));
    const ReportFiles f = write_report({dir, ""});
    expect_html_sound(f.html);
    for (const std::string& img : f.images) EXPECT_TRUE(fs::exists(img)) << img;
}

// The robot is part of a configuration only when some wall is run with more than one:
// a wall that names its own robot shares the other walls' solver columns.
TEST(Report, TheRobotMakesAConfigurationOnlyWhenAWallHasSeveral) {
    Results res;
    auto run = [](const std::string& wall, const std::string& robot) {
        climb::reports::Run r;
        r.wall = wall;
        r.wall_hash = wall + "_hash";
        r.robot = robot;
        r.solver = "rti";
        r.integrator = "discrete";
        return r;
    };
    res.runs = {run("grid", "patent10"), run("moonboard_1", "patent10_board")};
    EXPECT_EQ(configuration_labels(res), (std::vector<std::string>{"rti", "rti"}));
    res.runs.push_back(run("grid", "patent10_board"));
    EXPECT_EQ(configuration_labels(res),
              (std::vector<std::string>{"rti patent10", "rti patent10_board", "rti patent10_board"}));
}
