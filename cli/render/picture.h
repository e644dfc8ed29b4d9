// The pictures of one run: the overview (the whole climb on one image) and frames (the
// climb at time t). Layout and drawing order live here; pixels come from GlCanvas (shapes,
// supersampled) and Font (text, after the box filter, at the final resolution).
#pragma once

#include <map>
#include <memory>
#include <tuple>

#include "cli/render/field.h"
#include "cli/render/gl_canvas.h"
#include "cli/render/image.h"
#include "cli/render/render_options.h"
#include "cli/render/scene.h"
#include "cli/render/text.h"

namespace climb::render {

class ClimbPainter {
public:
    // Keeps references to both; makes OSMesa contexts on first use (on the calling thread:
    // use one painter per thread).
    ClimbPainter(const Scene& scene, const RenderOptions& options);
    ~ClimbPainter();

    Image overview();
    Image frame(double t);

private:
    struct View;
    Image draw(const View& v);
    GlCanvas& canvas(int w, int h);
    const FieldGrid& field(int nx, int ny);
    const Image& field_texture(int nx, int ny);
    const std::vector<Segment2>& field_contours(int nx, int ny);

    const Scene& scene_;
    RenderOptions opt_;
    Font font_;
    std::map<std::pair<int, int>, std::unique_ptr<GlCanvas>> canvases_;
    std::map<std::pair<int, int>, FieldGrid> fields_;
    std::map<std::pair<int, int>, Image> textures_;
    std::map<std::pair<int, int>, std::vector<Segment2>> contours_;
    FieldScale field_scale_;
};

// Where things go on a picture of `width` x `height` pixels: the wall on the left at its
// true aspect ratio, the panel (title, key, timeline) on the right.
struct PlotLayout {
    double u = 1;                     // one "pixel at 1200x900": line widths and fonts scale with it
    double margin = 14;
    double ppm = 1;                   // pixels per metre of wall
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the wall's rectangle in pixels
    double panel_x0 = 0, panel_x1 = 0;
    double wall_width = 0;
    Vec2 to_px(const Point& p) const { return {x0 + (p.x + wall_width / 2) * ppm, y1 - p.y * ppm}; }
};
PlotLayout plot_layout(const walls::Wall& wall, int width, int height, bool frame);

// Index of the trace row at or just before t (0 before the first).
std::size_t sample_at(const Scene& scene, double t);

}  // namespace climb::render
