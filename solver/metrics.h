// Metrics of a closed-loop climb (docs/method.md §5), computed from its
// sampled history. Pure, deterministic functions on plain data: no solver, robot or file
// knowledge. Times in seconds, lengths in metres, except SolveTimeStats (milliseconds).
//
// Definitions fixed here (the reports use exactly these):
//
// * Samples and time weighting. Sample i stands for the half-open interval
//   [t_i, t_i + dt_i) with dt_i = t_{i+1} - t_i; the last sample takes the previous
//   period, dt_{n-1} = dt_{n-2} (sample-and-hold). A single sample has dt = 0. Sample
//   times must be finite and non-decreasing (equal times give zero-duration samples).
//   The run's duration is the sum of the dt_i.
// * Holding, with hysteresis. A tip that holds nothing starts holding hold j at a sample
//   when |p_k - h_j| <= r_grasp (Euclidean, in the wall plane, boundary included); if
//   several holds qualify, the nearest one (an exact tie goes to the hold listed first).
//   It keeps holding j while |p_k - h_j| <= r_release (>= r_grasp), so a tip hovering at
//   the edge of r_grasp holds on instead of letting go and grasping again at every
//   re-entry; it moves to another hold without letting go when that hold is within
//   r_grasp and nearer than j. r_release NaN (the default) means r_release = r_grasp,
//   no hysteresis. A tip with a NaN coordinate holds nothing.
// * Holding interval: a maximal run of consecutive samples in which tip k holds the same
//   hold. Moving straight from one hold to another (without a sample holding nothing)
//   ends one interval and starts the next. start = t of the first sample, end = t of the
//   last sample + its dt_i (so a run that reaches the end of the history ends at
//   t_{n-1} + dt_{n-2}). A run present at the first sample or still open at the last is
//   an interval like any other.
// * Grasp: a holding interval with end - start >= t_grasp_min - 1e-9 s (the 1e-9 s
//   absorbs round-off in sample times such as i * 0.01). Shorter intervals are touches:
//   they count for support but are not grasps.
// * Hold choice (hold_sequence): per limb, the hold ids of its grasps in time order. A
//   limb that lets go of a hold and grasps it again appears twice.
// * Downward regrasp: a pair of consecutive grasps of one limb whose second hold is
//   strictly lower (y) than the first, with a release in between: at least one sample
//   between the two at which the tip holds nothing. A tip that slides from one hold to a
//   lower one a few centimetres away without ever leaving r_grasp of some hold has not
//   let go (docs/method.md §8: "count a regrasp only after a real grasp"). Touches in
//   between are ignored.
// * Climb time: the time of the first sample with waist_y >= goal_height (a sample time,
//   not interpolated). goal_height NaN (the default) means the goal is never reached.
// * Finish holds (the MoonBoard rule): with finish_holds given, goal_height is not used;
//   the run has climbed when a limb of finish_limbs (the hands) grasps a finish hold, and
//   the climb time is the start of the first such grasp (its first holding sample). A
//   touch (shorter than t_grasp_min) does not finish.
// * Support at a sample: the number of limbs holding some hold (touch or grasp). support_min
//   is the minimum over all samples (zero-duration samples included); the shares are the
//   time-weighted fractions of the run with support >= 2 and >= 3. If the run's duration
//   is zero (a single sample, or all times equal) the shares are the fractions of samples.
// * Limbs in flight at a sample: ntips - support (limbs not holding). With this
//   definition max_limbs_in_flight == ntips - support_min.
// * Empty history (no samples): climbed = false, climb_time = best_height = NaN, no
//   grasps, hold_sequence = ntips empty lists, support_min = 0, shares = 0,
//   downward_regrasps = 0, max_limbs_in_flight = 0, duration = 0.
//
// Invalid input throws std::invalid_argument: ntips < 0, a tip_xy of size != 2*ntips,
// r_grasp negative or NaN, r_release below r_grasp, t_grasp_min NaN, a non-finite or
// decreasing sample time.
#pragma once

#include <limits>
#include <vector>

namespace climb::solver {

struct HoldPoint {
  int id;       // hold id as in the wall file
  double x, y;  // m
};

// One control update of the closed loop.
struct ClimbSample {
  double t;                     // s
  std::vector<double> tip_xy;   // 2*ntips: x0 y0 x1 y1 ...
  double waist_y;               // m
};

struct MetricsOptions {
  double r_grasp = 0.05;      // m
  double r_release = std::numeric_limits<double>::quiet_NaN();  // m, >= r_grasp; NaN: r_grasp
  double t_grasp_min = 0.1;   // s
  double goal_height = std::numeric_limits<double>::quiet_NaN();  // waist, m; NaN: no goal
  // Indices into the holds (not ids) whose grasp by a limb of finish_limbs (bit k: tip k)
  // finishes the climb instead of goal_height; empty: goal_height decides.
  std::vector<int> finish_holds;
  unsigned finish_limbs = ~0u;
};

// A holding interval of at least t_grasp_min.
struct Grasp {
  int limb;      // tip index 0..ntips-1
  int hold;      // hold id (HoldPoint::id)
  double start;  // s, time of the first holding sample
  double end;    // s, time of the last holding sample + its period
};

struct ClimbMetrics {
  bool climbed = false;
  double climb_time = std::numeric_limits<double>::quiet_NaN();   // s; NaN if never
  double best_height = std::numeric_limits<double>::quiet_NaN();  // max waist_y; NaN if no samples
  double duration = 0.0;                                          // s, sum of sample periods
  std::vector<Grasp> grasps;                    // all limbs, sorted by (start, limb)
  std::vector<std::vector<int>> hold_sequence;  // per limb: hold ids of its grasps in time order
  int support_min = 0;
  double share_support_ge2 = 0.0;  // time-weighted fraction in [0, 1]
  double share_support_ge3 = 0.0;
  int downward_regrasps = 0;
  int max_limbs_in_flight = 0;
};

// Holding as defined above, sample by sample: the state carried between samples,
// for a closed loop that needs support as it goes (and for climb_metrics).
class HoldingTracker {
public:
  // Throws std::invalid_argument for r_grasp negative or NaN, or r_release < r_grasp.
  HoldingTracker(const std::vector<HoldPoint>& holds, int ntips, const MetricsOptions& options);
  // The next sample, at time t, and its tips (2*ntips): which hold each tip holds (index
  // into holds, -1: none). Without t, holding_since() is NaN.
  const std::vector<int>& update(double t, const double* tip_xy);
  const std::vector<int>& update(const double* tip_xy) { return update(kNoTime, tip_xy); }
  const std::vector<int>& held() const { return held_; }
  int support() const;  // limbs holding at the last sample
  // Time of the first sample of the holding interval tip k is in (NaN: holds nothing).
  double holding_since(int k) const { return since_[static_cast<std::size_t>(k)]; }

private:
  static constexpr double kNoTime = std::numeric_limits<double>::quiet_NaN();
  const std::vector<HoldPoint>& holds_;
  double r_grasp2_, r_release2_;
  std::vector<int> held_;
  std::vector<double> since_;
};

// Whether the run finishes at sample time t by the finish-hold rule (options.finish_holds):
// a tip of finish_limbs has held a finish hold since `holding_since` long enough for a grasp,
// counting the sample's period dt (as climb_metrics counts a grasp's end). The closed loop
// stops there; climb_metrics then finds that grasp and its start as the climb time.
bool finish_reached(const HoldingTracker& tracker, const MetricsOptions& options, double t, double dt);

ClimbMetrics climb_metrics(const std::vector<ClimbSample>& samples,
                           const std::vector<HoldPoint>& holds, int ntips,
                           const MetricsOptions& options = MetricsOptions{});

// A hold that moves or vanishes during the run (a disturbance, solver/climb_options.h):
// from the first sample at or after t, hold `hold` (index into holds) is at (x, y), or,
// with NaN coordinates, is no hold any more (no tip can hold it). Changes in time order.
// climb_metrics with changes judges holding against the holds as they were at each
// sample; hold ids, heights for downward regrasps and the finish rule keep the holds
// as given.
struct HoldChange {
  double t;
  int hold;
  double x, y;
};
ClimbMetrics climb_metrics(const std::vector<ClimbSample>& samples,
                           const std::vector<HoldPoint>& holds, int ntips,
                           const MetricsOptions& options, const std::vector<HoldChange>& changes);

// Linear-interpolation quantile of `values` (any order), q in [0, 1]: with the values
// sorted x_0 <= ... <= x_{n-1} and h = q (n - 1), the result is
// x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h))  (Hyndman-Fan type 7, numpy's
// default, Excel PERCENTILE.INC). q = 0.5 gives the usual median (mean of the two middle
// values for an even count). NaN for no values. Throws std::invalid_argument for q outside
// [0, 1] or a NaN value.
double quantile_linear(std::vector<double> values, double q);

// Solve-time statistics. Input: wall-clock seconds per control update; output in ms.
// p95 = quantile_linear(., 0.95); for the exact positions 0.95 (n - 1) and 0.5 (n - 1)
// are computed in integer arithmetic. realtime_factor = dt_ctrl / median solve time
// (> 1: faster than real time; the median, not the mean, so that a few slow updates do
// not hide the typical one), realtime_factor_p95 = dt_ctrl / p95 (the pessimistic one).
// A zero denominator gives +inf. No values: count = 0, every other field NaN.
// Throws std::invalid_argument for a negative or NaN solve time, or dt_ctrl not > 0.
struct SolveTimeStats {
  int count = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();    // ms
  double median = std::numeric_limits<double>::quiet_NaN();  // ms
  double p95 = std::numeric_limits<double>::quiet_NaN();     // ms
  double max = std::numeric_limits<double>::quiet_NaN();     // ms
  double realtime_factor = std::numeric_limits<double>::quiet_NaN();      // dt_ctrl / median
  double realtime_factor_p95 = std::numeric_limits<double>::quiet_NaN();  // dt_ctrl / p95
  int deadline_misses = 0;  // updates whose solve took longer than dt_ctrl (a real robot's missed deadline)
};

SolveTimeStats solve_time_stats(const std::vector<double>& seconds, double dt_ctrl);

}  // namespace climb::solver
