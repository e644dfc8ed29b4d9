// Hand-written reference implementation of the climbing model and cost
// (docs/method.md §2-3).
//
// Purpose: ground truth for the code generator's tests and the "hand-written
// Eigen" competitor in the benchmarks. Everything is written directly from
// the formulas with analytic derivatives (no autodiff, no finite differences).
//
// Kinematics of one tip. Let c_0..c_{d-1} be the links from the waist to the
// tip link, e_i = l_i (cos a_i, sin a_i), S_a = sum_{m>=a} e_{c_m} (the vector
// from the start of link c_a to the tip) and perp(v) = (-v_y, v_x). Then
//   p          = q0 + S_0
//   dp/dphi_ca = perp(S_a),                  dp/dq0 = I
//   d2p/dphi_ca dphi_cb        = -S_max(a,b)
//   d3p/dphi_ca dphi_cb dphi_cm = -perp(S_max(a,b,m))
// because phi_c only moves the links at or below c on the chain.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace climbref {

// A limb tree: link i has parent[i] (-1 = the waist/base) and length[i].
// Parents may have larger indices than children (any order, must be acyclic).
struct Tree {
  std::vector<int> parent;
  std::vector<double> length;
  std::vector<int> tip_link;  // tip k is the far end of link tip_link[k]
  int nlinks() const { return static_cast<int>(parent.size()); }
  int ntips() const { return static_cast<int>(tip_link.size()); }
  int nx() const { return nlinks() + 2; }  // x = [phi_0..phi_{n-1}, q0x, q0y]
  int nu() const { return nx(); }          // u = xdot
};

// Spec section 2 table: links L1..L10 in table order, tips L3, L5, L8, L10.
Tree patent10_tree();
// Spec section 2 nominal start pose (12 entries).
Eigen::VectorXd patent10_nominal_x();

// Tip k sees the hold iff k < 32 and (mask >> k) & 1.
struct Hold {
  double x, y, s;
  unsigned mask;
};

// Sizes: qh, sh: ntips+1 (last entry = waist); sm, smf: ntips; su: nu.
// floor .. eps: the boundary penalty (see Model::boundary); floor = 0 turns it off.
struct Params {
  Eigen::VectorXd qh, sm, smf, sh, su;
  double sigma;
  double floor = 0.0;                         // weight S_floor
  double floor_y = 0.0, wall_xmin = -1e6, wall_xmax = 1e6;  // m
  double eps = 1e-3;                          // m, smoothing length of h
  double pose_weight = 0.0;                   // S_pose of the reference pose (0: none)
  Eigen::VectorXd pose;                       // nlinks + 2: the reference pose r (used when pose_weight != 0)
};

// All evaluation functions are const but use per-instance scratch buffers
// (allocated once in the constructor) so that hot calls do not allocate:
// one Model instance must not be used from two threads at the same time.
// Outputs are resized only when their size is wrong, so passing correctly
// sized outputs means no heap allocation.
class Model {
 public:
  // Throws std::invalid_argument for an inconsistent or cyclic tree.
  explicit Model(Tree tree);

  const Tree& tree() const { return tree_; }
  int nlinks() const { return tree_.nlinks(); }
  int ntips() const { return tree_.ntips(); }
  int nx() const { return tree_.nx(); }
  int nu() const { return tree_.nu(); }
  // Links from the waist to tip k's link, root first.
  const std::vector<int>& chain(int k) const { return chain_[k]; }

  // p = [p1x, p1y, p2x, p2y, ...] (2*ntips).
  void tips(const Eigen::VectorXd& x, Eigen::VectorXd& p) const;
  // J (2*ntips x nx), rows in the order of tips().
  void tips_jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const;
  // H[2k+c] = d^2 p_{k,c} / dx^2 (nx x nx); H gets 2*ntips entries.
  void tip_hessians(const Eigen::VectorXd& x, std::vector<Eigen::MatrixXd>& H) const;

  // W_k(p) = sum over the holds tip k sees of (1 - s/(1 + sigma |p - h|^2))^2,
  // with gradient g and Hessian H w.r.t. (px, py) when non-null.
  static double well(int k, double px, double py, const std::vector<Hold>& holds,
                     double sigma, Eigen::Vector2d* g, Eigen::Matrix2d* H);

  // Joint points: c_0 = the waist, c_{i+1} = the far end of link i; xy gets
  // 2 (nlinks+1) entries, J is 2 (nlinks+1) x nx.
  void link_points(const Eigen::VectorXd& x, Eigen::VectorXd& xy) const;
  void link_points_jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const;

  // The boundary penalty on every joint point c_i:
  //   B(x) = floor sum_i [h(c_i,y - floor_y) + h(c_i,x - wall_xmin) + h(wall_xmax - c_i,x)],
  //   h(d) = q(d)^2,  q(d) = (d - sqrt(d^2 + eps^2)) / 2   (a smooth min(0, d)),
  // so h' = 2 q q', h'' = 2 q'^2 + 2 q q'' with q' = (1 - d/r) / 2, q'' = -eps^2 / (2 r^3),
  // r = sqrt(d^2 + eps^2).
  static double boundary_h(double d, double eps, double* h1, double* h2);

  // L(x, u) = sum_k Sm_k W_k(p_k) + sum_k Sh_k Qh_k (-v_k,y)
  //           + Sh_w Qh_w (-u_{nx-1}) + sum_i Su_i u_i^2 + B(x).
  // grad w.r.t. z = [x; u] (nx+nu); hess = the exact (nx+nu)^2 Hessian.
  double stage_cost(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Params& p,
                    const std::vector<Hold>& holds, Eigen::VectorXd* grad,
                    Eigen::MatrixXd* hess) const;
  // Same value and gradient; hess = sum_k Sm_k J_k' PSD(H_Wk) J_k in the x-x
  // block plus diag(2 Su) in the u-u block, plus B's terms floor max(h'', 0) r' r
  // (r the point coordinate's row of the joint-point Jacobian), nothing else.
  double stage_cost_tipspace(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                             const Params& p, const std::vector<Hold>& holds,
                             Eigen::VectorXd* grad, Eigen::MatrixXd* hess) const;

  // Phi(x) = sum_k Smf_k W_k(p_k) + B(x); grad and exact Hessian w.r.t. x.
  double terminal_cost(const Eigen::VectorXd& x, const Params& p, const std::vector<Hold>& holds,
                       Eigen::VectorXd* grad, Eigen::MatrixXd* hess) const;
  // Same value and gradient; hess = sum_k Smf_k J_k' PSD(H_Wk) J_k + B's r' r terms.
  double terminal_cost_tipspace(const Eigen::VectorXd& x, const Params& p,
                                const std::vector<Hold>& holds, Eigen::VectorXd* grad,
                                Eigen::MatrixXd* hess) const;

  // H = L + lambda' f with f = u:  Hx = dL/dx,  Hu = dL/du + lambda.
  void hamiltonian_grad(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                        const Eigen::VectorXd& lambda, const Params& p,
                        const std::vector<Hold>& holds, Eigen::VectorXd& Hx,
                        Eigen::VectorXd& Hu) const;

 private:
  enum class HessKind { Exact, TipSpace };
  double stage(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Params& p,
               const std::vector<Hold>& holds, Eigen::VectorXd* grad, Eigen::MatrixXd* hess,
               HessKind kind) const;
  double terminal(const Eigen::VectorXd& x, const Params& p, const std::vector<Hold>& holds,
                  Eigen::VectorXd* grad, Eigen::MatrixXd* hess, HessKind kind) const;
  // Well terms weighted by w[k], added into value/grad/hess (x part, nx block).
  double add_wells(const Eigen::VectorXd& w, const std::vector<Hold>& holds, double sigma,
                   Eigen::VectorXd* grad, Eigen::MatrixXd* hess, HessKind kind) const;
  // B(x) added into value/grad/hess (x part). Needs kinematics(x) first.
  double add_boundary(const Params& p, Eigen::VectorXd* grad, Eigen::MatrixXd* hess, HessKind kind) const;
  // S_pose sum_i (x_i - r_i)^2 over the configuration (angles, waist x, y).
  double add_pose(const Eigen::VectorXd& x, const Params& p, Eigen::VectorXd* grad, Eigen::MatrixXd* hess) const;
  void kinematics(const Eigen::VectorXd& x) const;  // fills S_, Sl_ and q0_

  Tree tree_;
  std::vector<int> order_;               // links, every parent before its children
  std::vector<std::vector<int>> chain_;  // per tip: links root..tip link
  std::vector<std::vector<int>> link_chain_;  // per link: links root..that link
  int max_depth_ = 0;

  // Scratch, valid after kinematics(x).
  mutable Eigen::VectorXd abs_;               // absolute angle per link
  mutable Eigen::Matrix2Xd e_;                // e_i = l_i (cos a_i, sin a_i)
  mutable std::vector<Eigen::Matrix2Xd> S_;  // per tip: column a = S_a
  mutable std::vector<Eigen::Matrix2Xd> Sl_; // per link: column a = S_a along link_chain_
  mutable Eigen::Vector2d q0_;
  mutable Eigen::Matrix2Xd Jk_, HJ_, E_;      // per-tip Jacobian columns, H_W*J, E_a
  mutable Eigen::VectorXd gz_;                // gradient scratch for hamiltonian_grad
};

}  // namespace climbref
