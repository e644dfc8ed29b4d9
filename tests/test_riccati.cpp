// Riccati recursion for the stage-wise QP, checked against a dense KKT solve, a closed-form
// scalar LQR, and detection of an indefinite reduced Hessian.
#include "solver/riccati.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using climb::solver::Riccati;

template <typename M>
M random_matrix(std::mt19937& gen) {
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  M m;
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) m(i, j) = dist(gen);
  return m;
}

template <int n>
Eigen::Matrix<double, n, n> random_spd(std::mt19937& gen, double floor) {
  const auto M = random_matrix<Eigen::Matrix<double, n, n>>(gen);
  return M * M.transpose() / n + floor * Eigen::Matrix<double, n, n>::Identity();
}

// Random strictly convex stage costs and random gradients / residuals; dynamics left to the caller.
template <int NX, int NU>
void fill_random_costs(Riccati<NX, NU>& rc, std::mt19937& gen) {
  const int N = rc.horizon();
  for (int k = 0; k < N; ++k) {
    const auto W = random_spd<NX + NU>(gen, 0.1);
    rc.Q[k] = W.template topLeftCorner<NX, NX>();
    rc.S[k] = W.template bottomLeftCorner<NU, NX>();
    rc.R[k] = W.template bottomRightCorner<NU, NU>();
    rc.q[k] = random_matrix<Eigen::Matrix<double, NX, 1>>(gen);
    rc.r[k] = random_matrix<Eigen::Matrix<double, NU, 1>>(gen);
    rc.b[k] = random_matrix<Eigen::Matrix<double, NX, 1>>(gen);
  }
  rc.Q[N] = random_spd<NX>(gen, 0.1);
  rc.q[N] = random_matrix<Eigen::Matrix<double, NX, 1>>(gen);
}

// Random stable-ish dynamics for the 4-state, 2-input problems: A near I/2, B scaled.
void fill_random_dynamics(Riccati<4, 2>& rc, std::mt19937& gen, double b_scale = 1.0) {
  for (int k = 0; k < rc.horizon(); ++k) {
    rc.A[k] = 0.5 * Eigen::Matrix4d::Identity() + 0.4 * random_matrix<Eigen::Matrix4d>(gen);
    rc.B[k] = b_scale * random_matrix<Eigen::Matrix<double, 4, 2>>(gen);
  }
}

struct DenseSolution {
  Eigen::VectorXd x, u, lambda;  // stacked dx_0..dx_N, du_0..du_{N-1}, lambda_0..lambda_N
};

// Builds and solves the full KKT system with dynamic matrices. Variables z = [dx_0..dx_N,
// du_0..du_{N-1}], constraints C z = d with block 0: -dx_0 = -dx0 and block k+1:
// A_k dx_k + B_k du_k - dx_{k+1} = -b_k, so that the KKT multipliers (H z + g + C' nu = 0)
// follow the header's convention for lambda.
template <int NX, int NU>
DenseSolution dense_kkt(const Riccati<NX, NU>& rc, const Eigen::Matrix<double, NX, 1>& dx0) {
  const int N = rc.horizon();
  const int nxs = NX * (N + 1), nz = nxs + NU * N, nc = NX * (N + 1);
  auto xi = [&](int k) { return NX * k; };
  auto ui = [&](int k) { return nxs + NU * k; };
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nz, nz), C = Eigen::MatrixXd::Zero(nc, nz);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nz), d = Eigen::VectorXd::Zero(nc);
  for (int k = 0; k < N; ++k) {
    H.block(xi(k), xi(k), NX, NX) = rc.Q[k];
    H.block(ui(k), ui(k), NU, NU) = rc.R[k];
    H.block(ui(k), xi(k), NU, NX) = rc.S[k];
    H.block(xi(k), ui(k), NX, NU) = rc.S[k].transpose();
    g.segment(xi(k), NX) = rc.q[k];
    g.segment(ui(k), NU) = rc.r[k];
    const int row = NX * (k + 1);
    C.block(row, xi(k), NX, NX) = rc.A[k];
    C.block(row, ui(k), NX, NU) = rc.B[k];
    C.block(row, xi(k + 1), NX, NX) = -Eigen::MatrixXd::Identity(NX, NX);
    d.segment(row, NX) = -rc.b[k];
  }
  H.block(xi(N), xi(N), NX, NX) = rc.Q[N];
  g.segment(xi(N), NX) = rc.q[N];
  C.block(0, 0, NX, NX) = -Eigen::MatrixXd::Identity(NX, NX);
  d.head(NX) = -dx0;

  Eigen::MatrixXd KKT = Eigen::MatrixXd::Zero(nz + nc, nz + nc);
  KKT.topLeftCorner(nz, nz) = H;
  KKT.topRightCorner(nz, nc) = C.transpose();
  KKT.bottomLeftCorner(nc, nz) = C;
  Eigen::VectorXd rhs(nz + nc);
  rhs << -g, d;
  const Eigen::VectorXd sol = KKT.fullPivLu().solve(rhs);
  EXPECT_LT((KKT * sol - rhs).norm(), 1e-10 * std::max(1.0, rhs.norm()));
  return {sol.head(nxs), sol.segment(nxs, NU * N), sol.tail(nc)};
}

template <int NX, int NU>
DenseSolution stacked(const Riccati<NX, NU>& rc) {
  const int N = rc.horizon();
  DenseSolution s{Eigen::VectorXd(NX * (N + 1)), Eigen::VectorXd(NU * N),
                  Eigen::VectorXd(NX * (N + 1))};
  for (int k = 0; k <= N; ++k) {
    s.x.segment(NX * k, NX) = rc.dx[k];
    s.lambda.segment(NX * k, NX) = rc.lambda[k];
  }
  for (int k = 0; k < N; ++k) s.u.segment(NU * k, NU) = rc.du[k];
  return s;
}

double rel_err(const Eigen::VectorXd& a, const Eigen::VectorXd& ref) {
  return (a - ref).norm() / std::max(1.0, ref.norm());
}

template <int NX, int NU>
void expect_matches_dense(Riccati<NX, NU>& rc, const Eigen::Matrix<double, NX, 1>& dx0) {
  ASSERT_TRUE(rc.solve(dx0));
  const DenseSolution ref = dense_kkt(rc, dx0);
  const DenseSolution got = stacked(rc);
  EXPECT_LT(rel_err(got.x, ref.x), 1e-9);
  EXPECT_LT(rel_err(got.u, ref.u), 1e-9);
  EXPECT_LT(rel_err(got.lambda, ref.lambda), 1e-9);
  // The problem is not trivial: the solution is far from zero.
  EXPECT_GT(ref.u.norm(), 1e-3);
  EXPECT_GT(ref.lambda.norm(), 1e-3);
}

TEST(Riccati, MatchesDenseKktRandomSmall) {
  std::mt19937 gen(12345);
  for (int trial = 0; trial < 5; ++trial) {
    Riccati<4, 2> rc(10);
    fill_random_costs(rc, gen);
    fill_random_dynamics(rc, gen);
    const Eigen::Vector4d dx0 =
        trial == 0 ? Eigen::Vector4d::Zero() : random_matrix<Eigen::Vector4d>(gen);
    SCOPED_TRACE(trial);
    expect_matches_dense(rc, dx0);
  }
}

// The climbing model's shape, A = I and B = h I: the general recursion against the
// dense KKT solve, and the kinematic variant (A and B assumed, never read) against it.
TEST(Riccati, MatchesDenseKktClimbingShape) {
  std::mt19937 gen(777);
  constexpr double h = 0.05;
  for (int trial = 0; trial < 3; ++trial) {
    Riccati<12, 12> rc(20);
    fill_random_costs(rc, gen);
    for (int k = 0; k < rc.horizon(); ++k) {
      rc.A[k].setIdentity();
      rc.B[k] = h * Eigen::Matrix<double, 12, 12>::Identity();
    }
    // Inputs copied member by member: a copy of the whole solver would copy its
    // never-computed LLT, whose status Eigen leaves uninitialised.
    Riccati<12, 12> kin(rc.horizon());
    kin.Q = rc.Q;
    kin.S = rc.S;
    kin.R = rc.R;
    kin.q = rc.q;
    kin.r = rc.r;
    kin.b = rc.b;
    kin.kinematic = true;
    kin.h = h;
    for (int k = 0; k < kin.horizon(); ++k) {  // must not be read
      kin.A[k].setConstant(std::nan(""));
      kin.B[k].setConstant(std::nan(""));
    }
    const Eigen::Matrix<double, 12, 1> dx0 = random_matrix<Eigen::Matrix<double, 12, 1>>(gen);
    SCOPED_TRACE(trial);
    expect_matches_dense(rc, dx0);
    ASSERT_TRUE(kin.solve(dx0));
    for (int k = 0; k < rc.horizon(); ++k) {
      EXPECT_LT((kin.du[k] - rc.du[k]).cwiseAbs().maxCoeff(), 1e-10 * (1 + rc.du[k].cwiseAbs().maxCoeff()));
      EXPECT_LT((kin.dx[k + 1] - rc.dx[k + 1]).cwiseAbs().maxCoeff(), 1e-10 * (1 + rc.dx[k + 1].cwiseAbs().maxCoeff()));
      EXPECT_LT((kin.lambda[k] - rc.lambda[k]).cwiseAbs().maxCoeff(), 1e-9 * (1 + rc.lambda[k].cwiseAbs().maxCoeff()));
    }
  }
}

// resolve(): new gradients on the kept factorisations equal a fresh solve with them
// (general recursion and the kinematic variant), and differ from the old solution.
TEST(Riccati, ResolveWithNewGradientsMatchesAFreshSolve) {
  std::mt19937 gen(4242);
  constexpr double h = 0.05;
  for (const bool kinematic : {false, true}) {
    Riccati<12, 12> rc(20);
    fill_random_costs(rc, gen);
    for (int k = 0; k < rc.horizon(); ++k) {
      rc.A[k].setIdentity();
      rc.B[k] = h * Eigen::Matrix<double, 12, 12>::Identity();
    }
    rc.kinematic = kinematic;
    rc.h = h;
    const Eigen::Matrix<double, 12, 1> dx0 = random_matrix<Eigen::Matrix<double, 12, 1>>(gen);
    ASSERT_TRUE(rc.solve(dx0));
    const auto old_du = rc.du;
    for (int k = 0; k <= rc.horizon(); ++k) {
      rc.q[k] = random_matrix<Eigen::Matrix<double, 12, 1>>(gen);
      if (k < rc.horizon()) rc.r[k] = random_matrix<Eigen::Matrix<double, 12, 1>>(gen);
    }
    rc.resolve(dx0);
    SCOPED_TRACE(kinematic);
    const DenseSolution ref = dense_kkt(rc, dx0);
    const DenseSolution got = stacked(rc);
    EXPECT_LT(rel_err(got.x, ref.x), 1e-9);
    EXPECT_LT(rel_err(got.u, ref.u), 1e-9);
    EXPECT_LT(rel_err(got.lambda, ref.lambda), 1e-9);
    EXPECT_GT((rc.du[0] - old_du[0]).norm(), 1e-3);
  }
}

TEST(Riccati, NonConvexRButPositiveReducedHessianStillSolves) {
  // R < 0 is fine as long as H = R + B'PB > 0; the dense KKT still agrees.
  std::mt19937 gen(4);
  Riccati<4, 2> rc(6);
  fill_random_costs(rc, gen);
  fill_random_dynamics(rc, gen);
  rc.S[rc.horizon() - 1].setZero();
  rc.R[rc.horizon() - 1] = -0.01 * Eigen::Matrix2d::Identity();
  expect_matches_dense(rc, random_matrix<Eigen::Vector4d>(gen));
}

TEST(Riccati, ScalarLqrGainMatchesDare) {
  const double a = 1.2, bb = 0.5, qq = 1.0, rr = 0.1;
  // DARE: P = q + a^2 P - (a b P)^2 / (r + b^2 P)  <=>  b^2 P^2 + (r - q b^2 - a^2 r) P - q r = 0.
  const double c1 = rr - qq * bb * bb - a * a * rr;
  const double Pinf = (-c1 + std::sqrt(c1 * c1 + 4 * bb * bb * qq * rr)) / (2 * bb * bb);
  const double Kinf = -a * bb * Pinf / (rr + bb * bb * Pinf);
  ASSERT_GT(Pinf, 0.0);
  ASSERT_LT(std::abs(a + bb * Kinf), 1.0);  // stabilising

  const int N = 200;
  Riccati<1, 1> rc(N);
  for (int k = 0; k < N; ++k) {
    rc.Q[k](0, 0) = qq;
    rc.R[k](0, 0) = rr;
    rc.A[k](0, 0) = a;
    rc.B[k](0, 0) = bb;
  }
  // Q_N = 0: the last gain is zero, the first has converged to the stationary one.
  Eigen::Matrix<double, 1, 1> x0;
  x0 << 2.0;
  ASSERT_TRUE(rc.solve(x0));
  EXPECT_NEAR(rc.K[N - 1](0, 0), 0.0, 1e-15);
  EXPECT_NEAR(rc.P[0](0, 0), Pinf, 1e-10 * Pinf);
  EXPECT_NEAR(rc.K[0](0, 0), Kinf, 1e-10 * std::abs(Kinf));
  EXPECT_NEAR(rc.du[0](0), Kinf * 2.0, 1e-9);
  EXPECT_NEAR(rc.lambda[0](0), Pinf * 2.0, 1e-9);
  // Optimal value 1/2 P x0^2 (b = 0, q = 0): check against the closed-loop cost.
  double cost = 0.0;
  for (int k = 0; k < N; ++k)
    cost += 0.5 * (qq * rc.dx[k](0) * rc.dx[k](0) + rr * rc.du[k](0) * rc.du[k](0));
  EXPECT_NEAR(cost, 0.5 * Pinf * 4.0, 1e-9);
}

TEST(Riccati, IndefiniteHessianDetected) {
  std::mt19937 gen(99);
  Riccati<4, 2> rc(10);
  fill_random_costs(rc, gen);
  fill_random_dynamics(rc, gen, 0.1);
  const Eigen::Vector4d dx0 = random_matrix<Eigen::Vector4d>(gen);
  ASSERT_TRUE(rc.solve(dx0));  // convex as generated

  // An interior stage with strongly negative curvature in du: H_5 is indefinite.
  rc.S[5].setZero();
  rc.R[5] << -5.0, 0.0, 0.0, 1.0;
  const Eigen::Vector4d sentinel = Eigen::Vector4d::Constant(42.0);
  for (auto& v : rc.dx) v = sentinel;
  for (auto& v : rc.lambda) v = sentinel;
  for (auto& v : rc.du) v = Eigen::Vector2d::Constant(42.0);
  EXPECT_FALSE(rc.solve(dx0));
  for (const auto& v : rc.dx) EXPECT_EQ(v, sentinel);
  for (const auto& v : rc.lambda) EXPECT_EQ(v, sentinel);
  for (const auto& v : rc.du) EXPECT_EQ(v, Eigen::Vector2d::Constant(42.0));

  // Negative definite in every direction at the first stage as well.
  Riccati<1, 1> tiny(1);
  tiny.R[0](0, 0) = -1.0;
  EXPECT_FALSE(tiny.solve(Eigen::Matrix<double, 1, 1>::Zero()));

  // Regularisation large enough makes the same problem solvable again, and it then matches
  // the dense solve of the regularised problem (R_k + reg I).
  rc.regularisation = 10.0;
  ASSERT_TRUE(rc.solve(dx0));
  for (int k = 0; k < rc.horizon(); ++k) rc.R[k].diagonal().array() += 10.0;
  rc.regularisation = 0.0;
  const DenseSolution ref = dense_kkt(rc, dx0);
  rc.regularisation = 10.0;
  for (int k = 0; k < rc.horizon(); ++k) rc.R[k].diagonal().array() -= 10.0;
  const DenseSolution got = stacked(rc);
  EXPECT_LT(rel_err(got.x, ref.x), 1e-9);
  EXPECT_LT(rel_err(got.u, ref.u), 1e-9);
  EXPECT_LT(rel_err(got.lambda, ref.lambda), 1e-9);
}

}  // namespace
