/* The robot model table: the only thing the solver library sees of a robot.
 *
 * climb-codegen writes one `climb_model` per robot file, filled with pointers to
 * generated, allocation-free C functions, and a registry of them (climb_models.c),
 * so a solver selects a robot by name at run time. Conventions, for every robot:
 *
 *  - x (nx): joint angles phi (nlinks, each relative to its parent link; links on
 *    the waist absolute, from +x, CCW), waist position (x, y), then for dynamics
 *    with an actuator lag the actual speeds of those nq = nlinks + 2 coordinates.
 *    phi and the waist always come first: x[nlinks + 1] is the waist y.
 *  - Speed-lag weights Qh_k (k = 0..ntips, ntips the waist): "frozen" (the patent's
 *    and the default) reads them from p, constant over one prediction, and has
 *    x_qh = -1, p_vref = -1. "predicted" (robot file `dynamics: qh: predicted`,
 *    kinematic dynamics only) predicts them as states appended after the waist:
 *        x = [phi (nlinks), waist (2), z (ntips+1), s],   x_qh = nq = offset of z,
 *        z_k' = -v_k,y (z_ntips' = -qdot_wy),   s' = 1 (time into the prediction),
 *        Qh_k(tau) = z_k + v_ref s             (v_ref = p[p_vref]),
 *    so a prediction starts from z = the measured Qh and s = 0. The dynamics then
 *    depend on x (through v_k,y) and the discrete step is RK4 with the robot file's
 *    substeps. z and s have nominal 0 and no bounds. The Qh block of p is kept at
 *    the same offset (every other offset equals the frozen model's) but the cost
 *    of a predicted model does not read it; v_ref is appended as the last entry.
 *    Tip Jacobians have zero columns for z and s; the tip-space Hessians have
 *    zero rows and columns for them (they, like the frozen model's Sh term
 *    curvature, leave out the bilinear speed-reward terms).
 *  - u (nu = nq): joint speeds and waist velocity (commanded, for a lag model).
 *  - Matrices are column-major (Eigen's default): M[r + rows * c].
 *  - Tips are limb ends in robot-file order, k = 0..ntips-1; index ntips in the
 *    per-limb weight vectors Qh and Sh is the waist.
 *  - holds: n_holds records of CLIMB_HOLD_STRIDE doubles {x, y, s, mask}; tip k's
 *    well sums only the holds whose mask has bit k set (mask = 2^ntips - 1 is the
 *    spec's field where every limb sees every hold). mask is stored as a double
 *    holding an integer < 2^32.
 *  - p (np): the cost parameters, at the offsets in the table:
 *        Qh[ntips+1] Sm[ntips] Smf[ntips] Sh[ntips+1] Su[nu] sigma
 *        S_floor floor_y x_min x_max S_pose r[nq] [v_ref]
 *    (v_ref only for a predicted-Qh model, where Qh is unused; see above). The
 *    bounds must be finite: a side without an edge is CLIMB_NO_EDGE away (there
 *    the penalty is exactly 0); S_floor = 0 turns the boundary off.
 *
 * Cost (docs/method.md §3), with qdot the configuration speed
 * (u for the kinematic model, the speed states for a lag model):
 *    l(x,u,p) = sum_k Sm_k W_k(p_k(x)) - sum_k Sh_k Qh_k v_k,y - Sh_w Qh_w qdot_wy
 *               + sum_i Su_i u_i^2 + B(x) + R(x),      v_k,y = (d p_k,y / d x) qdot
 *    (Qh_k = p[p_qh + k] frozen, z_k + v_ref s predicted)
 *    Phi(x,p) = sum_k Smf_k W_k(p_k(x)) + B(x) + R(x)
 *    R(x) = S_pose sum_{i<nq} (q_i - r_i)^2, a reference pose (S_pose = 0: none;
 *    the tip-space Hessians add its exact 2 S_pose on the q diagonal)
 *    W_k(px,py) = sum_{j: mask_j has bit k} (1 - s_j / (1 + sigma |p - h_j|^2))^2
 *
 * The floor and the wall's side edges, as a smooth exterior penalty on every joint
 * point c_i of link_points (the waist and each link's end, tips included):
 *    B(x) = S_floor sum_i [ h(c_i,y - floor_y) + h(c_i,x - x_min) + h(x_max - c_i,x) ]
 *    h(d) = ((d - sqrt(d^2 + eps^2)) / 2)^2,   eps = CLIMB_BOUNDARY_EPS
 * a smooth min(0, d)^2: d^2 below the boundary (d << -eps), eps^2/4 on it, about
 * eps^4 / (16 d^2) above; convex (0 < h'' < 2). It is in every optimiser's cost,
 * so every optimiser sees the floor as a (soft) state constraint. The tip-space
 * Hessians add S_floor max(h''(d), 0) r' r per term, r the point coordinate's
 * Jacobian row (the term's exact 1x1 curvature chained through the point).
 */
#ifndef CLIMBMPC_MODEL_H
#define CLIMBMPC_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

#define CLIMB_HOLD_STRIDE 4
/* The smoothing length (m) of the boundary penalty h (see above). */
#define CLIMB_BOUNDARY_EPS 1e-3
/* A bound this far (m) is no bound: h is exactly 0 at this distance. */
#define CLIMB_NO_EDGE 1e6

typedef enum { CLIMB_DYNAMICS_KINEMATIC = 0, CLIMB_DYNAMICS_ACTUATOR_LAG = 1 } climb_dynamics;

typedef struct climb_model {
    const char *name;
    const char *source_hash; /* FNV-1a of the robot file: changes when the robot does */
    climb_dynamics dynamics;
    int nx, nu, nq, nlinks, ntips, np;
    /* offset of the predicted weights z (ntips+1, then s) in x; -1 when Qh is frozen */
    int x_qh;
    /* offsets of the parameter blocks in p; p_vref is -1 when Qh is frozen */
    int p_qh, p_sm, p_smf, p_sh, p_su, p_sigma, p_vref;
    /* offsets of the boundary penalty's weight S_floor and its bounds floor_y, x_min, x_max */
    int p_floor, p_floor_y, p_wall_xmin, p_wall_xmax;
    /* offsets of the reference pose's weight S_pose and the pose r (nq) */
    int p_pose_weight, p_pose;

    const char *const *link_names;  /* nlinks */
    const int *link_parent;         /* nlinks, -1 = waist */
    const double *link_length;      /* nlinks */
    const char *const *tip_names;   /* ntips */
    const int *tip_link;            /* ntips */
    const double *x_nominal;        /* nx: the nominal start pose, speeds (and z, s) zero */
    const double *x_lower;          /* nx: joint-angle limits; -INFINITY where none */
    const double *x_upper;          /* nx */

    /* Kinematics */
    void (*tips)(const double *x, double *tip_xy);            /* 2*ntips: x0 y0 x1 y1 ... */
    void (*tips_jac)(const double *x, double *J);             /* (2*ntips) x nx */
    void (*vy_rows)(const double *x, double *R);              /* (ntips+1) x nx: d p_k,y / d x, last row the waist y */
    void (*link_points)(const double *x, double *xy);         /* 2*(nlinks+1): waist, then each link's end */
    void (*link_points_jac)(const double *x, double *J);      /* (2*(nlinks+1)) x nx */

    /* Dynamics: continuous, and the generated fixed-step scheme (RK4, robot-file
       substeps) over a step h with forward sensitivities A = dx+/dx, B = dx+/du. */
    void (*dyn)(const double *x, const double *u, double *xdot);
    void (*dyn_jac)(const double *x, const double *u, double *xdot, double *fx, double *fu);
    void (*step)(const double *x, const double *u, double h, double *x_next);
    void (*step_sens)(const double *x, const double *u, double h, double *x_next, double *A, double *B);

    /* Stage cost l(x,u,p); gradient in z = [x; u], Hessians (nx+nu) x (nx+nu). */
    void (*stage_cost)(const double *x, const double *u, const double *p,
                       const double *holds, int n_holds, double *l);
    void (*stage_cost_grad)(const double *x, const double *u, const double *p,
                            const double *holds, int n_holds, double *l, double *g);
    void (*stage_cost_hess)(const double *x, const double *u, const double *p,
                            const double *holds, int n_holds, double *l, double *g, double *H);
    /* Exact value and gradient; Hessian: each tip's exact 2x2 well Hessian made
       positive semi-definite, chained through the tip Jacobian, plus 2 diag(Su),
       plus the boundary terms' curvature (see above). */
    void (*stage_cost_hess_tipspace)(const double *x, const double *u, const double *p,
                                     const double *holds, int n_holds, double *l, double *g, double *H);

    /* Terminal cost Phi(x,p); gradient in x, Hessians nx x nx. */
    void (*terminal_cost)(const double *x, const double *p, const double *holds, int n_holds, double *phi);
    void (*terminal_cost_hess)(const double *x, const double *p, const double *holds, int n_holds,
                               double *phi, double *g, double *H);
    void (*terminal_cost_hess_tipspace)(const double *x, const double *p, const double *holds, int n_holds,
                                        double *phi, double *g, double *H);

    /* Hamiltonian H = l + lambda' f: H_x (nx) and H_u (nu), for C/GMRES. */
    void (*hamiltonian_grad)(const double *x, const double *u, const double *lambda, const double *p,
                             const double *holds, int n_holds, double *Hx, double *Hu);
} climb_model;

/* Every generated robot, NULL-terminated, in robot-file name order. */
extern const climb_model *const climb_models[];
/* The robot called `name`, or NULL. */
const climb_model *climb_model_find(const char *name);

#ifdef __cplusplus
}
#endif

#endif /* CLIMBMPC_MODEL_H */
