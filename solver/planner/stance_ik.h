// Poses for stances (one hold per limb), as the reachability planner needs them:
// whether a pose exists with every tip within r_grasp of its hold, the joints
// within their limits and no joint point below the floor; and how high the waist
// can go while the stance holds. Damped, projected Levenberg-Marquardt on the
// generated kinematics only (tips, link points and their Jacobians).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "climbmpc/model.h"

namespace climb::solver::planner {

struct StanceIkOptions {
    double r_grasp = 0.05;          // m: a tip holds within this of its hold
    double floor_y = 0.0;           // m
    double floor_tolerance = 0.005; // m: a joint point this far below the floor still passes
    // The tips are pulled only until they are within dead_zone x r_grasp of their
    // holds: any pose that does so is a solution, and the small pull to the
    // nominal joint angles then picks the least contorted of them (the one the
    // next move starts from).
    double dead_zone = 0.5;
    double pull = 1e-3;             // weight of |phi - phi_nominal|^2 (tips: 1 per m^2)
    double lift = 1e3;              // weight of the squared depth below the floor
    int max_iterations = 200;
    int raise_iterations = 60;      // the waist raise: at most this many solves (each a lower bound of the highest waist)
};

// Scratch for the solvers (sized once per robot: no allocation per solve).
class StanceIk {
public:
    StanceIk(const climb_model& m, const StanceIkOptions& o);

    // Moves x (nx; only the first nq entries) to a pose that puts tip k within the
    // dead zone of targets[2k..2k+1] as far as the weights allow (weight[k] = 0:
    // the tip is free). Returns whether every tip with weight > 0 ended within
    // r_grasp of its target and the floor is kept. It stops when an accepted step
    // lowers the objective by less than `stall` of it: loose for the steps of a
    // move, tight (settle) for the pose a stance keeps, so that the pose depends
    // as little as possible on the path that reached it.
    bool solve(const double* targets, const double* weights, std::vector<double>& x, double stall = 1e-4);

    // From a pose x that holds `targets` (all tips), the waist raised as far as
    // every tip staying within the dead zone (and the floor) allows, to within
    // about 1 cm of a local maximum; x is moved to the highest holding pose
    // found. Returns that waist height (x's own if it is the highest; -inf if x
    // does not hold).
    double raise_waist(const double* targets, std::vector<double>& x);

    // Whether every tip with weight > 0 is within r_grasp of its target and the
    // floor is kept, at x.
    bool holds(const double* targets, const double* weights, const std::vector<double>& x);

    // The largest tip distance from its target among tips with weight > 0 (m).
    double worst_tip(const double* targets, const double* weights, const std::vector<double>& x);

private:
    const climb_model& m_;
    StanceIkOptions o_;
    int nt_, nq_, np_;
    std::vector<double> tips_, J_, pts_, Jp_, trial_;
    std::vector<double> to_waist_;  // per tip: the lengths of the links from it to the waist (m)
    double waist_goal_ = NAN;       // raise_waist: the waist held no lower than this (NaN: free)
    Eigen::MatrixXd H_;
    Eigen::VectorXd g_, step_;
    Eigen::LDLT<Eigen::MatrixXd> ldlt_;

    // Stacked residual (tips in their dead zones, floor, pull, the raise's waist) and its Jacobian
    // over the nq configuration coordinates; the sum of squares.
    double residual(const double* targets, const double* weights, double r0, double pull, const std::vector<double>& x,
                    std::vector<double>* r, std::vector<double>* Jr);
};

}  // namespace climb::solver::planner
