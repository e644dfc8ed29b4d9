// One shooting stage of the OCP, as a prediction integrator sees it: from the
// state at the start of the stage and the input held over it, the state at its
// end with its sensitivities, and the stage's cost integral with its gradient
// and Hessian in z = [x; u]. Two integrators fill it: the generated fixed-step
// scheme with a quadrature rule (`discrete`), and SUNDIALS CVODES with forward
// sensitivities (`cvodes`).
#pragma once

#include <vector>

#include "climbmpc/model.h"

namespace climb::solver {

// The discrete integrator's rule for a stage's cost integral (the state map is
// the generated scheme either way). Simpson and two-point Gauss-Legendre are both
// exact for cubics in time; the rectangle rule h l(x_k, u_k) is what acados'
// discrete cost evaluates (../shared/anchors/acados), one node per stage.
enum class Quadrature { Simpson, Gauss2, Rectangle };
const char* to_string(Quadrature q);

// What the cost of a stage depends on besides (x, u): parameters and holds.
struct StageData {
    const climb_model* model = nullptr;
    const double* p = nullptr;      // model->np cost parameters
    const double* holds = nullptr;  // n_holds * CLIMB_HOLD_STRIDE
    int n_holds = 0;
    double h = 0.0;                 // stage length (s)
    Quadrature quadrature = Quadrature::Simpson;  // the cost integral's rule (discrete, and cvodes at its flow's nodes)
};

enum class Hessian { TipSpace, Exact };

// Column-major, sized by resize(); filled by an integrator.
struct StageResult {
    std::vector<double> x_next;  // nx
    std::vector<double> A;       // nx x nx, d x_next / d x
    std::vector<double> B;       // nx x nu, d x_next / d u
    double cost = 0.0;           // integral of l over the stage
    std::vector<double> grad;    // nz = nx + nu
    std::vector<double> hess;    // nz x nz

    void resize(const climb_model& m) {
        const int nz = m.nx + m.nu;
        x_next.assign(m.nx, 0.0);
        A.assign(m.nx * m.nx, 0.0);
        B.assign(m.nx * m.nu, 0.0);
        grad.assign(nz, 0.0);
        hess.assign(nz * nz, 0.0);
    }
};

}  // namespace climb::solver
