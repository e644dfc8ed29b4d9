// The options of one closed-loop climb (docs/method.md §4): the OCP's settings,
// the weights, the release rule and its knobs, the plant and the start.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "solver/boundary.h"
#include "solver/metrics.h"
#include "solver/optimizer.h"

namespace climb::solver {

// A weight per limb: for tip k its own value if given, else its group's (hands
// or feet, solver/limbs.h), else the common one.
struct LimbWeights {
    double hands = std::numeric_limits<double>::quiet_NaN();  // NaN: not given
    double feet = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> per_limb;  // empty, or one per tip (NaN: not given)
    double of(const climb_model& m, int k, double common) const;
};

// Disturbances (README "Disturbances"): what the plant does that the controller
// does not expect, to measure whether a climb that replans from the measured state
// survives it. Every draw comes from ClimbOptions::seed (a stream of its own, so a
// disturbance does not change the start perturbation). All off by default.
struct Disturbances {
    // A hold gives way: "none"; "time": hold fail_hold (an id; -1: the highest hold a
    // tip holds then) at fail_time; "grasp": hold fail_hold when first grasped (-1:
    // the first hold grasped after the start); "random": every grasp made during the
    // climb (not the start's), with probability fail_probability. The plant's hold is
    // gone (no tip holds it any more) and a tip on it falls away: its limb's own
    // joints drop it kFallSpeed for kFallDuration, whatever the command.
    std::string fail = "none";
    int fail_hold = -1;
    double fail_time = 10.0;         // s
    double fail_probability = 0.0;   // per grasp
    // When the controller's wall learns that a hold gave way or slipped: < 0 never (it
    // knows only what it measures: the tip away from where the hold was), else this
    // long after (the hold leaves its OCP and release rule; a slipped one moves there).
    double detect_delay = -1.0;      // s
    // A hold slips: at a grasp made during the climb, with probability slip_probability
    // (once per hold), the hold moves slip_offset straight down over kSlipDuration, the
    // tips on it dragged along by their limbs' own joints.
    double slip_offset = 0.0;        // m; 0: none
    double slip_probability = 0.25;
    // Sensing: Gaussian noise (standard deviation) on every measured configuration
    // component (joint angles in rad, the waist in m), and a delay of the measurement
    // (rounded to whole updates): the controller and its release rule see the plant's
    // state this long ago.
    double noise_std = 0.0;          // rad, m
    double measure_delay = 0.0;      // s
    // Model mismatch (beside plant_tau): the plant moves input i at (1 + e_i) times the
    // commanded speed, e_i uniform in [-gain_error, gain_error], drawn once per run.
    double gain_error = 0.0;
    // A push: the whole body (joint angles unchanged) moved push metres along x within
    // the one control update that starts at push_time, too fast for the controller to
    // act against (a kinematic robot has no mass to take an impulse: the push is the
    // displacement it would cause).
    double push = 0.0;               // m
    double push_time = 10.0;         // s
    static constexpr double kFallSpeed = 0.5, kFallDuration = 0.3;  // m/s, s: a drop of 0.15 m
    static constexpr double kSlipDuration = 0.2;                    // s
    bool any() const {
        return fail != "none" || slip_offset > 0 || noise_std > 0 || measure_delay > 0 || gain_error > 0 || push != 0;
    }
};

struct ClimbOptions {
    std::string optimizer = "rti";
    std::optional<OptimizerOptions> optimizer_options;  // none: default_options(optimizer)
    std::string release = "arbitrated";  // a release rule (solver/release/): "arbitrated" or "patent"
    double dt_ctrl = 0.01;      // s, update period
    double time_limit = 60.0;   // s
    double goal_height = 3.0;   // waist y (m)
    // Finish holds (indices into the wall; the MoonBoard rule): not empty, the climb is
    // done when a hand (a tip that is not a foot, solver/limbs.h) grasps one of them
    // (metrics.h: within r_grasp for t_grasp_min), at that grasp's start, and goal_height
    // no longer decides. The loop stops there.
    std::vector<int> finish_holds;
    double v_ref = 0.1;         // m/s
    int stages = 20;
    double horizon = 1.0;       // s
    double sigma = 100.0;
    double u_bound = 2.0;
    Hessian hessian = Hessian::TipSpace;
    Integrator integrator = Integrator::Discrete;
    // The discrete integrator's rule for the stage cost: acados' rectangle rule
    // h l(x_k, u_k) by default. Measured over the default sweep against Simpson's
    // (3 nodes a stage): every wall climbed that Simpson climbs but random60 under
    // the patent rule (lost support; 1 of 3 seeds climbs it at 0.01 s either way),
    // traverse and crux/cgmres climbed besides, rti's update 0.46x the instructions.
    Quadrature quadrature = Quadrature::Rectangle;
    // Weights: docs/method.md §7's tuned values for the random wall (Sm = Smf = 3),
    // which under this arbitration climb both reference walls (the grid's Sm = 1
    // loses support on random60 in some seeds). Sm and Smf weigh every limb's
    // field in the running and the terminal cost, Sh every limb's and the waist's
    // speed lag; the per-limb weights below override them for some limbs.
    double Sm = 3.0, Smf = 3.0, Sh = 10.0, Su = 1.0;
    LimbWeights Sm_limbs, Smf_limbs, Sh_limbs;
    // Sm_k, Smf_k, Sh_k of tip k (docs/method.md §3's per-limb weights): the most
    // specific value given.
    double sm(const climb_model& m, int k) const { return Sm_limbs.of(m, k, Sm); }
    double smf(const climb_model& m, int k) const { return Smf_limbs.of(m, k, Smf); }
    double sh(const climb_model& m, int k) const { return Sh_limbs.of(m, k, Sh); }
    // Arbitration (section 8).
    double holding_weight = 5.0;  // Sm and Smf factor for limbs that hold
    double qh_max = 1.0;          // clamp of every Qh to [0, qh_max]; <= 0: no clamp
    double qh_leak = 0.0;         // 1/s: Qh' = v_ref - v_y - qh_leak Qh (docs/method.md §8 measured it to stall); 0: none
    double regrasp_timeout = 2.0; // s in flight before the limb settles for a near hold
    double reach_fraction = 0.9;  // a moving limb is offered only holds this close to its root (x its length)
    // The rules people climb by on boards set for them (README "Release rules"):
    // match_hands lets a hand take the hold the other hand holds (matching);
    // foot_above lets a foot take a hold up to this far above the waist (0: only
    // below it, a high step). The planner follows the same rules.
    bool match_hands = false;
    double foot_above = 0.0;      // m
    // Hold choice that looks along the route (lookahead): each hold scored, per limb,
    // by the fewest moves that limb alone needs from it to the goal (the planner's
    // lower bound, solver/planner/reachability.h moves_to_goal); the moving limb's field
    // offers only its best-scored candidates, and a limb whose move gains (a lower
    // score than its own hold's) is let go before one whose move does not.
    bool lookahead = false;
    // release = "planned" (the MoonBoard sweep's controller; the bundled walls climb
    // by the arbitration's own choice): the arbitration's machinery, but the limb that
    // lets go and the hold it goes to are the reachability planner's next move (limb,
    // hold index), in order.
    // With each move the planner's poses (nq each, may be empty): `before`, the
    // pose the move starts from (the stance before it with the waist raised as far
    // as its four holds allow), and `reach`, the pose its IK ended the move in. With
    // pose_weight > 0 the cost pulls the configuration towards `before` while every
    // limb holds and towards `reach` while the move's limb is in flight (README
    // "MoonBoard routes").
    struct PlannedMove {
        int limb, hold;
        std::vector<double> before = {}, reach = {};
    };
    std::vector<PlannedMove> planned_moves;
    double pose_weight = 0.5;     // S_pose of the planner's poses (release = planned only)
    // Non-empty (nq): the start pose, instead of the start fit (release = planned:
    // the planner's, which its first move starts from; the fit can leave a tip off
    // a hold the planner's IK puts it on).
    std::vector<double> start_pose;
    // The guide well: a hold of the field is a well about 1/sqrt(sigma) wide (0.1 m),
    // which pulls nothing from 0.3 m and more. While the moving limb's nearest offered
    // hold is farther than guide_step from its tip, the limb's field also has a guide
    // well of that hold's stability guide_step from the tip towards it, moved with the
    // tip at every update (a hold drawn nearer, for that limb only). 0: no guide.
    double guide_step = 0.0;      // m
    // r_grasp, r_release, t_grasp_min (goal_height is set from above): a tip that
    // comes within 5 cm holds until it is 8 cm away (hysteresis, solver/metrics.h).
    // The finish holds are ClimbOptions::finish_holds (the loop sets them and the hands).
    MetricsOptions metrics = {0.05, 0.08, 0.1, std::numeric_limits<double>::quiet_NaN(), {}, ~0u};
    // Support: once at least min_support limbs hold, a run whose support stays
    // below that for longer than support_grace ends "lost_support" (a climber
    // that lets go of everything falls: 0.2 s of free fall is 0.2 m).
    int min_support = 2;
    double support_grace = 0.2;   // s
    // The plant (SUNDIALS CVODE between updates): the model itself, or with a
    // first-order lag of time constant plant_tau (s) between commanded and actual
    // speeds, which the controller does not model (robustness to mismatch).
    double plant_tau = 0.0;
    Disturbances disturb;         // holds that give way or slip, noise, delay, gain errors, a push
    // Start holds per limb (indices into the wall): the start pose is the nominal
    // pose moved onto them (least squares, solver/start_pose.h). Empty: the hold
    // nearest to each tip of the nominal pose. start_on_holds false: the nominal
    // pose itself. A fitted tip farther than start_tolerance from its hold is
    // reported (ClimbResult::start_off_holds).
    std::vector<int> start_holds;
    bool start_on_holds = true;
    double start_tolerance = 0.01;  // m
    double start_perturbation = 0.0;  // rad, added to every joint angle of the start pose
    // The floor and the wall's side edges: no joint point (the waist, every link's
    // end) below floor_y or outside [x_min, x_max]. The OCP sees them as a penalty of
    // weight floor_weight in the cost (climbmpc/model.h; 0: off, and the start pose
    // is not lifted either); the plant is checked after every step, and a point more
    // than floor_tolerance out ends the run "floor_violated". Default: the floor
    // y = 0 and no side edges (the cli passes the wall's width with edges=wall).
    WallBounds bounds;
    double floor_weight = 3e4;
    double floor_tolerance = 0.005;  // m
    unsigned seed = 0;                // for the perturbation
    bool record_trace = false;
};

}  // namespace climb::solver
