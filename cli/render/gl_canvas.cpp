#include "cli/render/gl_canvas.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace climb::render {

struct GlCanvas::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<std::uint8_t> buffer;  // OSMesa renders straight into it
    GLuint texture = 0;
    const Image* uploaded = nullptr;  // what `texture` holds
    int uploaded_w = 0, uploaded_h = 0;
};

GlCanvas::GlCanvas(int width, int height) : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
    if (width <= 0 || height <= 0) throw std::runtime_error("OSMesa: bad canvas size");
    GLint max_size[2] = {0, 0};
    // RGBA, no depth/stencil/accum: drawing order is the painter's algorithm.
    impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create a context");
    impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
    begin();
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_size[0]);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_size[1]);
    if (width > max_size[0] || height > max_size[1]) {
        OSMesaDestroyContext(impl_->ctx);
        throw std::runtime_error("OSMesa: canvas " + std::to_string(width) + "x" + std::to_string(height) +
                                 " is larger than the maximum " + std::to_string(max_size[0]) + "x" +
                                 std::to_string(max_size[1]) + " (lower --scale or the supersampling)");
    }
}

GlCanvas::~GlCanvas() {
    if (impl_->ctx) {
        if (impl_->texture) {
            OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_);
            glDeleteTextures(1, &impl_->texture);
        }
        // Unbind first: a destroyed context left current would dangle in this thread.
        OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(impl_->ctx);
    }
}

void GlCanvas::begin() {
    if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
        throw std::runtime_error("OSMesa: cannot make the context current");
    // Row 0 of the buffer is the top of the picture, as PNG wants.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glViewport(0, 0, width_, height_);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width_, height_, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void GlCanvas::clear(Rgba c) {
    glClearColor(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
}

Image GlCanvas::read_downsampled(int factor) {
    glFinish();
    // Lend the buffer to an Image (a swap, no copy) and take it back: OSMesa keeps its address.
    Image view;
    view.width = width_;
    view.height = height_;
    view.rgba.swap(impl_->buffer);
    Image out = downsample(view, factor);
    impl_->buffer.swap(view.rgba);
    return out;
}

Image GlCanvas::read() {
    glFinish();
    Image img(width_, height_);
    std::memcpy(img.rgba.data(), impl_->buffer.data(), impl_->buffer.size());
    return img;
}

static void color(Rgba c) { glColor4ub(c.r, c.g, c.b, c.a); }

// Chords of about 3 px: round to the eye after the box filter, few triangles for small discs.
static int circle_steps(double r) { return std::clamp(static_cast<int>(std::ceil(2 * M_PI * r / 3.0)), 8, 360); }

void GlCanvas::rect(double x0, double y0, double x1, double y1, Rgba c) {
    color(c);
    glBegin(GL_QUADS);
    glVertex2d(x0, y0);
    glVertex2d(x1, y0);
    glVertex2d(x1, y1);
    glVertex2d(x0, y1);
    glEnd();
}

void GlCanvas::disc(Vec2 c, double r, Rgba col) {
    const int n = circle_steps(r);
    color(col);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2d(c.x, c.y);
    for (int i = 0; i <= n; ++i) {
        const double a = 2 * M_PI * i / n;
        glVertex2d(c.x + r * std::cos(a), c.y + r * std::sin(a));
    }
    glEnd();
}

void GlCanvas::ring(Vec2 c, double r_in, double r_out, Rgba col) {
    const int n = circle_steps(r_out);
    color(col);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= n; ++i) {
        const double a = 2 * M_PI * i / n, ca = std::cos(a), sa = std::sin(a);
        glVertex2d(c.x + r_out * ca, c.y + r_out * sa);
        glVertex2d(c.x + r_in * ca, c.y + r_in * sa);
    }
    glEnd();
}

// Two triangles of a segment's quad, inside an open glBegin(GL_TRIANGLES).
static void emit_segment(Vec2 a, Vec2 b, double w) {
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len <= 0) return;
    const double nx = -dy / len * w / 2, ny = dx / len * w / 2;
    glVertex2d(a.x + nx, a.y + ny);
    glVertex2d(b.x + nx, b.y + ny);
    glVertex2d(b.x - nx, b.y - ny);
    glVertex2d(a.x + nx, a.y + ny);
    glVertex2d(b.x - nx, b.y - ny);
    glVertex2d(a.x - nx, a.y - ny);
}

// A disc as triangles, inside an open glBegin(GL_TRIANGLES).
static void emit_disc(Vec2 c, double r) {
    const int n = circle_steps(r);
    double px = c.x + r, py = c.y;
    for (int i = 1; i <= n; ++i) {
        const double a = 2 * M_PI * i / n, qx = c.x + r * std::cos(a), qy = c.y + r * std::sin(a);
        glVertex2d(c.x, c.y);
        glVertex2d(px, py);
        glVertex2d(qx, qy);
        px = qx;
        py = qy;
    }
}

void GlCanvas::segment(Vec2 a, Vec2 b, double w, Rgba c) {
    color(c);
    glBegin(GL_TRIANGLES);
    emit_segment(a, b, w);
    glEnd();
}

void GlCanvas::segments(const std::vector<std::pair<Vec2, Vec2>>& segs, double w, Rgba c) {
    // One draw call for all: Mesa's cost is per glBegin/glEnd far more than per triangle.
    color(c);
    glBegin(GL_TRIANGLES);
    for (const auto& [a, b] : segs) emit_segment(a, b, w);
    glEnd();
}

void GlCanvas::polyline(const std::vector<Vec2>& pts, double w, Rgba c) {
    color(c);
    glBegin(GL_TRIANGLES);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) emit_segment(pts[i], pts[i + 1], w);
    // Round joins only where the line turns (over ~10 degrees) and at the ends: on a smooth
    // path the quads already meet, and discs at every vertex were most of a frame's triangles.
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (i > 0 && i + 1 < pts.size()) {
            const double ax = pts[i].x - pts[i - 1].x, ay = pts[i].y - pts[i - 1].y;
            const double bx = pts[i + 1].x - pts[i].x, by = pts[i + 1].y - pts[i].y;
            const double na = std::hypot(ax, ay), nb = std::hypot(bx, by);
            if (na > 0 && nb > 0 && (ax * bx + ay * by) / (na * nb) > 0.985) continue;
        }
        emit_disc(pts[i], w / 2);
    }
    glEnd();
}

void GlCanvas::dashed(Vec2 a, Vec2 b, double w, double dash, double gap, Rgba c) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0) return;
    const double ux = (b.x - a.x) / len, uy = (b.y - a.y) / len;
    color(c);
    glBegin(GL_TRIANGLES);
    for (double s = 0; s < len; s += dash + gap) {
        const double e = std::min(len, s + dash);
        emit_segment({a.x + ux * s, a.y + uy * s}, {a.x + ux * e, a.y + uy * e}, w);
    }
    glEnd();
}

void GlCanvas::textured_rect(double x0, double y0, double x1, double y1, const Image& tex) {
    if (!impl_->texture) glGenTextures(1, &impl_->texture);
    glBindTexture(GL_TEXTURE_2D, impl_->texture);
    // Frames draw the same heat map again and again: upload it once.
    if (impl_->uploaded != &tex || impl_->uploaded_w != tex.width || impl_->uploaded_h != tex.height) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, tex.width, tex.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex.rgba.data());
        impl_->uploaded = &tex;
        impl_->uploaded_w = tex.width;
        impl_->uploaded_h = tex.height;
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2d(0, 0);
    glVertex2d(x0, y0);
    glTexCoord2d(1, 0);
    glVertex2d(x1, y0);
    glTexCoord2d(1, 1);
    glVertex2d(x1, y1);
    glTexCoord2d(0, 1);
    glVertex2d(x0, y1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

}  // namespace climb::render
