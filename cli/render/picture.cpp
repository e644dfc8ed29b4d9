#include "cli/render/picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "cli/render/style.h"

namespace climb::render {
namespace {

std::string fixed(double v, int digits) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

// A tick step of 1, 2 or 5 times a power of ten giving about `n` ticks over `range`.
double nice_step(double range, int n) {
    const double raw = range / std::max(1, n);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

Rgba faded(Rgba c, double strength) { return mix(kPanelColor, c, strength); }

}  // namespace

struct ClimbPainter::View {
    int width = 0, height = 0, ss = 1;
    bool frame = false;
    double t = 0.0;
};

PlotLayout plot_layout(const walls::Wall& wall, int width, int height, bool frame) {
    PlotLayout L;
    const double W = width, H = height;
    L.u = std::max(0.55, std::min(W / 1200.0, H / 900.0) * (frame ? 1.25 : 1.0));
    L.margin = 14 * L.u;
    const double axis_w = 34 * L.u;
    const double avail_w = W * 0.55 - axis_w - L.margin, avail_h = H - 2 * L.margin;
    L.ppm = std::min(avail_w / wall.width, avail_h / wall.height);
    L.x0 = L.margin + axis_w;
    L.y0 = L.margin + (avail_h - wall.height * L.ppm) / 2;
    L.x1 = L.x0 + wall.width * L.ppm;
    L.y1 = L.y0 + wall.height * L.ppm;
    L.panel_x0 = L.x1 + 64 * L.u;  // room for the goal label
    L.panel_x1 = W - L.margin;
    L.wall_width = wall.width;
    return L;
}

std::size_t sample_at(const Scene& s, double t) {
    const auto it = std::upper_bound(s.trace.begin(), s.trace.end(), t,
                                     [](double v, const TraceSample& x) { return v < x.t; });
    return it == s.trace.begin() ? 0 : static_cast<std::size_t>(it - s.trace.begin()) - 1;
}

ClimbPainter::ClimbPainter(const Scene& scene, const RenderOptions& options)
    : scene_(scene), opt_(options), field_scale_(field_scale(scene.wall, scene.sigma)) {}

// Contours at a quarter, half and three quarters of the colour scale.
const std::vector<Segment2>& ClimbPainter::field_contours(int nx, int ny) {
    auto it = contours_.find({nx, ny});
    if (it != contours_.end()) return it->second;
    std::vector<Segment2> all;
    for (double t : {0.25, 0.5, 0.75}) {
        const std::vector<Segment2> c = contour(field(nx, ny), field_scale_.lo + t * (field_scale_.hi - field_scale_.lo));
        all.insert(all.end(), c.begin(), c.end());
    }
    return contours_.emplace(std::make_pair(nx, ny), std::move(all)).first->second;
}
ClimbPainter::~ClimbPainter() = default;

GlCanvas& ClimbPainter::canvas(int w, int h) {
    auto& c = canvases_[{w, h}];
    if (!c) c = std::make_unique<GlCanvas>(w, h);
    return *c;
}

const FieldGrid& ClimbPainter::field(int nx, int ny) {
    auto it = fields_.find({nx, ny});
    if (it == fields_.end()) it = fields_.emplace(std::make_pair(nx, ny), field_depth_grid(scene_.wall, scene_.sigma, nx, ny)).first;
    return it->second;
}

const Image& ClimbPainter::field_texture(int nx, int ny) {
    auto it = textures_.find({nx, ny});
    if (it != textures_.end()) return it->second;
    const FieldGrid& g = field(nx, ny);
    Image tex(nx, ny);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            // sqrt: the wells' rims stay visible, not only their centres.
            const Rgba c = field_color(field_scale_.normalise(g.at(i, j)));
            std::uint8_t* p = &tex.rgba[(static_cast<std::size_t>(j) * nx + i) * 4];
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            p[3] = 255;
        }
    return textures_.emplace(std::make_pair(nx, ny), std::move(tex)).first->second;
}

Image ClimbPainter::overview() {
    View v;
    v.width = static_cast<int>(std::lround(opt_.width * opt_.scale));
    v.height = static_cast<int>(std::lround(opt_.height * opt_.scale));
    v.ss = std::max(1, opt_.supersample);
    return draw(v);
}

Image ClimbPainter::frame(double t) {
    View v;
    v.width = static_cast<int>(std::lround(opt_.frame_width * opt_.scale));
    v.height = static_cast<int>(std::lround(opt_.frame_height * opt_.scale));
    v.ss = std::max(1, opt_.frame_supersample);
    v.frame = true;
    v.t = t;
    return draw(v);
}

Image ClimbPainter::draw(const View& v) {
    const Scene& s = scene_;
    const walls::Wall& wall = s.wall;
    const double W = v.width, H = v.height;
    const PlotLayout L = plot_layout(wall, v.width, v.height, v.frame);
    const double u = L.u, m = L.margin, ppm = L.ppm;
    const double px0 = L.x0, py0 = L.y0, px1 = L.x1, py1 = L.y1, panel_x0 = L.panel_x0, panel_x1 = L.panel_x1;
    auto P = [&L](const Point& p) { return L.to_px(p); };
    const double floor_px = 9.0 * std::max(0.5, std::min(W / 640.0, H / 480.0));
    auto fs = [&](double px) { return std::max(px * u, floor_px); };

    const double t_end = s.trace.back().t;
    const double t_now = v.frame ? std::min(v.t, t_end) : t_end;
    const std::size_t i_now = sample_at(s, t_now);
    // Words of `str` on lines no wider than `max_w` at `px` (a word is never split).
    auto wrap = [&](const std::string& str, double px, double max_w) {
        std::vector<std::string> out;
        std::string line, word;
        auto flush_word = [&] {
            if (word.empty()) return;
            const std::string cand = line.empty() ? word : line + " " + word;
            if (!line.empty() && font_.width(cand, px) > max_w) {
                out.push_back(line);
                line = word;
            } else {
                line = cand;
            }
            word.clear();
        };
        for (char c : str) {
            if (c == ' ')
                flush_word();
            else
                word += c;
        }
        flush_word();
        if (!line.empty()) out.push_back(line);
        return out;
    };

    struct TextItem {
        double x, y;
        std::string text;
        TextStyle style;
    };
    std::vector<TextItem> texts;
    auto text = [&](double x, double y, const std::string& str, double px, Rgba c, double align = 0, double valign = 0,
                    bool bold = false, bool halo = false) {
        TextStyle st;
        st.px = px;
        st.color = c;
        st.align = align;
        st.valign = valign;
        st.bold = bold;
        if (halo) st.halo = rgb(0xffffff, 230);
        texts.push_back({x, y, str, st});
    };

    GlCanvas& gl = canvas(v.width * v.ss, v.height * v.ss);
    gl.begin();
    gl.clear(kPanelColor);
    // Layout is in final pixels; the canvas is ss times larger (k), scaled at each call.
    const double k = v.ss;
    auto S = [k](Vec2 p) { return Vec2{p.x * k, p.y * k}; };

    // --- the wall: field heat map, contours ---
    if (opt_.field) {
        const int nx = std::max(8, static_cast<int>(std::ceil(wall.width * ppm / 2))),
                  ny = std::max(8, static_cast<int>(std::ceil(wall.height * ppm / 2)));
        gl.textured_rect(px0 * k, py0 * k, px1 * k, py1 * k, field_texture(nx, ny));
        // Grid cell centre (i, j) -> pixels.
        auto gp = [&](double i, double j) {
            return Vec2{(px0 + (i + 0.5) * (px1 - px0) / nx) * k, (py0 + (j + 0.5) * (py1 - py0) / ny) * k};
        };
        std::vector<std::pair<Vec2, Vec2>> segs;
        for (const Segment2& sg : field_contours(nx, ny)) segs.emplace_back(gp(sg.ax, sg.ay), gp(sg.bx, sg.by));
        gl.segments(segs, 1.0 * u * k, kContourColor);
    } else {
        gl.rect(px0 * k, py0 * k, px1 * k, py1 * k, kWallColor);
    }
    // Frame of the wall and height ticks.
    const Rgba axis = rgb(0x9a9a9a);
    for (auto [a, b] : {std::pair<Vec2, Vec2>{{px0, py0}, {px1, py0}}, {{px1, py0}, {px1, py1}}, {{px1, py1}, {px0, py1}}, {{px0, py1}, {px0, py0}}})
        gl.segment(S(a), S(b), 1.0 * u * k, axis);
    // Ticks every 0.25 or 0.5 m on walls of climbing size, fewer on taller ones (at most
    // about 20: a loop over every half metre of a very tall wall would not end in time).
    const double ystep = wall.height > 10 ? nice_step(wall.height, 10) : wall.height > 3 ? 0.5 : 0.25;
    for (double y = 0; y <= wall.height + 1e-9 && std::isfinite(ystep) && ystep > 0; y += ystep) {
        const Vec2 a = P({-wall.width / 2, y});
        const bool major = std::fabs(y - std::round(y)) < 1e-9;
        gl.segment(S({a.x - (major ? 7 : 4) * u, a.y}), S({a.x, a.y}), 1.0 * u * k, axis);
        if (major) text(a.x - 9 * u, a.y, fixed(y, 0) + " m", fs(11), kMutedText, 1, 0.5);
    }

    // --- the goal: the waist height that completes the climb ---
    {
        const Vec2 a = P({-wall.width / 2, s.goal_height}), b = P({wall.width / 2, s.goal_height});
        gl.dashed(S(a), S(b), 2.5 * u * k, 10 * u * k, 6 * u * k, kGoalColor);
        // In the gap right of the wall: over the wall it would cover holds' labels.
        text(b.x + 4 * u, a.y, "goal", fs(12), kGoalColor, 0, 1, true);
        text(b.x + 4 * u, a.y, fixed(s.goal_height, 2) + " m", fs(11), kGoalColor, 0, 0);
    }

    // --- holds: disc size and darkness = stability ---
    std::map<int, const walls::Hold*> hold_by_id;
    for (const walls::Hold& h : wall.holds) hold_by_id[h.id] = &h;
    const double hs = ppm / 200.0;  // discs scale with the wall (radius at 200 px/m = style.h's)
    for (const walls::Hold& h : wall.holds) {
        const Vec2 c = P({h.x, h.y});
        const double r = stability_radius(h.stability) * hs;
        gl.disc(S(c), (r + 1.0 * u) * k, rgb(0xffffff, 200));
        gl.disc(S(c), r * k, stability_color(h.stability));
    }

    // Grasps up to now, by hold, in time order.
    std::vector<const Grasp*> grasps;
    for (const Grasp& g : s.grasps)
        if (g.start_s <= t_now + 1e-9) grasps.push_back(&g);
    std::stable_sort(grasps.begin(), grasps.end(), [](const Grasp* a, const Grasp* b) { return a->start_s < b->start_s; });
    std::set<int> used_holds;
    for (const Grasp* g : grasps) used_holds.insert(g->hold_id);
    // Frames are small: no ids. The overview labels every hold unless they would crowd.
    const bool label_all = wall.holds.size() <= 130 && ppm * 0.2 > 28 * u;
    for (const walls::Hold& h : wall.holds) {
        if (v.frame || (!label_all && !used_holds.count(h.id))) continue;
        const Vec2 c = P({h.x, h.y});
        const double r = stability_radius(h.stability) * hs;
        text(c.x - r * 0.7, c.y - r * 0.7, std::to_string(h.id), fs(v.frame ? 8.5 : 10), kMutedText, 1, 1, false, true);
    }

    // --- tip paths and the waist's ---
    const std::size_t nl = s.limbs.size();
    for (std::size_t l = 0; l <= nl; ++l) {
        std::vector<Vec2> pts;
        for (std::size_t i = 0; i <= i_now; ++i) {
            const Point p = l < nl ? s.trace[i].tips[l] : (s.trace[i].joints.empty() ? Point{} : s.trace[i].joints[0]);
            const Vec2 q = S(P(p));
            // Drop points closer than a pixel to the last kept: same picture, fewer quads.
            if (!pts.empty() && std::hypot(q.x - pts.back().x, q.y - pts.back().y) < 1.0 * k && i != i_now) continue;
            pts.push_back(q);
        }
        if (l < nl)
            gl.polyline(pts, 2.2 * u * k, faded(limb_color(static_cast<int>(l)), 0.55));
        else if (!s.trace[0].joints.empty())
            gl.polyline(pts, 1.6 * u * k, faded(kBodyColor, 0.45));
    }

    // --- robot poses ---
    auto draw_pose = [&](const TraceSample& ts, double strength, double width) {
        if (ts.joints.empty()) return;
        if (s.bones.empty()) {
            for (const Point& j : ts.joints) gl.disc(S(P(j)), 3.0 * u * k, faded(kBodyColor, strength));
        } else {
            for (const Bone& b : s.bones) {
                const Rgba c = faded(b.limb >= 0 ? limb_color(b.limb) : kBodyColor, strength);
                gl.segment(S(P(ts.joints[b.from])), S(P(ts.joints[b.to])), width * k, c);
            }
            // Round joints in the colour of a link that ends there.
            for (const Bone& b : s.bones) {
                const Rgba c = faded(b.limb >= 0 ? limb_color(b.limb) : kBodyColor, strength);
                gl.disc(S(P(ts.joints[b.to])), width * 0.5 * k, c);
            }
            gl.disc(S(P(ts.joints[0])), width * 0.75 * k, faded(kBodyColor, strength));
        }
        for (std::size_t l = 0; l < nl && l < ts.tips.size(); ++l) {
            gl.disc(S(P(ts.tips[l])), width * 0.8 * k, faded(limb_color(static_cast<int>(l)), strength));
            gl.disc(S(P(ts.tips[l])), width * 0.35 * k, faded(rgb(0xffffff), strength));
        }
    };
    const double bone_w = std::max(2.0, 0.03 * ppm) * (v.frame ? 1.0 : 1.0);
    std::vector<double> pose_times;
    if (!v.frame) {
        const int n = std::clamp(static_cast<int>(t_end / 5.0) + 1, 3, 7);
        for (int i = 0; i < n - 1; ++i) pose_times.push_back(t_end * i / (n - 1));
        for (std::size_t i = 0; i < pose_times.size(); ++i)
            draw_pose(s.trace[sample_at(s, pose_times[i])], 0.18 + 0.32 * i / std::max<std::size_t>(1, pose_times.size()), bone_w);
    }

    // --- grasp rings: one ring per limb that used the hold, in the limb's colour ---
    // Regrasps of the same hold by the same limb share the ring; its label says how often.
    struct HoldUse {
        int hold, limb, count;
        double first;
        bool active;
    };
    std::vector<HoldUse> uses;
    for (const Grasp* g : grasps) {
        auto it = std::find_if(uses.begin(), uses.end(), [&](const HoldUse& x) { return x.hold == g->hold_id && x.limb == g->limb; });
        if (it == uses.end()) {
            uses.push_back({g->hold_id, g->limb, 0, g->start_s, false});
            it = uses.end() - 1;
        }
        ++it->count;
        it->active |= v.frame && g->end_s >= t_now;
    }
    std::map<int, int> rings_on, line_on;
    for (const HoldUse& use : uses) rings_on[use.hold]++;
    std::map<int, int> ring_index;
    for (const HoldUse& use : uses) {
        const auto it = hold_by_id.find(use.hold);
        if (it == hold_by_id.end()) continue;
        const walls::Hold& h = *it->second;
        const Vec2 c = P({h.x, h.y});
        const int n = ring_index[h.id]++;
        const double r = stability_radius(h.stability) * hs;
        const double rin = r + (1.5 + 3.4 * n) * u, rout = rin + 2.6 * u;
        gl.ring(S(c), rin * k, (rout + (use.active ? 1.5 * u : 0)) * k, limb_color(use.limb));
        // Frames are small, and on a crowded wall the times would cover the ids (the timeline has them).
        if (v.frame || !label_all) continue;
        // The time it was first grasped, right of the hold, stacked when several limbs used it.
        const int lines = rings_on[h.id], line = line_on[h.id]++;
        const double rx = r + (1.5 + 3.4 * lines) * u + 1.5 * u, lh = fs(10) * 1.05;
        text(c.x + rx + 2 * u, c.y - (lines * lh) / 2 + line * lh,
             fixed(use.first, 1) + (use.count > 1 ? " ×" + std::to_string(use.count) : ""), fs(10), limb_color(use.limb), 0, 0,
             true, true);
    }

    // --- disturbances (runs.csv disturbance_events: "kind hold t x y"): a red cross where a
    // hold gave way or began to slip (a line down to where it slipped to) or the waist was
    // pushed, labelled with what and when; a frame shows those that have happened by then ---
    {
        std::istringstream events(s.get("disturbance_events"));
        std::string item;
        const double slip = std::atof(s.get("slip_offset").c_str());
        while (std::getline(events, item, ';')) {
            std::istringstream f(item);
            std::string kind;
            int hold = -1;
            double t = 0, x = 0, y = 0;
            if (!(f >> kind >> hold >> t >> x >> y) || kind == "detected" || t > t_now + 1e-9) continue;
            const Vec2 c = P({x, y});
            const double a = 7 * u;
            if (kind == "slip" && slip > 0) gl.polyline({S(c), S(P({x, y - slip}))}, 2.0 * u * k, kFailColor);
            gl.polyline({S({c.x - a, c.y - a}), S({c.x + a, c.y + a})}, 2.4 * u * k, kFailColor);
            gl.polyline({S({c.x - a, c.y + a}), S({c.x + a, c.y - a})}, 2.4 * u * k, kFailColor);
            const std::string what = kind == "fail" ? "gave way" : kind == "slip" ? "slipped" : kind;
            text(c.x, c.y + a + 1.5 * u, what + " " + fixed(t, 1) + " s", fs(v.frame ? 8.5 : 10), kFailColor, 0.5, 0, true, true);
        }
    }

    // --- the robot now (the last pose, or the frame's) ---
    draw_pose(s.trace[i_now], 1.0, bone_w * (v.frame ? 1.0 : 1.15));

    // ---------------- the panel ----------------
    double y = m;
    const std::string solver = s.get("solver") + (s.get("solver_version").empty() ? "" : " " + s.get("solver_version"));
    text(panel_x0, y, wall.name, fs(v.frame ? 20 : 26), kTextColor, 0, 0, true);
    y += fs(v.frame ? 20 : 26) * 1.25;
    // A route's goal is a hand on a finish hold (the wall's `finish`), not the waist's height.
    std::string finish;
    for (int id : wall.finish) finish += (finish.empty() ? "" : ", ") + std::to_string(id);
    const std::string verdict =
        !finish.empty()
            ? (s.climbed ? "FINISHED (a hand on hold " + finish + ") in " + fixed(s.climb_time, 1) + " s"
                         : "NOT FINISHED (hold " + finish + "): best waist height " + fixed(s.best_height, 2) + " m")
        : s.climbed ? "REACHED THE GOAL in " + fixed(s.climb_time, 1) + " s"
                    : "DID NOT REACH THE GOAL: best waist height " + fixed(s.best_height, 2) + " m of " + fixed(s.goal_height, 2) + " m";
    if (v.frame) {
        const double waist = s.trace[i_now].joints.empty() ? 0.0 : s.trace[i_now].joints[0].y;
        text(panel_x0, y, "t = " + fixed(t_now, 1) + " s   waist at " + fixed(waist, 2) + " m (goal " + fixed(s.goal_height, 2) + " m)",
             fs(15), kTextColor, 0, 0, true);
        y += fs(15) * 1.3;
        text(panel_x0, y, (s.climbed ? "reaches the goal at " + fixed(s.climb_time, 1) + " s" : std::string("does not reach the goal")),
             fs(12), s.climbed ? kGoalColor : kFailColor, 0, 0, true);
        y += fs(12) * 1.3;
        text(panel_x0, y, s.get("robot") + " · " + solver + " · " + s.get("integrator"), fs(11), kMutedText);
        y += fs(11) * 1.5;
    } else {
        for (const std::string& piece : wrap(verdict, fs(17), panel_x1 - panel_x0)) {
            text(panel_x0, y, piece, fs(17), s.climbed ? kGoalColor : kFailColor, 0, 0, true);
            y += fs(17) * 1.3;
        }
        y += fs(17) * 0.1;
        const std::string lines[] = {
            "robot " + s.get("robot") + " · solver " + solver + " · integrator " + s.get("integrator") + " · dt " +
                s.get("dt_ctrl") + " s · sigma " + s.get("sigma") + " · release " + s.get("release"),
            s.get("n_grasps") + " grasps · support: at least " + s.get("support_min") + " limbs holding, 3 or more " +
                (s.get("support_ge3_frac").empty() ? std::string("?") : fixed(100 * std::atof(s.get("support_ge3_frac").c_str()), 0)) +
                "% of the time · " + s.get("downward_regrasps") + " downward regrasps",
            "run " + s.run_id + " (" + s.get("wall_hash") + ")",
            s.get("disturbance").empty() ? std::string() : "disturbance: " + s.get("disturbance"),
        };
        for (const std::string& l : lines) {
            if (l.empty()) continue;
            for (const std::string& piece : wrap(l, fs(12), panel_x1 - panel_x0)) {
                text(panel_x0, y, piece, fs(12), kMutedText);
                y += fs(12) * 1.35;
            }
        }
        y += 8 * u;
    }

    // Limbs: colour, name, the holds it grasped (in order).
    const double sw = 26 * u;
    for (std::size_t l = 0; l < nl; ++l) {
        // Hold ids in grasp order; the same hold again and again is written once, "28×6".
        std::string holds;
        int last = 0, run = 0;
        auto flush = [&] {
            if (run) holds += (holds.empty() ? "" : " ") + std::to_string(last) + (run > 1 ? "×" + std::to_string(run) : "");
        };
        for (const Grasp* g : grasps) {
            if (g->limb != static_cast<int>(l)) continue;
            if (run && g->hold_id == last) {
                ++run;
            } else {
                flush();
                last = g->hold_id;
                run = 1;
            }
        }
        flush();
        const double lh = fs(v.frame ? 11 : 14) * 1.35;
        gl.segment(S({panel_x0, y + lh * 0.45}), S({panel_x0 + sw, y + lh * 0.45}), 5 * u * k, limb_color(static_cast<int>(l)));
        gl.disc(S({panel_x0 + sw, y + lh * 0.45}), 4.5 * u * k, limb_color(static_cast<int>(l)));
        text(panel_x0 + sw + 10 * u, y + lh * 0.45, s.limbs[l], fs(v.frame ? 11 : 14), limb_color(static_cast<int>(l)), 0, 0.5, true);
        if (!v.frame) {
            double name_w = 0;
            for (const std::string& n : s.limbs) name_w = std::max(name_w, font_.width(n, fs(14), true));
            const double hx = panel_x0 + sw + 18 * u + name_w;
            const auto pieces = wrap("holds " + (holds.empty() ? std::string("none") : holds), fs(13), panel_x1 - hx);
            for (std::size_t i = 0; i < pieces.size(); ++i)
                text(hx, y + lh * 0.45 + i * fs(13) * 1.25, pieces[i], fs(13), kTextColor, 0, 0.5);
            y += (pieces.size() - 1) * fs(13) * 1.25;
        }
        y += lh;
    }
    y += 6 * u;

    // Key to the symbols (the overview only; frames keep to the essentials).
    if (!v.frame) {
        const double lh = fs(12) * 1.55;
        double x = panel_x0;
        const double sizes[] = {0.25, 0.5, 0.75, 1.0};
        for (double st : sizes) {
            const double r = stability_radius(st) * hs;
            gl.disc(S({x + r, y + lh * 0.5}), r * k, stability_color(st));
            text(x + 2 * r + 3 * u, y + lh * 0.5, fixed(st, 2), fs(11), kMutedText, 0, 0.5);
            x += 2 * r + 3 * u + font_.width(fixed(st, 2), fs(11)) + 10 * u;
        }
        // A key's words, wrapped to the panel; y moves past them.
        auto key = [&](const std::string& str) {
            const auto pieces = wrap(str, fs(12), panel_x1 - panel_x0 - 70 * u);
            for (std::size_t i = 0; i < pieces.size(); ++i)
                text(panel_x0 + 70 * u, y + lh * 0.5 + i * fs(12) * 1.2, pieces[i], fs(12), kTextColor, 0, 0.5);
            y += lh + (pieces.size() - 1) * fs(12) * 1.2;
        };
        text(x + 4 * u, y + lh * 0.5, "hold stability; id top left", fs(12), kTextColor, 0, 0.5);
        y += lh;
        gl.disc(S({panel_x0 + 9 * u, y + lh * 0.5}), 5 * u * k, stability_color(0.7));
        gl.ring(S({panel_x0 + 9 * u, y + lh * 0.5}), 6.5 * u * k, 9.1 * u * k, limb_color(0));
        text(panel_x0 + 22 * u, y + lh * 0.5, "12.3", fs(10), limb_color(0), 0, 0.5, true);
        key("a limb used the hold: ring in its colour, time of its first grasp there (s), ×n grasps");
        gl.polyline({S({panel_x0, y + lh * 0.5}), S({panel_x0 + sw, y + lh * 0.3})}, 2.2 * u * k, faded(limb_color(1), 0.55));
        key("tip paths; the robot every " + fixed(pose_times.size() > 1 ? pose_times[1] : t_end, 1) +
            " s, fainter = earlier, solid = at the end");
        if (opt_.field) {
            for (int i = 0; i < 10; ++i)
                gl.rect((panel_x0 + i * 4.5 * u) * k, (y + lh * 0.2) * k, (panel_x0 + (i + 1) * 4.5 * u) * k, (y + lh * 0.8) * k,
                        field_color(i / 9.0));
            key("potential field W of docs/method.md §3: darker = deeper well; contour lines");
        }
        y += 6 * u;
    }

    // --- timeline: waist height over time, then each limb's grasps (hold ids in the bars) ---
    {
        double label_w = 0;
        for (const std::string& n : s.limbs) label_w = std::max(label_w, font_.width(n, fs(v.frame ? 9 : 11), true));
        label_w += 8 * u;
        const double tx0 = panel_x0 + label_w, tx1 = panel_x1 - 6 * u;
        const double ty1 = H - m - fs(10) * 2.5;  // room for the time axis and its caption
        const double row_h = std::max(fs(v.frame ? 10 : 12) * 1.7, 14 * u);
        const double rows_h = row_h * nl;
        const double ty0 = y + 16 * u;
        const double hy1 = ty1 - rows_h - 8 * u;  // bottom of the height chart
        const double tmax = std::max(1.0, t_end);
        auto TX = [&](double t) { return tx0 + (tx1 - tx0) * t / tmax; };
        if (hy1 - ty0 > 20 * u && tx1 - tx0 > 40 * u) {
            double hmax = s.goal_height;
            for (const TraceSample& ts : s.trace)
                if (!ts.joints.empty()) hmax = std::max(hmax, ts.joints[0].y);
            hmax *= 1.08;
            auto HY = [&](double h) { return hy1 - (hy1 - ty0) * h / hmax; };
            gl.rect(tx0 * k, ty0 * k, tx1 * k, hy1 * k, rgb(0xf7f7f7));
            gl.dashed(S({tx0, HY(s.goal_height)}), S({tx1, HY(s.goal_height)}), 1.8 * u * k, 8 * u * k, 5 * u * k, kGoalColor);
            text(panel_x0, HY(s.goal_height), "goal", fs(11), kGoalColor, 0, 0.5, true);
            text(panel_x0, (ty0 + hy1) / 2, "waist (m)", fs(11), kMutedText, 0, 0.5);
            text(tx0 - 4 * u, hy1, "0", fs(10), kMutedText, 1, 1);
            text(tx0 - 4 * u, ty0, fixed(hmax, 1), fs(10), kMutedText, 1, 0);
            std::vector<Vec2> curve;
            for (std::size_t i = 0; i <= i_now; ++i) {
                if (s.trace[i].joints.empty()) continue;
                const Vec2 q = S({TX(s.trace[i].t), HY(s.trace[i].joints[0].y)});
                // Under a pixel from the last point kept: the same curve, fewer triangles.
                if (!curve.empty() && i != i_now && std::hypot(q.x - curve.back().x, q.y - curve.back().y) < 1.0 * k) continue;
                curve.push_back(q);
            }
            gl.polyline(curve, 1.8 * u * k, faded(kBodyColor, 0.75));
            // When a disturbance struck (a hold gave way or slipped, a push): a red dashed line.
            std::istringstream events(s.get("disturbance_events"));
            for (std::string item; std::getline(events, item, ';');) {
                std::istringstream f(item);
                std::string kind;
                double t = 0;
                if (!(f >> kind >> t >> t) || kind == "detected" || t > t_now + 1e-9) continue;
                gl.dashed(S({TX(t), ty0}), S({TX(t), hy1}), 1.4 * u * k, 4 * u * k, 3 * u * k, faded(kFailColor, 0.8));
            }
            if (s.climbed && s.climb_time <= t_now + 1e-9) {
                gl.disc(S({TX(s.climb_time), HY(s.goal_height)}), 4 * u * k, kGoalColor);
            }
        }
        for (std::size_t l = 0; l < nl; ++l) {
            const double ry = ty1 - rows_h + l * row_h;
            const Rgba lc = limb_color(static_cast<int>(l));
            gl.rect(tx0 * k, (ry + 1 * u) * k, tx1 * k, (ry + row_h - 1 * u) * k, rgb(0xf2f2f2));
            text(panel_x0, ry + row_h / 2, s.limbs[l], fs(v.frame ? 9 : 11), lc, 0, 0.5, true);
            for (const Grasp& g : s.grasps) {
                if (g.limb != static_cast<int>(l) || g.start_s > t_now + 1e-9) continue;
                const double a = TX(g.start_s), b = TX(std::min({g.end_s, tmax, t_now}));
                gl.rect(a * k, (ry + 2 * u) * k, std::max(a + 1, b) * k, (ry + row_h - 2 * u) * k, faded(lc, 0.75));
                const std::string id = std::to_string(g.hold_id);
                if (b - a > font_.width(id, fs(v.frame ? 8.5 : 10), true) + 3 * u)
                    text((a + b) / 2, ry + row_h / 2, id, fs(v.frame ? 8.5 : 10), rgb(0xffffff), 0.5, 0.5, true);
            }
        }
        // Time axis.
        const double step = nice_step(tmax, v.frame ? 5 : 8);
        for (double t = 0; t <= tmax + 1e-9 && std::isfinite(step) && step > 0; t += step) {
            gl.segment(S({TX(t), ty1}), S({TX(t), ty1 + 4 * u}), 1.0 * u * k, axis);
            text(TX(t), ty1 + 5 * u, fixed(t, step < 1 ? 1 : 0), fs(10), kMutedText, 0.5, 0);
        }
        text(tx1, ty1 + 5 * u + fs(10) * 1.2, "time (s); bars = holding, gaps = limb in flight", fs(10), kMutedText, 1, 0);
        if (v.frame) gl.segment(S({TX(t_now), ty0}), S({TX(t_now), ty1}), 2.0 * u * k, kFailColor);
    }

    Image img = downsample(gl.read(), v.ss);
    for (const TextItem& t : texts)
        if (!t.text.empty()) font_.draw(img, t.x, t.y, t.text, t.style);
    return img;
}

}  // namespace climb::render
