#include "climbing_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "climbmpc/model.h"
#include "diff.h"

namespace climb::codegen {

namespace {

std::vector<int> inputs(Graph& g, const std::string& array, int n) {
    std::vector<int> v;
    for (int i = 0; i < n; ++i) v.push_back(g.input(array + "[" + std::to_string(i) + "]"));
    return v;
}

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

ClimbingModel::ClimbingModel(const RobotDescription& robot) : robot_(robot) {
    const bool predicted = robot.qh == QhModel::Predicted;
    if (predicted && robot.dynamics != DynamicsModel::Kinematic)
        throw std::invalid_argument("ClimbingModel: predicted Qh needs kinematic dynamics");
    const int nt = ntips();
    nq_ = robot.n_config();
    nu_ = nq_;
    nx_ = robot.dynamics == DynamicsModel::ActuatorLag ? 2 * nq_ : nq_;
    // Predicted Qh: z (one per tip and the waist), then s, after phi and the waist.
    x_qh_ = predicted ? nx_ : -1;
    if (predicted) nx_ += nt + 2;
    // The Qh block stays in p for every model (a predicted model's cost does not
    // read it), so every other offset is the frozen model's; v_ref comes last.
    layout_.qh = 0;
    layout_.sm = layout_.qh + nt + 1;
    layout_.smf = layout_.sm + nt;
    layout_.sh = layout_.smf + nt;
    layout_.su = layout_.sh + nt + 1;
    layout_.sigma = layout_.su + nu_;
    layout_.floor = layout_.sigma + 1;
    layout_.floor_y = layout_.floor + 1;
    layout_.wall_xmin = layout_.floor_y + 1;
    layout_.wall_xmax = layout_.wall_xmin + 1;
    layout_.pose_weight = layout_.wall_xmax + 1;
    layout_.pose = layout_.pose_weight + 1;
    layout_.vref = predicted ? layout_.pose + nq_ : -1;
    layout_.np = predicted ? layout_.vref + 1 : layout_.pose + nq_;

    x_ = inputs(g_, "x", nx_);
    u_ = inputs(g_, "u", nu_);
    p_ = inputs(g_, "p", layout_.np);
    lambda_ = inputs(g_, "lambda", nx_);
    h_ = g_.input("h");

    // The well of one hold at tip position (a0, a1) with steepness a2 = sigma:
    // (1 - s / (1 + sigma |p - h|^2))^2, summed over the holds by the emitted loop.
    well_kernel_ = g_.make_kernel("well", 3);
    const HoldKernel& k = g_.kernel(well_kernel_);
    const int dx = g_.sub(k.args[0], k.hold_x);
    const int dy = g_.sub(k.args[1], k.hold_y);
    // The squared distance as a named intermediate: the well is radial, so its
    // derivatives are the 1-D chain in d2 times derivatives of d2.
    const int d2 = g_.add_kernel_intermediate(well_kernel_, g_.add(g_.mul(dx, dx), g_.mul(dy, dy)));
    const HoldKernel& kw = g_.kernel(well_kernel_);
    const int r = g_.sub(g_.one(), g_.div(kw.hold_s, g_.add(g_.one(), g_.mul(kw.args[2], d2))));
    g_.set_kernel_value(well_kernel_, g_.mul(r, r));

    build_functions();
}

ClimbingModel::Vec ClimbingModel::link_points(const Vec& x) {
    const int n = static_cast<int>(robot_.links.size());
    Vec angle(n), ex(n), ey(n);
    const int base_x = x[n], base_y = x[n + 1];
    for (int i : links_parent_first(robot_)) {
        const Link& link = robot_.links[i];
        const bool on_base = link.parent < 0;
        angle[i] = on_base ? x[i] : g_.add(angle[link.parent], x[i]);
        const int sx = on_base ? base_x : ex[link.parent];
        const int sy = on_base ? base_y : ey[link.parent];
        const int len = g_.constant(link.length);
        ex[i] = g_.add(sx, g_.mul(len, g_.cos(angle[i])));
        ey[i] = g_.add(sy, g_.mul(len, g_.sin(angle[i])));
    }
    Vec pts{base_x, base_y};
    for (int i = 0; i < n; ++i) {
        pts.push_back(ex[i]);
        pts.push_back(ey[i]);
    }
    return pts;
}

ClimbingModel::Vec ClimbingModel::tips(const Vec& x) {
    const Vec pts = link_points(x);
    Vec t;
    for (const Tip& tip : robot_.tips) {
        t.push_back(pts[2 * (tip.link + 1)]);
        t.push_back(pts[2 * (tip.link + 1) + 1]);
    }
    return t;
}

ClimbingModel::Vec ClimbingModel::configuration_speed(const Vec& x, const Vec& u) {
    if (robot_.dynamics == DynamicsModel::Kinematic) return Vec(u.begin(), u.begin() + nq_);
    return Vec(x.begin() + nq_, x.begin() + 2 * nq_);
}

ClimbingModel::Vec ClimbingModel::vertical_speeds(const Vec& x, const Vec& qdot) {
    const Vec t = tips(x);
    const Vec q(x.begin(), x.begin() + nq_);
    Vec tip_y;
    for (int k = 0; k < ntips(); ++k) tip_y.push_back(t[2 * k + 1]);
    // v_k,y = (d p_k,y / d q) qdot: one forward sweep in the direction qdot. x may be
    // any expressions (an RK4 stage): the sweep seeds q itself, not the inputs below it.
    Vec vy = forward(g_, tip_y, q, qdot);
    vy.push_back(qdot[nq_ - 1]);
    return vy;
}

int ClimbingModel::qh_weight(const Vec& x, int k) {
    if (x_qh_ < 0) return p_[layout_.qh + k];
    const int s = x[x_qh_ + ntips() + 1];
    return g_.add(x[x_qh_ + k], g_.mul(p_[layout_.vref], s));
}

ClimbingModel::Vec ClimbingModel::dynamics(const Vec& x, const Vec& u) {
    if (robot_.dynamics == DynamicsModel::Kinematic) {
        if (x_qh_ < 0) return u;  // xdot = u
        // [phi, waist]' = u, z_k' = -v_k,y, s' = 1
        Vec f = u;
        for (int v : vertical_speeds(x, u)) f.push_back(g_.neg(v));
        f.push_back(g_.one());
        return f;
    }
    Vec f = configuration_speed(x, u);
    const int inv_tau = g_.constant(1.0 / robot_.tau);
    for (int i = 0; i < nq_; ++i) f.push_back(g_.mul(inv_tau, g_.sub(u[i], x[nq_ + i])));
    return f;
}

ClimbingModel::Vec ClimbingModel::discrete_step(const Vec& x0, const Vec& u, int h) {
    const Vec f0 = dynamics(x0, u);
    // With f independent of x (xdot = u) and u held over the step, x + h f is the
    // exact flow: no Runge-Kutta stages, and A = I exactly.
    const Vec fx = jacobian(g_, f0, x0);
    if (std::all_of(fx.begin(), fx.end(), [&](int e) { return e == g_.zero(); })) {
        Vec x1;
        for (int i = 0; i < nx_; ++i) x1.push_back(g_.add(x0[i], g_.mul(h, f0[i])));
        return x1;
    }
    const int hs = g_.div(h, g_.constant(robot_.substeps));
    const int half = g_.mul(g_.constant(0.5), hs);
    const int sixth = g_.div(hs, g_.constant(6.0));
    const int two = g_.constant(2.0);
    auto axpy = [&](const Vec& a, int s, const Vec& b) {
        Vec r;
        for (std::size_t i = 0; i < a.size(); ++i) r.push_back(g_.add(a[i], g_.mul(s, b[i])));
        return r;
    };
    Vec x = x0;
    for (int s = 0; s < robot_.substeps; ++s) {
        const Vec k1 = dynamics(x, u);
        const Vec k2 = dynamics(axpy(x, half, k1), u);
        const Vec k3 = dynamics(axpy(x, half, k2), u);
        const Vec k4 = dynamics(axpy(x, hs, k3), u);
        Vec sum;
        for (int i = 0; i < nx_; ++i)
            sum.push_back(g_.add(g_.add(k1[i], k4[i]), g_.mul(two, g_.add(k2[i], k3[i]))));
        x = axpy(x, sixth, sum);
    }
    return x;
}

int ClimbingModel::well(int tip, int px, int py, std::vector<int> derivative) {
    return g_.hold_sum(well_kernel_, {px, py, p_[layout_.sigma]}, tip, std::move(derivative));
}

int ClimbingModel::stage_cost(const Vec& x, const Vec& u) {
    const Vec t = tips(x);
    // v_k,y and, last, the waist's vertical speed qdot_wy.
    const Vec vy = vertical_speeds(x, configuration_speed(x, u));

    int l = g_.zero();
    for (int k = 0; k < ntips(); ++k) {
        l = g_.add(l, g_.mul(p_[layout_.sm + k], well(k, t[2 * k], t[2 * k + 1])));
        l = g_.sub(l, g_.mul(g_.mul(p_[layout_.sh + k], qh_weight(x, k)), vy[k]));
    }
    const int waist = ntips();
    l = g_.sub(l, g_.mul(g_.mul(p_[layout_.sh + waist], qh_weight(x, waist)), vy[waist]));
    for (int i = 0; i < nu_; ++i) l = g_.add(l, g_.mul(p_[layout_.su + i], g_.mul(u[i], u[i])));
    return g_.add(g_.add(l, boundary_penalty(x)), pose_penalty(x));
}

// S_pose sum_i (q_i - r_i)^2 over the configuration: a reference pose (the
// planner's, when the release rule follows its plan); S_pose = 0 turns it off.
int ClimbingModel::pose_penalty(const Vec& x) {
    int sum = g_.zero();
    for (int i = 0; i < nq_; ++i) {
        const int d = g_.sub(x[i], p_[layout_.pose + i]);
        sum = g_.add(sum, g_.mul(d, d));
    }
    return g_.mul(p_[layout_.pose_weight], sum);
}

// Its (exact, constant) curvature 2 S_pose on the configuration's diagonal.
void ClimbingModel::add_pose_curvature(int n, Vec& H) {
    const int c = g_.mul(g_.constant(2.0), p_[layout_.pose_weight]);
    for (int i = 0; i < nq_; ++i) {
        const std::size_t d = static_cast<std::size_t>(i) * (n + 1);
        H[d] = g_.add(H[d], c);
    }
}

int ClimbingModel::terminal_cost(const Vec& x) {
    const Vec t = tips(x);
    int phi = g_.zero();
    for (int k = 0; k < ntips(); ++k)
        phi = g_.add(phi, g_.mul(p_[layout_.smf + k], well(k, t[2 * k], t[2 * k + 1])));
    return g_.add(g_.add(phi, boundary_penalty(x)), pose_penalty(x));
}

namespace {

// The signed distances d into the allowed region of one joint point (px, py) from
// the bounds {floor_y, x_min, x_max}, each with the coordinate it moves with (0 = x, 1 = y).
struct BoundaryTerm {
    int d, coordinate;
};

std::vector<BoundaryTerm> boundary_terms(Graph& g, const std::vector<int>& bounds, int px, int py) {
    return {{g.sub(py, bounds[0]), 1}, {g.sub(px, bounds[1]), 0}, {g.sub(bounds[2], px), 0}};
}

// q = (d - sqrt(d^2 + eps^2)) / 2, a smooth min(0, d): h(d) = q^2 (climbmpc/model.h).
int smooth_min0(Graph& g, int d, int* root = nullptr) {
    const int s = g.sqrt(g.add(g.mul(d, d), g.constant(CLIMB_BOUNDARY_EPS * CLIMB_BOUNDARY_EPS)));
    if (root) *root = s;
    return g.mul(g.constant(0.5), g.sub(d, s));
}

}  // namespace

int ClimbingModel::boundary_penalty(const Vec& x) {
    const Vec pts = link_points(x);
    const Vec bounds{p_[layout_.floor_y], p_[layout_.wall_xmin], p_[layout_.wall_xmax]};
    int sum = g_.zero();
    for (std::size_t i = 0; i < pts.size(); i += 2)
        for (const BoundaryTerm& b : boundary_terms(g_, bounds, pts[i], pts[i + 1])) {
            const int q = smooth_min0(g_, b.d);
            sum = g_.add(sum, g_.mul(q, q));
        }
    return g_.mul(p_[layout_.floor], sum);
}

void ClimbingModel::add_boundary_curvature(const Vec& x, int n, Vec& H) {
    const Vec pts = link_points(x);
    const Vec J = jacobian(g_, pts, x);  // row-major 2 (nlinks+1) x nx
    const Vec bounds{p_[layout_.floor_y], p_[layout_.wall_xmin], p_[layout_.wall_xmax]};
    const int eps2 = g_.constant(CLIMB_BOUNDARY_EPS * CLIMB_BOUNDARY_EPS);
    // Per point, the curvature of each coordinate (the sign of d does not matter in r' r).
    for (std::size_t i = 0; i < pts.size(); i += 2) {
        int c[2] = {g_.zero(), g_.zero()};
        for (const BoundaryTerm& b : boundary_terms(g_, bounds, pts[i], pts[i + 1])) {
            // h'' = 2 q'^2 + 2 q q'' with q' = -q / s, q'' = -eps^2 / (2 s^3):
            //     = q (2 q - eps^2 / s) / s^2, >= 0 (q <= 0); clamped at 0 against rounding.
            int s = -1;
            const int q = smooth_min0(g_, b.d, &s);
            const int h2 = g_.div(g_.mul(q, g_.sub(g_.mul(g_.constant(2.0), q), g_.div(eps2, s))), g_.mul(s, s));
            c[b.coordinate] = g_.add(c[b.coordinate], g_.max(h2, g_.zero()));
        }
        for (int coord = 0; coord < 2; ++coord) {
            const int w = g_.mul(p_[layout_.floor], c[coord]);
            const std::size_t row = (i + coord) * nx_;
            for (int rr = 0; rr < nx_; ++rr) {
                if (J[row + rr] == g_.zero()) continue;
                const int wr = g_.mul(w, J[row + rr]);
                for (int cc = 0; cc <= rr; ++cc) {
                    if (J[row + cc] == g_.zero()) continue;
                    const std::size_t k = static_cast<std::size_t>(rr) * n + cc;
                    H[k] = g_.add(H[k], g_.mul(wr, J[row + cc]));
                    H[static_cast<std::size_t>(cc) * n + rr] = H[k];
                }
            }
        }
    }
}

ClimbingModel::Vec ClimbingModel::tipspace_curvature(const Vec& x, int weight_offset, int n) {
    const Vec t = tips(x);
    const Vec J = jacobian(g_, t, x);  // row-major (2 ntips) x nx
    Vec H(static_cast<std::size_t>(n) * n, g_.zero());
    const int half = g_.constant(0.5);
    const int floor = g_.constant(1e-12);
    for (int k = 0; k < ntips(); ++k) {
        const int px = t[2 * k], py = t[2 * k + 1];
        const int a = well(k, px, py, {0, 0}), b = well(k, px, py, {0, 1}), c = well(k, px, py, {1, 1});
        // PSD projection of [a b; b c] in closed form: eigenvalues m +- r, the
        // projector on the larger one E1 = (H - l2 I) / (2r); P = l1+ E1 + l2+ (I - E1).
        // r is floored only as a divisor: where the eigenvalues meet, (l1+ - l2+) E1
        // is then off by less than r < 1e-12, and exactly zero for a zero matrix.
        const int m = g_.mul(half, g_.add(a, c));
        const int d = g_.mul(half, g_.sub(a, c));
        const int r = g_.sqrt(g_.add(g_.mul(d, d), g_.mul(b, b)));
        const int l1 = g_.max(g_.add(m, r), g_.zero());
        const int l2 = g_.max(g_.sub(m, r), g_.zero());
        const int inv2r = g_.div(half, g_.max(r, floor));
        const int e_aa = g_.mul(g_.add(d, r), inv2r);  // E1 = [e_aa e_ab; e_ab 1 - e_aa]
        const int e_ab = g_.mul(b, inv2r);
        const int dl = g_.sub(l1, l2);
        const int P00 = g_.add(l2, g_.mul(dl, e_aa));
        const int P01 = g_.mul(dl, e_ab);
        const int P11 = g_.sub(l1, g_.mul(dl, e_aa));
        const int w = p_[weight_offset + k];
        const std::size_t row0 = static_cast<std::size_t>(2 * k) * nx_, row1 = row0 + nx_;
        Vec PJ0, PJ1;  // rows of w P J_k
        for (int col = 0; col < nx_; ++col) {
            PJ0.push_back(g_.mul(w, g_.add(g_.mul(P00, J[row0 + col]), g_.mul(P01, J[row1 + col]))));
            PJ1.push_back(g_.mul(w, g_.add(g_.mul(P01, J[row0 + col]), g_.mul(P11, J[row1 + col]))));
        }
        for (int rr = 0; rr < nx_; ++rr)
            for (int cc = 0; cc <= rr; ++cc) {
                const int e = g_.add(g_.mul(J[row0 + rr], PJ0[cc]), g_.mul(J[row1 + rr], PJ1[cc]));
                const std::size_t i = static_cast<std::size_t>(rr) * n + cc;
                H[i] = g_.add(H[i], e);
                H[static_cast<std::size_t>(cc) * n + rr] = H[i];
            }
    }
    return H;
}

ClimbingModel::Outputs ClimbingModel::outputs(const std::string& array, const Vec& values) {
    Outputs out;
    for (std::size_t i = 0; i < values.size(); ++i) out.emplace_back(array + "[" + std::to_string(i) + "]", values[i]);
    return out;
}

namespace {
// Row-major r x c -> column-major (the table's convention).
std::vector<int> column_major(const std::vector<int>& m, int rows, int cols) {
    std::vector<int> out(m.size());
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) out[r + static_cast<std::size_t>(rows) * c] = m[static_cast<std::size_t>(r) * cols + c];
    return out;
}
std::vector<int> concat(std::vector<int> a, const std::vector<int>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}
}  // namespace

ClimbingModel::Outputs ClimbingModel::join(std::initializer_list<Outputs> parts) {
    Outputs out;
    for (const Outputs& part : parts) out.insert(out.end(), part.begin(), part.end());
    return out;
}

void ClimbingModel::add(const std::string& function, const std::string& doc, std::vector<std::string> params,
                        Outputs outs) {
    functions_.push_back({robot_.name + "_" + function, doc, std::move(params), std::move(outs)});
}

void ClimbingModel::build_functions() {
    const int nt = ntips();
    const std::string X = "const double *x", U = "const double *u", P = "const double *p",
                      HOLDS = "const double *holds", NH = "int n_holds";
    const Vec z = concat(x_, u_);
    const int nz = nx_ + nu_;

    const Vec t = tips(x_);
    add("tips", "limb tip positions, x0 y0 x1 y1 ...", {X, "double *tip_xy"}, outputs("tip_xy", t));
    add("tips_jac", "tip Jacobian d tips / d x, column-major (2 ntips) x nx", {X, "double *J"},
        outputs("J", column_major(jacobian(g_, t, x_), 2 * nt, nx_)));

    Vec rows;
    for (int k = 0; k < nt; ++k) {
        const Vec row = jacobian(g_, {t[2 * k + 1]}, x_);
        rows.insert(rows.end(), row.begin(), row.end());
    }
    for (int c = 0; c < nx_; ++c) rows.push_back(c == nq_ - 1 ? g_.one() : g_.zero());
    add("vy_rows", "vertical-speed rows d p_k,y / d x (last: waist y), column-major (ntips+1) x nx",
        {X, "double *R"}, outputs("R", column_major(rows, nt + 1, nx_)));
    const Vec pts = link_points(x_);
    add("link_points", "waist, then the far end of every link", {X, "double *xy"}, outputs("xy", pts));
    add("link_points_jac", "joint-point Jacobian d link_points / d x, column-major 2 (nlinks+1) x nx",
        {X, "double *J"}, outputs("J", column_major(jacobian(g_, pts, x_), static_cast<int>(pts.size()), nx_)));

    const Vec f = dynamics(x_, u_);
    add("dyn", "continuous dynamics xdot = f(x, u)", {X, U, "double *xdot"}, outputs("xdot", f));
    add("dyn_jac", "f and its Jacobians fx (nx x nx), fu (nx x nu), column-major",
        {X, U, "double *xdot", "double *fx", "double *fu"},
        join({outputs("xdot", f), outputs("fx", column_major(jacobian(g_, f, x_), nx_, nx_)),
              outputs("fu", column_major(jacobian(g_, f, u_), nx_, nu_))}));

    const Vec xn = discrete_step(x_, u_, h_);
    add("step", "discrete step over h, inputs held", {X, U, "double h", "double *x_next"}, outputs("x_next", xn));
    add("step_sens", "discrete step with forward sensitivities A = dx+/dx, B = dx+/du, column-major",
        {X, U, "double h", "double *x_next", "double *A", "double *B"},
        join({outputs("x_next", xn), outputs("A", column_major(jacobian(g_, xn, x_), nx_, nx_)),
              outputs("B", column_major(jacobian(g_, xn, u_), nx_, nu_))}));

    const int l = stage_cost(x_, u_);
    const Vec gl = gradient(g_, l, z);
    const Outputs cost_grad = join({{{"*l", l}}, outputs("g", gl)});
    add("stage_cost", "stage cost l(x, u, p)", {X, U, P, HOLDS, NH, "double *l"}, {{"*l", l}});
    add("stage_cost_grad", "stage cost and gradient in z = [x; u]", {X, U, P, HOLDS, NH, "double *l", "double *g"},
        cost_grad);
    add("stage_cost_hess", "stage cost, gradient and exact Hessian in z = [x; u]",
        {X, U, P, HOLDS, NH, "double *l", "double *g", "double *H"},
        join({cost_grad, outputs("H", hessian_of_gradient(g_, gl, z))}));
    Vec Ht = tipspace_curvature(x_, layout_.sm, nz);
    for (int i = 0; i < nu_; ++i) {
        const std::size_t d = static_cast<std::size_t>(nx_ + i) * (nz + 1);
        Ht[d] = g_.mul(g_.constant(2.0), p_[layout_.su + i]);
    }
    add_boundary_curvature(x_, nz, Ht);
    add_pose_curvature(nz, Ht);
    add("stage_cost_hess_tipspace", "stage cost, gradient and the convex tip-space Hessian",
        {X, U, P, HOLDS, NH, "double *l", "double *g", "double *H"}, join({cost_grad, outputs("H", Ht)}));

    const int phi = terminal_cost(x_);
    const Vec gphi = gradient(g_, phi, x_);
    const Outputs term_grad = join({{{"*phi", phi}}, outputs("g", gphi)});
    Vec terminal_tipspace = tipspace_curvature(x_, layout_.smf, nx_);
    add_boundary_curvature(x_, nx_, terminal_tipspace);
    add_pose_curvature(nx_, terminal_tipspace);
    add("terminal_cost", "terminal cost Phi(x, p)", {X, P, HOLDS, NH, "double *phi"}, {{"*phi", phi}});
    add("terminal_cost_hess", "terminal cost, gradient and exact Hessian in x",
        {X, P, HOLDS, NH, "double *phi", "double *g", "double *H"},
        join({term_grad, outputs("H", hessian_of_gradient(g_, gphi, x_))}));
    add("terminal_cost_hess_tipspace", "terminal cost, gradient and the convex tip-space Hessian",
        {X, P, HOLDS, NH, "double *phi", "double *g", "double *H"},
        join({term_grad, outputs("H", terminal_tipspace)}));

    int H = l;
    for (int i = 0; i < nx_; ++i) H = g_.add(H, g_.mul(lambda_[i], f[i]));
    const Vec gH = gradient(g_, H, z);
    add("hamiltonian_grad", "H_x and H_u of H = l + lambda' f",
        {X, U, "const double *lambda", P, HOLDS, NH, "double *Hx", "double *Hu"},
        join({outputs("Hx", Vec(gH.begin(), gH.begin() + nx_)), outputs("Hu", Vec(gH.begin() + nx_, gH.end()))}));
}

namespace {

std::string fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string c_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

template <class T, class F>
std::string c_array(const std::vector<T>& v, F f) {
    std::string s = "{";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + f(v[i]);
    return s + "}";
}

std::string bound(double v) {
    if (v == -HUGE_VAL) return "-INFINITY";
    if (v == HUGE_VAL) return "INFINITY";
    return c_literal(v);
}

}  // namespace

GeneratedRobot generate_robot(const RobotDescription& robot, const std::string& source_text,
                              const std::string& header_name) {
    const ClimbingModel model(robot);
    const std::string N = robot.name, U = upper(robot.name);
    const ParamLayout& pl = model.params();
    const int nl = static_cast<int>(robot.links.size());
    const std::string banner = "/* Generated by climb-codegen from " + robot.source_file +
                               ". Do not edit: change the robot file and rebuild. */\n";

    std::ostringstream h;
    h << banner << "#ifndef CLIMB_GENERATED_" << U << "_H\n#define CLIMB_GENERATED_" << U << "_H\n\n"
      << "#include \"climbmpc/model.h\"\n\n"
      << "#define " << U << "_NX " << model.nx() << "\n"
      << "#define " << U << "_NU " << model.nu() << "\n"
      << "#define " << U << "_NQ " << model.nq() << "\n"
      << "#define " << U << "_NLINKS " << nl << "\n"
      << "#define " << U << "_NTIPS " << model.ntips() << "\n"
      << "#define " << U << "_NP " << pl.np << "\n"
      << "#define " << U << "_X_QH " << model.x_qh() << "\n"
      << "#define " << U << "_P_QH " << pl.qh << "\n"
      << "#define " << U << "_P_SM " << pl.sm << "\n"
      << "#define " << U << "_P_SMF " << pl.smf << "\n"
      << "#define " << U << "_P_SH " << pl.sh << "\n"
      << "#define " << U << "_P_SU " << pl.su << "\n"
      << "#define " << U << "_P_SIGMA " << pl.sigma << "\n"
      << "#define " << U << "_P_FLOOR " << pl.floor << "\n"
      << "#define " << U << "_P_FLOOR_Y " << pl.floor_y << "\n"
      << "#define " << U << "_P_WALL_XMIN " << pl.wall_xmin << "\n"
      << "#define " << U << "_P_WALL_XMAX " << pl.wall_xmax << "\n"
      << "#define " << U << "_P_POSE_WEIGHT " << pl.pose_weight << "\n"
      << "#define " << U << "_P_POSE " << pl.pose << "\n"
      << "#define " << U << "_P_VREF " << pl.vref << "\n\n"
      << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
      << "extern const climb_model climb_model_" << N << ";\n\n";
    for (const CFunction& f : model.functions()) h << c_prototype(f) << ";\n";
    h << "\n#ifdef __cplusplus\n}\n#endif\n\n#endif\n";

    std::ostringstream c;
    c << banner << "#include \"" << header_name << "\"\n\n#include <math.h>\n\n";
    for (const CFunction& f : model.functions()) c << emit_c_function(model.graph(), f);

    std::vector<double> nominal(model.nx(), 0.0), lower(model.nx(), -HUGE_VAL), upper_b(model.nx(), HUGE_VAL);
    for (int i = 0; i < nl; ++i) {
        nominal[i] = robot.links[i].nominal;
        lower[i] = robot.links[i].lower;
        upper_b[i] = robot.links[i].upper;
    }
    nominal[nl] = robot.base_x;
    nominal[nl + 1] = robot.base_y;
    std::vector<std::string> link_names, tip_names;
    std::vector<int> parents, tip_links;
    std::vector<double> lengths;
    for (const Link& l : robot.links) {
        link_names.push_back(l.name);
        parents.push_back(l.parent);
        lengths.push_back(l.length);
    }
    for (const Tip& t : robot.tips) {
        tip_names.push_back(t.name);
        tip_links.push_back(t.link);
    }
    auto str = [](const std::string& s) { return c_string(s); };
    auto num = [](double v) { return c_literal(v); };
    auto integer = [](int v) { return std::to_string(v); };
    c << "static const char *const link_names[] = " << c_array(link_names, str) << ";\n"
      << "static const int link_parent[] = " << c_array(parents, integer) << ";\n"
      << "static const double link_length[] = " << c_array(lengths, num) << ";\n"
      << "static const char *const tip_names[] = " << c_array(tip_names, str) << ";\n"
      << "static const int tip_link[] = " << c_array(tip_links, integer) << ";\n"
      << "static const double x_nominal[] = " << c_array(nominal, num) << ";\n"
      << "static const double x_lower[] = " << c_array(lower, bound) << ";\n"
      << "static const double x_upper[] = " << c_array(upper_b, bound) << ";\n\n";

    c << "const climb_model climb_model_" << N << " = {\n"
      << "    " << c_string(N) << ", " << c_string(fnv1a(source_text)) << ",\n"
      << "    " << (robot.dynamics == DynamicsModel::Kinematic ? "CLIMB_DYNAMICS_KINEMATIC" : "CLIMB_DYNAMICS_ACTUATOR_LAG") << ",\n"
      << "    " << U << "_NX, " << U << "_NU, " << U << "_NQ, " << U << "_NLINKS, " << U << "_NTIPS, " << U << "_NP,\n"
      << "    " << U << "_X_QH,\n"
      << "    " << U << "_P_QH, " << U << "_P_SM, " << U << "_P_SMF, " << U << "_P_SH, " << U << "_P_SU, " << U << "_P_SIGMA, "
      << U << "_P_VREF,\n"
      << "    " << U << "_P_FLOOR, " << U << "_P_FLOOR_Y, " << U << "_P_WALL_XMIN, " << U << "_P_WALL_XMAX,\n"
      << "    " << U << "_P_POSE_WEIGHT, " << U << "_P_POSE,\n"
      << "    link_names, link_parent, link_length, tip_names, tip_link, x_nominal, x_lower, x_upper,\n";
    for (std::size_t i = 0; i < model.functions().size(); ++i)
        c << "    " << model.functions()[i].name << (i + 1 < model.functions().size() ? ",\n" : "\n");
    c << "};\n";
    return {c.str(), h.str()};
}

std::string generate_registry(const std::vector<std::string>& robot_names,
                              const std::vector<std::string>& header_names) {
    std::vector<std::size_t> order(robot_names.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return robot_names[a] < robot_names[b]; });
    std::ostringstream c;
    c << "/* Generated by climb-codegen: the registry of every robot. Do not edit. */\n";
    for (std::size_t i : order) c << "#include \"" << header_names[i] << "\"\n";
    c << "\n#include <stddef.h>\n#include <string.h>\n\nconst climb_model *const climb_models[] = {\n";
    for (std::size_t i : order) c << "    &climb_model_" << robot_names[i] << ",\n";
    c << "    NULL\n};\n\n"
      << "const climb_model *climb_model_find(const char *name) {\n"
      << "    const climb_model *const *m;\n"
      << "    for (m = climb_models; *m; ++m)\n"
      << "        if (strcmp((*m)->name, name) == 0) return *m;\n"
      << "    return NULL;\n}\n";
    return c.str();
}

std::string generate_sizes(std::vector<std::pair<int, int>> sizes) {
    std::sort(sizes.begin(), sizes.end());
    sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
    std::ostringstream h;
    h << "/* Generated by climb-codegen: the (nx, nu) of every robot. Do not edit. */\n"
      << "#ifndef CLIMB_MODEL_SIZES_H\n#define CLIMB_MODEL_SIZES_H\n\n#define CLIMB_FOR_EACH_MODEL_SIZE(X)";
    for (const auto& [nx, nu] : sizes) h << " \\\n    X(" << nx << ", " << nu << ")";
    h << "\n\n#endif\n";
    return h.str();
}

}  // namespace climb::codegen
