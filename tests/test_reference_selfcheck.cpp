// Self-check of the hand-written reference model (tests/reference): its
// analytic derivatives against central differences of its own values, and a
// few values computed by hand from the spec's section 2 table.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "reference_model.h"

using climbref::Hold;
using climbref::Model;
using climbref::Params;
using climbref::Tree;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

const double kPi = 3.14159265358979323846;

struct Rng {
  std::mt19937 gen;
  explicit Rng(unsigned seed) : gen(seed) {}
  double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  unsigned bits(int n) { return std::uniform_int_distribution<unsigned>(0, (1u << n) - 1)(gen); }
};

// |a - b|_inf / max(1, |b|_inf): b is the finite-difference side.
double rel_err(const MatrixXd& a, const MatrixXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1.0, b.lpNorm<Eigen::Infinity>());
}

VectorXd fd_grad(const std::function<double(const VectorXd&)>& f, const VectorXd& z, double h) {
  VectorXd g(z.size());
  for (int i = 0; i < z.size(); ++i) {
    VectorXd zp = z, zm = z;
    zp[i] += h;
    zm[i] -= h;
    g[i] = (f(zp) - f(zm)) / (2 * h);
  }
  return g;
}

// Jacobian of a vector function, column i = d f / d z_i.
MatrixXd fd_jac(const std::function<VectorXd(const VectorXd&)>& f, const VectorXd& z, double h) {
  const int m = static_cast<int>(f(z).size());
  MatrixXd J(m, z.size());
  for (int i = 0; i < z.size(); ++i) {
    VectorXd zp = z, zm = z;
    zp[i] += h;
    zm[i] -= h;
    J.col(i) = (f(zp) - f(zm)) / (2 * h);
  }
  return J;
}

Tree quadruped_tree() {
  // 4 limbs of 2 links off the waist. Children get the low indices and the
  // parents the high ones, so nothing may assume parent < child.
  Tree t;
  t.parent = {4, 5, 6, 7, -1, -1, -1, -1};
  t.length = {0.25, 0.30, 0.35, 0.40, 0.20, 0.22, 0.24, 0.26};
  t.tip_link = {0, 1, 2, 3};
  return t;
}

VectorXd quadruped_nominal_x() {
  VectorXd x(10);
  x << -0.5, 0.4, 0.5, -0.4, 0.6, 2.5, -0.8, -2.3, 0.1, 1.0;
  return x;
}

struct Case {
  VectorXd x, u, lambda;
  Params p;
  std::vector<Hold> holds;
};

// Random state near x0, holds near its tips (some masks not all-ones, a few
// far holds), random positive weights and signed Qh.
Case random_case(const Model& m, const VectorXd& x0, Rng& rng) {
  const int T = m.ntips(), nx = m.nx(), n = m.nlinks();
  Case c;
  c.x = x0;
  for (int i = 0; i < n; ++i) c.x[i] += rng.uni(-0.3, 0.3);
  c.x[n] += rng.uni(-0.1, 0.1);
  c.x[n + 1] += rng.uni(-0.1, 0.1);
  c.u = VectorXd::NullaryExpr(nx, [&] { return rng.uni(-2, 2); });
  c.lambda = VectorXd::NullaryExpr(nx, [&] { return rng.uni(-3, 3); });

  VectorXd tips;
  m.tips(c.x, tips);
  const unsigned all = (1u << T) - 1;
  for (int k = 0; k < T; ++k)
    for (int j = 0; j < 2; ++j) {
      const unsigned mask = rng.uni(0, 1) < 0.5 ? all : (rng.bits(T) | (1u << k));
      c.holds.push_back({tips[2 * k] + rng.uni(-0.08, 0.08), tips[2 * k + 1] + rng.uni(-0.08, 0.08),
                         rng.uni(0.3, 1.0), mask});
    }
  for (int j = 0; j < 3; ++j)
    c.holds.push_back({rng.uni(-0.8, 0.8), rng.uni(0, 4), rng.uni(0.3, 1.0), rng.bits(T)});

  auto pos = [&](int size) { return VectorXd::NullaryExpr(size, [&] { return rng.uni(0.5, 3); }); };
  c.p.qh = VectorXd::NullaryExpr(T + 1, [&] { return rng.uni(-1, 2); });
  c.p.sh = pos(T + 1);
  c.p.sm = pos(T);
  c.p.smf = pos(T);
  c.p.su = pos(nx);
  c.p.sigma = 100;
  // The boundary: through the body (points below the floor, beyond the edges) or,
  // half the time, within a few eps of one joint point (the curved part of h).
  VectorXd pts;
  m.link_points(c.x, pts);
  auto near_point = [&](int coord) {
    const int i = std::uniform_int_distribution<int>(0, n)(rng.gen);
    return pts[2 * i + coord] + rng.uni(-3, 3) * c.p.eps;
  };
  c.p.floor = rng.uni(1, 100);
  c.p.floor_y = rng.uni(0, 1) < 0.5 ? near_point(1) : rng.uni(-0.1, 0.5);
  c.p.wall_xmin = rng.uni(0, 1) < 0.5 ? near_point(0) : rng.uni(-0.5, 0.0);
  c.p.wall_xmax = rng.uni(0, 1) < 0.5 ? near_point(0) : rng.uni(0.0, 0.5);
  return c;
}

double min_eig(const MatrixXd& H) {
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(H).eigenvalues().minCoeff();
}

// Derivative checks shared by both trees.
void check_derivatives(const Model& m, const VectorXd& x0, unsigned seed, int samples) {
  Rng rng(seed);
  const int nx = m.nx(), nu = m.nu();
  double worst_kin = 0, worst_g = 0, worst_h = 0, worst_tg = 0, worst_th = 0;
  for (int s = 0; s < samples; ++s) {
    const Case c = random_case(m, x0, rng);
    const Params& p = c.p;
    const auto& holds = c.holds;

    // Kinematics: J vs FD of tips, tip Hessians vs FD of J, joint-point Jacobian vs FD.
    MatrixXd J;
    m.tips_jacobian(c.x, J);
    const MatrixXd Jfd = fd_jac([&](const VectorXd& x) { VectorXd t; m.tips(x, t); return t; },
                                c.x, 1e-6);
    worst_kin = std::max(worst_kin, rel_err(J, Jfd));
    MatrixXd Jp;
    m.link_points_jacobian(c.x, Jp);
    worst_kin = std::max(worst_kin, rel_err(Jp, fd_jac([&](const VectorXd& x) { VectorXd q; m.link_points(x, q); return q; },
                                                       c.x, 1e-6)));
    std::vector<MatrixXd> H;
    m.tip_hessians(c.x, H);
    ASSERT_EQ(static_cast<int>(H.size()), 2 * m.ntips());
    for (int r = 0; r < 2 * m.ntips(); ++r) {
      const MatrixXd Hfd = fd_jac(
          [&](const VectorXd& x) { MatrixXd Jx; m.tips_jacobian(x, Jx); return VectorXd(Jx.row(r).transpose()); },
          c.x, 1e-5);
      worst_kin = std::max(worst_kin, rel_err(H[r], Hfd));
    }

    // Stage cost over z = [x; u].
    VectorXd z(nx + nu);
    z << c.x, c.u;
    auto L = [&](const VectorXd& zz) {
      return m.stage_cost(zz.head(nx), zz.tail(nu), p, holds, nullptr, nullptr);
    };
    auto gradL = [&](const VectorXd& zz) {
      VectorXd g;
      m.stage_cost(zz.head(nx), zz.tail(nu), p, holds, &g, nullptr);
      return g;
    };
    VectorXd g;
    MatrixXd Hs;
    const double v = m.stage_cost(c.x, c.u, p, holds, &g, &Hs);
    EXPECT_DOUBLE_EQ(v, L(z));
    worst_g = std::max(worst_g, rel_err(g, fd_grad(L, z, 1e-6)));
    worst_h = std::max(worst_h, rel_err(Hs, fd_jac(gradL, z, 1e-5)));
    EXPECT_LT((Hs - Hs.transpose()).lpNorm<Eigen::Infinity>(), 1e-12);

    // Terminal cost over x.
    auto Phi = [&](const VectorXd& x) { return m.terminal_cost(x, p, holds, nullptr, nullptr); };
    auto gradPhi = [&](const VectorXd& x) {
      VectorXd gx;
      m.terminal_cost(x, p, holds, &gx, nullptr);
      return gx;
    };
    VectorXd gt;
    MatrixXd Ht;
    const double vt = m.terminal_cost(c.x, p, holds, &gt, &Ht);
    EXPECT_DOUBLE_EQ(vt, Phi(c.x));
    worst_tg = std::max(worst_tg, rel_err(gt, fd_grad(Phi, c.x, 1e-6)));
    worst_th = std::max(worst_th, rel_err(Ht, fd_jac(gradPhi, c.x, 1e-5)));

    // Hamiltonian gradient = stage gradient plus lambda on the u part.
    VectorXd Hx, Hu;
    m.hamiltonian_grad(c.x, c.u, c.lambda, p, holds, Hx, Hu);
    EXPECT_LT((Hx - g.head(nx)).lpNorm<Eigen::Infinity>(), 1e-14);
    EXPECT_LT((Hu - g.tail(nu) - c.lambda).lpNorm<Eigen::Infinity>(), 1e-14);
  }
  EXPECT_LT(worst_kin, 1e-6);
  EXPECT_LT(worst_g, 1e-6);
  EXPECT_LT(worst_h, 1e-4);
  EXPECT_LT(worst_tg, 1e-6);
  EXPECT_LT(worst_th, 1e-4);
}

// Tip-space checks: same value and gradient as the exact variant, PSD,
// exactly the documented structure.
void check_tipspace(const Model& m, const VectorXd& x0, unsigned seed, int samples) {
  Rng rng(seed);
  const int nx = m.nx(), nu = m.nu(), T = m.ntips();
  for (int s = 0; s < samples; ++s) {
    const Case c = random_case(m, x0, rng);
    VectorXd g, gts;
    MatrixXd H, Hts;
    const double v = m.stage_cost(c.x, c.u, c.p, c.holds, &g, &H);
    const double vts = m.stage_cost_tipspace(c.x, c.u, c.p, c.holds, &gts, &Hts);
    EXPECT_EQ(v, vts);
    EXPECT_EQ((g - gts).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_GT(min_eig(Hts), -1e-10 * std::max(1.0, Hts.lpNorm<Eigen::Infinity>()));

    // Built independently from the public pieces: sum_k Sm_k J_k' PSD(H_Wk) J_k,
    // plus floor max(h'', 0) r' r for every boundary term of every joint point.
    MatrixXd J, Jp;
    VectorXd tips, pts;
    m.tips_jacobian(c.x, J);
    m.tips(c.x, tips);
    m.link_points(c.x, pts);
    m.link_points_jacobian(c.x, Jp);
    MatrixXd Hb = MatrixXd::Zero(nx, nx);
    for (int i = 0; i < pts.size(); i += 2) {
      const double d[3] = {pts[i + 1] - c.p.floor_y, pts[i] - c.p.wall_xmin, c.p.wall_xmax - pts[i]};
      const int row[3] = {i + 1, i, i};
      for (int t = 0; t < 3; ++t) {
        double h2;
        Model::boundary_h(d[t], c.p.eps, nullptr, &h2);
        Hb += c.p.floor * std::max(h2, 0.0) * Jp.row(row[t]).transpose() * Jp.row(row[t]);
      }
    }
    MatrixXd Hxx = Hb, Hxx_f = Hb;
    for (int k = 0; k < T; ++k) {
      Eigen::Vector2d gw;
      Eigen::Matrix2d hw;
      Model::well(k, tips[2 * k], tips[2 * k + 1], c.holds, c.p.sigma, &gw, &hw);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(hw);
      const Eigen::Matrix2d hp = es.eigenvectors() *
                                 es.eigenvalues().cwiseMax(0.0).asDiagonal() *
                                 es.eigenvectors().transpose();
      const MatrixXd Jk = J.middleRows(2 * k, 2);
      Hxx += c.p.sm[k] * Jk.transpose() * hp * Jk;
      Hxx_f += c.p.smf[k] * Jk.transpose() * hp * Jk;
    }
    const double scale = std::max(1.0, Hxx.lpNorm<Eigen::Infinity>());
    EXPECT_LT((Hts.topLeftCorner(nx, nx) - Hxx).lpNorm<Eigen::Infinity>() / scale, 1e-12);
    EXPECT_EQ(Hts.topRightCorner(nx, nu).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_EQ(Hts.bottomLeftCorner(nu, nx).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_EQ((Hts.bottomRightCorner(nu, nu) - MatrixXd(2 * c.p.su.asDiagonal()))
                  .lpNorm<Eigen::Infinity>(), 0.0);

    VectorXd gt, gtts;
    MatrixXd Ht, Htts;
    EXPECT_EQ(m.terminal_cost(c.x, c.p, c.holds, &gt, &Ht),
              m.terminal_cost_tipspace(c.x, c.p, c.holds, &gtts, &Htts));
    EXPECT_EQ((gt - gtts).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_LT((Htts - Hxx_f).lpNorm<Eigen::Infinity>() / std::max(1.0, Hxx_f.lpNorm<Eigen::Infinity>()),
              1e-12);
    EXPECT_GT(min_eig(Htts), -1e-10 * std::max(1.0, Htts.lpNorm<Eigen::Infinity>()));
  }
}

// Each tip sees one hold exactly at itself and Qh = 0: then gW = 0 (no
// second-order kinematic term), H_W = 4 sigma s (1-s) I is PSD and there is
// no speed term, so the exact and tip-space Hessians must agree.
void check_tipspace_equals_exact_on_holds(const Model& m, const VectorXd& x0, unsigned seed) {
  Rng rng(seed);
  for (int s = 0; s < 20; ++s) {
    Case c = random_case(m, x0, rng);
    VectorXd tips;
    m.tips(c.x, tips);
    c.holds.clear();
    for (int k = 0; k < m.ntips(); ++k)
      c.holds.push_back({tips[2 * k], tips[2 * k + 1], rng.uni(0.3, 0.95), 1u << k});
    c.p.qh.setZero();
    c.p.floor = 0.0;  // h' != 0 on a boundary term gives the exact Hessian a second-order part
    VectorXd g, gts;
    MatrixXd H, Hts;
    m.stage_cost(c.x, c.u, c.p, c.holds, &g, &H);
    m.stage_cost_tipspace(c.x, c.u, c.p, c.holds, &gts, &Hts);
    EXPECT_LT(g.head(m.nx()).lpNorm<Eigen::Infinity>(), 1e-12);  // every tip at its well bottom
    EXPECT_LT(rel_err(Hts, H), 1e-12);
    MatrixXd Ht, Htts;
    m.terminal_cost(c.x, c.p, c.holds, nullptr, &Ht);
    m.terminal_cost_tipspace(c.x, c.p, c.holds, nullptr, &Htts);
    EXPECT_LT(rel_err(Htts, Ht), 1e-12);
  }
}

}  // namespace

TEST(ReferencePatent10, TreeMatchesSpecTable) {
  const Tree t = climbref::patent10_tree();
  EXPECT_EQ(t.nlinks(), 10);
  EXPECT_EQ(t.ntips(), 4);
  EXPECT_EQ(t.nx(), 12);
  EXPECT_EQ(t.nu(), 12);
  const Model m(t);
  EXPECT_EQ(m.chain(0), (std::vector<int>{0, 1, 2}));  // L1 L2 L3
  EXPECT_EQ(m.chain(1), (std::vector<int>{0, 3, 4}));  // L1 L4 L5
  EXPECT_EQ(m.chain(2), (std::vector<int>{5, 6, 7}));  // L6 L7 L8
  EXPECT_EQ(m.chain(3), (std::vector<int>{5, 8, 9}));  // L6 L9 L10
}

TEST(ReferencePatent10, NominalTipsByHand) {
  const Model m(climbref::patent10_tree());
  VectorXd p;
  m.tips(climbref::patent10_nominal_x(), p);
  ASSERT_EQ(p.size(), 8);
  // Torso L1 straight up (a1 = pi/2) to (0, 1.25); arms at a = pi/4 and
  // 3pi/4 then forearms straight up (a3 = a5 = pi/2).
  const double r = 0.3 / std::sqrt(2.0);
  const double hand_y = 0.9 + 0.35 + r + 0.3;
  // Pelvis L6 straight down (a6 = -pi/2) to (0, 0.8); thighs at -pi/2 +- 0.4,
  // shanks straight down again (a8 = a10 = -pi/2).
  const double foot_x = 0.4 * std::sin(0.4);
  const double foot_y = 0.9 - 0.1 - 0.4 * std::cos(0.4) - 0.4;
  const double expect[8] = {r, hand_y, -r, hand_y, foot_x, foot_y, -foot_x, foot_y};
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(p[i], expect[i], 1e-14) << "entry " << i;
}

TEST(ReferencePatent10, NominalJacobianByHand) {
  const Model m(climbref::patent10_tree());
  MatrixXd J;
  m.tips_jacobian(climbref::patent10_nominal_x(), J);
  ASSERT_EQ(J.rows(), 8);
  ASSERT_EQ(J.cols(), 12);
  const double r = 0.3 / std::sqrt(2.0);
  // Right hand: phi3 turns the 0.3 m vertical forearm: perp((0, 0.3)) = (-0.3, 0).
  EXPECT_NEAR(J(0, 2), -0.3, 1e-14);
  EXPECT_NEAR(J(1, 2), 0.0, 1e-14);
  // phi1 turns the whole arm about the waist: perp(S) with S = (r, 0.65 + r).
  EXPECT_NEAR(J(0, 0), -(0.65 + r), 1e-14);
  EXPECT_NEAR(J(1, 0), r, 1e-14);
  // Legs and the other arm do not move the right hand; the waist translates every tip.
  for (int j : {3, 4, 5, 6, 7, 8, 9}) EXPECT_EQ(J.col(j).head(2).norm(), 0.0);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ((J.block(2 * k, 10, 2, 2) - Eigen::Matrix2d::Identity()).norm(), 0.0);
}

TEST(ReferenceWell, KnownValues) {
  const double s = 0.8, sigma = 100;
  std::vector<Hold> holds = {{0.3, 1.2, s, 0x1u}};
  Eigen::Vector2d g;
  Eigen::Matrix2d H;
  // At the hold: r = 1 - s, gradient 0, Hessian 2 r d2r = 4 sigma s (1 - s) I.
  EXPECT_NEAR(Model::well(0, 0.3, 1.2, holds, sigma, &g, &H), (1 - s) * (1 - s), 1e-15);
  EXPECT_EQ(g.norm(), 0.0);
  EXPECT_NEAR((H - 4 * sigma * s * (1 - s) * Eigen::Matrix2d::Identity()).norm(), 0.0, 1e-12);
  // Tip 1 does not see the hold (mask bit 1 clear): no terms at all.
  EXPECT_EQ(Model::well(1, 0.3, 1.2, holds, sigma, &g, &H), 0.0);
  EXPECT_EQ(g.norm() + H.norm(), 0.0);
  // d^2 = 0.01 -> D = 2, r = 1 - s/2.
  EXPECT_NEAR(Model::well(0, 0.4, 1.2, holds, sigma, nullptr, nullptr), (1 - s / 2) * (1 - s / 2),
              1e-15);
  // Sum over holds: a second hold at d^2 = 0.04 (D = 5) adds (1 - s/5)^2.
  holds.push_back({0.3, 1.0, s, 0x3u});
  EXPECT_NEAR(Model::well(0, 0.3, 1.2, holds, sigma, nullptr, nullptr),
              (1 - s) * (1 - s) + (1 - s / 5) * (1 - s / 5), 1e-15);
}

TEST(ReferenceWell, DerivativesVsFiniteDifferences) {
  Rng rng(7);
  std::vector<Hold> holds;
  for (int j = 0; j < 6; ++j) holds.push_back({rng.uni(-0.2, 0.2), rng.uni(-0.2, 0.2), rng.uni(0.3, 1), rng.bits(2)});
  double worst_g = 0, worst_h = 0;
  for (int s = 0; s < 300; ++s) {
    const int k = s % 2;
    const VectorXd p0 = VectorXd::NullaryExpr(2, [&] { return rng.uni(-0.25, 0.25); });
    auto W = [&](const VectorXd& q) { return Model::well(k, q[0], q[1], holds, 100, nullptr, nullptr); };
    auto G = [&](const VectorXd& q) {
      Eigen::Vector2d g;
      Model::well(k, q[0], q[1], holds, 100, &g, nullptr);
      return VectorXd(g);
    };
    Eigen::Vector2d g;
    Eigen::Matrix2d H;
    EXPECT_EQ(Model::well(k, p0[0], p0[1], holds, 100, &g, &H), W(p0));
    worst_g = std::max(worst_g, rel_err(g, fd_grad(W, p0, 1e-6)));
    worst_h = std::max(worst_h, rel_err(H, fd_jac(G, p0, 1e-5)));
  }
  EXPECT_LT(worst_g, 1e-6);
  EXPECT_LT(worst_h, 1e-4);
}

TEST(ReferencePatent10, DerivativesVsFiniteDifferences) {
  check_derivatives(Model(climbref::patent10_tree()), climbref::patent10_nominal_x(), 1, 300);
}

TEST(ReferencePatent10, TipSpaceHessian) {
  check_tipspace(Model(climbref::patent10_tree()), climbref::patent10_nominal_x(), 2, 200);
}

TEST(ReferencePatent10, TipSpaceEqualsExactWithTipsOnHoldsAndNoSpeedTerm) {
  check_tipspace_equals_exact_on_holds(Model(climbref::patent10_tree()),
                                       climbref::patent10_nominal_x(), 3);
}

TEST(ReferencePatent10, ExactHessianIsIndefiniteSomewhere) {
  // Sanity: the exact Hessian must not be PSD in general, else the tip-space
  // checks above would prove nothing about it.
  const Model m(climbref::patent10_tree());
  Rng rng(4);
  bool found = false;
  for (int s = 0; s < 50 && !found; ++s) {
    const Case c = random_case(m, climbref::patent10_nominal_x(), rng);
    MatrixXd H;
    m.stage_cost(c.x, c.u, c.p, c.holds, nullptr, &H);
    found = min_eig(H) < -1e-6;
  }
  EXPECT_TRUE(found);
}

TEST(ReferenceQuadruped, NothingIsPatent10Specific) {
  const Model m(quadruped_tree());
  EXPECT_EQ(m.nx(), 10);
  EXPECT_EQ(m.chain(0), (std::vector<int>{4, 0}));
  EXPECT_EQ(m.chain(3), (std::vector<int>{7, 3}));
  // Known pose: every upper link straight down, every lower link straight on.
  VectorXd x = VectorXd::Zero(10);
  for (int j = 4; j < 8; ++j) x[j] = -kPi / 2;
  x[8] = 0.1;
  x[9] = 1.0;
  VectorXd p;
  m.tips(x, p);
  const double len_up[4] = {0.20, 0.22, 0.24, 0.26}, len_low[4] = {0.25, 0.30, 0.35, 0.40};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(p[2 * k], 0.1, 1e-14);
    EXPECT_NEAR(p[2 * k + 1], 1.0 - len_up[k] - len_low[k], 1e-14);
  }
  // Lower link of limb 2 bent by +pi/2: it then points along +x.
  x[2] = kPi / 2;
  m.tips(x, p);
  EXPECT_NEAR(p[4], 0.1 + 0.35, 1e-14);
  EXPECT_NEAR(p[5], 1.0 - 0.24, 1e-14);

  check_derivatives(m, quadruped_nominal_x(), 5, 100);
  check_tipspace(m, quadruped_nominal_x(), 6, 50);
  check_tipspace_equals_exact_on_holds(m, quadruped_nominal_x(), 7);
}

TEST(ReferenceModel, RejectsBadTrees) {
  Tree cyc;
  cyc.parent = {1, 2, 0};
  cyc.length = {1, 1, 1};
  cyc.tip_link = {0};
  EXPECT_THROW(Model{cyc}, std::invalid_argument);
  Tree bad = climbref::patent10_tree();
  bad.length.pop_back();
  EXPECT_THROW(Model{bad}, std::invalid_argument);
  bad = climbref::patent10_tree();
  bad.tip_link.push_back(10);
  EXPECT_THROW(Model{bad}, std::invalid_argument);
  bad = climbref::patent10_tree();
  bad.parent[3] = 10;
  EXPECT_THROW(Model{bad}, std::invalid_argument);
}

TEST(ReferenceModel, RejectsWrongSizes) {
  const Model m(climbref::patent10_tree());
  Rng rng(8);
  Case c = random_case(m, climbref::patent10_nominal_x(), rng);
  EXPECT_THROW(m.stage_cost(c.x.head(11), c.u, c.p, c.holds, nullptr, nullptr), std::invalid_argument);
  c.p.qh.resize(4);
  EXPECT_THROW(m.stage_cost(c.x, c.u, c.p, c.holds, nullptr, nullptr), std::invalid_argument);
}

// Compile everything with -DEIGEN_RUNTIME_NO_MALLOC to run this: Eigen then
// aborts on any heap allocation while it is disallowed.
TEST(ReferenceModel, NoEigenHeapAllocationWithPresizedOutputs) {
#ifndef EIGEN_RUNTIME_NO_MALLOC
  GTEST_SKIP() << "build with -DEIGEN_RUNTIME_NO_MALLOC";
#else
  const Model m(climbref::patent10_tree());
  Rng rng(9);
  const Case c = random_case(m, climbref::patent10_nominal_x(), rng);
  VectorXd p, g, gt, Hx, Hu;
  MatrixXd J, H, Ht;
  std::vector<MatrixXd> TH;
  auto run = [&] {
    m.tips(c.x, p);
    m.tips_jacobian(c.x, J);
    m.tip_hessians(c.x, TH);
    m.stage_cost(c.x, c.u, c.p, c.holds, &g, &H);
    m.stage_cost_tipspace(c.x, c.u, c.p, c.holds, &g, &H);
    m.terminal_cost(c.x, c.p, c.holds, &gt, &Ht);
    m.terminal_cost_tipspace(c.x, c.p, c.holds, &gt, &Ht);
    m.hamiltonian_grad(c.x, c.u, c.lambda, c.p, c.holds, Hx, Hu);
  };
  run();  // sizes the outputs
  Eigen::internal::set_is_malloc_allowed(false);
  run();
  Eigen::internal::set_is_malloc_allowed(true);
  SUCCEED();
#endif
}

// h(d) = ((d - sqrt(d^2 + eps^2)) / 2)^2 at and away from the boundary, by hand.
TEST(ReferenceBoundary, KnownValues) {
  const double eps = 1e-3;
  double h1, h2;
  EXPECT_NEAR(Model::boundary_h(0.0, eps, &h1, &h2), eps * eps / 4, 1e-20);
  EXPECT_NEAR(h1, -eps / 2, 1e-15);
  EXPECT_NEAR(h2, 1.0, 1e-12);
  // Far below: d^2, 2d, 2 (to eps^2 / d^2).
  EXPECT_NEAR(Model::boundary_h(-0.1, eps, &h1, &h2), 0.01, 1e-6);
  EXPECT_NEAR(h1, -0.2, 1e-5);
  EXPECT_NEAR(h2, 2.0, 1e-4);
  // Far above: eps^4 / (16 d^2) and -eps^4 / (8 d^3) (to O(eps^2 / d^2) and the
  // cancellation in d - sqrt(d^2 + eps^2)), nothing to speak of.
  const double far = std::pow(eps, 4) / (16 * 0.01);
  EXPECT_NEAR(Model::boundary_h(0.1, eps, &h1, &h2), far, 1e-4 * far);
  EXPECT_NEAR(h1, -far * 2 / 0.1, 1e-3 * far * 2 / 0.1);
  EXPECT_GT(h2, 0.0);
  // Its own derivatives, by central differences, across the boundary.
  for (double d = -5 * eps; d <= 5 * eps; d += eps / 4) {
    const double step = 1e-7;
    Model::boundary_h(d, eps, &h1, &h2);
    const double fd1 = (Model::boundary_h(d + step, eps, nullptr, nullptr) -
                        Model::boundary_h(d - step, eps, nullptr, nullptr)) / (2 * step);
    double g_p, g_m;
    Model::boundary_h(d + step, eps, &g_p, nullptr);
    Model::boundary_h(d - step, eps, &g_m, nullptr);
    EXPECT_NEAR(h1, fd1, 1e-9) << d;
    EXPECT_NEAR(h2, (g_p - g_m) / (2 * step), 1e-6) << d;
    EXPECT_GT(h2, 0.0) << d;
  }
}
