#include "cli/render/field.h"

#include <algorithm>
#include <cmath>

namespace climb::render {

double field_w(const walls::Wall& wall, double sigma, double x, double y) {
    double w = 0.0;
    for (const walls::Hold& h : wall.holds) {
        const double d2 = (x - h.x) * (x - h.x) + (y - h.y) * (y - h.y);
        const double r = 1.0 - h.stability / (1.0 + sigma * d2);
        w += r * r;
    }
    return w;
}

FieldGrid field_depth_grid(const walls::Wall& wall, double sigma, int nx, int ny) {
    FieldGrid g;
    g.nx = nx;
    g.ny = ny;
    g.x0 = -wall.width / 2;
    g.x1 = wall.width / 2;
    g.y0 = 0;
    g.y1 = wall.height;
    g.depth.assign(static_cast<std::size_t>(nx) * ny, 0.0);
    const double n = static_cast<double>(wall.holds.size());
    for (int j = 0; j < ny; ++j) {
        const double y = g.y1 - (j + 0.5) * (g.y1 - g.y0) / ny;
        for (int i = 0; i < nx; ++i) {
            const double x = g.x0 + (i + 0.5) * (g.x1 - g.x0) / nx;
            g.depth[static_cast<std::size_t>(j) * nx + i] = n - field_w(wall, sigma, x, y);
        }
    }
    return g;
}

FieldScale field_scale(const walls::Wall& wall, double sigma) {
    const double n = static_cast<double>(wall.holds.size());
    FieldScale sc;
    sc.lo = 1e300;
    sc.hi = -1e300;
    for (int j = 0; j <= 100; ++j)
        for (int i = 0; i <= 100; ++i)
            sc.lo = std::min(sc.lo, n - field_w(wall, sigma, -wall.width / 2 + wall.width * i / 100, wall.height * j / 100));
    for (const walls::Hold& h : wall.holds) sc.hi = std::max(sc.hi, n - field_w(wall, sigma, h.x, h.y));
    if (!(sc.hi > sc.lo)) sc.hi = sc.lo + 1;
    return sc;
}

std::vector<Segment2> contour(const FieldGrid& g, double level) {
    std::vector<Segment2> out;
    auto cross = [&](double ax, double ay, double va, double bx, double by, double vb, double* px, double* py) {
        const double t = (level - va) / (vb - va);
        *px = ax + (bx - ax) * t;
        *py = ay + (by - ay) * t;
    };
    for (int j = 0; j + 1 < g.ny; ++j) {
        for (int i = 0; i + 1 < g.nx; ++i) {
            // Corners counter-clockwise: (i,j) (i+1,j) (i+1,j+1) (i,j+1).
            const double v[4] = {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
            const double cx[4] = {double(i), double(i + 1), double(i + 1), double(i)};
            const double cy[4] = {double(j), double(j), double(j + 1), double(j + 1)};
            double px[4], py[4];
            int n = 0;
            for (int e = 0; e < 4; ++e) {
                const int a = e, b = (e + 1) % 4;
                if ((v[a] < level) != (v[b] < level)) {
                    cross(cx[a], cy[a], v[a], cx[b], cy[b], v[b], &px[n], &py[n]);
                    ++n;
                }
            }
            // 2 crossings: one segment; 4 (a saddle): pair them in edge order (either choice
            // is a valid contour at this resolution).
            for (int k = 0; k + 1 < n; k += 2) out.push_back({px[k], py[k], px[k + 1], py[k + 1]});
        }
    }
    return out;
}

}  // namespace climb::render
