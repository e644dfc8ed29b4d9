// Climb images (cli/render): a tiny results folder written here, rendered off-screen
// (OSMesa: no X server), and its pixels, sizes, bytes, frames and text chunks checked.
#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/render/field.h"
#include "cli/render/picture.h"
#include "cli/render/png_io.h"
#include "cli/render/render_run.h"
#include "cli/render/scene.h"
#include "cli/render/style.h"
#include "cli/wall_file.h"

namespace fs = std::filesystem;
using namespace climb::render;

namespace {

const char* kRunId = "tiny-rti-0000000000000001";
const char* kHash = "00000000deadbeef";

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

// Three holds, a three-link robot (two limbs) standing still at known joints:
// waist (0, 0.7); link a to (0.2, 0.9), link b (a's child) to (0.2, 1.2) = tip 0 on hold 2;
// link c to (0, 0.4) = tip 1.
struct TinyFolder {
    fs::path dir;
    explicit TinyFolder(const std::string& name, const std::vector<std::string>& run_ids = {kRunId}) {
        dir = fs::path(::testing::TempDir()) / ("climb_render_" + name);
        fs::remove_all(dir);
        write(dir / "walls" / (std::string(kHash) + ".yaml"),
              "name: tiny\nwidth: 1\nheight: 1.5\ngoal_height: 1.2\nholds:\n"
              "  - {id: 0, x: -0.3, y: 0.3, stability: 1}\n"
              "  - {id: 1, x: 0.3, y: 0.3, stability: 0.5}\n"
              "  - {id: 2, x: 0, y: 1.2, stability: 0.8}\n");
        write(dir / "robots" / "tri3.yaml",
              "name: tri3\nbase: {name: waist, nominal: [0, 0.7]}\ndynamics: {model: kinematic}\nlinks:\n"
              "  - {name: a, parent: waist, length: 0.28, limits: [-3, 3], nominal: 0.785}\n"
              "  - {name: b, parent: a, length: 0.3, limits: [-3, 3], nominal: 0.785}\n"
              "  - {name: c, parent: waist, length: 0.3, limits: [-3, 3], nominal: -1.57}\n"
              "tips:\n  - {name: hand, link: b}\n  - {name: foot, link: c}\n");
        std::string runs =
            "run_id,wall,wall_file,wall_hash,robot,solver,solver_version,integrator,dt_ctrl,goal_height,sigma,release,"
            "seed,repeat,climbed,climb_time_s,best_height_m,n_grasps,limbs,hold_sequences,support_min,"
            "support_ge3_frac,downward_regrasps,status,error\n";
        std::string grasps = "run_id,limb,limb_name,hold_id,start_s,end_s\n";
        for (const std::string& id : run_ids) {
            runs += id + ",tiny,tiny.yaml," + kHash + ",tri3,rti,1,discrete,0.5,1.2,100,arbitrated,0,0,false,,0.7,1,hand;foot,2;,1,0,0,not_climbed,\n";
            grasps += id + ",0,hand,2,0,2\n";
            std::string trace = "t_s,tip0_x,tip0_y,tip1_x,tip1_y,flying,joint0_x,joint0_y,joint1_x,joint1_y,joint2_x,joint2_y,joint3_x,joint3_y\n";
            for (int i = 0; i <= 4; ++i)
                trace += std::to_string(0.5 * i) + ",0.2,1.2,0,0.4,-1,0,0.7,0.2,0.9,0.2,1.2,0,0.4\n";
            write(dir / "trace" / (id + ".csv"), trace);
        }
        write(dir / "runs.csv", runs);
        write(dir / "grasps.csv", grasps);
    }
    ~TinyFolder() { fs::remove_all(dir); }

    RenderOptions options() const {
        RenderOptions o;
        o.robots_dir = (dir / "robots").string();
        o.frame_interval = 0.5;
        return o;
    }
    Image overview(const std::string& id = kRunId) const { return read_png((dir / "images" / (id + ".png")).string()); }
};

int dist(Rgba a, Rgba b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }

Rgba pixel(const Image& img, Vec2 p) {
    return img.at(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}

}  // namespace

TEST(Render, DrawsHoldsLinksAndBackgroundWhereTheyAre) {
    TinyFolder f("pixels");
    RenderOptions o = f.options();
    o.field = false;  // the background is then one colour, kWallColor
    o.frames = o.gif = false;
    std::string err;
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    const Image img = f.overview();
    const PlotLayout L = plot_layout(climb::walls::load_wall((f.dir / "walls" / (std::string(kHash) + ".yaml")).string()),
                                     img.width, img.height, false);
    // Hold discs: their stability colour at the centre.
    EXPECT_LE(dist(pixel(img, L.to_px({-0.3, 0.3})), stability_color(1.0)), 1);
    EXPECT_LE(dist(pixel(img, L.to_px({0.3, 0.3})), stability_color(0.5)), 1);
    // Links: the limb's colour along the segment between its joints (last pose, solid).
    for (double t : {0.3, 0.5, 0.7}) {
        EXPECT_LE(dist(pixel(img, L.to_px({0.2 * t, 0.7 + 0.2 * t})), limb_color(0)), 1) << "link a at " << t;
        EXPECT_LE(dist(pixel(img, L.to_px({0.2, 0.9 + 0.3 * t})), limb_color(0)), 1) << "link b at " << t;
        EXPECT_LE(dist(pixel(img, L.to_px({0.0, 0.7 - 0.3 * t})), limb_color(1)), 1) << "link c at " << t;
    }
    // Away from everything: the wall's background.
    for (Point p : {Point{-0.4, 0.9}, Point{0.35, 0.75}, Point{-0.2, 0.05}})
        EXPECT_EQ(pixel(img, L.to_px(p)), kWallColor) << p.x << ", " << p.y;
    // Outside the wall, below the title: the panel's white.
    EXPECT_EQ(img.at(2, img.height - 2), kPanelColor);
}

TEST(Render, HeatMapIsTheSpecsField) {
    TinyFolder f("field");
    RenderOptions o = f.options();
    o.frames = o.gif = false;
    std::string err;
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    const Image img = f.overview();
    const climb::walls::Wall wall = climb::walls::load_wall((f.dir / "walls" / (std::string(kHash) + ".yaml")).string());
    const PlotLayout L = plot_layout(wall, img.width, img.height, false);
    // W far from holds is the hold count; at a hold of stability 1, one term is 0.
    EXPECT_NEAR(field_w(wall, 100, -0.3, 0.3), (1 - 0.5 / (1 + 100 * 0.36)) * (1 - 0.5 / (1 + 100 * 0.36)) +
                                                  std::pow(1 - 0.8 / (1 + 100 * (0.09 + 0.81)), 2), 1e-12);
    // The heat map's colour: the depth 3 - W on the wall's colour scale (texture filtering
    // between grid cells: a few levels off at most).
    const FieldScale sc = field_scale(wall, 100);
    EXPECT_NEAR(sc.hi, 3 - field_w(wall, 100, -0.3, 0.3), 1e-12);  // the deepest hold centre: stability 1
    for (Point p : {Point{-0.4, 0.9}, Point{0.35, 0.75}}) {
        const double depth = 3 - field_w(wall, 100, p.x, p.y);
        EXPECT_LE(dist(pixel(img, L.to_px(p)), field_color(sc.normalise(depth))), 3) << p.x << ", " << p.y;
    }
    EXPECT_LE(dist(pixel(img, L.to_px({-0.3, 0.3})), stability_color(1.0)), 1);
}

TEST(Render, ImageSizesFollowTheOptions) {
    TinyFolder f("sizes");
    RenderOptions o = f.options();
    o.width = 500;
    o.height = 400;
    o.frame_width = 300;
    o.frame_height = 200;
    o.scale = 1.5;
    std::string err;
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    const Image img = f.overview();
    EXPECT_EQ(img.width, 750);
    EXPECT_EQ(img.height, 600);
    const Image fr = read_png((f.dir / "images" / kRunId / "frame_0000.png").string());
    EXPECT_EQ(fr.width, 450);
    EXPECT_EQ(fr.height, 300);
}

TEST(Render, SameTraceGivesTheSameBytes) {
    TinyFolder f("bytes");
    const RenderOptions o = f.options();
    std::string err;
    const fs::path img = f.dir / "images";
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    const std::string png1 = slurp(img / (std::string(kRunId) + ".png")), gif1 = slurp(img / (std::string(kRunId) + ".gif")),
                      fr1 = slurp(img / kRunId / "frame_0002.png");
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    EXPECT_FALSE(png1.empty());
    EXPECT_EQ(png1, slurp(img / (std::string(kRunId) + ".png")));
    EXPECT_EQ(gif1, slurp(img / (std::string(kRunId) + ".gif")));
    EXPECT_EQ(fr1, slurp(img / kRunId / "frame_0002.png"));
}

TEST(Render, FramesAndGifHaveOneImagePerInterval) {
    TinyFolder f("gif");
    const RenderOptions o = f.options();  // trace 0..2 s, every 0.5 s: 5 frames
    std::string err;
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(f.dir / "images" / kRunId)) pngs += e.path().extension() == ".png";
    EXPECT_EQ(pngs, 5);
    int gerr = 0;
    GifFileType* gif = DGifOpenFileName((f.dir / "images" / (std::string(kRunId) + ".gif")).c_str(), &gerr);
    ASSERT_NE(gif, nullptr) << GifErrorString(gerr);
    ASSERT_EQ(DGifSlurp(gif), GIF_OK);
    EXPECT_EQ(gif->ImageCount, 5);
    EXPECT_EQ(gif->SWidth, o.frame_width);
    EXPECT_EQ(gif->SHeight, o.frame_height);
    // The loop extension is there (NETSCAPE2.0 before the first image).
    bool loops = false;
    // (giflib files the extensions before an image with that image.)
    const SavedImage& first = gif->SavedImages[0];
    for (int i = 0; i < first.ExtensionBlockCount; ++i)
        loops |= first.ExtensionBlocks[i].ByteCount == 11 &&
                 std::string(reinterpret_cast<char*>(first.ExtensionBlocks[i].Bytes), 11) == "NETSCAPE2.0";
    EXPECT_TRUE(loops);
    DGifCloseFile(gif, &gerr);
}

TEST(Render, PngCarriesTheRunInTextChunks) {
    TinyFolder f("text");
    RenderOptions o = f.options();
    o.frames = o.gif = false;
    std::string err;
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    TextChunks text;
    read_png((f.dir / "images" / (std::string(kRunId) + ".png")).string(), &text);
    std::map<std::string, std::string> t(text.begin(), text.end());
    EXPECT_EQ(t["run_id"], kRunId);
    EXPECT_EQ(t["wall"], "tiny");
    EXPECT_EQ(t["solver"], "rti");
    EXPECT_EQ(t["wall_hash"], kHash);
    EXPECT_NE(t["parameters"].find("sigma=100"), std::string::npos) << t["parameters"];
    EXPECT_NE(t["parameters"].find("dt_ctrl=0.5"), std::string::npos);
    EXPECT_EQ(t.count("Creation Time"), 0u);  // nothing time-dependent
}

TEST(Render, ARunWithoutATraceIsAClearError) {
    TinyFolder f("notrace");
    fs::remove(f.dir / "trace" / (std::string(kRunId) + ".csv"));
    std::string err;
    EXPECT_FALSE(render_run(f.dir.string(), kRunId, f.options(), &err));
    EXPECT_NE(err.find("no trace: run with --trace or --images"), std::string::npos) << err;
    EXPECT_FALSE(render_run(f.dir.string(), "no-such-run", f.options(), &err));
    EXPECT_NE(err.find("no run no-such-run"), std::string::npos) << err;
    EXPECT_FALSE(render_run((f.dir / "nothing").string(), kRunId, f.options(), &err));
}

TEST(Render, AnUnknownRobotIsDrawnAsJoints) {
    TinyFolder f("norobot");
    RenderOptions o = f.options();
    o.robots_dir = (f.dir / "elsewhere").string();
    o.frames = o.gif = false;
    std::string err;
    EXPECT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
}

TEST(Render, ParallelRendersMatchSerialOnes) {
    const std::vector<std::string> ids = {"tiny-rti-a", "tiny-rti-b", "tiny-rti-c", "tiny-rti-d"};
    TinyFolder serial("serial", ids), parallel("parallel", ids);
    RenderOptions o = serial.options();
    o.frame_interval = 1.0;
    std::string err;
    for (const std::string& id : ids) ASSERT_TRUE(render_run(serial.dir.string(), id, o, &err)) << err;
    o.robots_dir = (parallel.dir / "robots").string();
    {
        RenderQueue q(parallel.dir.string(), o, 3);  // one OSMesa context per render, on three threads
        for (const std::string& id : ids) q.submit(id);
        EXPECT_TRUE(q.finish().empty());
    }
    for (const std::string& id : ids) {
        EXPECT_EQ(slurp(serial.dir / "images" / (id + ".png")), slurp(parallel.dir / "images" / (id + ".png"))) << id;
        EXPECT_EQ(slurp(serial.dir / "images" / (id + ".gif")), slurp(parallel.dir / "images" / (id + ".gif"))) << id;
    }
}

TEST(Render, QueueReportsFailuresAndKeepsGoing) {
    TinyFolder f("queue", {"tiny-rti-a", "tiny-rti-b"});
    fs::remove(f.dir / "trace" / "tiny-rti-a.csv");
    RenderOptions o = f.options();
    o.frames = o.gif = false;
    RenderQueue q(f.dir.string(), o, 2);
    q.submit("tiny-rti-a");
    q.submit("tiny-rti-b");
    const std::vector<std::string> failures = q.finish();
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_NE(failures[0].find("tiny-rti-a: "), std::string::npos);
    EXPECT_TRUE(fs::exists(f.dir / "images" / "tiny-rti-b.png"));
    EXPECT_TRUE(fs::exists(f.dir / "runs.csv"));
}

TEST(Render, RobotFileGivesBonesWithTheirLimbs) {
    const std::vector<Bone> b = read_robot_bones(std::string(CLIMB_SOURCE_DIR) + "/codegen/robots/patent10.yaml");
    ASSERT_EQ(b.size(), 10u);
    EXPECT_EQ(b[0].from, 0);  // torso off the waist, shared by both arms
    EXPECT_EQ(b[0].limb, -1);
    EXPECT_EQ(b[2].from, 2);  // right forearm from the right upper arm's end
    EXPECT_EQ(b[2].limb, 0);
    EXPECT_EQ(b[5].limb, -1);  // pelvis
    EXPECT_EQ(b[9].from, 9);
    EXPECT_EQ(b[9].limb, 3);
}

// A disturbance (runs.csv disturbance_events) is drawn where it happened: a red cross
// over the hold that gave way, only in frames from its time on.
TEST(Render, MarksWhereAHoldGaveWay) {
    TinyFolder f("disturbance");
    std::string runs = slurp(f.dir / "runs.csv");
    const std::size_t eol = runs.find('\n');
    runs.insert(eol, ",disturbance,disturbance_events");
    runs.insert(runs.size() - 1, ",hold 1 gave way at 1.00 s,fail 1 1 0.3 0.3");
    write(f.dir / "runs.csv", runs);
    RenderOptions o = f.options();
    o.field = false;
    o.gif = false;
    std::string err;
    ASSERT_TRUE(render_run(f.dir.string(), kRunId, o, &err)) << err;
    const Image img = f.overview();
    const PlotLayout L = plot_layout(climb::walls::load_wall((f.dir / "walls" / (std::string(kHash) + ".yaml")).string()),
                                     img.width, img.height, false);
    EXPECT_LE(dist(pixel(img, L.to_px({0.3, 0.3})), kFailColor), 8) << "the cross over hold 1";
    EXPECT_LE(dist(pixel(img, L.to_px({-0.3, 0.3})), stability_color(1.0)), 1) << "hold 0 as it was";
    // The first frame (t = 0) is before it: hold 1 as it was there.
    const Image frame = read_png((f.dir / "images" / kRunId / "frame_0000.png").string());
    const PlotLayout Lf = plot_layout(climb::walls::load_wall((f.dir / "walls" / (std::string(kHash) + ".yaml")).string()),
                                      frame.width, frame.height, true);
    EXPECT_GT(dist(pixel(frame, Lf.to_px({0.3, 0.3})), kFailColor), 40);
}
