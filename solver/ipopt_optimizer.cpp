// `ipopt`: the multiple-shooting NLP through Ipopt's TNLP; see ipopt_optimizer.h.
#include "solver/ipopt_optimizer.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpoptConfig.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "solver/integrator_cvodes.h"
#include "solver/integrator_discrete.h"

#ifdef IPOPT_VERSION
#define CLIMB_IPOPT_VERSION "1 (Ipopt " IPOPT_VERSION ")"
#else
#define CLIMB_IPOPT_VERSION "1 (Ipopt, version unknown)"
#endif

namespace climb::solver {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// Debian's MUMPS is the sequential build, whose Fortran modules keep global state:
// two Ipopt solves at once in one process abort inside DMUMPS (seen with `climb
// sweep -j 2`). One Ipopt call at a time per process; the solve time is counted
// from when the lock is held.
std::mutex& ipopt_mutex() {
    static std::mutex m;
    return m;
}

constexpr double kIpoptInf = 1e19;  // Ipopt's nlp_{lower,upper}_bound_inf
constexpr double kWarmMu = 1e-7;     // mu_init from the previous solution (with its multipliers)
constexpr double kGuessMu = 1e-4;    // mu_init from a primal guess
constexpr double kGuessPush = 1e-6;  // bound_push and bound_frac from a primal guess

double finite_or_inf(double v) { return std::isfinite(v) ? v : (v > 0 ? kIpoptInf : -kIpoptInf); }

// Whether the step F(x, u) is affine, i.e. its sensitivities A, B are the same at
// four probe points (around the nominal pose, inputs of both signs) for two step
// lengths. An assumption confirmed at the probes, which is what "the constraint
// Hessians vanish" needs; for the shipped models it is exact (xdot = u, the linear
// actuator lag) or clearly false (predicted Qh: A depends on x through v_k,y).
bool affine_step(const climb_model& m) {
    const int nx = m.nx, nu = m.nu;
    std::vector<double> x(nx), u(nu), xn(nx), A(nx * nx), B(nx * nu), A0(nx * nx), B0(nx * nu);
    for (double h : {0.05, 0.0123}) {
        for (int probe = 0; probe < 4; ++probe) {
            for (int i = 0; i < nx; ++i)
                x[i] = (m.x_nominal ? m.x_nominal[i] : 0.0) + 0.3 * std::sin(1.7 * (i + 1) * (probe + 1) + 0.4 * probe);
            for (int i = 0; i < nu; ++i) u[i] = 1.1 * std::cos(2.3 * (i + 1) + 1.9 * probe);
            m.step_sens(x.data(), u.data(), h, xn.data(), A.data(), B.data());
            if (probe == 0) {
                A0 = A;
                B0 = B;
                continue;
            }
            for (int i = 0; i < nx * nx; ++i)
                if (std::fabs(A[i] - A0[i]) > 1e-12 * (1.0 + std::fabs(A0[i]))) return false;
            for (int i = 0; i < nx * nu; ++i)
                if (std::fabs(B[i] - B0[i]) > 1e-12 * (1.0 + std::fabs(B0[i]))) return false;
        }
    }
    return true;
}

SolveStatus map_status(Ipopt::ApplicationReturnStatus s) {
    switch (s) {
        case Ipopt::Solve_Succeeded: return SolveStatus::Converged;
        case Ipopt::Solved_To_Acceptable_Level:
        case Ipopt::Feasible_Point_Found:
        case Ipopt::Maximum_Iterations_Exceeded:
        case Ipopt::Maximum_CpuTime_Exceeded:
        case Ipopt::User_Requested_Stop: return SolveStatus::IterationLimit;
        case Ipopt::Search_Direction_Becomes_Too_Small:
        case Ipopt::Restoration_Failed:
        case Ipopt::Infeasible_Problem_Detected: return SolveStatus::LineSearchFailed;
        case Ipopt::Invalid_Number_Detected:
        case Ipopt::Diverging_Iterates: return SolveStatus::NonFinite;
        default: return SolveStatus::QpFailed;
    }
}

// The NLP as Ipopt sees it. Layout in ipopt_optimizer.h: w interleaved per stage,
// constraints c_0 = x_0 - x0, c_{k+1} = x_{k+1} - F(x_k, u_k).
class Nlp final : public Ipopt::TNLP {
public:
    Nlp(const climb_model& m, int stages, bool limited_memory)
        : m_(m), N_(stages), nx_(m.nx), nu_(m.nu), nz_(m.nx + m.nu), n_(stages * nz_ + nx_),
          ncon_((stages + 1) * nx_), integrator_(m), stage_(stages), gN_(nx_), HN_(nx_ * nx_), x0_(nx_),
          w_eval_(n_), w_(n_), zl_(n_, 0.0), zu_(n_, 0.0), lambda_(ncon_, 0.0), w_out_(n_), zl_out_(n_),
          zu_out_(n_), lambda_out_(ncon_) {
        for (auto& s : stage_) s.resize(m);
        affine_ = affine_step(m);
        limited_memory_ = limited_memory;
        xt_.resize(nx_), At_.resize(nx_ * nx_), Bt_.resize(nx_ * nu_), Ap_.resize(nx_ * nx_), Bp_.resize(nx_ * nu_);
        zp_.resize(nz_), gt_.resize(nz_), ct_.resize(nx_), C_.resize(nz_ * nz_), Ht_.resize(nz_ * nz_);
    }

    bool affine() const { return affine_; }
    bool limited_memory() const { return limited_memory_; }

    // --- set by the optimiser around a solve ---
    const Ocp* ocp = nullptr;
    bool warm_multipliers = false;  // give Ipopt z and lambda (warm_start_init_point yes)
    bool finalized = false;         // finalize_solution was called with a finite iterate
    double final_cost = 0.0;

    void begin(const Ocp& o, const double* x0) {
        ocp = &o;
        data_ = o.stage_data();
        std::copy(x0, x0 + nx_, x0_.begin());
        values_valid_ = derivatives_valid_ = false;
        finalized = false;
    }

    std::vector<double>& w() { return w_; }
    std::vector<double>& zl() { return zl_; }
    std::vector<double>& zu() { return zu_; }
    std::vector<double>& lambda() { return lambda_; }

    // The objective at w (values only), for reporting when Ipopt gave nothing back.
    double objective_at(const std::vector<double>& w) {
        std::copy(w.begin(), w.end(), w_eval_.begin());
        values_valid_ = derivatives_valid_ = false;
        if (!evaluate(false)) return NAN;
        return cost_;
    }

    // --- Ipopt::TNLP ---
    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
        n = n_;
        m = ncon_;
        nnz_jac_g = nx_ + N_ * (nx_ * nz_ + nx_);
        nnz_h_lag = limited_memory_ ? 0 : N_ * (nz_ * (nz_ + 1) / 2) + nx_ * (nx_ + 1) / 2;
        style = C_STYLE;
        return true;
    }

    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
        if (n != n_ || m != ncon_) return false;
        const Ocp& o = *ocp;
        for (int i = 0; i < nx_; ++i) x_l[i] = -kIpoptInf, x_u[i] = kIpoptInf;  // x_0: fixed by c_0
        for (int k = 0; k < N_; ++k) {
            const int u0 = k * nz_ + nx_, x1 = (k + 1) * nz_;
            for (int i = 0; i < nu_; ++i) x_l[u0 + i] = finite_or_inf(o.u_lower[i]), x_u[u0 + i] = finite_or_inf(o.u_upper[i]);
            for (int i = 0; i < nx_; ++i) x_l[x1 + i] = finite_or_inf(o.x_lower[i]), x_u[x1 + i] = finite_or_inf(o.x_upper[i]);
        }
        std::fill(g_l, g_l + m, 0.0);
        std::fill(g_u, g_u + m, 0.0);
        return true;
    }

    bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                            bool init_lambda, Number* lambda) override {
        if (n != n_ || m != ncon_) return false;
        if (init_x) std::copy(w_.begin(), w_.end(), x);
        if ((init_z || init_lambda) && !warm_multipliers) return false;
        if (init_z) {
            std::copy(zl_.begin(), zl_.end(), z_L);
            std::copy(zu_.begin(), zu_.end(), z_U);
        }
        if (init_lambda) std::copy(lambda_.begin(), lambda_.end(), lambda);
        return true;
    }

    bool eval_f(Index n, const Number* x, bool new_x, Number& obj) override {
        if (!at(n, x, new_x) || !evaluate(false)) return false;
        obj = cost_;
        return true;
    }

    bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override {
        if (!at(n, x, new_x) || !evaluate(true)) return false;
        for (int k = 0; k < N_; ++k) std::copy(stage_[k].grad.begin(), stage_[k].grad.end(), g + k * nz_);
        std::copy(gN_.begin(), gN_.end(), g + N_ * nz_);
        return true;
    }

    bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
        if (m != ncon_ || !at(n, x, new_x) || !evaluate(false)) return false;
        for (int i = 0; i < nx_; ++i) g[i] = w_eval_[i] - x0_[i];
        for (int k = 0; k < N_; ++k) {
            const double* xn = w_eval_.data() + (k + 1) * nz_;
            const double* F = stage_[k].x_next.data();
            for (int i = 0; i < nx_; ++i) g[(k + 1) * nx_ + i] = xn[i] - F[i];
        }
        return true;
    }

    bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele, Index* iRow, Index* jCol,
                    Number* values) override {
        if (m != ncon_) return false;
        if (!values) {  // structure, once: [-A -B I] per stage, dense blocks
            Index e = 0;
            for (int i = 0; i < nx_; ++i, ++e) iRow[e] = i, jCol[e] = i;
            for (int k = 0; k < N_; ++k) {
                const int row0 = (k + 1) * nx_;
                for (int c = 0; c < nz_; ++c)
                    for (int r = 0; r < nx_; ++r, ++e) iRow[e] = row0 + r, jCol[e] = k * nz_ + c;
                for (int i = 0; i < nx_; ++i, ++e) iRow[e] = row0 + i, jCol[e] = (k + 1) * nz_ + i;
            }
            return e == nele;
        }
        if (!at(n, x, new_x) || !evaluate(true)) return false;
        Index e = 0;
        for (int i = 0; i < nx_; ++i) values[e++] = 1.0;
        for (int k = 0; k < N_; ++k) {
            const StageResult& s = stage_[k];
            for (double a : s.A) values[e++] = -a;  // column-major, as the structure
            for (double b : s.B) values[e++] = -b;
            for (int i = 0; i < nx_; ++i) values[e++] = 1.0;
        }
        return true;
    }

    bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda,
                bool /*new_lambda*/, Index nele, Index* iRow, Index* jCol, Number* values) override {
        if (limited_memory_ || m != ncon_) return false;  // limited-memory: never asked
        if (!values) {  // structure: lower triangles of the stage blocks, then the terminal block
            Index e = 0;
            for (int k = 0; k < N_; ++k)
                for (int i = 0; i < nz_; ++i)
                    for (int j = 0; j <= i; ++j, ++e) iRow[e] = k * nz_ + i, jCol[e] = k * nz_ + j;
            for (int i = 0; i < nx_; ++i)
                for (int j = 0; j <= i; ++j, ++e) iRow[e] = N_ * nz_ + i, jCol[e] = N_ * nz_ + j;
            return e == nele;
        }
        if (!at(n, x, new_x) || !evaluate(true)) return false;
        Index e = 0;
        for (int k = 0; k < N_; ++k) {
            const double* H = stage_[k].hess.data();
            // An affine step: the stage's block is exact as it is. Otherwise add the
            // second-order state sensitivities (see second_order()).
            if (!affine_) second_order(k, obj_factor, lambda + (k + 1) * nx_);
            for (int i = 0; i < nz_; ++i)
                for (int j = 0; j <= i; ++j)
                    values[e++] = obj_factor * H[i + nz_ * j] + (affine_ ? 0.0 : C_[i + nz_ * j]);
        }
        for (int i = 0; i < nx_; ++i)
            for (int j = 0; j <= i; ++j) values[e++] = obj_factor * HN_[i + nx_ * j];
        return true;
    }

    void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U,
                           Index m, const Number*, const Number* lambda, Number obj_value, const Ipopt::IpoptData*,
                           Ipopt::IpoptCalculatedQuantities*) override {
        if (n != n_ || m != ncon_ || !x) return;
        const auto finite = [](const Number* v, int len) {
            for (int i = 0; i < len; ++i)
                if (!std::isfinite(v[i])) return false;
            return true;
        };
        if (!finite(x, n) || (z_L && !finite(z_L, n)) || (z_U && !finite(z_U, n)) || (lambda && !finite(lambda, m)))
            return;
        std::copy(x, x + n, w_out_.begin());
        if (z_L) std::copy(z_L, z_L + n, zl_out_.begin());
        if (z_U) std::copy(z_U, z_U + n, zu_out_.begin());
        if (lambda) std::copy(lambda, lambda + m, lambda_out_.begin());
        have_multipliers_out_ = z_L && z_U && lambda;
        final_cost = obj_value;
        finalized = true;
    }

    // After a solve whose finalize_solution saw a finite iterate: it becomes ours.
    // Returns whether the multipliers came with it.
    bool adopt_result() {
        w_.swap(w_out_);
        if (have_multipliers_out_) {
            zl_.swap(zl_out_);
            zu_.swap(zu_out_);
            lambda_.swap(lambda_out_);
        }
        return have_multipliers_out_;
    }

private:
    const climb_model& m_;
    const int N_, nx_, nu_, nz_, n_, ncon_;
    DiscreteIntegrator integrator_;
    std::unique_ptr<CvodesIntegrator> cvodes_;  // made on first use of Integrator::Cvodes
    std::vector<StageResult> stage_;
    std::vector<double> gN_, HN_;
    double cost_ = 0.0;
    StageData data_;
    std::vector<double> x0_;
    std::vector<double> w_eval_;               // the point the caches belong to
    bool values_valid_ = false, derivatives_valid_ = false;
    std::vector<double> w_, zl_, zu_, lambda_;  // the iterate (warm start in, solution out)
    std::vector<double> w_out_, zl_out_, zu_out_, lambda_out_;
    bool have_multipliers_out_ = false;
    bool affine_ = true;          // the step F is affine in (x, u)
    bool limited_memory_ = false;  // Ipopt's L-BFGS instead of eval_h

    // Scratch of second_order(), sized once.
    std::vector<double> xt_, At_, Bt_, Ap_, Bp_, zp_, gt_, ct_, C_, Ht_;

    // The terms of stage k's Lagrangian Hessian that the integrator leaves out when
    // the step is not affine, into C_ (nz x nz, symmetric):
    //   sum_t c(t)' d2 x(t) / dz2,   c(h/2) = obj_factor (4h/6) l_x(x(h/2), u),
    //                                c(h)   = obj_factor (h/6) l_x(x(h), u) - lambda_{k+1},
    // the second-order state sensitivities at the `discrete` integrator's Simpson
    // nodes (x(0) = x is linear) under the cost's gradient, and the defect
    // constraint's curvature under its multiplier (c_{k+1} = x_{k+1} - F(z_k)).
    // d2 x(t) / dz2 by forward differences of the generated step sensitivities
    // [A B](t) (m.step_sens, 0.7 us for patent10_qhp): 2 (nz + 1) calls per stage,
    // accurate to ~1e-8 relative. With `cvodes` the nodes are the discrete scheme's
    // too (its Hessian omits the same terms, as an integral).
    void second_order(int k, double obj_factor, const double* lambda) {
        const double* z = w_eval_.data() + k * nz_;
        const double h = data_.h;
        std::fill(C_.begin(), C_.end(), 0.0);
        for (int node = 0; node < 2; ++node) {
            const double t = node == 0 ? 0.5 * h : h, w = node == 0 ? 4 * h / 6 : h / 6;
            m_.step_sens(z, z + nx_, t, xt_.data(), At_.data(), Bt_.data());
            double l;
            if (m_.stage_cost_grad)
                m_.stage_cost_grad(xt_.data(), z + nx_, data_.p, data_.holds, data_.n_holds, &l, gt_.data());
            else
                m_.stage_cost_hess(xt_.data(), z + nx_, data_.p, data_.holds, data_.n_holds, &l, gt_.data(), Ht_.data());
            for (int i = 0; i < nx_; ++i) ct_[i] = obj_factor * w * gt_[i] - (node == 1 ? lambda[i] : 0.0);
            for (int c = 0; c < nz_; ++c) {
                std::copy(z, z + nz_, zp_.begin());
                const double eps = 1.5e-8 * std::max(1.0, std::fabs(z[c]));
                zp_[c] += eps;
                m_.step_sens(zp_.data(), zp_.data() + nx_, t, xt_.data(), Ap_.data(), Bp_.data());
                // Column c: (d [A B] / dz_c)' c(t).
                for (int r = 0; r < nz_; ++r) {
                    const double* J0 = r < nx_ ? At_.data() + nx_ * r : Bt_.data() + nx_ * (r - nx_);
                    const double* J1 = r < nx_ ? Ap_.data() + nx_ * r : Bp_.data() + nx_ * (r - nx_);
                    double sum = 0.0;
                    for (int i = 0; i < nx_; ++i) sum += ct_[i] * (J1[i] - J0[i]);
                    C_[r + nz_ * c] += sum / eps;
                }
            }
        }
        for (int i = 0; i < nz_; ++i)
            for (int j = 0; j < i; ++j) C_[i + nz_ * j] = C_[j + nz_ * i] = 0.5 * (C_[i + nz_ * j] + C_[j + nz_ * i]);
    }

    // Ipopt's new_x: the caches are stale. (They are also invalidated at every begin().)
    bool at(Index n, const Number* x, bool new_x) {
        if (n != n_) return false;
        if (new_x || !values_valid_) {
            std::copy(x, x + n, w_eval_.begin());
            values_valid_ = derivatives_valid_ = false;
        }
        return true;
    }

    // Every stage at w_eval_: values, or values with derivatives (exact Hessian).
    // An integrator that throws (CVODES) is an evaluation error for Ipopt.
    bool evaluate(bool derivatives) {
        if (derivatives ? derivatives_valid_ : values_valid_) return true;
        // CVODES always computes the derivatives: then the terminal cost's too.
        if (ocp->integrator == Integrator::Cvodes) derivatives = true;
        try {
            double J = 0.0;
            for (int k = 0; k < N_; ++k) {
                const double* xk = w_eval_.data() + k * nz_;
                const double* uk = xk + nx_;
                if (ocp->integrator == Integrator::Discrete) {
                    integrator_.stage(data_, xk, uk, Hessian::Exact, derivatives, stage_[k]);
                } else {
                    if (!cvodes_) cvodes_ = make_prediction_cvodes(m_);
                    cvodes_->stage(data_, xk, uk, Hessian::Exact, stage_[k]);  // always with derivatives
                }
                J += stage_[k].cost;
            }
            double phi;
            terminal_cost(data_, w_eval_.data() + N_ * nz_, Hessian::Exact, derivatives, phi, gN_, HN_);
            cost_ = J + phi;
        } catch (const std::exception&) {
            values_valid_ = derivatives_valid_ = false;
            return false;
        }
        values_valid_ = true;
        derivatives_valid_ = derivatives;
        return true;
    }
};

bool set_option(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value) {
    return app.Options()->SetStringValue(name, value);
}
bool set_option(Ipopt::IpoptApplication& app, const std::string& name, double value) {
    return app.Options()->SetNumericValue(name, value);
}
bool set_option(Ipopt::IpoptApplication& app, const std::string& name, int value) {
    return app.Options()->SetIntegerValue(name, value);
}

}  // namespace

struct IpoptOptimizer::Impl {
    const climb_model& m;
    const int N;
    OptimizerOptions options;
    Ipopt::SmartPtr<Nlp> nlp;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    std::vector<double> X, U;  // the plan, row per stage
    bool initialised = false;   // X, U hold an iterate
    bool multipliers = false;   // nlp's z and lambda belong to it
    bool guess = false;         // X, U are a primal guess (set_guess or a solve), not the cold start
    bool optimized_once = false;
    int last_status = 0;

    Impl(const climb_model& model, int stages, const OptimizerOptions& o)
        : m(model), N(stages), options(o), X((stages + 1) * model.nx, 0.0), U(stages * model.nu, 0.0) {}

    int nz() const { return m.nx + m.nu; }

    void pack() {
        std::vector<double>& w = nlp->w();
        for (int k = 0; k <= N; ++k) std::copy(X.begin() + k * m.nx, X.begin() + (k + 1) * m.nx, w.begin() + k * nz());
        for (int k = 0; k < N; ++k)
            std::copy(U.begin() + k * m.nu, U.begin() + (k + 1) * m.nu, w.begin() + k * nz() + m.nx);
    }
    void unpack() {
        const std::vector<double>& w = nlp->w();
        for (int k = 0; k <= N; ++k) std::copy(w.begin() + k * nz(), w.begin() + k * nz() + m.nx, X.begin() + k * m.nx);
        for (int k = 0; k < N; ++k)
            std::copy(w.begin() + k * nz() + m.nx, w.begin() + (k + 1) * nz(), U.begin() + k * m.nu);
    }

    // Move a vector laid out like w forward by `f` of a stage (x_N and u_{N-1} kept).
    void shift_w(std::vector<double>& v, double f) const {
        for (int k = 0; k < N; ++k) {
            double* zk = v.data() + k * nz();
            const double* zn = zk + nz();
            const int len = k + 1 < N ? nz() : m.nx;
            for (int i = 0; i < len; ++i) zk[i] += f * (zn[i] - zk[i]);
        }
    }

    void shift(const Ocp& ocp, double f) {
        // The plan exactly as Sqp moves it: interpolated, last input repeated, end re-predicted.
        for (int k = 0; k < N; ++k) {
            double* xk = X.data() + k * m.nx;
            const double* xn = xk + m.nx;
            for (int i = 0; i < m.nx; ++i) xk[i] += f * (xn[i] - xk[i]);
            if (k + 1 < N) {
                double* uk = U.data() + k * m.nu;
                const double* un = uk + m.nu;
                for (int i = 0; i < m.nu; ++i) uk[i] += f * (un[i] - uk[i]);
            }
        }
        m.step(X.data() + (N - 1) * m.nx, U.data() + (N - 1) * m.nu, ocp.stage_length(), X.data() + N * m.nx);
        if (!multipliers) return;
        shift_w(nlp->zl(), f);
        shift_w(nlp->zu(), f);
        std::vector<double>& l = nlp->lambda();  // per constraint block: the costates at x_0 .. x_N
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < m.nx; ++i) l[k * m.nx + i] += f * (l[(k + 1) * m.nx + i] - l[k * m.nx + i]);
    }
};

IpoptOptimizer::IpoptOptimizer(const climb_model& m, int stages, const OptimizerOptions& options,
                               IpoptHessian hessian)
    : impl_(std::make_unique<Impl>(m, stages, options)) {
    if (stages < 1) throw std::invalid_argument("IpoptOptimizer: at least one stage");
    Impl& s = *impl_;
    s.nlp = new Nlp(m, stages, hessian == IpoptHessian::LimitedMemory);
    s.app = new Ipopt::IpoptApplication(false);  // no console journal: nothing printed, ever
    Ipopt::IpoptApplication& app = *s.app;
    bool ok = set_option(app, "option_file_name", std::string(""));  // never read a stray ipopt.opt
    ok &= set_option(app, "print_level", 0);
    ok &= set_option(app, "linear_solver", std::string("mumps"));
    // Tuned on closed-loop climbs of the grid wall (patent10), where MUMPS takes ~80%
    // of the time (factorisation ~half, solves a quarter, the symbolic analysis that
    // Ipopt redoes every solve the rest). CPU time per update against Ipopt's
    // defaults: MUMPS's AMD ordering with no permutation or scaling of the KKT
    // matrix -20%, iterative refinement only when the residual asks for it -20%;
    // neither changed an iteration count. (Ipopt 3.11 reuses nothing of MUMPS's
    // analysis across re-optimisations, warm_start_same_structure included.)
    ok &= set_option(app, "mumps_pivot_order", 0);
    ok &= set_option(app, "mumps_permuting_scaling", 0);
    ok &= set_option(app, "mumps_scaling", 0);
    ok &= set_option(app, "min_refinement_steps", 0);
    // Monotone barrier from mu_init 1e-7 on warm starts (see solve()): at dt_ctrl 0.01
    // 2.3 iterations per update on average, the most 33; from 1e-5 3.4, from 1e-6 3.2;
    // the adaptive strategy (loqo oracle) 2.5, the most 58.
    ok &= set_option(app, "mu_strategy", std::string("monotone"));
    ok &= set_option(app, "warm_start_bound_push", 1e-8);
    ok &= set_option(app, "warm_start_bound_frac", 1e-8);
    ok &= set_option(app, "warm_start_slack_bound_push", 1e-8);
    ok &= set_option(app, "warm_start_slack_bound_frac", 1e-8);
    ok &= set_option(app, "warm_start_mult_bound_push", 1e-8);
    if (s.nlp->affine()) ok &= set_option(app, "jac_c_constant", std::string("yes"));
    if (s.nlp->limited_memory()) ok &= set_option(app, "hessian_approximation", std::string("limited-memory"));
    if (!ok) throw std::logic_error("IpoptOptimizer: Ipopt rejected an option");
    if (app.Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("IpoptOptimizer: Ipopt failed to initialise");
}

IpoptOptimizer::~IpoptOptimizer() {
    const std::lock_guard<std::mutex> one_at_a_time(ipopt_mutex());  // MUMPS's clean-up, too
    impl_.reset();
}

const char* IpoptOptimizer::version() const { return CLIMB_IPOPT_VERSION; }
const std::vector<double>& IpoptOptimizer::states() const { return impl_->X; }
const std::vector<double>& IpoptOptimizer::inputs() const { return impl_->U; }
bool IpoptOptimizer::affine_step() const { return impl_->nlp->affine(); }
bool IpoptOptimizer::exact_hessian() const { return !impl_->nlp->limited_memory(); }
bool IpoptOptimizer::limited_memory() const { return impl_->nlp->limited_memory(); }
int IpoptOptimizer::ipopt_status() const { return impl_->last_status; }

void IpoptOptimizer::set_guess(const std::vector<double>& states, const std::vector<double>& inputs) {
    Impl& s = *impl_;
    if (states.size() != s.X.size() || inputs.size() != s.U.size())
        throw std::invalid_argument("set_guess: wrong trajectory sizes");
    s.X = states;
    s.U = inputs;
    s.initialised = true;
    s.guess = true;
    s.multipliers = false;  // a primal guess: Ipopt initialises the multipliers
}

SolveStats IpoptOptimizer::solve(const Ocp& ocp, const double* x0) {
    const std::lock_guard<std::mutex> one_at_a_time(ipopt_mutex());
    const auto start = std::chrono::steady_clock::now();
    Impl& s = *impl_;
    const climb_model& m = s.m;
    if (ocp.model != &m || ocp.stages != s.N) throw std::invalid_argument("IpoptOptimizer::solve: OCP of another model or horizon");
    SolveStats st;
    if (!s.initialised) {
        for (int k = 0; k <= s.N; ++k) std::copy(x0, x0 + m.nx, s.X.begin() + k * m.nx);
        for (int k = 0; k < s.N; ++k)
            for (int i = 0; i < m.nu; ++i) s.U[k * m.nu + i] = std::clamp(0.0, ocp.u_lower[i], ocp.u_upper[i]);
        s.initialised = true;
        s.guess = false;
        s.multipliers = false;
    } else if (s.options.warm_start == WarmStart::Shift) {
        s.shift(ocp, 1.0);
    } else if (s.options.warm_start == WarmStart::Fractional && s.options.shift_fraction > 0) {
        s.shift(ocp, std::min(s.options.shift_fraction, 1.0));
    }
    s.pack();
    Nlp& nlp = *s.nlp;
    nlp.begin(ocp, x0);
    nlp.warm_multipliers = s.multipliers;

    Ipopt::IpoptApplication& app = *s.app;
    app.Options()->SetIntegerValue("max_iter", std::max(0, s.options.max_iterations));
    app.Options()->SetNumericValue("tol", s.options.kkt_tolerance);
    app.Options()->SetNumericValue("dual_inf_tol", s.options.kkt_tolerance);
    app.Options()->SetNumericValue("constr_viol_tol", s.options.kkt_tolerance);
    // Where the iterate comes from decides how Ipopt starts:
    //  * nothing (states x0, inputs 0): Ipopt's defaults, mu_init 0.1, bounds pushed 1e-2;
    //  * a primal guess (set_guess): small mu_init and pushes, bound multipliers
    //    mu / slack: with the defaults the first barrier problems pull a converged
    //    guess (sqp's) into another local minimum;
    //  * the previous solution, multipliers included: warm_start_init_point.
    const bool cold = !s.guess && !s.multipliers;
    app.Options()->SetStringValue("warm_start_init_point", s.multipliers ? "yes" : "no");
    app.Options()->SetNumericValue("mu_init", cold ? 0.1 : s.multipliers ? kWarmMu : kGuessMu);
    app.Options()->SetNumericValue("bound_push", cold ? 1e-2 : kGuessPush);
    app.Options()->SetNumericValue("bound_frac", cold ? 1e-2 : kGuessPush);
    app.Options()->SetStringValue("bound_mult_init_method", cold ? "constant" : "mu-based");

    Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
    try {
        const Ipopt::SmartPtr<Ipopt::TNLP> tnlp(GetRawPtr(s.nlp));
        // The structure is given once: later updates re-optimise the same TNLP.
        status = s.optimized_once ? app.ReOptimizeTNLP(tnlp) : app.OptimizeTNLP(tnlp);
        s.optimized_once = true;
    } catch (...) {
        status = Ipopt::Internal_Error;  // an Ipopt exception outside its own handlers
        s.optimized_once = false;
    }
    s.last_status = static_cast<int>(status);
    st.status = map_status(status);

    if (nlp.finalized) {
        s.multipliers = nlp.adopt_result();
        s.guess = true;
        s.unpack();
        st.cost = nlp.final_cost;
    } else {
        st.cost = nlp.objective_at(nlp.w());
    }
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app.Statistics();
    if (Ipopt::IsValid(stats)) {
        st.iterations = stats->IterationCount();
        Number dual_inf, constr_viol, compl_inf, kkt_error;
        stats->Infeasibilities(dual_inf, constr_viol, compl_inf, kkt_error);
        st.kkt = std::max(dual_inf, constr_viol);
    } else {
        st.kkt = INFINITY;
    }
    if (st.status == SolveStatus::Converged && !(std::isfinite(st.cost) && std::isfinite(st.kkt)))
        st.status = SolveStatus::NonFinite;
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return st;
}

}  // namespace climb::solver
