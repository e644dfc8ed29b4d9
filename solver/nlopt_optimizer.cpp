#include "solver/nlopt_optimizer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <nlopt.hpp>
#include <stdexcept>
#include <string>

namespace climb::solver {

namespace {
using CMatMap = Eigen::Map<const Eigen::MatrixXd>;
using VecMap = Eigen::Map<Eigen::VectorXd>;
using CVecMap = Eigen::Map<const Eigen::VectorXd>;
}  // namespace

// ---------------------------------------------------------------------------
// SingleShooting

SingleShooting::SingleShooting(const climb_model& m, int stages)
    : m_(m), N_(stages), nx_(m.nx), nu_(m.nu), integrator_(m), stage_(stages), X_((stages + 1) * m.nx, 0.0),
      g_(stages * m.nu, 0.0), gN_(m.nx, 0.0), HN_(m.nx * m.nx, 0.0), lambda_(m.nx, 0.0), tmp_(m.nx, 0.0) {
    if (stages < 1) throw std::invalid_argument("SingleShooting: at least one stage");
    for (auto& s : stage_) s.resize(m);
}

double SingleShooting::evaluate(const Ocp& ocp, const double* x0, const double* U, bool derivatives,
                                double penalty) {
    const StageData d = ocp.stage_data();
    // Value and gradient are the same with either Hessian. The Hessian itself is not
    // used, but the integrators compute it with every gradient (they have no
    // gradient-only path): about half of an evaluation's time.
    const Hessian kind = Hessian::TipSpace;
    std::copy(x0, x0 + nx_, X_.begin());
    double J = 0.0;
    for (int k = 0; k < N_; ++k) {
        const double* xk = X_.data() + k * nx_;
        const double* uk = U + k * nu_;
        StageResult& s = stage_[k];
        if (ocp.integrator == Integrator::Discrete) {
            integrator_.stage(d, xk, uk, kind, derivatives, s);
        } else {
            if (!cvodes_) cvodes_ = make_prediction_cvodes(m_);
            cvodes_->stage(d, xk, uk, kind, s);
        }
        J += s.cost;
        std::copy(s.x_next.begin(), s.x_next.end(), X_.begin() + (k + 1) * nx_);
    }
    double phi = 0.0;
    terminal_cost(d, X_.data() + N_ * nx_, kind, derivatives, phi, gN_, HN_);
    J += phi;
    cost_ = J;

    // The penalty on joint-limit violations, k >= 1: value now, its gradient in x_k
    // is added to the adjoint below.
    double P = 0.0;
    auto violation = [&](int k, int i) {
        const double x = X_[k * nx_ + i];
        if (x > ocp.x_upper[i]) return x - ocp.x_upper[i];
        if (x < ocp.x_lower[i]) return x - ocp.x_lower[i];
        return 0.0;
    };
    if (penalty > 0)
        for (int k = 1; k <= N_; ++k)
            for (int i = 0; i < nx_; ++i) {
                const double v = violation(k, i);
                P += 0.5 * penalty * v * v;
            }
    if (!derivatives) return J + P;

    // The adjoint sweep.
    VecMap lambda(lambda_.data(), nx_), tmp(tmp_.data(), nx_);
    lambda = CVecMap(gN_.data(), nx_);
    if (penalty > 0)
        for (int i = 0; i < nx_; ++i) lambda[i] += penalty * violation(N_, i);
    for (int k = N_ - 1; k >= 0; --k) {
        const StageResult& s = stage_[k];
        const CMatMap A(s.A.data(), nx_, nx_), B(s.B.data(), nx_, nu_);
        VecMap gu(g_.data() + k * nu_, nu_);
        gu = CVecMap(s.grad.data() + nx_, nu_);
        gu.noalias() += B.transpose() * lambda;
        tmp.noalias() = A.transpose() * lambda;
        lambda = tmp + CVecMap(s.grad.data(), nx_);
        if (penalty > 0 && k > 0)
            for (int i = 0; i < nx_; ++i) lambda[i] += penalty * violation(k, i);
    }
    return J + P;
}

void SingleShooting::state_gradient(int k, int i, double* row) {
    std::fill(row, row + N_ * nu_, 0.0);
    VecMap w(lambda_.data(), nx_), tmp(tmp_.data(), nx_);
    w.setZero();
    w[i] = 1.0;
    for (int j = k - 1; j >= 0; --j) {
        const StageResult& s = stage_[j];
        const CMatMap A(s.A.data(), nx_, nx_), B(s.B.data(), nx_, nu_);
        VecMap(row + j * nu_, nu_).noalias() = B.transpose() * w;
        if (j > 0) {
            tmp.noalias() = A.transpose() * w;
            w = tmp;
        }
    }
}

// ---------------------------------------------------------------------------
// The optimiser

namespace {

nlopt::algorithm algorithm_of(const std::string& name, const char*& label) {
    if (name == "slsqp") {
        label = "SLSQP";
        return nlopt::LD_SLSQP;
    }
    if (name == "lbfgs") {
        label = "L-BFGS";
        return nlopt::LD_LBFGS;
    }
    if (name == "mma") {
        label = "MMA";
        return nlopt::LD_MMA;
    }
    throw std::invalid_argument("nlopt: unknown algorithm '" + name + "' (slsqp, lbfgs, mma)");
}

class NloptOptimizer final : public Optimizer {
public:
    NloptOptimizer(const climb_model& m, int stages, const OptimizerOptions& options)
        : m_(m), N_(stages), nx_(m.nx), nu_(m.nu), n_(stages * m.nu), options_(options),
          algorithm_(algorithm_of(options.nlopt.algorithm, label_)), opt_(algorithm_, static_cast<unsigned>(n_)),
          shooting_(m, stages), X_((stages + 1) * m.nx, 0.0), U_(n_, 0.0), w_(n_, 0.0), lb_(n_, 0.0),
          ub_(n_, 0.0), grad_(n_, 0.0), cache_w_(n_, 0.0), cache_grad_(n_, 0.0), row_(n_, 0.0) {
        int major = 0, minor = 0, bugfix = 0;
        nlopt::version(major, minor, bugfix);
        version_ = "1 (NLopt " + std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix) +
                   ", " + label_ + ")";
        opt_.set_min_objective(&NloptOptimizer::objective_cb, this);
        // Every limit a constraint could be: k >= 1, finite bounds (from the robot).
        limits_.reserve(2 * stages * m.nx);
        tol_.reserve(2 * stages * m.nx);
        penalty_ = algorithm_ == nlopt::LD_LBFGS ? options.nlopt.penalty : 0.0;
    }

    const char* name() const override { return "nlopt"; }
    const char* version() const override { return version_.c_str(); }
    const std::vector<double>& states() const override { return X_; }
    const std::vector<double>& inputs() const override { return U_; }
    void set_guess(const std::vector<double>& states, const std::vector<double>& inputs) override {
        if (states.size() != X_.size() || inputs.size() != U_.size())
            throw std::invalid_argument("set_guess: wrong trajectory sizes");
        X_ = states;
        U_ = inputs;
        initialised_ = true;
    }

    SolveStats solve(const Ocp& ocp, const double* x0) override;

private:
    // One joint limit as a constraint c <= 0: c = sign * (x_{k,i} - bound).
    struct Limit {
        int k, i;
        double sign, bound;
    };

    const climb_model& m_;
    const int N_, nx_, nu_, n_;
    OptimizerOptions options_;
    const char* label_ = "";
    nlopt::algorithm algorithm_;
    nlopt::opt opt_;  // one object for every update
    std::string version_;
    SingleShooting shooting_;
    std::vector<double> X_, U_;       // the plan
    std::vector<double> w_;           // NLopt's variables (the inputs)
    std::vector<double> lb_, ub_, grad_;
    // The last evaluation, for NLopt's repeated requests at one point.
    std::vector<double> cache_w_, cache_grad_;
    double cache_f_ = 0.0;
    bool cache_valid_ = false, cache_derivatives_ = false;
    std::vector<Limit> limits_;  // passed to NLopt this round
    std::vector<double> tol_, row_;
    double penalty_ = 0.0;
    const Ocp* ocp_ = nullptr;
    const double* x0_ = nullptr;
    int evaluations_ = 0, calls_ = 0;
    bool nonfinite_ = false;
    bool initialised_ = false;

    static double objective_cb(unsigned n, const double* w, double* grad, void* data) {
        return static_cast<NloptOptimizer*>(data)->objective(n, w, grad);
    }
    static void constraints_cb(unsigned m, double* result, unsigned n, const double* w, double* grad, void* data) {
        static_cast<NloptOptimizer*>(data)->constraints(m, result, n, w, grad);
    }

    // Evaluate at w, unless the last evaluation was there (with what is asked for).
    double evaluate_at(const double* w, bool derivatives) {
        if (cache_valid_ && (cache_derivatives_ || !derivatives) &&
            std::memcmp(w, cache_w_.data(), sizeof(double) * n_) == 0)
            return cache_f_;
        const double f = shooting_.evaluate(*ocp_, x0_, w, derivatives, penalty_);
        ++evaluations_;
        std::copy(w, w + n_, cache_w_.begin());
        cache_f_ = f;
        cache_valid_ = true;
        cache_derivatives_ = derivatives;
        if (derivatives)
            for (int j = 0; j < n_; ++j) cache_grad_[j] = shooting_.gradient()[j];
        return f;
    }

    double objective(unsigned, const double* w, double* grad) {
        ++calls_;
        const double f = evaluate_at(w, grad != nullptr);
        if (!std::isfinite(f)) {
            nonfinite_ = true;
            throw nlopt::forced_stop();  // NLopt stops; optimize() rethrows it
        }
        if (grad) std::copy(cache_grad_.begin(), cache_grad_.end(), grad);
        return f;
    }

    void constraints(unsigned m, double* result, unsigned, const double* w, double* grad) {
        evaluate_at(w, grad != nullptr);  // NLopt asks right after the objective: a cache hit
        const std::vector<double>& X = shooting_.states();
        for (unsigned c = 0; c < m; ++c) {
            const Limit& l = limits_[c];
            result[c] = l.sign * (X[l.k * nx_ + l.i] - l.bound);
            if (!grad) continue;
            double* row = grad + static_cast<std::size_t>(c) * n_;
            shooting_.state_gradient(l.k, l.i, row);
            if (l.sign < 0)
                for (int j = 0; j < n_; ++j) row[j] = -row[j];
        }
    }

    // The limits (k >= 1, finite) that the rollout X comes within `margin` of.
    void select_limits(const Ocp& ocp, const std::vector<double>& X, double margin) {
        limits_.clear();
        for (int k = 1; k <= N_; ++k)
            for (int i = 0; i < nx_; ++i) {
                const double x = X[k * nx_ + i];
                if (std::isfinite(ocp.x_upper[i]) && x > ocp.x_upper[i] - margin)
                    limits_.push_back({k, i, 1.0, ocp.x_upper[i]});
                if (std::isfinite(ocp.x_lower[i]) && x < ocp.x_lower[i] + margin)
                    limits_.push_back({k, i, -1.0, ocp.x_lower[i]});
            }
    }

    // Limits violated by X (beyond tol) that are not in the set yet join it; how many.
    int add_violated_limits(const Ocp& ocp, const std::vector<double>& X, double tol) {
        int added = 0;
        auto has = [&](int k, int i, double sign) {
            for (const Limit& l : limits_)
                if (l.k == k && l.i == i && l.sign == sign) return true;
            return false;
        };
        for (int k = 1; k <= N_; ++k)
            for (int i = 0; i < nx_; ++i) {
                const double x = X[k * nx_ + i];
                if (x > ocp.x_upper[i] + tol && !has(k, i, 1.0)) {
                    limits_.push_back({k, i, 1.0, ocp.x_upper[i]});
                    ++added;
                }
                if (x < ocp.x_lower[i] - tol && !has(k, i, -1.0)) {
                    limits_.push_back({k, i, -1.0, ocp.x_lower[i]});
                    ++added;
                }
            }
        return added;
    }

    void warm_start(const Ocp& ocp) {
        if (!initialised_) {
            for (int k = 0; k < N_; ++k)
                for (int i = 0; i < nu_; ++i) U_[k * nu_ + i] = std::clamp(0.0, ocp.u_lower[i], ocp.u_upper[i]);
            initialised_ = true;
            return;
        }
        double fraction = 0.0;
        if (options_.warm_start == WarmStart::Shift) fraction = 1.0;
        else if (options_.warm_start == WarmStart::Fractional && options_.shift_fraction > 0)
            fraction = std::min(options_.shift_fraction, 1.0);
        if (fraction <= 0) return;
        // Moved forward by `fraction` of a stage, interpolated; the last input repeated.
        for (int k = 0; k + 1 < N_; ++k)
            for (int i = 0; i < nu_; ++i) U_[k * nu_ + i] += fraction * (U_[(k + 1) * nu_ + i] - U_[k * nu_ + i]);
    }

    // Projected-gradient stationarity at the last evaluation (with derivatives, at U_),
    // less least-squares multipliers of the active joint constraints; plus the largest
    // violation of any joint limit.
    double kkt_residual(const Ocp& ocp);
};

double NloptOptimizer::kkt_residual(const Ocp& ocp) {
    const std::vector<double>& g = shooting_.gradient();
    const std::vector<double>& X = shooting_.states();
    auto free_input = [&](int j) {
        const double at_bound = 1e-9 * (1 + std::fabs(lb_[j]) + std::fabs(ub_[j]));
        return U_[j] > lb_[j] + at_bound && U_[j] < ub_[j] - at_bound;
    };
    double violation = 0.0;
    for (int k = 1; k <= N_; ++k)
        for (int i = 0; i < nx_; ++i) {
            const double x = X[k * nx_ + i];
            violation = std::max({violation, x - ocp.x_upper[i], ocp.x_lower[i] - x});
        }
    std::copy(g.begin(), g.end(), grad_.begin());
    // Active joint constraints (SLSQP, MMA): multipliers mu >= 0 with g + G' mu ~ 0 on
    // the free inputs, by least squares, clamped at zero. NLopt does not return its own.
    std::vector<int> active;  // allocates: only with active joint limits, once per update
    for (std::size_t c = 0; c < limits_.size(); ++c) {
        const Limit& l = limits_[c];
        if (l.sign * (X[l.k * nx_ + l.i] - l.bound) > -1e-6) active.push_back(static_cast<int>(c));
    }
    if (!active.empty()) {
        const int na = static_cast<int>(active.size());
        Eigen::MatrixXd G(n_, na), Gfree(n_, na);
        Eigen::VectorXd gfree(n_);
        for (int a = 0; a < na; ++a) {
            const Limit& l = limits_[active[a]];
            shooting_.state_gradient(l.k, l.i, row_.data());
            for (int j = 0; j < n_; ++j) {
                G(j, a) = l.sign * row_[j];
                Gfree(j, a) = free_input(j) ? G(j, a) : 0.0;
            }
        }
        for (int j = 0; j < n_; ++j) gfree[j] = free_input(j) ? g[j] : 0.0;
        const Eigen::VectorXd mu = Gfree.completeOrthogonalDecomposition().solve(-gfree).cwiseMax(0.0);
        VecMap(grad_.data(), n_) += G * mu;
    }
    double r = violation;
    for (int j = 0; j < n_; ++j) r = std::max(r, std::fabs(U_[j] - std::clamp(U_[j] - grad_[j], lb_[j], ub_[j])));
    return r;
}

SolveStats NloptOptimizer::solve(const Ocp& ocp, const double* x0) {
    const auto start = std::chrono::steady_clock::now();
    SolveStats st;
    if (ocp.model != &m_ || ocp.stages != N_)
        throw std::invalid_argument("nlopt: OCP of another model or horizon");  // a caller's bug, as in Sqp
    auto finish = [&](SolveStatus s) {
        st.status = s;
        st.iterations = evaluations_;
        st.qp_iterations = calls_;
        st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return st;
    };
    evaluations_ = calls_ = 0;
    nonfinite_ = false;
    cache_valid_ = false;
    ocp_ = &ocp;
    x0_ = x0;
    for (int i = 0; i < nx_; ++i)
        if (!std::isfinite(x0[i])) return finish(SolveStatus::NonFinite);

    try {
        warm_start(ocp);
        for (int k = 0; k < N_; ++k)
            for (int i = 0; i < nu_; ++i) {
                const int j = k * nu_ + i;
                lb_[j] = ocp.u_lower[i];
                ub_[j] = ocp.u_upper[i];
                U_[j] = std::clamp(U_[j], lb_[j], ub_[j]);
            }
        // The warm start's rollout chooses the limits to pass; NLopt's first request
        // is this point again (a cache hit).
        std::copy(U_.begin(), U_.end(), w_.begin());
        double f = evaluate_at(w_.data(), true);
        X_ = shooting_.states();
        st.cost = shooting_.cost();
        if (!std::isfinite(f)) return finish(SolveStatus::NonFinite);
        opt_.set_lower_bounds(lb_);
        opt_.set_upper_bounds(ub_);
        opt_.set_ftol_rel(options_.nlopt.ftol_rel);
        opt_.set_xtol_rel(options_.nlopt.xtol_rel);
        limits_.clear();
        if (penalty_ == 0.0) select_limits(ocp, X_, options_.nlopt.limit_margin);

        nlopt::result result = nlopt::FAILURE;
        for (int round = 0;; ++round) {
            opt_.remove_inequality_constraints();
            if (!limits_.empty()) {
                tol_.assign(limits_.size(), 1e-9);
                opt_.add_inequality_mconstraint(&NloptOptimizer::constraints_cb, this, tol_);
            }
            opt_.set_maxeval(std::max(1, options_.max_iterations - calls_));
            if (options_.nlopt.max_seconds > 0) {  // what is left of the update's budget
                const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                opt_.set_maxtime(std::max(options_.nlopt.max_seconds - used, 1e-6));
            }
            try {
                result = opt_.optimize(w_, f);
            } catch (const nlopt::roundoff_limited&) {
                result = nlopt::ROUNDOFF_LIMITED;
            } catch (const nlopt::forced_stop&) {
                result = nlopt::FORCED_STOP;
            } catch (const std::exception&) {
                result = opt_.last_optimize_result();
                if (result >= 0) result = nlopt::FAILURE;
            }
            if (nonfinite_) break;
            // w_ holds NLopt's best point whatever the result.
            for (int j = 0; j < n_; ++j)
                if (!std::isfinite(w_[j])) nonfinite_ = true;
            if (nonfinite_ || penalty_ != 0.0 || round >= 2 || result == nlopt::MAXEVAL_REACHED ||
                result == nlopt::MAXTIME_REACHED)
                break;
            // A limit left out of the set and violated joins it; NLopt goes on from here.
            evaluate_at(w_.data(), false);
            if (add_violated_limits(ocp, shooting_.states(), 1e-7) == 0) break;
        }
        if (nonfinite_) return finish(SolveStatus::NonFinite);

        // The plan: NLopt's best point, its rollout and its stationarity.
        f = evaluate_at(w_.data(), true);
        std::copy(w_.begin(), w_.end(), U_.begin());
        X_ = shooting_.states();
        st.cost = shooting_.cost();
        if (!std::isfinite(f)) return finish(SolveStatus::NonFinite);
        st.kkt = kkt_residual(ocp);
        if (!std::isfinite(st.kkt)) return finish(SolveStatus::NonFinite);
        switch (result) {
            case nlopt::SUCCESS:
            case nlopt::STOPVAL_REACHED:
            case nlopt::FTOL_REACHED:
            case nlopt::XTOL_REACHED: return finish(SolveStatus::Converged);
            case nlopt::MAXEVAL_REACHED:
            case nlopt::MAXTIME_REACHED: return finish(SolveStatus::IterationLimit);
            case nlopt::ROUNDOFF_LIMITED:
                // No descent along the search direction (SLSQP): at a KKT point that is convergence.
                return finish(st.kkt <= options_.kkt_tolerance ? SolveStatus::Converged
                                                                : SolveStatus::LineSearchFailed);
            default: return finish(SolveStatus::QpFailed);  // NLopt's failure (e.g. SLSQP's subproblem)
        }
    } catch (...) {
        // Nothing escapes an update (a CVODES failure, an allocation): a failed update.
        return finish(SolveStatus::QpFailed);
    }
}

}  // namespace

std::unique_ptr<Optimizer> make_nlopt_optimizer(const climb_model& m, int stages, const OptimizerOptions& options) {
    return std::make_unique<NloptOptimizer>(m, stages, options);
}

}  // namespace climb::solver
