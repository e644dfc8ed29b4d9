// `cgmres`: Ohtsuka's continuation/GMRES method (T. Ohtsuka, "A continuation/GMRES
// method for fast computation of nonlinear receding horizon control", Automatica
// 40(4), 2004). The optimality conditions F(U, x, t) = 0 of the discretised OCP are
// not solved at each update but traced in time: U' is chosen so that dF/dt = -zeta F,
//
//     F_U U' = -zeta F - F_x xdot - F_t,
//
// solved by matrix-free GMRES (k_max iterations, every product a forward difference
// of F), and U += dt_ctrl U'. Single shooting: the unknowns are the inputs (below: in
// polar form where bounded); the states are predicted forward from the measured state
// and the costates rolled backward at every evaluation of F.
//
// Stationarity. With h = T/N, inputs u_0, ..., u_{N-1} and lambda the costate, the
// inputs' stationarity per unit time Hbar_u(k) comes from one of two schemes:
//  * default, the adjoint of the OCP's own discretisation (`discrete`: the generated
//    step and Simpson's rule per stage, exactly DiscreteIntegrator's; `cvodes`:
//    CvodesIntegrator's flow and quadratures): with c_k the stage's cost integral and
//    A_k, B_k its sensitivities, lambda_N = Phi_x(x_N),
//        lambda_k = dc_k/dx + A_k' lambda_{k+1},   Hbar_u(k) = (dc_k/du + B_k' lambda_{k+1}) / h,
//    so F = 0 is the KKT system of the OCP `sqp` solves (xdot = u: A = I, B = h I);
//  * cgmres.euler, Ohtsuka's Euler scheme with the generated Hamiltonian gradient:
//        x_{k+1} = step(x_k, u_k, h),   lambda_k = lambda_{k+1} + h H_x(x_k, u_k, lambda_{k+1}),
//        Hbar_u(k) = H_u(x_k, u_k, lambda_{k+1}),
//    the KKT system of the rectangle rule J = h sum l(x_k, u_k) + Phi(x_N) (exact for
//    xdot = u, whose step is exact; for a model with f(x) it is Ohtsuka's
//    approximation): one generated call per stage instead of three, but a coarser OCP
//    than sqp's.
// Input bounds: Ohtsuka's dummy inputs, in polar form. |u_i - c_i| <= r_i (c, r from
// ocp.u_lower/upper) is C = (u_i - c_i)^2 + v_i^2 - r_i^2 = 0 with a dummy input v_i, a
// multiplier mu_i and the dummy's cost -r_v v_i per unit time. Here C = 0 holds by
// construction, (u_i - c_i, v_i) = r_i (sin th_i, cos th_i), and the unknowns are the
// angles th (unbounded inputs: u itself); mu = r_v / (2 v) solves the dummy's row. The
// remaining row, d J_b / d th_i / (h r_i) with J_b = J - h r_v sum v, is
//        F_k,i = cos th_i Hbar_u(k)_i + r_v sin th_i  =  (v / r) (Hbar_u + 2 mu (u - c)),
// Ohtsuka's stationarity row scaled by v / r. Why not his (u, v, mu) as unknowns: on the
// reference climb an arbitration switch drove a pair (v, mu) to (0, 0), where
// 2 mu v = r_v has no nearby solution and F_U is singular, and Newton-GMRES stalled
// there; eliminating v and mu as a barrier r_v d / sqrt(r^2 - d^2) in u instead made F
// stiff near a bound (curvature ~ 1/v^3) and the explicit continuation step overshot
// by 10-100 in ||F||. In th, F is smooth with bounded curvature, every th is feasible
// (no step rule), a saturated input has the well-conditioned curvature r_v / cos th,
// and F is the gradient of J_b, so a re-solve can descend on it. The dummies' cost
// biases interior inputs by r_v tan th: the solution is within O(r_v) of the box-
// constrained optimum.
// Joint limits (ocp.x_lower/upper): C/GMRES has no state constraints. They enter as an
// exterior penalty rho/2 |violation|^2 per unit time at the nodes x_1..x_N (zero inside
// the limits, so it changes nothing while they hold), added to the costate here since
// the cost is generated code; cgmres.limit_weight = 0 ignores the limits.
//
// GMRES is right-preconditioned (cgmres.preconditioner, default): M is the OCP
// linearised at the iterate with the discrete integrator's tip-space Hessian (PSD),
// the penalty's curvature and the polar map's, factorised by Riccati at every
// cgmres.preconditioner_period-th update (and at every re-solve step; it is a model,
// and a few updates old it still is: 4 cut the median update from 0.30 to 0.20 ms,
// with the same climbs); each M^{-1} v is one vector pass. Without it (Ohtsuka's plain
// GMRES) 10 iterations reduced the residual only to 0.2-0.9 of its start on the
// reference climb, ||F|| stayed at 2-10 and the robot stalled at 1.4 m; with it 5
// iterations reach 1e-3 to 1e-7.
//
// Horizon: T(t) = T (1 - exp(-alpha t)), t the time since the first update
// (cgmres.horizon_growth = alpha), or T throughout (alpha = 0, the default: the
// closed loop hands over a converged `sqp` solution of the full-horizon OCP, so the
// continuation can start at full length; growing from T = 0, where the solution is
// trivial, is what one does without such a start).
//
// The initial solution (first solve, and after set_guess): the guess's inputs (or
// zero) strictly inside their boxes, then Newton-GMRES to ||F||_inf below
// cgmres.init_kkt: GMRES on F_U D = -F (preconditioned; D = -M^{-1} F if that is not a
// descent direction of J_b) and Armijo backtracking on J_b.
// Re-solves (cgmres.resolve_kkt > 0): an update that starts with ||F||_inf above the
// threshold first takes up to cgmres.resolve_steps descent steps on J_b. F jumps when
// the release arbitration edits weights and hold masks (a switch of the moving limb:
// ||F|| 7-20, up to 400, from ~0.03), and the solution path C/GMRES follows ends where a limb
// escapes a well (a fold: F_U singular, the continuation step blows up). Exact Newton
// steps (cgmres.resolve_kmax > 0) head for the nearest root of F, saddles included, and
// lost support on some climbs; the default steps along -M^{-1} F, the tip-space model's
// (positive definite) Gauss-Newton step, as rti's, which descends towards a minimum.
// Without re-solves the continuation diverged at the first switches (||F|| ~1e6).
//
// SolveStats: iterations = GMRES iterations (all, Newton's included), qp_iterations =
// descent steps (initial solution and re-solves), line_search_cuts = their backtracking
// cuts, kkt = ||F||_inf at the start of the update (the measured state and the plan of
// the last update, after any re-solve; per unit time, i.e. 1/h times sqp's gradient
// rows, a bounded input's row scaled by v / r as above), cost = J there (the OCP's
// objective plus the joint-limit penalty, without the dummies' cost). Converged when
// kkt <= kkt_tolerance, NonFinite on NaN, else IterationLimit.
//
// The applied input is u_0 of the updated plan (U + dt U', from the measured state); the
// state prediction xdot uses that input, estimated from the last rate U'.
// Every buffer is allocated in the constructor (cvodes: its integrator on first use);
// solve() does not allocate.
//
// Options: OptimizerOptions' kkt_tolerance, update_period (or shift_fraction) and
// OptimizerOptions::cgmres (CgmresOptions, solver/cgmres_options.h); the names
// cgmres.X above are its fields.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "solver/cgmres_options.h"
#include "solver/integrator_cvodes.h"
#include "solver/integrator_discrete.h"
#include "solver/optimizer.h"
#include "solver/riccati.h"

namespace climb::solver {

// By the model's sizes (every robot's, climb_model_sizes.h); solver/cgmres_optimizer.cpp.
std::unique_ptr<Optimizer> make_cgmres(const climb_model& m, int stages, const OptimizerOptions& options);

template <int NX, int NU>
class Cgmres final : public Optimizer {
public:
    using VecX = Eigen::Matrix<double, NX, 1>;
    using VecU = Eigen::Matrix<double, NU, 1>;
    using MatX = Eigen::Matrix<double, NX, NX>;
    using MatXU = Eigen::Matrix<double, NX, NU>;

    Cgmres(const climb_model& m, int stages, const OptimizerOptions& options)
        : m_(m), N_(stages), dim_(stages * NU), o_(options),
          kmax_(std::max({1, options.cgmres.kmax, options.cgmres.init_kmax, options.cgmres.resolve_kmax})),
          Th_(dim_, 0.0), Thdot_(dim_, 0.0), Tt_(dim_), Tn_(dim_), D_(dim_), F0_(dim_), F1_(dim_), F2_(dim_),
          Hb_(dim_), Hb0_(dim_), Uin_(dim_), b_(dim_), V_((kmax_ + 1) * dim_), H_((kmax_ + 1) * kmax_), cs_(kmax_),
          sn_(kmax_), g_(kmax_ + 1), y_(kmax_), Y_(dim_), Pz_(dim_), X_((stages + 1) * NX),
          Xout_((stages + 1) * NX, 0.0), Uout_(dim_, 0.0), chat_(stages * (NX + NU)), A_(stages * NX * NX),
          Bhat_(stages * NX * NU), gN_(NX), HN_(NX * NX), lin_integrator_(m), ric_(stages),
          Xpc_((stages + 1) * NX), cpc_(dim_) {
        if (m.nx != NX || m.nu != NU) throw std::invalid_argument("Cgmres: model sizes differ from the template's");
        if (stages < 1) throw std::invalid_argument("Cgmres: at least one stage");
        if (options.cgmres.euler && !m.hamiltonian_grad)
            throw std::invalid_argument("Cgmres: the Euler scheme needs the model's hamiltonian_grad");
        stage_.resize(m);
        lin_.resize(m);
    }

    const char* name() const override { return "cgmres"; }
    const char* version() const override { return "1"; }
    const std::vector<double>& states() const override { return Xout_; }
    const std::vector<double>& inputs() const override { return Uout_; }
    void set_guess(const std::vector<double>& states, const std::vector<double>& inputs) override {
        if (states.size() != Xout_.size() || inputs.size() != Uout_.size())
            throw std::invalid_argument("set_guess: wrong trajectory sizes");
        guess_ = inputs;  // mapped to angles and Newton-GMRES at the next solve (which knows the boxes)
        Xout_ = states;
        Uout_ = inputs;
        pending_ = true;
    }

    SolveStats solve(const Ocp& ocp, const double* x0) override {
        const auto start = std::chrono::steady_clock::now();
        SolveStats st;
        prepare(ocp);
        const double dt = period(ocp);
        const double zeta = o_.cgmres.zeta > 0 ? o_.cgmres.zeta : 0.5 / dt;
        const double hd = o_.cgmres.fd_step;
        if (pending_ && initial_solution(ocp, x0, st) == SolveStatus::NonFinite) {
            st.status = SolveStatus::NonFinite;
            return finish(st, start);
        }
        const double T = horizon(ocp, t_);
        double J = residual_at(ocp, Th_.data(), x0, T, true);
        double kkt = norm_inf(F0_);
        if (std::isfinite(kkt) && o_.cgmres.resolve_kkt > 0 && kkt > o_.cgmres.resolve_kkt) {
            newton(ocp, x0, T, o_.cgmres.resolve_steps, o_.cgmres.resolve_kmax, o_.cgmres.resolve_kkt, J, st);
            kkt = norm_inf(F0_);
            std::fill(Thdot_.begin(), Thdot_.end(), 0.0);  // the last rate belongs to the old problem
        }
        st.kkt = kkt;
        st.cost = J;
        if (!std::isfinite(kkt) || !std::isfinite(J)) {
            st.status = SolveStatus::NonFinite;
            return finish(st, start);
        }
        if (++pc_age_ >= o_.cgmres.preconditioner_period || !pc_ok_) setup_preconditioner(ocp, x0, T);

        // The continuation: F_U U' = -zeta F - (F(U, x + hd xdot, t + hd) - F(U, x, t)) / hd,
        // every product at (x + hd xdot, t + hd), from the last U' (Ohtsuka's forward
        // differences). xdot is the motion under the input that will be applied, u_0 of the
        // updated plan, estimated with the last rate (with u_0 itself the prediction is off
        // by dt (u_0(t + dt) - u_0(t)) and the closed loop lags by it).
        VecX xs = Eigen::Map<const VecX>(x0);
        {
            VecU ua;
            for (int i = 0; i < NU; ++i) ua[i] = input(i, Th_[i] + dt * Thdot_[i]);
            VecX xdot;
            if (m_.dyn) {
                m_.dyn(x0, ua.data(), xdot.data());
            } else {  // a model without f: the step's difference quotient
                m_.step(x0, ua.data(), hd, xdot.data());
                xdot = (xdot - xs) / hd;
            }
            xs += hd * xdot;
        }
        const double Ts = horizon(ocp, t_ + hd);
        evaluate(ocp, Th_.data(), xs.data(), Ts, F1_.data(), false);
        for (int i = 0; i < dim_; ++i) b_[i] = -zeta * F0_[i] - (F1_[i] - F0_[i]) / hd;
        D_ = Thdot_;
        st.iterations += gmres(ocp, Th_.data(), xs.data(), Ts, F1_.data(), b_.data(), D_.data(), o_.cgmres.kmax, 1e-10);
        bool finite = true;
        for (double v : D_) finite = finite && std::isfinite(v);
        if (!finite) {
            st.status = SolveStatus::NonFinite;
            return finish(st, start);
        }
        Thdot_.swap(D_);
        for (int i = 0; i < dim_; ++i) Th_[i] += dt * Thdot_[i];
        reflect(Th_.data(), Thdot_.data());
        t_ += dt;
        publish(ocp, x0);
        st.status = kkt <= o_.kkt_tolerance ? SolveStatus::Converged : SolveStatus::IterationLimit;
        return finish(st, start);
    }

    // Beyond the interface (tests, diagnostics).
    // Newton-GMRES at x0 from the current iterate (or the guess) to cgmres.init_kkt at
    // the current time, without a continuation step; the plan is published.
    SolveStats initialise(const Ocp& ocp, const double* x0) {
        SolveStats st;
        prepare(ocp);
        if (pending_) {
            st.status = initial_solution(ocp, x0, st);
        } else {
            const double T = horizon(ocp, t_);
            st.cost = residual_at(ocp, Th_.data(), x0, T, true);
            st.status = newton(ocp, x0, T, o_.cgmres.init_iterations, o_.cgmres.init_kmax, o_.cgmres.init_kkt, st.cost, st);
        }
        st.kkt = norm_inf(F0_);
        publish(ocp, x0);
        return st;
    }
    // F at x0 and the current iterate, at the current time (N nu).
    const std::vector<double>& residual(const Ocp& ocp, const double* x0) {
        prepare(ocp);
        residual_at(ocp, Th_.data(), x0, horizon(ocp, t_), true);
        return F0_;
    }
    // GMRES's relative residual |b - F_U z| / |b - F_U z_0| at the end of the last solve.
    double linear_residual() const { return last_linear_residual_; }
    // The horizon the next update uses.
    double current_horizon(const Ocp& ocp) const { return horizon(ocp, t_); }
    // Input i's dummy input v = r cos th and multiplier mu = r_v / (2 v) at stage k (0 if unbounded).
    double dummy(int k, int i) const { return bounded_[i] ? r_[i] * std::cos(Th_[k * NU + i]) : 0.0; }
    double multiplier(int k, int i) const {
        return bounded_[i] ? o_.cgmres.dummy_weight / (2.0 * dummy(k, i)) : 0.0;
    }

private:
    static constexpr double kMinStage = 1e-9;  // s: a horizon growing from 0 starts at a positive stage

    const climb_model& m_;
    const int N_, dim_;
    OptimizerOptions o_;
    const int kmax_;
    std::vector<double> Th_, Thdot_, Tt_, Tn_, D_;  // iterate (angles / inputs), its rate, scratch
    std::vector<double> F0_, F1_, F2_;              // F at (x0, T), at (x0 + hd xdot, T(t + hd)), scratch
    std::vector<double> Hb_, Hb0_, Uin_, b_;        // Hbar_u (last evaluation, at F0_); inputs; rhs
    std::vector<double> V_, H_, cs_, sn_, g_, y_, Y_, Pz_;  // GMRES: Krylov basis, Hessenberg, Givens, scratch
    std::vector<double> X_, Xout_, Uout_;                   // rollout scratch; the published plan
    std::vector<double> chat_, A_, Bhat_;                   // per stage: [dc/dx, dc/du] / h, A, B / h
    std::vector<double> gN_, HN_, guess_;
    VecU c_ = VecU::Zero(), r_ = VecU::Ones();  // input boxes |u - c| <= r
    Eigen::Matrix<bool, NU, 1> bounded_ = Eigen::Matrix<bool, NU, 1>::Constant(false);
    StageResult stage_;
    std::unique_ptr<CvodesIntegrator> cvodes_;
    // The preconditioner: the OCP linearised with the tip-space Hessian, by Riccati.
    DiscreteIntegrator lin_integrator_;
    StageResult lin_;
    Riccati<NX, NU> ric_;
    std::vector<double> Xpc_, cpc_;  // its states; cos th per component (1 if unbounded)
    double pc_h_ = 0.0;
    bool pc_ok_ = false;
    int pc_age_ = 0;  // continuation updates since it was set up
    double merit_ = 0.0;   // J_b at the last evaluation (with `cost` in the Euler scheme)
    double merit0_ = 0.0;  // J_b at F0_
    double last_linear_residual_ = 0.0;
    double t_ = 0.0;        // time since the first update
    bool pending_ = true;   // initial solution due

    double period(const Ocp& ocp) const {
        if (o_.update_period > 0) return o_.update_period;
        if (o_.shift_fraction > 0) return o_.shift_fraction * ocp.stage_length();
        throw std::invalid_argument("cgmres: the update period is unknown (set update_period or shift_fraction)");
    }
    double horizon(const Ocp& ocp, double t) const {
        if (o_.cgmres.horizon_growth > 0) return ocp.horizon * (1.0 - std::exp(-o_.cgmres.horizon_growth * t));
        return ocp.horizon;
    }

    void prepare(const Ocp& ocp) {
        if (ocp.model != &m_ || ocp.stages != N_)
            throw std::invalid_argument("Cgmres::solve: OCP of another model or horizon");
        for (int i = 0; i < NU; ++i) {
            bounded_[i] = std::isfinite(ocp.u_lower[i]) && std::isfinite(ocp.u_upper[i]);
            c_[i] = bounded_[i] ? 0.5 * (ocp.u_lower[i] + ocp.u_upper[i]) : 0.0;
            r_[i] = bounded_[i] ? 0.5 * (ocp.u_upper[i] - ocp.u_lower[i]) : 1.0;
        }
    }

    // Input i for the unknown th: c + r sin th if bounded, th itself otherwise.
    double input(int i, double th) const { return bounded_[i] ? c_[i] + r_[i] * std::sin(th) : th; }

    SolveStats finish(SolveStats& st, std::chrono::steady_clock::time_point start) const {
        st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return st;
    }

    static double norm_inf(const std::vector<double>& v) {
        double n = 0.0;
        for (double e : v) {
            if (!std::isfinite(e)) return std::numeric_limits<double>::quiet_NaN();
            n = std::max(n, std::fabs(e));
        }
        return n;
    }
    double dot(const double* a, const double* b) const {
        return Eigen::Map<const Eigen::VectorXd>(a, dim_).dot(Eigen::Map<const Eigen::VectorXd>(b, dim_));
    }
    double norm2(const double* a) const { return Eigen::Map<const Eigen::VectorXd>(a, dim_).norm(); }

    // F(Th, x0, T) into F; returns J, and J_b into merit_.
    double evaluate(const Ocp& ocp, const double* Th, const double* x0, double T, double* F, bool cost) {
        const double h = std::max(T / N_, kMinStage);
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) Uin_[k * NU + i] = input(i, Th[k * NU + i]);
        const double J = evaluate_inputs(ocp, Uin_.data(), x0, T, Hb_.data(), cost);
        const double rv = o_.cgmres.dummy_weight;
        double dummies = 0.0;
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) {
                const int j = k * NU + i;
                if (!bounded_[i]) {
                    F[j] = Hb_[j];
                    continue;
                }
                const double ct = std::cos(Th[j]), sn = std::sin(Th[j]);
                F[j] = ct * Hb_[j] + rv * sn;
                dummies -= rv * r_[i] * ct;
            }
        merit_ = J + h * dummies;
        return J;
    }

    // F0_ at Th (and Hbar_u there into Hb0_); returns J.
    double residual_at(const Ocp& ocp, const double* Th, const double* x0, double T, bool cost) {
        const double J = evaluate(ocp, Th, x0, T, F0_.data(), cost);
        Hb0_ = Hb_;
        merit0_ = merit_;
        return J;
    }

    // The guess's inputs (or zero) strictly inside their boxes as angles, then Newton-GMRES.
    SolveStatus initial_solution(const Ocp& ocp, const double* x0, SolveStats& st) {
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) {
                const int j = k * NU + i;
                const double u = guess_.empty() ? 0.0 : guess_[j];
                Th_[j] = bounded_[i] ? std::asin(std::clamp((u - c_[i]) / r_[i], -0.999, 0.999)) : u;
            }
        std::fill(Thdot_.begin(), Thdot_.end(), 0.0);
        pending_ = false;
        const double T = horizon(ocp, t_);
        st.cost = residual_at(ocp, Th_.data(), x0, T, true);
        return newton(ocp, x0, T, o_.cgmres.init_iterations, o_.cgmres.init_kmax, o_.cgmres.init_kkt, st.cost, st);
    }

    // Descent on J_b towards F(., x0, T) = 0 from Th_ (F0_ holding F there), until
    // ||F||_inf <= tol or `steps` steps: each step Newton-GMRES (kmax iterations; the
    // preconditioner's step if that is not a descent direction) or, kmax = 0, the
    // preconditioner's step -M^{-1} F (a Gauss-Newton step on the tip-space model, as
    // rti's), then Armijo backtracking on J_b. F0_, Hb0_, J and merit_ follow the iterate.
    SolveStatus newton(const Ocp& ocp, const double* x0, double T, int steps, int kmax, double tol, double& J,
                       SolveStats& st) {
        const double h = std::max(T / N_, kMinStage);
        for (int s = 0;; ++s) {
            const double r_inf = norm_inf(F0_);
            if (!std::isfinite(r_inf) || !std::isfinite(J)) return SolveStatus::NonFinite;
            if (r_inf <= tol) return SolveStatus::Converged;
            if (s >= steps) return SolveStatus::IterationLimit;
            setup_preconditioner(ocp, x0, T);
            for (int i = 0; i < dim_; ++i) b_[i] = -F0_[i];
            std::fill(D_.begin(), D_.end(), 0.0);
            if (kmax > 0 || !pc_ok_)
                st.iterations += gmres(ocp, Th_.data(), x0, T, F0_.data(), b_.data(), D_.data(), std::max(kmax, 1), 1e-8);
            ++st.qp_iterations;
            // J_b's slope along D is h sum r F D: an indefinite F_U can give an ascent
            // direction; then the preconditioner's own (positive definite) step.
            auto slope_along = [&]() {
                double sl = 0.0;
                for (int k = 0; k < N_; ++k)
                    for (int i = 0; i < NU; ++i) sl += r_[i] * F0_[k * NU + i] * D_[k * NU + i];
                return h * sl;
            };
            double slope = slope_along();
            if ((kmax == 0 || !(slope < 0)) && pc_ok_) {
                apply_preconditioner(b_.data(), D_.data());
                slope = slope_along();
            }
            if (!(slope < 0)) return SolveStatus::LineSearchFailed;
            const double merit0 = merit0_;
            double alpha = 1.0;
            bool accepted = false;
            for (int cut = 0; cut <= 30 && !accepted; ++cut, alpha *= 0.5) {
                for (int i = 0; i < dim_; ++i) Tn_[i] = Th_[i] + alpha * D_[i];
                reflect(Tn_.data(), nullptr);
                const double Jt = evaluate(ocp, Tn_.data(), x0, T, F2_.data(), true);
                const double rounding = 1e-12 * std::fabs(merit0);
                if (std::isfinite(merit_) && std::isfinite(Jt) && merit_ <= merit0 + 1e-4 * alpha * slope + rounding) {
                    Th_.swap(Tn_);
                    F0_.swap(F2_);
                    Hb0_ = Hb_;
                    merit0_ = merit_;
                    J = Jt;
                    accepted = true;
                } else {
                    ++st.line_search_cuts;
                }
            }
            if (!accepted) return SolveStatus::LineSearchFailed;
        }
    }

    // Angles back onto the branch v = r cos th > 0: th beyond +-pi/2 is reflected about it
    // (th -> +-pi - th: the same input, the dummy's sign flipped), and so is its rate.
    // Across pi/2 the roots of F are the mirror solutions (v < 0), maxima of -r_v v,
    // which the continuation otherwise follows onto every bound at once.
    void reflect(double* Th, double* Thdot) const {
        constexpr double half_pi = 1.5707963267948966;
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) {
                if (!bounded_[i]) continue;
                double& th = Th[k * NU + i];
                if (std::fabs(th) <= half_pi) continue;
                th = std::remainder(th, 2.0 * half_pi * 2.0);  // into [-pi, pi]
                if (th > half_pi) th = 2.0 * half_pi - th;
                else if (th < -half_pi) th = -2.0 * half_pi - th;
                if (Thdot) Thdot[k * NU + i] = -Thdot[k * NU + i];
            }
    }

    // The plan of Th_ from x0: inputs and the predicted states (the generated step).
    void publish(const Ocp& ocp, const double* x0) {
        const double h = std::max(horizon(ocp, t_) / N_, kMinStage);
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) Uout_[k * NU + i] = input(i, Th_[k * NU + i]);
        std::copy(x0, x0 + NX, Xout_.begin());
        for (int k = 0; k < N_; ++k) m_.step(&Xout_[k * NX], &Uout_[k * NU], h, &Xout_[(k + 1) * NX]);
    }

    // GMRES on F_U z = b from z's value, right-preconditioned by M^{-1} when set up: at
    // most kmax iterations or a residual below rel_tol |r_0|; F_U d is the forward
    // difference (F(Th + hd d / |d|, x, T) - F_base) |d| / hd. Returns the iterations.
    int gmres(const Ocp& ocp, const double* Th, const double* x, double T, const double* F_base, const double* b,
              double* z, int kmax, double rel_tol) {
        const double hd = o_.cgmres.fd_step;
        const bool pc = pc_ok_;
        kmax = std::min(kmax, kmax_);
        auto product = [&](const double* d, double* out) {
            const double nd = norm2(d);
            if (!(nd > 0)) {
                std::fill(out, out + dim_, 0.0);
                return;
            }
            const double e = hd / nd;
            for (int i = 0; i < dim_; ++i) Tt_[i] = Th[i] + e * d[i];
            evaluate(ocp, Tt_.data(), x, T, F2_.data(), false);
            for (int i = 0; i < dim_; ++i) out[i] = nd * (F2_[i] - F_base[i]) / hd;
        };
        double* r = &V_[0];
        product(z, r);
        for (int i = 0; i < dim_; ++i) r[i] = b[i] - r[i];
        const double beta = norm2(r);
        last_linear_residual_ = 0.0;
        if (!(beta > 0) || !std::isfinite(beta)) return 0;
        for (int i = 0; i < dim_; ++i) r[i] /= beta;
        std::fill(g_.begin(), g_.end(), 0.0);
        g_[0] = beta;
        auto Hij = [&](int i, int j) -> double& { return H_[i + (kmax_ + 1) * j]; };
        int it = 0;
        for (int j = 0; j < kmax; ++j) {
            const double* vj = &V_[j * dim_];
            double* w = &V_[(j + 1) * dim_];
            if (pc) {
                apply_preconditioner(vj, Pz_.data());
                product(Pz_.data(), w);
            } else {
                product(vj, w);
            }
            for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
                const double* vi = &V_[i * dim_];
                const double hij = dot(w, vi);
                Hij(i, j) = hij;
                for (int l = 0; l < dim_; ++l) w[l] -= hij * vi[l];
            }
            const double hn = norm2(w);
            Hij(j + 1, j) = hn;
            for (int i = 0; i < j; ++i) {  // the previous rotations
                const double a = Hij(i, j), c = Hij(i + 1, j);
                Hij(i, j) = cs_[i] * a + sn_[i] * c;
                Hij(i + 1, j) = -sn_[i] * a + cs_[i] * c;
            }
            const double a = Hij(j, j), c = Hij(j + 1, j), rho = std::hypot(a, c);
            if (!(rho > 0) || !std::isfinite(rho)) break;
            cs_[j] = a / rho;
            sn_[j] = c / rho;
            Hij(j, j) = rho;
            Hij(j + 1, j) = 0.0;
            g_[j + 1] = -sn_[j] * g_[j];
            g_[j] = cs_[j] * g_[j];
            it = j + 1;
            if (hn <= 1e-14 * rho || std::fabs(g_[j + 1]) <= rel_tol * beta) break;
            for (int l = 0; l < dim_; ++l) w[l] /= hn;
        }
        last_linear_residual_ = std::fabs(g_[it]) / beta;
        for (int i = it - 1; i >= 0; --i) {
            double s = g_[i];
            for (int l = i + 1; l < it; ++l) s -= Hij(i, l) * y_[l];
            y_[i] = s / Hij(i, i);
        }
        std::fill(Y_.begin(), Y_.end(), 0.0);
        for (int i = 0; i < it; ++i) {
            const double* vi = &V_[i * dim_];
            for (int l = 0; l < dim_; ++l) Y_[l] += y_[i] * vi[l];
        }
        if (pc) {
            apply_preconditioner(Y_.data(), Pz_.data());
            for (int l = 0; l < dim_; ++l) z[l] += Pz_[l];
        } else {
            for (int l = 0; l < dim_; ++l) z[l] += Y_[l];
        }
        return it;
    }

    // M at the iterate Th_ (F0_, Hb0_ there; from x0, horizon T). In the inputs, F_U's
    // model is the OCP linearised by the discrete integrator with the tip-space Hessian
    // and the penalty's curvature, H (per unit time, reduced); in the angles, with
    // w = r cos th th, F_th = R^-1 Dc H Dc + G, Dc = diag(r cos th), R = diag(r) and
    // G = diag(r_v cos th - sin th Hbar_u) (made positive). So M z = y is the QP with
    // H + Dc^-1 R G Dc^-1 and the gradient -Dc^-1 R y, z = Dc^-1 w: Riccati.
    void setup_preconditioner(const Ocp& ocp, const double* x0, double T) {
        pc_ok_ = false;
        pc_age_ = 0;
        if (!o_.cgmres.preconditioner) return;
        const double h = std::max(T / N_, kMinStage);
        pc_h_ = h;
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) Uin_[k * NU + i] = input(i, Th_[k * NU + i]);
        std::copy(x0, x0 + NX, Xpc_.begin());
        const StageData data{&m_, ocp.p.data(), ocp.holds.data(), ocp.n_holds(), h, ocp.quadrature};
        constexpr int NZ = NX + NU;
        const double rho = o_.cgmres.limit_weight, rv = o_.cgmres.dummy_weight;
        auto penalty_curvature = [&](const double* x, MatX& Q) {
            if (rho <= 0) return;
            for (int i = 0; i < NX; ++i)
                if (x[i] > ocp.x_upper[i] || x[i] < ocp.x_lower[i]) Q(i, i) += h * rho;
        };
        for (int k = 0; k < N_; ++k) {
            const double* u = &Uin_[k * NU];
            lin_integrator_.stage(data, &Xpc_[k * NX], u, Hessian::TipSpace, true, lin_);
            std::copy(lin_.x_next.begin(), lin_.x_next.end(), &Xpc_[(k + 1) * NX]);
            const Eigen::Map<const Eigen::Matrix<double, NZ, NZ>> H(lin_.hess.data());
            ric_.Q[k] = H.template topLeftCorner<NX, NX>();
            ric_.S[k] = H.template bottomLeftCorner<NU, NX>();
            ric_.R[k] = H.template bottomRightCorner<NU, NU>();
            ric_.A[k] = Eigen::Map<const MatX>(lin_.A.data());
            ric_.B[k] = Eigen::Map<const MatXU>(lin_.B.data());
            ric_.q[k].setZero();
            ric_.b[k].setZero();
            if (k >= 1) penalty_curvature(&Xpc_[k * NX], ric_.Q[k]);
            for (int i = 0; i < NU; ++i) {
                const int j = k * NU + i;
                if (!bounded_[i]) {
                    cpc_[j] = 1.0;
                    continue;
                }
                double ct = std::cos(Th_[j]);
                if (std::fabs(ct) < 1e-9) ct = ct < 0 ? -1e-9 : 1e-9;
                cpc_[j] = ct;
                const double G = std::max(rv * ct - std::sin(Th_[j]) * Hb0_[j], 0.1 * rv);
                ric_.R[k](i, i) += h * G / (r_[i] * ct * ct);
            }
        }
        double phi;
        m_.terminal_cost_hess_tipspace(&Xpc_[N_ * NX], ocp.p.data(), ocp.holds.data(), ocp.n_holds(), &phi,
                                       gN_.data(), HN_.data());
        ric_.Q[N_] = Eigen::Map<const MatX>(HN_.data());
        penalty_curvature(&Xpc_[N_ * NX], ric_.Q[N_]);
        ric_.q[N_].setZero();
        ric_.kinematic = m_.dynamics == CLIMB_DYNAMICS_KINEMATIC && NX == NU;
        ric_.h = h;
        double reg = 0.0;
        for (int attempt = 0; attempt < 6 && !pc_ok_; ++attempt) {
            ric_.regularisation = reg;
            pc_ok_ = ric_.solve(VecX::Zero());
            reg = reg > 0 ? reg * 100 : 1e-6;
        }
    }

    // z = M^{-1} y.
    void apply_preconditioner(const double* y, double* z) {
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) {
                const int j = k * NU + i;
                ric_.r[k][i] = -pc_h_ * y[j] / cpc_[j];  // r_i y_i / (r_i cos th_i)
            }
        ric_.resolve(VecX::Zero());
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) {
                const int j = k * NU + i;
                z[j] = ric_.du[k][i] / (r_[i] * cpc_[j]);
            }
    }

    // Hbar_u at the inputs U (x0, T) into Fs; returns J (in the Euler scheme only when
    // `cost`: it costs one more generated call per stage).
    double evaluate_inputs(const Ocp& ocp, const double* U, const double* x0, double T, double* Fs, bool cost) {
        const double h = std::max(T / N_, kMinStage);
        const double* p = ocp.p.data();
        const double* holds = ocp.holds.data();
        const int nh = ocp.n_holds();
        const bool euler = o_.cgmres.euler;
        const bool cvodes = !euler && ocp.integrator == Integrator::Cvodes;
        const bool kinematic = m_.dynamics == CLIMB_DYNAMICS_KINEMATIC && NX == NU;
        std::copy(x0, x0 + NX, X_.begin());
        double J = 0.0;
        const StageData data{&m_, p, holds, nh, h, ocp.quadrature};
        constexpr int NZ = NX + NU;
        for (int k = 0; k < N_; ++k) {
            const double* u = U + k * NU;
            const double* xk = &X_[k * NX];
            double* xn = &X_[(k + 1) * NX];
            Eigen::Map<Eigen::Matrix<double, NZ, 1>> c(&chat_[k * NZ]);
            if (euler) {
                m_.step(xk, u, h, xn);
                if (cost) {
                    double l;
                    m_.stage_cost(xk, u, p, holds, nh, &l);
                    J += h * l;
                }
                continue;
            }
            if (cvodes) {
                if (!cvodes_) cvodes_ = make_prediction_cvodes(m_);
                cvodes_->stage(data, xk, u, Hessian::TipSpace, stage_);
                std::copy(stage_.x_next.begin(), stage_.x_next.end(), xn);
                J += stage_.cost;
                c = Eigen::Map<const Eigen::Matrix<double, NZ, 1>>(stage_.grad.data()) / h;
                std::copy(stage_.A.begin(), stage_.A.end(), &A_[k * NX * NX]);
                Eigen::Map<MatXU> Bk(&Bhat_[k * NX * NU]);
                Bk = Eigen::Map<const MatXU>(stage_.B.data()) / h;
                continue;
            }
            // The discrete integrator's scheme: Simpson's rule at tau = 0, h/2, h along the
            // generated step (DiscreteIntegrator::stage), gradient only.
            Eigen::Matrix<double, NZ, 1> g;
            VecX xm;
            double l0, l1, l2;
            m_.stage_cost_grad(xk, u, p, holds, nh, &l0, g.data());
            c = g / 6.0;
            if (kinematic) {
                for (int i = 0; i < NX; ++i) xm[i] = xk[i] + 0.5 * h * u[i];
                m_.stage_cost_grad(xm.data(), u, p, holds, nh, &l1, g.data());
                c.template head<NX>() += (4.0 / 6.0) * g.template head<NX>();
                c.template tail<NU>() += (4.0 / 6.0) * (0.5 * h * g.template head<NU>() + g.template tail<NU>());
                m_.step(xk, u, h, xn);
                m_.stage_cost_grad(xn, u, p, holds, nh, &l2, g.data());
                c.template head<NX>() += (1.0 / 6.0) * g.template head<NX>();
                c.template tail<NU>() += (1.0 / 6.0) * (h * g.template head<NU>() + g.template tail<NU>());
            } else {
                MatX Ai;
                MatXU Bi;
                m_.step_sens(xk, u, 0.5 * h, xm.data(), Ai.data(), Bi.data());
                m_.stage_cost_grad(xm.data(), u, p, holds, nh, &l1, g.data());
                c.template head<NX>().noalias() += (4.0 / 6.0) * Ai.transpose() * g.template head<NX>();
                c.template tail<NU>().noalias() +=
                    (4.0 / 6.0) * (Bi.transpose() * g.template head<NX>() + g.template tail<NU>());
                m_.step_sens(xk, u, h, xn, Ai.data(), Bi.data());
                m_.stage_cost_grad(xn, u, p, holds, nh, &l2, g.data());
                c.template head<NX>().noalias() += (1.0 / 6.0) * Ai.transpose() * g.template head<NX>();
                c.template tail<NU>().noalias() +=
                    (1.0 / 6.0) * (Bi.transpose() * g.template head<NX>() + g.template tail<NU>());
                Eigen::Map<MatX> Ak(&A_[k * NX * NX]);
                Eigen::Map<MatXU> Bk(&Bhat_[k * NX * NU]);
                Ak = Ai;
                Bk = Bi / h;
            }
            J += h * (l0 + 4.0 * l1 + l2) / 6.0;
        }
        double phi;
        m_.terminal_cost_hess_tipspace(&X_[N_ * NX], p, holds, nh, &phi, gN_.data(), HN_.data());
        J += phi;
        VecX lam = Eigen::Map<const VecX>(gN_.data());
        J += limit_penalty(ocp, &X_[N_ * NX], h, lam);
        for (int k = N_ - 1; k >= 0; --k) {
            const double* u = U + k * NU;
            const double* xk = &X_[k * NX];
            double* Fk = Fs + k * NU;
            Eigen::Map<VecU> Fu(Fk);
            if (euler) {
                VecX Hx;
                m_.hamiltonian_grad(xk, u, lam.data(), p, holds, nh, Hx.data(), Fk);
                lam += h * Hx;
            } else {
                const Eigen::Map<const Eigen::Matrix<double, NZ, 1>> c(&chat_[k * NZ]);
                if (kinematic && !cvodes) {
                    Fu = c.template tail<NU>() + lam.template head<NU>();
                    lam += h * c.template head<NX>();
                } else {
                    Fu.noalias() = c.template tail<NU>() + Eigen::Map<const MatXU>(&Bhat_[k * NX * NU]).transpose() * lam;
                    lam = (Eigen::Map<const MatX>(&A_[k * NX * NX]).transpose() * lam).eval() + h * c.template head<NX>();
                }
            }
            if (k >= 1) J += limit_penalty(ocp, xk, h, lam);
        }
        return J;
    }

    // rho/2 |violation|^2 per unit time at node x: its value over a stage; its gradient
    // is added to lam.
    double limit_penalty(const Ocp& ocp, const double* x, double h, VecX& lam) const {
        const double rho = o_.cgmres.limit_weight;
        if (rho <= 0) return 0.0;
        double pen = 0.0;
        for (int i = 0; i < NX; ++i) {
            const double over = x[i] - ocp.x_upper[i], under = ocp.x_lower[i] - x[i];
            if (over > 0) {
                pen += over * over;
                lam[i] += h * rho * over;
            } else if (under > 0) {
                pen += under * under;
                lam[i] -= h * rho * under;
            }
        }
        return 0.5 * h * rho * pen;
    }
};

}  // namespace climb::solver
