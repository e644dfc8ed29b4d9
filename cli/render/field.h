// The potential field of docs/method.md §3, as one tip sees it over all holds:
//   W(x, y) = sum_j (1 - s_j / (1 + sigma ((x - hx_j)^2 + (y - hy_j)^2)))^2
// far from every hold W -> N (the hold count); a hold of stability s takes up to s(2 - s)
// off it at its centre. The picture shows the depth N - W.
#pragma once

#include <vector>

#include "cli/wall.h"

namespace climb::render {

double field_w(const walls::Wall& wall, double sigma, double x, double y);

// N - W on a grid of nx x ny cell centres over [x0, x1] x [y0, y1], row 0 at y1 (the top);
// limb masks are ignored (the field every limb sees when it may use every hold).
struct FieldGrid {
    int nx = 0, ny = 0;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    std::vector<double> depth;  // ny * nx
    double at(int i, int j) const { return depth[static_cast<std::size_t>(j) * nx + i]; }
};
FieldGrid field_depth_grid(const walls::Wall& wall, double sigma, int nx, int ny);

// The heat map's colour scale for a wall: depth `lo` (the shallowest point of a fixed
// 101 x 101 grid over the wall) is the lightest colour, `hi` (the deepest hold centre) the
// darkest. Fixed by the wall and sigma alone, so overview and frames, any size, agree.
struct FieldScale {
    double lo = 0, hi = 1;
    double normalise(double depth) const { return hi > lo ? (depth - lo) / (hi - lo) : 0.0; }
};
FieldScale field_scale(const walls::Wall& wall, double sigma);

// Contour segments of the grid at `level` by marching squares, in grid coordinates
// (cell-centre units: x = i, y = j).
struct Segment2 {
    double ax, ay, bx, by;
};
std::vector<Segment2> contour(const FieldGrid& g, double level);

}  // namespace climb::render
