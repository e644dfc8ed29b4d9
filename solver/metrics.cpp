#include "solver/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "common/quantile.h"

namespace climb::solver {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kGraspTimeTolerance = 1e-9;  // s

// Index into `holds` of the nearest hold within sqrt(r2) of (x, y), or -1.
int nearest_within(double x, double y, const std::vector<HoldPoint>& holds, double r2, double* d2_out) {
  int best = -1;
  double best_d2 = r2;
  for (std::size_t j = 0; j < holds.size(); ++j) {
    const double dx = x - holds[j].x;
    const double dy = y - holds[j].y;
    const double d2 = dx * dx + dy * dy;
    // <= for the first candidate (boundary included), < afterwards (ties: first listed).
    if (best < 0 ? d2 <= best_d2 : d2 < best_d2) {
      best = static_cast<int>(j);
      best_d2 = d2;
    }
  }
  *d2_out = best_d2;
  return best;
}

double ratio(double num, double den) {
  if (den == 0.0) return std::numeric_limits<double>::infinity();
  return num / den;
}

}  // namespace

HoldingTracker::HoldingTracker(const std::vector<HoldPoint>& holds, int ntips, const MetricsOptions& options)
    : holds_(holds), held_(static_cast<std::size_t>(std::max(ntips, 0)), -1), since_(held_.size(), kNaN) {
  if (!(options.r_grasp >= 0.0)) throw std::invalid_argument("climb_metrics: r_grasp must be >= 0");
  const double r_release = std::isnan(options.r_release) ? options.r_grasp : options.r_release;
  if (!(r_release >= options.r_grasp)) throw std::invalid_argument("climb_metrics: r_release must be >= r_grasp");
  r_grasp2_ = options.r_grasp * options.r_grasp;
  r_release2_ = r_release * r_release;
}

const std::vector<int>& HoldingTracker::update(double t, const double* tip_xy) {
  for (std::size_t k = 0; k < held_.size(); ++k) {
    const double x = tip_xy[2 * k], y = tip_xy[2 * k + 1];
    double d2_new = 0.0;
    const int grasped = nearest_within(x, y, holds_, r_grasp2_, &d2_new);
    int& h = held_[k];
    const int before = h;
    if (h >= 0) {
      const double dx = x - holds_[static_cast<std::size_t>(h)].x, dy = y - holds_[static_cast<std::size_t>(h)].y;
      const double d2 = dx * dx + dy * dy;
      if (!(d2 <= r_release2_)) h = grasped;                  // let go (or straight onto another)
      else if (grasped >= 0 && grasped != h && d2_new < d2) h = grasped;  // onto a nearer hold
    } else {
      h = grasped;
    }
    if (h < 0) since_[k] = kNaN;
    else if (h != before) since_[k] = t;
  }
  return held_;
}

bool finish_reached(const HoldingTracker& tracker, const MetricsOptions& options, double t, double dt) {
  const std::vector<int>& held = tracker.held();
  for (std::size_t k = 0; k < held.size() && k < 32; ++k) {
    if (held[k] < 0 || !((options.finish_limbs >> k) & 1u)) continue;
    if (std::find(options.finish_holds.begin(), options.finish_holds.end(), held[k]) == options.finish_holds.end())
      continue;
    // The interval so far ends at t + dt (the sample's period), as climb_metrics counts it.
    if (t + dt - tracker.holding_since(static_cast<int>(k)) >= options.t_grasp_min - kGraspTimeTolerance) return true;
  }
  return false;
}

int HoldingTracker::support() const {
  int n = 0;
  for (int h : held_) n += h >= 0;
  return n;
}

ClimbMetrics climb_metrics(const std::vector<ClimbSample>& samples,
                           const std::vector<HoldPoint>& holds, int ntips,
                           const MetricsOptions& options) {
  return climb_metrics(samples, holds, ntips, options, {});
}

ClimbMetrics climb_metrics(const std::vector<ClimbSample>& samples,
                           const std::vector<HoldPoint>& holds, int ntips,
                           const MetricsOptions& options, const std::vector<HoldChange>& changes) {
  if (ntips < 0) throw std::invalid_argument("climb_metrics: ntips < 0");
  std::vector<HoldPoint> live = holds;  // the holds as they are at each sample
  for (const HoldChange& c : changes)
    if (c.hold < 0 || static_cast<std::size_t>(c.hold) >= holds.size())
      throw std::invalid_argument("climb_metrics: a hold change of hold index " + std::to_string(c.hold) + ", not a hold");
  std::size_t next_change = 0;
  HoldingTracker tracker(live, ntips, options);
  if (std::isnan(options.t_grasp_min)) throw std::invalid_argument("climb_metrics: t_grasp_min is NaN");
  const std::size_t n = samples.size();
  const std::size_t nt = static_cast<std::size_t>(ntips);
  for (std::size_t i = 0; i < n; ++i) {
    if (samples[i].tip_xy.size() != 2 * nt)
      throw std::invalid_argument("climb_metrics: sample " + std::to_string(i) + " has " +
                                  std::to_string(samples[i].tip_xy.size()) +
                                  " tip coordinates, expected " + std::to_string(2 * nt));
    if (!std::isfinite(samples[i].t))
      throw std::invalid_argument("climb_metrics: sample " + std::to_string(i) + " has a non-finite time");
    if (i > 0 && samples[i].t < samples[i - 1].t)
      throw std::invalid_argument("climb_metrics: sample times decrease at sample " + std::to_string(i));
  }

  ClimbMetrics m;
  m.hold_sequence.assign(nt, {});
  if (n == 0) return m;

  // Sample periods (sample-and-hold; the last takes the previous period).
  std::vector<double> dt(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) dt[i] = samples[i + 1].t - samples[i].t;
  if (n >= 2) dt[n - 1] = dt[n - 2];
  for (double d : dt) m.duration += d;

  const bool finish_rule = !options.finish_holds.empty();
  for (int j : options.finish_holds)
    if (j < 0 || static_cast<std::size_t>(j) >= holds.size())
      throw std::invalid_argument("climb_metrics: finish hold index " + std::to_string(j) + " is not a hold");

  // Climb time (by goal_height; the finish rule's below, from the grasps) and best height.
  for (std::size_t i = 0; i < n; ++i) {
    const double wy = samples[i].waist_y;
    if (!finish_rule && !m.climbed && wy >= options.goal_height) {
      m.climbed = true;
      m.climb_time = samples[i].t;
    }
    if (!std::isnan(wy) && !(wy <= m.best_height)) m.best_height = wy;  // NaN best_height: take wy
  }

  // Which hold (index into holds, -1: none) each tip holds at each sample.
  std::vector<int> held(n * nt, -1);  // held[i * nt + k]
  for (std::size_t i = 0; i < n; ++i) {
    for (; next_change < changes.size() && changes[next_change].t <= samples[i].t + 1e-9; ++next_change) {
      HoldPoint& p = live[static_cast<std::size_t>(changes[next_change].hold)];
      p.x = changes[next_change].x;
      p.y = changes[next_change].y;
    }
    const std::vector<int>& h = tracker.update(samples[i].tip_xy.data());
    std::copy(h.begin(), h.end(), held.begin() + static_cast<std::ptrdiff_t>(i * nt));
  }

  // Holding intervals -> grasps, per limb.
  std::vector<std::vector<int>> grasp_hold_index(nt);  // per limb, index into holds
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> grasp_samples(nt);  // first, last sample
  for (std::size_t k = 0; k < nt; ++k) {
    std::size_t i = 0;
    while (i < n) {
      const int h = held[i * nt + k];
      if (h < 0) {
        ++i;
        continue;
      }
      std::size_t last = i;
      while (last + 1 < n && held[(last + 1) * nt + k] == h) ++last;
      const double start = samples[i].t;
      const double end = samples[last].t + dt[last];
      if (end - start >= options.t_grasp_min - kGraspTimeTolerance) {
        m.grasps.push_back(Grasp{static_cast<int>(k), holds[static_cast<std::size_t>(h)].id, start, end});
        m.hold_sequence[k].push_back(holds[static_cast<std::size_t>(h)].id);
        grasp_hold_index[k].push_back(h);
        grasp_samples[k].push_back({i, last});
      }
      i = last + 1;
    }
  }
  std::stable_sort(m.grasps.begin(), m.grasps.end(), [](const Grasp& a, const Grasp& b) {
    return std::tie(a.start, a.limb) < std::tie(b.start, b.limb);
  });

  // The finish rule: the first grasp of a finish hold by a finish limb, at its start.
  if (finish_rule) {
    for (std::size_t k = 0; k < nt && k < 32; ++k) {
      if (!((options.finish_limbs >> k) & 1u)) continue;
      for (std::size_t g = 0; g < grasp_hold_index[k].size(); ++g) {
        const int h = grasp_hold_index[k][g];
        if (std::find(options.finish_holds.begin(), options.finish_holds.end(), h) == options.finish_holds.end()) continue;
        const double start = samples[grasp_samples[k][g].first].t;
        if (!m.climbed || start < m.climb_time) m.climb_time = start;
        m.climbed = true;
        break;  // a limb's later grasps start later
      }
    }
  }

  for (std::size_t k = 0; k < nt; ++k) {
    const auto& seq = grasp_hold_index[k];
    for (std::size_t g = 1; g < seq.size(); ++g) {
      if (!(holds[static_cast<std::size_t>(seq[g])].y < holds[static_cast<std::size_t>(seq[g - 1])].y)) continue;
      bool released = false;
      for (std::size_t i = grasp_samples[k][g - 1].second + 1; i < grasp_samples[k][g].first && !released; ++i)
        released = held[i * nt + k] < 0;
      if (released) ++m.downward_regrasps;
    }
  }

  // Support.
  double w_ge2 = 0.0, w_ge3 = 0.0;
  int c_ge2 = 0, c_ge3 = 0;
  m.support_min = ntips;
  for (std::size_t i = 0; i < n; ++i) {
    int support = 0;
    for (std::size_t k = 0; k < nt; ++k)
      if (held[i * nt + k] >= 0) ++support;
    m.support_min = std::min(m.support_min, support);
    if (support >= 2) {
      w_ge2 += dt[i];
      ++c_ge2;
    }
    if (support >= 3) {
      w_ge3 += dt[i];
      ++c_ge3;
    }
  }
  if (m.duration > 0.0) {
    m.share_support_ge2 = std::min(1.0, w_ge2 / m.duration);
    m.share_support_ge3 = std::min(1.0, w_ge3 / m.duration);
  } else {
    m.share_support_ge2 = static_cast<double>(c_ge2) / static_cast<double>(n);
    m.share_support_ge3 = static_cast<double>(c_ge3) / static_cast<double>(n);
  }
  m.max_limbs_in_flight = ntips - m.support_min;
  return m;
}

double quantile_linear(std::vector<double> values, double q) {
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("quantile_linear: q must be in [0, 1]");
  for (double v : values)
    if (std::isnan(v)) throw std::invalid_argument("quantile_linear: NaN value");
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  return common::quantile_sorted(values, q);
}

SolveTimeStats solve_time_stats(const std::vector<double>& seconds, double dt_ctrl) {
  if (!(dt_ctrl > 0.0)) throw std::invalid_argument("solve_time_stats: dt_ctrl must be > 0");
  for (double s : seconds)
    if (!(s >= 0.0)) throw std::invalid_argument("solve_time_stats: negative or NaN solve time");
  SolveTimeStats st;
  st.count = static_cast<int>(seconds.size());
  if (seconds.empty()) return st;

  std::vector<double> ms(seconds.size());
  for (std::size_t i = 0; i < seconds.size(); ++i) {
    ms[i] = seconds[i] * 1e3;
    st.deadline_misses += seconds[i] > dt_ctrl;
  }
  std::sort(ms.begin(), ms.end());
  double sum = 0.0;
  for (double v : ms) sum += v;
  st.mean = sum / static_cast<double>(ms.size());
  st.median = common::quantile_sorted(ms, 1, 2);
  st.p95 = common::quantile_sorted(ms, 95, 100);
  st.max = ms.back();
  st.realtime_factor = ratio(dt_ctrl * 1e3, st.median);
  st.realtime_factor_p95 = ratio(dt_ctrl * 1e3, st.p95);
  return st;
}

}  // namespace climb::solver
