// Reference model and cost, docs/method.md §2-3. See reference_model.h for the
// chain formulas every derivative below is built from.
#include "reference_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace climbref {

namespace {

// const char* overload for the hot paths: no std::string built unless it throws.
void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("climbref: ") + what);
}
void require(bool ok, const std::string& what) { require(ok, what.c_str()); }

// Eigenvalues clamped at 0 (the spec's tip-space regularisation).
Eigen::Matrix2d psd(const Eigen::Matrix2d& H) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(H);
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0);
  return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

void zero_vector(Eigen::VectorXd& v, int n) {
  if (v.size() != n) v.resize(n);
  v.setZero();
}

void zero_matrix(Eigen::MatrixXd& M, int n) {
  if (M.rows() != n || M.cols() != n) M.resize(n, n);
  M.setZero();
}

}  // namespace

Tree patent10_tree() {
  Tree t;
  //           L1  L2 L3 L4 L5  L6 L7 L8 L9 L10
  t.parent = {-1, 0, 1, 0, 3, -1, 5, 6, 5, 8};
  t.length = {0.35, 0.30, 0.30, 0.30, 0.30, 0.10, 0.40, 0.40, 0.40, 0.40};
  t.tip_link = {2, 4, 7, 9};  // L3, L5, L8, L10
  return t;
}

Eigen::VectorXd patent10_nominal_x() {
  const double pi = 3.14159265358979323846;
  Eigen::VectorXd x(12);
  x << pi / 2, -pi / 4, pi / 4, pi / 4, -pi / 4, -pi / 2, 0.4, -0.4, -0.4, 0.4, 0.0, 0.9;
  return x;
}

Model::Model(Tree tree) : tree_(std::move(tree)) {
  const int n = tree_.nlinks();
  require(n > 0, "tree has no links");
  require(static_cast<int>(tree_.length.size()) == n, "length.size() != parent.size()");
  require(tree_.ntips() > 0, "tree has no tips");
  // Hold::mask addresses tips by bit.
  require(tree_.ntips() <= std::numeric_limits<unsigned>::digits, "more tips than mask bits");
  for (int i = 0; i < n; ++i)
    require(tree_.parent[i] >= -1 && tree_.parent[i] < n && tree_.parent[i] != i,
            "bad parent of link " + std::to_string(i));

  // Depth by walking up; more than n steps means a cycle. Sorting by depth
  // puts every parent before its children whatever the index order.
  std::vector<int> depth(n, 0);
  for (int i = 0; i < n; ++i) {
    int steps = 0;
    for (int j = tree_.parent[i]; j >= 0; j = tree_.parent[j]) {
      require(++steps <= n, "cycle through link " + std::to_string(i));
    }
    depth[i] = steps;
  }
  order_.resize(n);
  for (int i = 0; i < n; ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return depth[a] < depth[b]; });

  chain_.resize(tree_.ntips());
  for (int k = 0; k < tree_.ntips(); ++k) {
    const int tl = tree_.tip_link[k];
    require(tl >= 0 && tl < n, "bad tip_link of tip " + std::to_string(k));
    for (int j = tl; j >= 0; j = tree_.parent[j]) chain_[k].push_back(j);
    std::reverse(chain_[k].begin(), chain_[k].end());
    max_depth_ = std::max(max_depth_, static_cast<int>(chain_[k].size()));
  }
  link_chain_.resize(n);
  Sl_.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j >= 0; j = tree_.parent[j]) link_chain_[i].push_back(j);
    std::reverse(link_chain_[i].begin(), link_chain_[i].end());
    Sl_[i].resize(2, link_chain_[i].size());
  }

  abs_.resize(n);
  e_.resize(2, n);
  S_.resize(tree_.ntips());
  for (int k = 0; k < tree_.ntips(); ++k) S_[k].resize(2, chain_[k].size());
  Jk_.resize(2, max_depth_ + 2);
  HJ_.resize(2, max_depth_ + 2);
  E_.resize(2, max_depth_);
  gz_.resize(nx() + nu());
}

void Model::kinematics(const Eigen::VectorXd& x) const {
  require(x.size() == nx(), "x has the wrong size");
  const int n = nlinks();
  q0_ << x[n], x[n + 1];
  for (int i : order_) {
    const int par = tree_.parent[i];
    abs_[i] = x[i] + (par < 0 ? 0.0 : abs_[par]);
    e_.col(i) << tree_.length[i] * std::cos(abs_[i]), tree_.length[i] * std::sin(abs_[i]);
  }
  for (int k = 0; k < ntips(); ++k) {
    const std::vector<int>& ch = chain_[k];
    const int d = static_cast<int>(ch.size());
    Eigen::Matrix2Xd& S = S_[k];
    S.col(d - 1) = e_.col(ch[d - 1]);
    for (int a = d - 2; a >= 0; --a) S.col(a) = S.col(a + 1) + e_.col(ch[a]);
  }
  for (int i = 0; i < n; ++i) {
    const std::vector<int>& ch = link_chain_[i];
    const int d = static_cast<int>(ch.size());
    Eigen::Matrix2Xd& S = Sl_[i];
    S.col(d - 1) = e_.col(ch[d - 1]);
    for (int a = d - 2; a >= 0; --a) S.col(a) = S.col(a + 1) + e_.col(ch[a]);
  }
}

void Model::link_points(const Eigen::VectorXd& x, Eigen::VectorXd& xy) const {
  kinematics(x);
  const int n = nlinks();
  if (xy.size() != 2 * (n + 1)) xy.resize(2 * (n + 1));
  xy.head<2>() = q0_;
  for (int i = 0; i < n; ++i) xy.segment<2>(2 * (i + 1)) = q0_ + Sl_[i].col(0);
}

void Model::link_points_jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
  kinematics(x);
  const int n = nlinks();
  if (J.rows() != 2 * (n + 1) || J.cols() != nx()) J.resize(2 * (n + 1), nx());
  J.setZero();
  for (int i = -1; i < n; ++i) {
    const int row = 2 * (i + 1);
    if (i >= 0)
      for (int a = 0; a < static_cast<int>(link_chain_[i].size()); ++a) {
        J(row, link_chain_[i][a]) = -Sl_[i](1, a);  // perp(S_a)
        J(row + 1, link_chain_[i][a]) = Sl_[i](0, a);
      }
    J(row, n) = 1.0;
    J(row + 1, n + 1) = 1.0;
  }
}

void Model::tips(const Eigen::VectorXd& x, Eigen::VectorXd& p) const {
  kinematics(x);
  if (p.size() != 2 * ntips()) p.resize(2 * ntips());
  for (int k = 0; k < ntips(); ++k) p.segment<2>(2 * k) = q0_ + S_[k].col(0);
}

void Model::tips_jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
  kinematics(x);
  const int n = nlinks();
  if (J.rows() != 2 * ntips() || J.cols() != nx()) J.resize(2 * ntips(), nx());
  J.setZero();
  for (int k = 0; k < ntips(); ++k) {
    const std::vector<int>& ch = chain_[k];
    const Eigen::Matrix2Xd& S = S_[k];
    for (int a = 0; a < static_cast<int>(ch.size()); ++a) {
      J(2 * k, ch[a]) = -S(1, a);  // perp(S_a)
      J(2 * k + 1, ch[a]) = S(0, a);
    }
    J(2 * k, n) = 1.0;
    J(2 * k + 1, n + 1) = 1.0;
  }
}

void Model::tip_hessians(const Eigen::VectorXd& x, std::vector<Eigen::MatrixXd>& H) const {
  kinematics(x);
  H.resize(2 * ntips());
  for (int k = 0; k < ntips(); ++k) {
    const std::vector<int>& ch = chain_[k];
    const int d = static_cast<int>(ch.size());
    for (int c = 0; c < 2; ++c) {
      Eigen::MatrixXd& Hc = H[2 * k + c];
      zero_matrix(Hc, nx());
      for (int a = 0; a < d; ++a)
        for (int b = 0; b < d; ++b) Hc(ch[a], ch[b]) = -S_[k](c, std::max(a, b));
    }
  }
}

double Model::well(int k, double px, double py, const std::vector<Hold>& holds, double sigma,
                   Eigen::Vector2d* g, Eigen::Matrix2d* H) {
  double W = 0.0;
  if (g) g->setZero();
  if (H) H->setZero();
  if (k < 0 || k >= std::numeric_limits<unsigned>::digits) return W;
  for (const Hold& h : holds) {
    if (!((h.mask >> k) & 1u)) continue;
    // r = 1 - s/D, D = 1 + sigma |delta|^2:
    //   dr/dp = alpha delta,  alpha = 2 sigma s / D^2
    //   d2r/dp2 = alpha I - (4 sigma alpha / D) delta delta'
    // and for r^2: grad = 2 r dr, Hess = 2 dr dr' + 2 r d2r.
    const Eigen::Vector2d delta(px - h.x, py - h.y);
    const double D = 1.0 + sigma * delta.squaredNorm();
    const double r = 1.0 - h.s / D;
    W += r * r;
    if (!g && !H) continue;
    const double alpha = 2.0 * sigma * h.s / (D * D);
    const Eigen::Vector2d dr = alpha * delta;
    if (g) *g += 2.0 * r * dr;
    if (H) {
      const Eigen::Matrix2d d2r =
          alpha * Eigen::Matrix2d::Identity() - (4.0 * sigma * alpha / D) * delta * delta.transpose();
      *H += 2.0 * dr * dr.transpose() + 2.0 * r * d2r;
    }
  }
  return W;
}

double Model::boundary_h(double d, double eps, double* h1, double* h2) {
  const double r = std::sqrt(d * d + eps * eps);
  const double q = 0.5 * (d - r);
  const double dq = 0.5 * (1.0 - d / r);
  const double ddq = -0.5 * eps * eps / (r * r * r);
  if (h1) *h1 = 2.0 * q * dq;
  if (h2) *h2 = 2.0 * dq * dq + 2.0 * q * ddq;
  return q * q;
}

// B(x) on every joint point (the waist, i = -1, and each link's far end), added
// into value, the x part of grad and the x-x block of hess. A point's coordinate c
// moves with dc/dphi_ca = perp(S_a)_c and dc/dq0_c = 1, d2c/dphi_ca dphi_cb =
// -S_max(a,b),c along the link's chain.
double Model::add_boundary(const Params& p, Eigen::VectorXd* grad, Eigen::MatrixXd* hess,
                           HessKind kind) const {
  if (p.floor == 0.0) return 0.0;
  const int n = nlinks();
  static const std::vector<int> none;
  double value = 0.0;
  for (int i = -1; i < n; ++i) {
    const std::vector<int>& ch = i < 0 ? none : link_chain_[i];
    const int d = static_cast<int>(ch.size());
    const Eigen::Vector2d c = i < 0 ? Eigen::Vector2d(q0_) : Eigen::Vector2d(q0_ + Sl_[i].col(0));
    struct Term {
      int coord;
      double sign, bound;
    };
    const Term terms[3] = {{1, 1.0, p.floor_y}, {0, 1.0, p.wall_xmin}, {0, -1.0, p.wall_xmax}};
    for (const Term& t : terms) {
      double h1 = 0.0, h2 = 0.0;
      value += p.floor * boundary_h(t.sign * (c[t.coord] - t.bound), p.eps, &h1, &h2);
      if (!grad && !hess) continue;
      // The coordinate's Jacobian row on its nonzero columns: the chain, then q0_c.
      auto row = [&](int a) { return a == d ? 1.0 : (t.coord == 0 ? -Sl_[i](1, a) : Sl_[i](0, a)); };
      auto col = [&](int a) { return a == d ? n + t.coord : ch[a]; };
      const double g1 = p.floor * t.sign * h1;
      if (grad)
        for (int a = 0; a <= d; ++a) (*grad)[col(a)] += g1 * row(a);
      if (hess) {
        const double c2 = p.floor * (kind == HessKind::TipSpace ? std::max(h2, 0.0) : h2);
        for (int a = 0; a <= d; ++a)
          for (int b = 0; b <= d; ++b) (*hess)(col(a), col(b)) += c2 * row(a) * row(b);
        if (kind == HessKind::Exact)
          for (int a = 0; a < d; ++a)
            for (int b = 0; b < d; ++b) (*hess)(ch[a], ch[b]) -= g1 * Sl_[i](t.coord, std::max(a, b));
      }
    }
  }
  return value;
}

// sum_k w_k W_k(p_k(x)) with its x-gradient and x-x Hessian added into
// entries 0..nx-1 of grad/hess. Needs kinematics(x) first.
double Model::add_wells(const Eigen::VectorXd& w, const std::vector<Hold>& holds, double sigma,
                        Eigen::VectorXd* grad, Eigen::MatrixXd* hess, HessKind kind) const {
  const int n = nlinks();
  double value = 0.0;
  for (int k = 0; k < ntips(); ++k) {
    const std::vector<int>& ch = chain_[k];
    const Eigen::Matrix2Xd& S = S_[k];
    const int d = static_cast<int>(ch.size());
    const Eigen::Vector2d pk = q0_ + S.col(0);
    Eigen::Vector2d g;
    Eigen::Matrix2d HW;
    value += w[k] * well(k, pk.x(), pk.y(), holds, sigma, (grad || hess) ? &g : nullptr,
                         hess ? &HW : nullptr);
    if (!grad && !hess) continue;

    // Tip k's Jacobian restricted to its nonzero columns: chain links, q0x, q0y.
    const int m = d + 2;
    for (int a = 0; a < d; ++a) Jk_.col(a) << -S(1, a), S(0, a);
    Jk_.col(d) << 1.0, 0.0;
    Jk_.col(d + 1) << 0.0, 1.0;
    auto idx = [&](int a) { return a < d ? ch[a] : n + (a - d); };

    if (grad)
      for (int a = 0; a < m; ++a) (*grad)[idx(a)] += w[k] * g.dot(Jk_.col(a));
    if (hess) {
      // First-order part J' H_W J (H_W made PSD for the tip-space variant).
      const Eigen::Matrix2d Hs = w[k] * (kind == HessKind::TipSpace ? psd(HW) : HW);
      HJ_.leftCols(m).noalias() = Hs * Jk_.leftCols(m);
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b) (*hess)(idx(a), idx(b)) += Jk_.col(a).dot(HJ_.col(b));
      // Second-order kinematic part gW . d2p/dx2, d2p/dphi_a dphi_b = -S_max(a,b).
      if (kind == HessKind::Exact) {
        const Eigen::Vector2d gw = w[k] * g;
        for (int a = 0; a < d; ++a)
          for (int b = 0; b < d; ++b) (*hess)(ch[a], ch[b]) -= gw.dot(S.col(std::max(a, b)));
      }
    }
  }
  return value;
}

double Model::stage(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Params& p,
                    const std::vector<Hold>& holds, Eigen::VectorXd* grad,
                    Eigen::MatrixXd* hess, HessKind kind) const {
  const int n = nlinks(), T = ntips(), nxx = nx(), nz = nx() + nu();
  require(u.size() == nu(), "u has the wrong size");
  require(p.qh.size() == T + 1 && p.sh.size() == T + 1, "qh/sh must have ntips+1 entries");
  require(p.sm.size() == T, "sm must have ntips entries");
  require(p.su.size() == nu(), "su must have nu entries");
  kinematics(x);
  if (grad) zero_vector(*grad, nz);
  if (hess) zero_matrix(*hess, nz);

  double L = add_wells(p.sm, holds, p.sigma, grad, hess, kind);
  L += add_boundary(p, grad, hess, kind);
  L += add_pose(x, p, grad, hess);

  // Speed reward -c_k v_k,y, c_k = Sh_k Qh_k, v_k,y = sum_a S_a.x u_{c_a} + u_{q0y}
  // (row y of the Jacobian is perp(S_a).y = S_a.x, and 1 for q0y). With
  // E_a = sum_m S_max(a,m) u_{c_m}:
  //   dL/dphi_ca            = -c (d2p_y/dx2 u)_ca   = c E_a.y
  //   d2L/dphi_ca dphi_cb   = -c (d3p_y/dx3 . u)    = c E_max(a,b).x
  //   d2L/dphi_ca du_cb     = -c d2p_y/dphi_ca dphi_cb = c S_max(a,b).y
  for (int k = 0; k < T; ++k) {
    const double c = p.sh[k] * p.qh[k];
    if (c == 0.0) continue;
    const std::vector<int>& ch = chain_[k];
    const Eigen::Matrix2Xd& S = S_[k];
    const int d = static_cast<int>(ch.size());
    double v = u[n + 1];
    for (int a = 0; a < d; ++a) v += S(0, a) * u[ch[a]];
    L -= c * v;
    if (!grad && !hess) continue;

    // E_a = S_a * sum_{m<=a} u_{c_m} + sum_{m>a} S_m u_{c_m}
    double U = 0.0;
    for (int a = 0; a < d; ++a) {
      U += u[ch[a]];
      E_.col(a) = U * S.col(a);
    }
    Eigen::Vector2d tail = Eigen::Vector2d::Zero();
    for (int a = d - 1; a >= 0; --a) {
      E_.col(a) += tail;
      tail += u[ch[a]] * S.col(a);
    }

    if (grad) {
      for (int a = 0; a < d; ++a) {
        (*grad)[ch[a]] += c * E_(1, a);
        (*grad)[nxx + ch[a]] -= c * S(0, a);
      }
      (*grad)[nxx + n + 1] -= c;
    }
    if (hess && kind == HessKind::Exact) {
      for (int a = 0; a < d; ++a)
        for (int b = 0; b < d; ++b) {
          const int M = std::max(a, b);
          (*hess)(ch[a], ch[b]) += c * E_(0, M);
          (*hess)(ch[a], nxx + ch[b]) += c * S(1, M);
          (*hess)(nxx + ch[b], ch[a]) += c * S(1, M);
        }
    }
  }

  // Waist speed reward -c_w u_{q0y}: linear in u, no curvature.
  const double cw = p.sh[T] * p.qh[T];
  L -= cw * u[nxx - 1];
  if (grad) (*grad)[nz - 1] -= cw;

  // Input penalty sum Su_i u_i^2.
  for (int i = 0; i < nu(); ++i) {
    L += p.su[i] * u[i] * u[i];
    if (grad) (*grad)[nxx + i] += 2.0 * p.su[i] * u[i];
    if (hess) (*hess)(nxx + i, nxx + i) += 2.0 * p.su[i];
  }
  return L;
}

double Model::terminal(const Eigen::VectorXd& x, const Params& p, const std::vector<Hold>& holds,
                       Eigen::VectorXd* grad, Eigen::MatrixXd* hess, HessKind kind) const {
  require(p.smf.size() == ntips(), "smf must have ntips entries");
  kinematics(x);
  if (grad) zero_vector(*grad, nx());
  if (hess) zero_matrix(*hess, nx());
  return add_wells(p.smf, holds, p.sigma, grad, hess, kind) + add_boundary(p, grad, hess, kind) +
         add_pose(x, p, grad, hess);
}

double Model::add_pose(const Eigen::VectorXd& x, const Params& p, Eigen::VectorXd* grad,
                       Eigen::MatrixXd* hess) const {
  if (p.pose_weight == 0.0) return 0.0;
  const int nq = nlinks() + 2;
  require(p.pose.size() == nq, "pose must have nlinks + 2 entries");
  double value = 0.0;
  for (int i = 0; i < nq; ++i) {
    const double d = x[i] - p.pose[i];
    value += p.pose_weight * d * d;
    if (grad) (*grad)[i] += 2.0 * p.pose_weight * d;
    if (hess) (*hess)(i, i) += 2.0 * p.pose_weight;
  }
  return value;
}

double Model::stage_cost(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Params& p,
                         const std::vector<Hold>& holds, Eigen::VectorXd* grad,
                         Eigen::MatrixXd* hess) const {
  return stage(x, u, p, holds, grad, hess, HessKind::Exact);
}

double Model::stage_cost_tipspace(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                  const Params& p, const std::vector<Hold>& holds,
                                  Eigen::VectorXd* grad, Eigen::MatrixXd* hess) const {
  return stage(x, u, p, holds, grad, hess, HessKind::TipSpace);
}

double Model::terminal_cost(const Eigen::VectorXd& x, const Params& p,
                            const std::vector<Hold>& holds, Eigen::VectorXd* grad,
                            Eigen::MatrixXd* hess) const {
  return terminal(x, p, holds, grad, hess, HessKind::Exact);
}

double Model::terminal_cost_tipspace(const Eigen::VectorXd& x, const Params& p,
                                     const std::vector<Hold>& holds, Eigen::VectorXd* grad,
                                     Eigen::MatrixXd* hess) const {
  return terminal(x, p, holds, grad, hess, HessKind::TipSpace);
}

void Model::hamiltonian_grad(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                             const Eigen::VectorXd& lambda, const Params& p,
                             const std::vector<Hold>& holds, Eigen::VectorXd& Hx,
                             Eigen::VectorXd& Hu) const {
  require(lambda.size() == nx(), "lambda has the wrong size");
  stage(x, u, p, holds, &gz_, nullptr, HessKind::Exact);
  if (Hx.size() != nx()) Hx.resize(nx());
  if (Hu.size() != nu()) Hu.resize(nu());
  Hx = gz_.head(nx());
  Hu = gz_.tail(nu()) + lambda;  // d(lambda' u)/du = lambda
}

}  // namespace climbref
