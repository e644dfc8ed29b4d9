// The optimal control problem one NMPC update solves (docs/method.md §3-4), in
// multiple-shooting form over N stages of length h = T / N:
//
//   min  sum_k  integral_stage l(x, u_k, p) dt  +  Phi(x_N, p)
//   s.t. x_0 = measured state, x_{k+1} = F(x_k, u_k) (the stage flow),
//        u_lower <= u_k <= u_upper, x_lower <= x_k <= x_upper (joint limits), k >= 1.
//
// Plain data with documented defaults, in the manner of Ceres' option structs;
// the parameters and holds may change between updates (release arbitration
// edits weights and hold masks), the sizes may not.
#pragma once

#include <string>
#include <vector>

#include "climbmpc/model.h"
#include "solver/stage.h"

namespace climb::solver {

enum class Integrator { Discrete, Cvodes };

struct Ocp {
    const climb_model* model = nullptr;
    int stages = 20;            // N
    double horizon = 1.0;       // T (s)
    std::vector<double> p;      // model->np cost parameters
    std::vector<double> holds;  // n_holds * CLIMB_HOLD_STRIDE
    std::vector<double> u_lower, u_upper;  // nu
    std::vector<double> x_lower, x_upper;  // nx; +-infinity where unbounded
    Hessian hessian = Hessian::TipSpace;
    Integrator integrator = Integrator::Discrete;
    Quadrature quadrature = Quadrature::Simpson;  // the discrete integrator's rule for the cost integral

    int n_holds() const { return static_cast<int>(holds.size()) / CLIMB_HOLD_STRIDE; }
    double stage_length() const { return horizon / stages; }
    StageData stage_data() const {
        return StageData{model, p.data(), holds.data(), n_holds(), stage_length(), quadrature};
    }
};

// `out` becomes `in` with only the holds some tip's mask admits, in their order.
// The generated hold sums skip a hold no mask admits, so a solve of `out` is a
// solve of `in` bit for bit; but the arbitration leaves most holds out of every
// mask, and the ~130 cost evaluations of an update then do not read them at all.
// Allocation-free once `out` holds an OCP of `in`'s sizes (the closed loop's copy).
void copy_admitted_holds(const Ocp& in, Ocp& out);

// An OCP for `model` with the spec's reference settings: |u_i| <= 2, the robot
// file's joint limits, N = 20 over T = 1 s, parameters zero but sigma = 100 (and
// the boundary penalty's bounds: floor y = 0, no side edges; its weight is 0, off).
Ocp reference_ocp(const climb_model& model);

enum class SolveStatus {
    Converged,         // KKT residual below the tolerance
    IterationLimit,    // stopped at the iteration cap (normal for RTI)
    QpFailed,          // the QP had no positive-definite reduced Hessian (exact Hessian: no descent step), even regularised
    LineSearchFailed,  // no step decreased the merit function
    NonFinite,         // NaN or infinity in the problem data or the iterate
};
const char* to_string(SolveStatus s);

// What happened in one solve (Ceres' Summary, for one control update).
struct SolveStats {
    SolveStatus status = SolveStatus::IterationLimit;
    int iterations = 0;          // SQP iterations
    int qp_iterations = 0;       // interior-point iterations, summed
    int line_search_cuts = 0;    // backtracking steps, summed
    double kkt = 0.0;            // max of stationarity and constraint residuals, at the end
    double cost = 0.0;           // J at the final iterate
    double seconds = 0.0;        // wall-clock time of solve()
};

}  // namespace climb::solver
