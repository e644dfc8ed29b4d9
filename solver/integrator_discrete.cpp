#include "solver/integrator_discrete.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace climb::solver {

namespace {
using MatMap = Eigen::Map<Eigen::MatrixXd>;
using CMatMap = Eigen::Map<const Eigen::MatrixXd>;
using VecMap = Eigen::Map<Eigen::VectorXd>;
}  // namespace

DiscreteIntegrator::DiscreteIntegrator(const climb_model& m, StageFlow* flow)
    : m_(m),
      flow_(flow),
      x_(m.nx),
      A_(m.nx * m.nx),
      B_(m.nx * m.nu),
      g_(m.nx + m.nu),
      H_((m.nx + m.nu) * (m.nx + m.nu)),
      S_((m.nx + m.nu) * (m.nx + m.nu)),
      HS_((m.nx + m.nu) * (m.nx + m.nu)) {}

const char* to_string(Quadrature q) {
    switch (q) {
        case Quadrature::Simpson: return "simpson";
        case Quadrature::Gauss2: return "gauss2";
        case Quadrature::Rectangle: return "rectangle";
    }
    return "unknown";
}

namespace {

// The quadrature's nodes in a stage of length h, and their weights; returns their count.
int quadrature_nodes(Quadrature q, double h, double tau[3], double weight[3]) {
    switch (q) {
        case Quadrature::Simpson:
            tau[0] = 0.0, tau[1] = 0.5 * h, tau[2] = h;
            weight[0] = h / 6, weight[1] = 4 * h / 6, weight[2] = h / 6;
            return 3;
        case Quadrature::Gauss2: {
            const double offset = 0.5 / std::sqrt(3.0);
            tau[0] = (0.5 - offset) * h, tau[1] = (0.5 + offset) * h;
            weight[0] = weight[1] = 0.5 * h;
            return 2;
        }
        case Quadrature::Rectangle:
            tau[0] = 0.0;
            weight[0] = h;
            return 1;
    }
    return 0;
}

}  // namespace

void DiscreteIntegrator::stage_gradient(const StageData& d, const double* x, const double* u, StageResult& out) {
    const int nx = m_.nx, nu = m_.nu;
    double tau[3], weight[3];
    const int nodes = quadrature_nodes(d.quadrature, d.h, tau, weight);
    const bool kinematic = m_.dynamics == CLIMB_DYNAMICS_KINEMATIC && nu == nx;
    if (flow_) flow_->begin(x, u, d.h);
    out.cost = 0.0;
    std::fill(out.grad.begin(), out.grad.end(), 0.0);
    for (int i = 0; i < nodes; ++i) {
        const double t = tau[i], w = weight[i];
        node(x, u, t, x_.data(), A_.data(), B_.data());
        double l;
        m_.stage_cost_grad(x_.data(), u, d.p, d.holds, d.n_holds, &l, g_.data());
        out.cost += w * l;
        if (kinematic) {  // S = [[I, t I], [0, I]]
            for (int j = 0; j < nx; ++j) {
                out.grad[j] += w * g_[j];
                out.grad[nx + j] += w * (t * g_[j] + g_[nx + j]);
            }
            continue;
        }
        // S' g with S = [[A, B], [0, I]]
        for (int c = 0; c < nx; ++c) {
            double s = 0.0;
            for (int r = 0; r < nx; ++r) s += A_[r + c * nx] * g_[r];
            out.grad[c] += w * s;
        }
        for (int c = 0; c < nu; ++c) {
            double s = g_[nx + c];
            for (int r = 0; r < nx; ++r) s += B_[r + c * nx] * g_[r];
            out.grad[nx + c] += w * s;
        }
    }
    node(x, u, d.h, out.x_next.data(), out.A.data(), out.B.data());  // after the nodes: a flow's times increase
}

void DiscreteIntegrator::stage(const StageData& d, const double* x, const double* u, Hessian kind,
                               bool derivatives, StageResult& out) {
    const int nx = m_.nx, nu = m_.nu, nz = nx + nu;
    // The quadrature's nodes in the stage and weights.
    double tau[3], weight[3];
    const int nodes = quadrature_nodes(d.quadrature, d.h, tau, weight);
    // The stage's end state and sensitivities come from the last node when it is
    // at the end (Simpson), else from a step of their own.
    const bool end_is_a_node = tau[nodes - 1] == d.h;
    out.cost = 0.0;
    const bool kinematic = m_.dynamics == CLIMB_DYNAMICS_KINEMATIC && nu == nx;
    // (The kinematic path writes its first node instead of adding it, when that node is at tau = 0.)
    if (derivatives && (!kinematic || tau[0] != 0.0)) {
        std::fill(out.grad.begin(), out.grad.end(), 0.0);
        std::fill(out.hess.begin(), out.hess.end(), 0.0);
    }
    // S = d(x(tau), u)/dz = [[A, B], [0, I]]; its constant part is set once per call.
    MatMap S(S_.data(), nz, nz);
    if (derivatives && !kinematic) {
        S.setZero();
        S.bottomRightCorner(nu, nu).setIdentity();
    }
    if (flow_) flow_->begin(x, u, d.h);
    for (int i = 0; i < nodes; ++i) {
        const bool last = i == nodes - 1 && end_is_a_node;
        if (!derivatives) {
            if (tau[i] == 0.0) std::copy(x, x + nx, x_.begin());
            else state_at(x, u, tau[i], x_.data());
            double l;
            m_.stage_cost(x_.data(), u, d.p, d.holds, d.n_holds, &l);
            out.cost += weight[i] * l;
            continue;
        }
        node(x, u, tau[i], x_.data(), A_.data(), B_.data());
        double l;
        if (kind == Hessian::TipSpace)
            m_.stage_cost_hess_tipspace(x_.data(), u, d.p, d.holds, d.n_holds, &l, g_.data(), H_.data());
        else
            m_.stage_cost_hess(x_.data(), u, d.p, d.holds, d.n_holds, &l, g_.data(), H_.data());
        out.cost += weight[i] * l;
        if (kinematic) {
            // x(tau) = x + tau u: S = [[I, tau I], [0, I]], so S'HS and S'g are block
            // sums, O(nz^2) instead of two dense nz^3 products; plain loops over the
            // column-major blocks (Eigen's dynamic-size block expressions cost 3x the
            // arithmetic here), each coefficient computed as the block expression
            // w (t Hxx + Hxu) etc. would compute it, so the sums are the same.
            const double t = tau[i], w = weight[i];
            const double* H = H_.data();
            double* oH = out.hess.data();
            if (t == 0.0) {  // S = I (the first node: written, not added)
                for (int j = 0; j < nz * nz; ++j) oH[j] = w * H[j];
                for (int j = 0; j < nz; ++j) out.grad[j] = w * g_[j];
                if (last) {  // a one-node rule whose node is the end: not one of ours
                    std::copy(x_.begin(), x_.end(), out.x_next.begin());
                    std::copy(A_.begin(), A_.end(), out.A.begin());
                    std::copy(B_.begin(), B_.end(), out.B.begin());
                }
                continue;
            }
            const double tt = t * t;
            for (int c = 0; c < nx; ++c) {
                const double* Hxx_c = H + c * nz;             // column c of Hxx
                const double* Hxu_c = H + (nx + c) * nz;      // column c of Hxu (rows 0..nx)
                const double* Huu_c = H + (nx + c) * nz + nx;  // column c of Huu
                double* tl = oH + c * nz;
                double* tr = oH + (nx + c) * nz;
                double* br = oH + (nx + c) * nz + nx;
                for (int r = 0; r < nx; ++r) {
                    tl[r] += w * Hxx_c[r];
                    const double v = w * (t * Hxx_c[r] + Hxu_c[r]);  // (t Hxx + Hxu)(r, c)
                    tr[r] += v;
                    oH[r * nz + nx + c] += v;  // its transpose: row nx + c, column r
                    const double hux = H[(nx + r) * nz + c];  // Hxu(c, r)
                    br[r] += w * (tt * Hxx_c[r] + t * (Hxu_c[r] + hux) + Huu_c[r]);
                }
            }
            for (int j = 0; j < nx; ++j) {
                out.grad[j] += w * g_[j];
                out.grad[nx + j] += w * (t * g_[j] + g_[nx + j]);
            }
            if (last) {
                std::copy(x_.begin(), x_.end(), out.x_next.begin());
                std::copy(A_.begin(), A_.end(), out.A.begin());
                std::copy(B_.begin(), B_.end(), out.B.begin());
            }
            continue;
        }
        S.topLeftCorner(nx, nx) = CMatMap(A_.data(), nx, nx);
        S.topRightCorner(nx, nu) = CMatMap(B_.data(), nx, nu);
        const CMatMap H(H_.data(), nz, nz);
        MatMap HS(HS_.data(), nz, nz);
        HS.noalias() = H * S;
        MatMap(out.hess.data(), nz, nz).noalias() += weight[i] * S.transpose() * HS;
        VecMap(out.grad.data(), nz).noalias() += weight[i] * S.transpose() * Eigen::Map<const Eigen::VectorXd>(g_.data(), nz);
        if (last) {
            std::copy(x_.begin(), x_.end(), out.x_next.begin());
            std::copy(A_.begin(), A_.end(), out.A.begin());
            std::copy(B_.begin(), B_.end(), out.B.begin());
        }
    }
    // The end state after the nodes (a flow's times increase), unless the last node was it.
    if (derivatives && !end_is_a_node) node(x, u, d.h, out.x_next.data(), out.A.data(), out.B.data());
    if (!derivatives) state_at(x, u, d.h, out.x_next.data());
}

void terminal_cost(const StageData& d, const double* x, Hessian kind, bool derivatives, double& phi,
                   std::vector<double>& grad, std::vector<double>& hess) {
    const climb_model& m = *d.model;
    if (!derivatives) {
        m.terminal_cost(x, d.p, d.holds, d.n_holds, &phi);
        return;
    }
    if (kind == Hessian::TipSpace)
        m.terminal_cost_hess_tipspace(x, d.p, d.holds, d.n_holds, &phi, grad.data(), hess.data());
    else
        m.terminal_cost_hess(x, d.p, d.holds, d.n_holds, &phi, grad.data(), hess.data());
}

}  // namespace climb::solver
