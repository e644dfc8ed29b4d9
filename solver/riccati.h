// Riccati recursion for the equality-constrained, stage-wise QP of a multiple-shooting OCP:
//
//   minimise  sum_{k=0}^{N-1} [ 1/2 [dx;du]' [Q_k S_k'; S_k R_k] [dx;du] + q_k' dx + r_k' du ]
//             + 1/2 dx_N' Q_N dx_N + q_N' dx_N
//   s.t.      dx_0 = dx0 (given),   dx_{k+1} = A_k dx_k + B_k du_k + b_k,   k = 0..N-1.
//
// Shapes: Q_k NX x NX, S_k NU x NX (the lower-left block), R_k NU x NU, A_k NX x NX,
// B_k NX x NU. Q_k and R_k are used as given (pass symmetric matrices).
//
// Multiplier sign convention. With the Lagrangian
//   L = cost + lambda_0' (dx0 - dx_0) + sum_{k=0}^{N-1} lambda_{k+1}' (A_k dx_k + B_k du_k + b_k - dx_{k+1})
// stationarity gives  lambda_k = Q_k dx_k + S_k' du_k + q_k + A_k' lambda_{k+1}  (k < N),
// lambda_N = Q_N dx_N + q_N, i.e. lambda_k = P_k dx_k + p_k = gradient of the cost-to-go.
// lambda_0 multiplies the initial-state constraint with the same convention.
//
// Backward recursion (P_N = Q_N, p_N = q_N; k = N-1..0):
//   H = R + B'PB + regularisation*I,  G = S + B'PA,  h = r + B'(P b + p)
//   K = -H^{-1} G,  kff = -H^{-1} h
//   P_k = Q + A'PA + G'K (symmetrised),  p_k = q + A'(P b + p) + G' kff
// Forward: du_k = K_k dx_k + kff_k, dx_{k+1} = A_k dx_k + B_k du_k + b_k, lambda_k = P_k dx_k + p_k.
//
// All storage is allocated in the constructor; solve() does not allocate.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cmath>
#include <vector>

namespace climb::solver {

// Triangular solves with the Cholesky factor L (the lower triangle of `llt`), in
// place, with plain loops in the orders that walk L and B down their columns
// (both column-major): for these fixed sizes several times fewer instructions
// than Eigen's blocked triangular solve, which packs its operands as if large.
// forward: B <- L^{-1} B (column-oriented, an axpy per pivot);
// backward: B <- L^{-T} B (row-oriented, a dot product with L's column per pivot).
template <int N, typename Rhs>
inline void cholesky_forward_in_place(const Eigen::Matrix<double, N, N>& llt, Rhs& B) {
  for (int k = 0; k < N; ++k) {
    const double inv = 1.0 / llt(k, k);
    for (int c = 0; c < B.cols(); ++c) {
      const double bk = B(k, c) * inv;
      B(k, c) = bk;
      for (int i = k + 1; i < N; ++i) B(i, c) -= llt(i, k) * bk;
    }
  }
}
template <int N, typename Rhs>
inline void cholesky_backward_in_place(const Eigen::Matrix<double, N, N>& llt, Rhs& B) {
  for (int c = 0; c < B.cols(); ++c)
    for (int k = N - 1; k >= 0; --k) {
      double s = B(k, c);
      for (int i = k + 1; i < N; ++i) s -= llt(i, k) * B(i, c);
      B(k, c) = s / llt(k, k);
    }
}
// The Cholesky factor of A in place, in A's lower triangle (the upper one is left
// as it was): false if a pivot is not positive. Plain loops in the order of Eigen's
// unblocked LLT (pivot minus the row's squared norm, then each entry below minus its
// dot product, then divided), which gives its factor bit for bit for these sizes
// (checked on random 12x12 matrices) at a fraction of the instructions: Eigen sends
// the column update through its dynamic-size GEMV kernel (5% of an rti update).
template <int N>
inline bool cholesky_in_place(Eigen::Matrix<double, N, N>& A) {
  for (int k = 0; k < N; ++k) {
    double x = A(k, k);
    if (k > 0) {
      double s = 0.0;
      for (int j = 0; j < k; ++j) s += A(k, j) * A(k, j);
      x -= s;
    }
    if (x <= 0.0) return false;
    x = std::sqrt(x);
    A(k, k) = x;
    for (int i = k + 1; i < N; ++i) {
      double acc = 0.0;
      for (int j = 0; j < k; ++j) acc += A(i, j) * A(k, j);
      A(i, k) -= acc;
    }
    for (int i = k + 1; i < N; ++i) A(i, k) /= x;
  }
  return true;
}

// L L' X = B.
template <int N, typename Rhs>
inline void cholesky_solve_in_place(const Eigen::Matrix<double, N, N>& llt, Rhs& B) {
  cholesky_forward_in_place<N>(llt, B);
  cholesky_backward_in_place<N>(llt, B);
}

template <int NX, int NU>
class Riccati {
  static_assert(NX > 0 && NU > 0, "Riccati needs fixed, positive sizes");

 public:
  using MatXX = Eigen::Matrix<double, NX, NX>;
  using MatUU = Eigen::Matrix<double, NU, NU>;
  using MatUX = Eigen::Matrix<double, NU, NX>;
  using MatXU = Eigen::Matrix<double, NX, NU>;
  using VecX = Eigen::Matrix<double, NX, 1>;
  using VecU = Eigen::Matrix<double, NU, 1>;
  template <typename T>
  using Array = std::vector<T, Eigen::aligned_allocator<T>>;

  // N >= 1 stages. All data zero-initialised.
  explicit Riccati(int N);

  int horizon() const { return N_; }

  // Problem data (inputs). Q, q have N+1 entries (index N: terminal); the others N.
  Array<MatXX> Q;
  Array<MatUX> S;
  Array<MatUU> R;
  Array<VecX> q;
  Array<VecU> r;
  Array<MatXX> A;
  Array<MatXU> B;
  Array<VecX> b;

  // Added to the diagonal of every H_k (default 0).
  double regularisation = 0.0;

  // xdot = u with u held over each stage: A_k = I, B_k = h I exactly. Set both and
  // the recursion skips A and B (NX == NU only): no A'PA, PB is h P.
  bool kinematic = false;
  double h = 0.0;

  // Solution (outputs): dx, lambda have N+1 entries; du has N.
  Array<VecX> dx;
  Array<VecU> du;
  Array<VecX> lambda;

  // Recursion by-products (outputs): cost-to-go P_k, p_k (N+1 entries, index N = Q_N, q_N)
  // and the affine feedback law du_k = K_k dx_k + kff_k (N entries).
  Array<MatXX> P;
  Array<VecX> p;
  Array<MatUX> K;
  Array<VecU> kff;

  // Solves the QP for the initial state dx0. Returns false if some H_k (after adding
  // `regularisation`) is not positive definite; then dx, du, lambda are left untouched
  // (P, p, K, kff are partially overwritten and meaningless).
  bool solve(const VecX& dx0);

  // Solves again after only the gradients q, r changed (Q, S, R, A, B, b and the
  // regularisation as at the last successful solve()): the factorisations are
  // reused, so only vectors are recomputed (an interior point's corrector step).
  void resolve(const VecX& dx0);

 private:
  bool solve_kinematic(const VecX& dx0);
  void forward(const VecX& dx0);

  int N_;
  Array<MatUU> chol_;  // per stage, the Cholesky factor of H (lower triangle), kept for resolve()
  Array<MatUX> G_;
};

template <int NX, int NU>
Riccati<NX, NU>::Riccati(int N)
    : Q(N + 1, MatXX::Zero()),
      S(N, MatUX::Zero()),
      R(N, MatUU::Zero()),
      q(N + 1, VecX::Zero()),
      r(N, VecU::Zero()),
      A(N, MatXX::Zero()),
      B(N, MatXU::Zero()),
      b(N, VecX::Zero()),
      dx(N + 1, VecX::Zero()),
      du(N, VecU::Zero()),
      lambda(N + 1, VecX::Zero()),
      P(N + 1, MatXX::Zero()),
      p(N + 1, VecX::Zero()),
      K(N, MatUX::Zero()),
      kff(N, VecU::Zero()),
      N_(N),
      chol_(N, MatUU::Identity()),
      G_(N, MatUX::Zero()) {}

template <int NX, int NU>
bool Riccati<NX, NU>::solve(const VecX& dx0) {
  // Products of fixed-size matrices this small are fastest coefficient-wise
  // (lazyProduct): Eigen's default sends them through its blocked GEMM kernel.
  P[N_] = Q[N_];
  p[N_] = q[N_];
  if constexpr (NX == NU) {
    if (kinematic) return solve_kinematic(dx0);
  }
  for (int k = N_ - 1; k >= 0; --k) {
    const MatXX& Pn = P[k + 1];
    const MatXU PB = Pn.lazyProduct(B[k]);
    const VecX Pbp = Pn.lazyProduct(b[k]) + p[k + 1];
    MatUU H = R[k] + B[k].transpose().lazyProduct(PB);
    H.diagonal().array() += regularisation;
    const MatUX G = S[k] + PB.transpose().lazyProduct(A[k]);
    const VecU h = r[k] + B[k].transpose().lazyProduct(Pbp);

    MatUU& L = chol_[k];
    L = H;
    if (!cholesky_in_place<NU>(L)) return false;
    G_[k] = G;
    K[k] = -G;
    cholesky_solve_in_place<NU>(L, K[k]);
    kff[k] = -h;
    cholesky_solve_in_place<NU>(L, kff[k]);

    const MatXX PA = Pn.lazyProduct(A[k]);
    const MatXX Pk = Q[k] + A[k].transpose().lazyProduct(PA) + G.transpose().lazyProduct(K[k]);
    P[k] = 0.5 * (Pk + Pk.transpose());
    p[k] = q[k] + A[k].transpose().lazyProduct(Pbp) + G.transpose().lazyProduct(kff[k]);
  }
  forward(dx0);
  return true;
}

template <int NX, int NU>
void Riccati<NX, NU>::resolve(const VecX& dx0) {
  p[N_] = q[N_];
  for (int k = N_ - 1; k >= 0; --k) {
    const VecX Pbp = P[k + 1].lazyProduct(b[k]) + p[k + 1];
    if constexpr (NX == NU) {
      if (kinematic) {
        kff[k] = -(r[k] + h * Pbp);
        cholesky_solve_in_place<NU>(chol_[k], kff[k]);
        p[k] = q[k] + Pbp + G_[k].transpose().lazyProduct(kff[k]);
        continue;
      }
    }
    kff[k] = -(r[k] + B[k].transpose().lazyProduct(Pbp));
    cholesky_solve_in_place<NU>(chol_[k], kff[k]);
    p[k] = q[k] + A[k].transpose().lazyProduct(Pbp) + G_[k].transpose().lazyProduct(kff[k]);
  }
  forward(dx0);
}

template <int NX, int NU>
void Riccati<NX, NU>::forward(const VecX& dx0) {
  dx[0] = dx0;
  for (int k = 0; k < N_; ++k) {
    du[k] = K[k].lazyProduct(dx[k]) + kff[k];
    if constexpr (NX == NU) {
      if (kinematic) {
        dx[k + 1] = dx[k] + h * du[k] + b[k];
        lambda[k] = P[k].lazyProduct(dx[k]) + p[k];
        continue;
      }
    }
    dx[k + 1] = A[k].lazyProduct(dx[k]) + B[k].lazyProduct(du[k]) + b[k];
    lambda[k] = P[k].lazyProduct(dx[k]) + p[k];
  }
  lambda[N_] = P[N_].lazyProduct(dx[N_]) + p[N_];
}

// Sizes instantiated once in riccati.cpp (others are instantiated where used).
template <int NX, int NU>
bool Riccati<NX, NU>::solve_kinematic(const VecX& dx0) {
  if constexpr (NX != NU) {
    return false;  // unreachable: solve() calls this only when NX == NU
  } else {
  for (int k = N_ - 1; k >= 0; --k) {
    const MatXX& Pn = P[k + 1];
    const VecX Pbp = Pn.lazyProduct(b[k]) + p[k + 1];
    MatUU H = R[k] + (h * h) * Pn;
    H.diagonal().array() += regularisation;
    const MatUX G = S[k] + h * Pn;
    const VecU hv = r[k] + h * Pbp;
    MatUU& L = chol_[k];
    L = H;
    if (!cholesky_in_place<NU>(L)) return false;
    G_[k] = G;
    // With Y = L^{-1} G: G' H^{-1} G = Y'Y (symmetric by construction) and K = -L^{-T} Y.
    MatUX Y = G;
    cholesky_forward_in_place<NU>(L, Y);
    P[k] = Q[k] + Pn - Y.transpose().lazyProduct(Y);
    K[k] = -Y;
    cholesky_backward_in_place<NU>(L, K[k]);
    kff[k] = -hv;
    cholesky_solve_in_place<NU>(L, kff[k]);
    p[k] = q[k] + Pbp + G.transpose().lazyProduct(kff[k]);
  }
  forward(dx0);
  return true;
  }
}

extern template class Riccati<4, 2>;
extern template class Riccati<12, 12>;

}  // namespace climb::solver
