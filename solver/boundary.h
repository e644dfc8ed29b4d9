// The floor and the wall's side edges (climbmpc/model.h, "boundary penalty"): what the
// solver knows of them besides the holds. The OCP sees them through the generated cost
// (a smooth exterior penalty on every joint point, weight S_floor in p), so every
// optimiser treats them as soft state constraints; the closed loop checks the plant
// against them after every step.
#pragma once

#include <limits>
#include <vector>

#include "climbmpc/model.h"

namespace climb::solver {

struct WallBounds {
    double floor_y = 0.0;  // m
    double x_min = -std::numeric_limits<double>::infinity();  // m; infinite: no edge
    double x_max = std::numeric_limits<double>::infinity();
};

// Writes S_floor = weight and the bounds into p (np entries). An infinite edge is
// written as CLIMB_NO_EDGE from the origin, where the penalty is exactly 0.
void set_boundary_parameters(const climb_model& m, const WallBounds& b, double weight, std::vector<double>& p);

// How far the deepest joint point of state x (link_points: the waist and every
// link's end) is below the floor or beyond an edge, in m; 0 when every point is
// inside. `points` is scratch of 2 (nlinks+1) doubles (no allocation).
double boundary_depth(const climb_model& m, const double* x, const WallBounds& b, double* points);

// A start pose out of the bounds by more than 0.1 mm (a knee in the floor: the tips
// fitted onto start holds low on a wall) moved back in: Levenberg-Marquardt, with
// steps accepted only when they lower it, on
//     |tips(x) - targets|^2 + pull |q - q_nominal|^2 + lift sum_c out(c)^2
// (out(c): how far joint-point coordinate c is beyond the floor or an edge, 0 inside;
// q the configuration, joint limits by clamping). A pose inside is left as it is.
void lift_into_bounds(const climb_model& m, const WallBounds& b, const double* targets, double pull, double lift,
                      std::vector<double>& x);

}  // namespace climb::solver
