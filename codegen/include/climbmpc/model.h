/* The robot model table: the only thing the solver library sees of a robot.
 *
 * climb-codegen writes one `climb_model` per robot file, filled with pointers to
 * generated, allocation-free C functions, and a registry of them (climb_models.c),
 * so a solver selects a robot by name at run time. Conventions, for every robot:
 *
 *  - x (nx): joint angles phi (nlinks, each relative to its parent link; links on
 *    the waist absolute, from +x, CCW), waist position (x, y), then for dynamics
 *    with an actuator lag the actual speeds of those nq = nlinks + 2 coordinates.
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
 *
 * Cost (shared/spec/climbing-nmpc.md section 3), with qdot the configuration speed
 * (u for the kinematic model, the speed states for a lag model):
 *    l(x,u,p) = sum_k Sm_k W_k(p_k(x)) - sum_k Sh_k Qh_k v_k,y - Sh_w Qh_w qdot_wy
 *               + sum_i Su_i u_i^2,      v_k,y = (d p_k,y / d x) qdot
 *    Phi(x,p) = sum_k Smf_k W_k(p_k(x))
 *    W_k(px,py) = sum_{j: mask_j has bit k} (1 - s_j / (1 + sigma |p - h_j|^2))^2
 */
#ifndef CLIMBMPC_MODEL_H
#define CLIMBMPC_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

#define CLIMB_HOLD_STRIDE 4

typedef enum { CLIMB_DYNAMICS_KINEMATIC = 0, CLIMB_DYNAMICS_ACTUATOR_LAG = 1 } climb_dynamics;

typedef struct climb_model {
    const char *name;
    const char *source_hash; /* FNV-1a of the robot file: changes when the robot does */
    climb_dynamics dynamics;
    int nx, nu, nq, nlinks, ntips, np;
    /* offsets of the parameter blocks in p */
    int p_qh, p_sm, p_smf, p_sh, p_su, p_sigma;

    const char *const *link_names;  /* nlinks */
    const int *link_parent;         /* nlinks, -1 = waist */
    const double *link_length;      /* nlinks */
    const char *const *tip_names;   /* ntips */
    const int *tip_link;            /* ntips */
    const double *x_nominal;        /* nx: the nominal start pose, speeds zero */
    const double *x_lower;          /* nx: joint-angle limits; -INFINITY where none */
    const double *x_upper;          /* nx */

    /* Kinematics */
    void (*tips)(const double *x, double *tip_xy);            /* 2*ntips: x0 y0 x1 y1 ... */
    void (*tips_jac)(const double *x, double *J);             /* (2*ntips) x nx */
    void (*vy_rows)(const double *x, double *R);              /* (ntips+1) x nx: d p_k,y / d x, last row the waist y */
    void (*link_points)(const double *x, double *xy);         /* 2*(nlinks+1): waist, then each link's end */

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
       positive semi-definite, chained through the tip Jacobian, plus 2 diag(Su). */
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
