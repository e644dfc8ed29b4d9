// SQP on the multiple-shooting OCP, structure-exploiting: every iteration
// linearises each stage (the prediction integrator's A, B, cost gradient and
// Hessian), solves the stage-wise QP with its bounds by BoxQp (interior point
// over Riccati on fixed-size matrices), and takes the step through a
// backtracking line search on the l1 merit function J + mu sum |defects|
// (docs/method.md §8: full steps chatter and drop the robot).
//
// `rti` is this with one iteration per update (more on demand when the KKT
// residual stays above a threshold); `sqp` iterates to convergence.
// Options: OptimizerOptions' max_iterations, kkt_tolerance, warm_start,
// shift_fraction, and OptimizerOptions::sqp (SqpOptions, solver/sqp_options.h).
//
// Exact-Hessian QPs are inertia-corrected (Ipopt's rule, Wachter & Biegler 2006,
// section 3.1): the exact Hessian is indefinite where a limb escapes a well (the
// speed terms' curvature, scaled by Qh), and there the QP's solution need not be a
// descent direction of the merit. A step is taken only if the QP's reduced Hessian
// is positive definite (Riccati) and the step descends the merit; otherwise
// delta I is added to the whole Hessian (states and inputs), delta from 1e-4
// (x100) in the first such iteration of a solve and from a third of the last one
// (x8) after that, up to 1e4. When `sqp` switched to the exact Hessian itself
// (exact_hessian_kkt) and that step still fails (no delta up to 1e4, or no
// decrease along it), the iteration takes the tip-space (PSD) step instead, and
// the exact Hessian comes back once the KKT residual is below exact_hessian_kkt.
#pragma once

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/box_qp.h"
#include "solver/integrator_cvodes.h"
#include "solver/integrator_discrete.h"
#include "solver/optimizer.h"
#include "solver/sqp_options.h"

namespace climb::solver {

template <int NX, int NU>
class Sqp final : public Optimizer {
public:
    using QP = BoxQp<NX, NU>;
    using VecX = typename QP::VecX;
    using VecU = typename QP::VecU;

    Sqp(const climb_model& m, int stages, const OptimizerOptions& options, const char* name)
        : m_(m), N_(stages), options_(options), name_(name), qp_(stages), integrator_(m),
          stage_(stages), trial_(stages), X_((stages + 1) * NX, 0.0), U_(stages * NU, 0.0),
          Xt_(X_.size()), Ut_(U_.size()), lambda_(stages + 1, VecX::Zero()),
          gN_(NX), HN_(NX * NX) {
        if (m.nx != NX || m.nu != NU) throw std::invalid_argument("Sqp: model sizes differ from the template's");
        qp_.options.tolerance = options.sqp.qp_tolerance;
        qp_.options.active_set_passes = options.sqp.qp_active_set_passes;
        for (auto& s : stage_) s.resize(m);
        for (auto& s : trial_) s.resize(m);
    }

    const char* name() const override { return name_; }
    // 2 (2026-12-24): the Riccati budget (qp_budget).
    const char* version() const override { return "2"; }
    const std::vector<double>& states() const override { return X_; }
    const std::vector<double>& inputs() const override { return U_; }
    void set_guess(const std::vector<double>& states, const std::vector<double>& inputs) override {
        if (states.size() != X_.size() || inputs.size() != U_.size())
            throw std::invalid_argument("set_guess: wrong trajectory sizes");
        X_ = states;
        U_ = inputs;
        initialised_ = true;
    }

    SolveStats solve(const Ocp& ocp, const double* x0) override {
        const auto start = std::chrono::steady_clock::now();
        SolveStats st;
        if (ocp.model != &m_ || ocp.stages != N_) throw std::invalid_argument("Sqp::solve: OCP of another model or horizon");
        if (!initialised_) initial_guess(ocp, x0);
        else if (options_.warm_start == WarmStart::Shift) shift(ocp, 1.0);
        else if (options_.warm_start == WarmStart::Fractional && options_.shift_fraction > 0)
            shift(ocp, std::min(options_.shift_fraction, 1.0));
        data_ = ocp.stage_data();
        x0_ = Eigen::Map<const VecX>(x0);

        hessian_ = ocp.hessian;
        delta_last_ = 0.0;
        trial_gradients_ = false;
        rule_ = rule_of(ocp);
        // sqp's own switch to the exact Hessian (the OCP asked for the tip-space one).
        const bool switches = options_.sqp.exact_hessian_kkt > 0 && ocp.hessian == Hessian::TipSpace;
        for (int it = 0;; ++it) {
            // Near the optimum the exact Hessian gives Newton's quadratic convergence,
            // where the tip-space one (no speed-term curvature) is only linear.
            if (options_.sqp.exact_hessian_kkt > 0 && it > 0 && st.kkt < options_.sqp.exact_hessian_kkt)
                hessian_ = Hessian::Exact;
            // After a step, where RTI most often stops (on_demand_kkt), the residual that
            // decides needs only gradients: the Hessians are computed when it goes on.
            const bool gradients_first = it > 0 && options_.sqp.on_demand_kkt > 0 && rule_ && hessian_ == Hessian::TipSpace;
            double cost = !gradients_first ? linearise() : trial_gradients_ ? accepted_gradients() : linearise_gradients();
            st.cost = cost;
            st.kkt = kkt_residual();
            if (!std::isfinite(cost) || !std::isfinite(st.kkt)) {
                st.status = SolveStatus::NonFinite;
                break;
            }
            if (st.kkt <= options_.kkt_tolerance) {
                st.status = SolveStatus::Converged;
                break;
            }
            if (enough_iterations(it, st)) {
                st.status = SolveStatus::IterationLimit;
                break;
            }
            if (gradients_first) cost = linearise();
            SolveStatus failure = SolveStatus::Converged;
            bool stepped = step(ocp, cost, st, failure);
            if (!stepped && switches && hessian_ == Hessian::Exact) {
                // The exact Hessian's step failed even inertia-corrected: this iteration
                // takes the tip-space step (PSD: a descent direction) from the same iterate.
                hessian_ = ocp.hessian;
                linearise();
                stepped = step(ocp, cost, st, failure);
            }
            if (!stepped) {
                st.status = failure;
                break;
            }
            st.iterations = it + 1;
            // Without a final linearisation the update ends on the step, with the
            // residual before it deciding (RTI's hold phases: below on_demand_kkt). It
            // saves a whole linearisation per update (the next update makes its own:
            // its parameters moved); st.kkt is then the residual before the step,
            // st.cost the cost after it.
            if (!options_.sqp.final_linearisation && enough_iterations(st.iterations, st)) {
                st.cost = accepted_cost_;
                st.status = SolveStatus::IterationLimit;
                break;
            }
        }
        st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return st;
    }

private:
    const climb_model& m_;
    const int N_;
    OptimizerOptions options_;
    const char* name_;
    QP qp_;
    DiscreteIntegrator integrator_;
    std::unique_ptr<CvodesIntegrator> cvodes_;  // made on first use of Integrator::Cvodes
    std::vector<StageResult> stage_, trial_;
    bool trial_gradients_ = false;  // trial_ holds the accepted iterate's gradients (gradients_next)
    DiscreteIntegrator* rule_ = nullptr;  // this solve's rule_of(ocp)
    std::vector<double> X_, U_, Xt_, Ut_;  // iterate and line-search trial, row per stage
    typename QP::template Array<VecX> lambda_;
    std::vector<double> gN_, HN_;
    StageData data_;
    VecX x0_;
    double accepted_cost_ = 0.0;  // J at the iterate the last line search accepted
    double mu_ = 1.0;  // merit penalty
    Hessian hessian_ = Hessian::TipSpace;  // of this iteration
    double delta_last_ = 0.0;  // the last inertia correction of this solve (0: none yet)
    bool initialised_ = false;

    double* x(std::vector<double>& v, int k) { return v.data() + k * NX; }
    double* u(std::vector<double>& v, int k) { return v.data() + k * NU; }

    void initial_guess(const Ocp& ocp, const double* x0) {
        for (int k = 0; k <= N_; ++k) std::copy(x0, x0 + NX, x(X_, k));
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NU; ++i) u(U_, k)[i] = std::clamp(0.0, ocp.u_lower[i], ocp.u_upper[i]);
        initialised_ = true;
    }

    // The plan moved forward by `fraction` of a stage: linear interpolation between
    // stages (states and inputs), the last input repeated, the end state re-predicted
    // and clamped into the joint limits. The interpolated states stay inside the boxes;
    // a re-predicted end state outside them made an iterate the QP must first pull back
    // into its box, a step the l1 merit (defects only) saw as an ascent: every cut of the
    // line search failed (random60, release=patent, sqp with fractional warm starts: 7
    // updates of 656). Clamped, the end state's defect is what the merit sees.
    void shift(const Ocp& ocp, double fraction) {
        for (int k = 0; k < N_; ++k) {
            double* xk = x(X_, k);
            const double* xn = x(X_, k + 1);
            for (int i = 0; i < NX; ++i) xk[i] += fraction * (xn[i] - xk[i]);
            if (k + 1 < N_) {
                double* uk = u(U_, k);
                const double* un = u(U_, k + 1);
                for (int i = 0; i < NU; ++i) uk[i] += fraction * (un[i] - uk[i]);
            }
        }
        double* xN = x(X_, N_);
        m_.step(x(X_, N_ - 1), u(U_, N_ - 1), ocp.stage_length(), xN);
        for (int i = 0; i < NX; ++i) xN[i] = std::clamp(xN[i], ocp.x_lower[i], ocp.x_upper[i]);
    }

    void integrate(const double* xk, const double* uk, bool derivatives, StageResult& out) {
        if (rule_) {
            rule_->stage(data_, xk, uk, hessian_, derivatives, out);
            return;
        }
        cvodes()->stage(data_, xk, uk, hessian_, out);  // always with derivatives
    }

    CvodesIntegrator* cvodes() {
        if (!cvodes_) cvodes_ = make_prediction_cvodes(m_);
        return cvodes_.get();
    }

    // The quadrature rule over the prediction's flow: the generated step's, or CVODES's
    // (its Mode::Nodes); nullptr for CVODES's integrals.
    DiscreteIntegrator* rule_of(const Ocp& ocp) {
        return ocp.integrator == Integrator::Discrete ? &integrator_ : cvodes()->nodes();
    }

    // J at the trajectories (X, U), every stage's result into `stages`; with
    // derivatives, the stage linearisations and the terminal gradient and Hessian too.
    double objective(std::vector<double>& X, std::vector<double>& U, bool derivatives,
                     std::vector<StageResult>& stages) {
        double J = 0.0;
        for (int k = 0; k < N_; ++k) {
            integrate(x(X, k), u(U, k), derivatives, stages[k]);
            J += stages[k].cost;
        }
        double phi;
        terminal_cost(data_, x(X, N_), hessian_, derivatives, phi, gN_, HN_);
        return J + phi;
    }

    // Whether an update that has taken `iterations` SQP steps stops short of
    // convergence: at the iteration cap; past min_iterations, with the residual below
    // on_demand_kkt or the Riccati budget spent (qp_budget < 0: not set by a closed
    // loop, off).
    bool enough_iterations(int iterations, const SolveStats& st) const {
        if (iterations >= options_.max_iterations) return true;
        if (iterations < options_.sqp.min_iterations) return false;
        return (options_.sqp.on_demand_kkt > 0 && st.kkt <= options_.sqp.on_demand_kkt) ||
               (options_.sqp.qp_budget > 0 && st.qp_iterations >= options_.sqp.qp_budget);
    }

    double linearise() { return objective(X_, U_, true, stage_); }

    // Whether the iteration after a step starts from gradients only (on_demand_kkt:
    // the residual that decides needs no Hessians), so that the line search's trial
    // may compute them at once: the accepted trial is then that linearisation.
    bool gradients_next() const {
        return options_.sqp.on_demand_kkt > 0 && options_.sqp.final_linearisation && rule_ &&
               hessian_ == Hessian::TipSpace;
    }

    // The accepted trial's stage results (maps, sensitivities, cost gradients: what
    // linearise_gradients computes at the same iterate, with the same functions) as
    // the linearisation; the terminal gradient at it.
    double accepted_gradients() {
        stage_.swap(trial_);
        trial_gradients_ = false;
        double J = 0.0;
        for (int k = 0; k < N_; ++k) J += stage_[k].cost;
        double phi;
        terminal_cost(data_, x(X_, N_), hessian_, true, phi, gN_, HN_);
        return J + phi;
    }

    // The stage maps, sensitivities and cost gradients at (X, U) into `stages`, no
    // Hessians (by rule_: never for CVODES's integrals), and J: what the KKT residual reads (at the
    // iterate, with the terminal gradient: linearise_gradients), or a line-search trial
    // that may become it (the terminal cost's value only: accepted_gradients adds it).
    double gradients_at(std::vector<double>& X, std::vector<double>& U, std::vector<StageResult>& stages,
                        bool terminal_gradient) {
        double J = 0.0;
        for (int k = 0; k < N_; ++k) {
            rule_->stage_gradient(data_, x(X, k), u(U, k), stages[k]);
            J += stages[k].cost;
        }
        double phi;
        terminal_cost(data_, x(X, N_), hessian_, terminal_gradient, phi, gN_, HN_);
        return J + phi;
    }
    double linearise_gradients() { return gradients_at(X_, U_, stage_, true); }

    double defect_norm1(const std::vector<double>& X, const std::vector<StageResult>& st) const {
        double c = 0.0;
        for (int i = 0; i < NX; ++i) c += std::fabs(x0_[i] - X[i]);
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < NX; ++i) c += std::fabs(st[k].x_next[i] - X[(k + 1) * NX + i]);
        return c;
    }

    // max |stationarity| and |defect| with the current multipliers.
    double kkt_residual() {
        double r = 0.0;
        for (int i = 0; i < NX; ++i) r = std::max(r, std::fabs(x0_[i] - X_[i]));
        for (int k = 0; k < N_; ++k) {
            const StageResult& s = stage_[k];
            const Eigen::Map<const Eigen::Matrix<double, NX, NX>> A(s.A.data());
            const Eigen::Map<const Eigen::Matrix<double, NX, NU>> B(s.B.data());
            const Eigen::Map<const Eigen::Matrix<double, NX + NU, 1>> g(s.grad.data());
            // lazyProduct: coefficient-wise, not Eigen's dynamic GEMV kernel (3% of an update).
            VecU ru = g.template tail<NU>() + B.transpose().lazyProduct(lambda_[k + 1]) - qp_.zu_lower[k] + qp_.zu_upper[k];
            r = std::max(r, ru.cwiseAbs().maxCoeff());
            if (k > 0) {
                VecX rx = g.template head<NX>() + A.transpose().lazyProduct(lambda_[k + 1]) - lambda_[k] -
                          qp_.zx_lower[k] + qp_.zx_upper[k];
                r = std::max(r, rx.cwiseAbs().maxCoeff());
            }
            for (int i = 0; i < NX; ++i) r = std::max(r, std::fabs(s.x_next[i] - X_[(k + 1) * NX + i]));
        }
        VecX rN = Eigen::Map<const VecX>(gN_.data()) - lambda_[N_] - qp_.zx_lower[N_] + qp_.zx_upper[N_];
        return std::max(r, rN.cwiseAbs().maxCoeff());
    }

    // One QP step and its line search; on failure, which one failed.
    bool step(const Ocp& ocp, double cost, SolveStats& st, SolveStatus& failure) {
        if (!solve_qp(ocp, cost, st)) {
            failure = SolveStatus::QpFailed;
            return false;
        }
        if (!line_search(cost, st)) {
            failure = SolveStatus::LineSearchFailed;
            return false;
        }
        return true;
    }

    bool solve_qp(const Ocp& ocp, double cost, SolveStats& st) {
        auto& P = qp_.qp;
        for (int k = 0; k < N_; ++k) {
            const StageResult& s = stage_[k];
            const Eigen::Map<const Eigen::Matrix<double, NX + NU, NX + NU>> H(s.hess.data());
            P.Q[k] = H.template topLeftCorner<NX, NX>();
            P.S[k] = H.template bottomLeftCorner<NU, NX>();
            P.R[k] = H.template bottomRightCorner<NU, NU>();
            P.q[k] = Eigen::Map<const Eigen::Matrix<double, NX + NU, 1>>(s.grad.data()).template head<NX>();
            P.r[k] = Eigen::Map<const Eigen::Matrix<double, NX + NU, 1>>(s.grad.data()).template tail<NU>();
            P.A[k] = Eigen::Map<const Eigen::Matrix<double, NX, NX>>(s.A.data());
            P.B[k] = Eigen::Map<const Eigen::Matrix<double, NX, NU>>(s.B.data());
            for (int i = 0; i < NX; ++i) P.b[k][i] = s.x_next[i] - X_[(k + 1) * NX + i];
            for (int i = 0; i < NU; ++i) {
                qp_.du_lower[k][i] = ocp.u_lower[i] - U_[k * NU + i];
                qp_.du_upper[k][i] = ocp.u_upper[i] - U_[k * NU + i];
            }
        }
        P.Q[N_] = Eigen::Map<const Eigen::Matrix<double, NX, NX>>(HN_.data());
        P.q[N_] = Eigen::Map<const VecX>(gN_.data());
        for (int k = 1; k <= N_; ++k)
            for (int i = 0; i < NX; ++i) {
                qp_.dx_lower[k][i] = ocp.x_lower[i] - X_[k * NX + i];
                qp_.dx_upper[k][i] = ocp.x_upper[i] - X_[k * NX + i];
            }
        // The exact xdot = u map (A = I, B = h I) lets Riccati skip A and B.
        P.kinematic = m_.dynamics == CLIMB_DYNAMICS_KINEMATIC && NX == NU;
        P.h = ocp.stage_length();
        const VecX dx0 = x0_ - Eigen::Map<const VecX>(X_.data());
        if (options_.sqp.qp_budget > 0) {
            // What is left of the update's budget after the active set's passes (the
            // unconstrained one and the warm-started ones), at least a few steps.
            const int left = options_.sqp.qp_budget - st.qp_iterations - 1 - std::max(qp_.options.active_set_passes, 0);
            qp_.options.max_iterations = std::clamp(left, kMinInteriorPoint, BoxQpOptions{}.max_iterations);
        }
        if (hessian_ == Hessian::Exact) return solve_qp_inertia_corrected(dx0, cost, st);
        // The tip-space Hessian is PSD with 2 Su on the input diagonal: regularise only
        // if the QP still needs it.
        double reg = options_.sqp.regularisation;
        for (int attempt = 0; attempt < 6; ++attempt) {
            P.regularisation = reg;
            if (qp_.solve(dx0)) {
                st.qp_iterations += qp_.iterations;
                return true;
            }
            reg = reg > 0 ? reg * 100 : 1e-6;
        }
        return false;
    }

    // The exact Hessian's QP, with delta I added to the whole Hessian as far as needed
    // for a positive definite reduced Hessian and a step that descends the merit
    // (Ipopt's inertia correction: delta from 1e-4, x100, in the first corrected
    // iteration of a solve; then from a third of the last delta, x8; at most 1e4).
    // A slope within rounding of the cost counts as descent (the line search allows
    // for the same rounding).
    bool solve_qp_inertia_corrected(const VecX& dx0, double cost, SolveStats& st) {
        auto& P = qp_.qp;
        double delta = 0.0;
        for (;;) {
            for (int k = 1; k <= N_; ++k) {
                const double* H = k < N_ ? stage_[k].hess.data() : HN_.data();
                const int ld = k < N_ ? NX + NU : NX;
                for (int i = 0; i < NX; ++i) P.Q[k](i, i) = H[i * ld + i] + delta;
            }
            P.regularisation = options_.sqp.regularisation + delta;
            if (qp_.solve(dx0)) {
                st.qp_iterations += qp_.iterations;
                double mu;
                if (merit_derivative(mu) < kRounding * std::fabs(cost)) {
                    if (delta > 0) delta_last_ = delta;
                    return true;
                }
            }
            if (delta == 0.0) delta = delta_last_ > 0 ? std::max(kDeltaMin, delta_last_ / 3) : kDeltaFirst;
            else delta *= delta_last_ > 0 ? 8 : 100;
            if (delta > kDeltaMax) return false;
        }
    }
    static constexpr int kMinInteriorPoint = 3;  // interior-point iterations a QP always has under a budget
    static constexpr double kDeltaFirst = 1e-4, kDeltaMin = 1e-8, kDeltaMax = 1e4;
    static constexpr double kRounding = 1e-12;  // relative rounding of the cost

    // Directional derivative of the l1 merit along the QP step, with the penalty mu
    // the step's multipliers ask for: the cost's slope, and the defects, which the
    // linearised step removes entirely.
    double merit_derivative(double& mu) const {
        const auto& P = qp_.qp;
        double lambda_max = 0.0;
        for (const auto& l : P.lambda) lambda_max = std::max(lambda_max, l.cwiseAbs().maxCoeff());
        mu = std::max(mu_, 2.0 * lambda_max + 1e-3);
        double slope = 0.0;
        for (int k = 0; k < N_; ++k) {
            const std::vector<double>& g = stage_[k].grad;
            for (int i = 0; i < NX; ++i) slope += g[i] * P.dx[k][i];
            for (int i = 0; i < NU; ++i) slope += g[NX + i] * P.du[k][i];
        }
        for (int i = 0; i < NX; ++i) slope += gN_[i] * P.dx[N_][i];
        return slope - mu * defect_norm1(X_, stage_);
    }

    // Backtracking on the l1 merit; on success the iterate and multipliers move.
    bool line_search(double cost, SolveStats& st) {
        const auto& P = qp_.qp;
        const double dmerit = merit_derivative(mu_);
        const double merit0 = cost + mu_ * defect_norm1(X_, stage_);
        double alpha = 1.0;
        const bool gradients = gradients_next();
        trial_gradients_ = false;
        for (int cut = 0; cut <= options_.sqp.max_line_search_cuts; ++cut, alpha *= 0.5) {
            for (int k = 0; k <= N_; ++k)
                for (int i = 0; i < NX; ++i) Xt_[k * NX + i] = X_[k * NX + i] + alpha * P.dx[k][i];
            for (int k = 0; k < N_; ++k)
                for (int i = 0; i < NU; ++i) Ut_[k * NU + i] = U_[k * NU + i] + alpha * P.du[k][i];
            const double trial_cost = gradients ? gradients_at(Xt_, Ut_, trial_, false) : objective(Xt_, Ut_, false, trial_);
            const double merit = trial_cost + mu_ * defect_norm1(Xt_, trial_);
            // Armijo, with room for rounding: near the optimum the predicted decrease is
            // below what the cost (hundreds) can resolve, and a step must still be taken.
            const double rounding = kRounding * std::fabs(merit0);
            if (std::isfinite(merit) && merit <= merit0 + 1e-4 * alpha * std::min(dmerit, 0.0) + rounding) {
                X_.swap(Xt_);
                U_.swap(Ut_);
                for (int k = 0; k <= N_; ++k) lambda_[k] += alpha * (P.lambda[k] - lambda_[k]);
                accepted_cost_ = trial_cost;
                trial_gradients_ = gradients;
                return true;
            }
            ++st.line_search_cuts;
        }
        return false;
    }
};

}  // namespace climb::solver
