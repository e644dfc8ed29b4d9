// Off-screen OpenGL through OSMesa (Mesa's software renderer, llvmpipe): no display, no X.
// One canvas = one OSMesa context with its own RGBA buffer; a context is current on one
// thread at a time, so each worker thread makes its own canvas (render_run does, per run).
// Drawing is legacy fixed-function GL in pixel coordinates, y down.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/render/image.h"

namespace climb::render {

struct Vec2 {
    double x = 0.0, y = 0.0;
};

class GlCanvas {
public:
    // Throws std::runtime_error when OSMesa cannot make a context.
    GlCanvas(int width, int height);
    ~GlCanvas();
    GlCanvas(const GlCanvas&) = delete;
    GlCanvas& operator=(const GlCanvas&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }

    // Makes this canvas' context current on the calling thread (again, after another
    // canvas was used on it) and sets pixel coordinates and blending.
    void begin();
    void clear(Rgba c);
    // Finishes drawing and returns the pixels, rows top to bottom.
    Image read();
    // The same box-filtered by `factor` (downsample(read(), factor) without the copy).
    Image read_downsampled(int factor);

    void rect(double x0, double y0, double x1, double y1, Rgba c);
    void disc(Vec2 c, double r, Rgba col);
    void ring(Vec2 c, double r_in, double r_out, Rgba col);
    // A line of width w with square ends (as a quad; GL's wide lines join badly).
    void segment(Vec2 a, Vec2 b, double w, Rgba c);
    // Many segments of one width and colour in one draw call.
    void segments(const std::vector<std::pair<Vec2, Vec2>>& segs, double w, Rgba c);
    // Round joins: segments and discs; opaque colours only look right (no double blending).
    void polyline(const std::vector<Vec2>& pts, double w, Rgba c);
    void dashed(Vec2 a, Vec2 b, double w, double dash, double gap, Rgba c);
    // An RGBA image stretched over the rectangle, linearly filtered. The texture is uploaded
    // once per image (by address and size): keep `tex` alive and unchanged while drawing it.
    void textured_rect(double x0, double y0, double x1, double y1, const Image& tex);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int width_, height_;
};

}  // namespace climb::render
