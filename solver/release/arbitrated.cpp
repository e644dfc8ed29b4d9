#include "solver/release/arbitrated.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/limbs.h"
#include "solver/planner/reachability.h"

namespace climb::solver {

// The release arbitration of docs/method.md §8, as state carried between updates:
//  * one limb at a time may let go: the holding limb with the largest Qh (ties
//    to the lowest tip); it stays designated until it grasps a new hold;
//  * its field sums only the free holds above the one it left (a foot's only
//    those below the waist + foot_above; a hand's may include the other hand's
//    with match_hands); every other limb's field holds only its own hold,
//    with Sm and Smf multiplied by holding_weight;
//  * after regrasp_timeout without a new grasp (and again after every further
//    timeout) its field is the one free hold, no lower than the one it left and
//    within reach, nearest to its tip (the old hold if none is);
//  * its grasp is any free hold, no lower than the one it left, held for
//    t_grasp_min; holding limbs have no speed reward (Sh = 0), the waist keeps its;
//  * every Qh is clamped to [0, qh_max] (and optionally leaks).
ArbitratedRelease::ArbitratedRelease(const climb_model& m, const std::vector<WallHold>& wall, const ClimbOptions& o,
                                     bool follow_plan)
    : m_(m), wall_(wall), o_(o), follow_plan_(follow_plan), own_(m.ntips, -1), near_count_(m.ntips, 0), near_hold_(m.ntips, -1),
      root_link_(m.ntips, -1), reach_(m.ntips, 0.0), points_(2 * (m.nlinks + 1)) {
    // A limb is the chain of links from its tip up to the first link shared with
    // another limb (the torso for an arm, the pelvis for a leg); its root is
    // where that chain starts and its reach the chain's length.
    std::vector<int> children(m.nlinks, 0);
    for (int i = 0; i < m.nlinks; ++i)
        if (m.link_parent[i] >= 0) ++children[m.link_parent[i]];
    for (int k = 0; k < m.ntips; ++k) {
        int link = m.tip_link[k];
        reach_[k] = m.link_length[link];
        while (m.link_parent[link] >= 0 && children[m.link_parent[link]] == 1) {
            link = m.link_parent[link];
            reach_[k] += m.link_length[link];
        }
        root_link_[k] = m.link_parent[link];  // -1: the limb hangs off the waist
    }
    if (o.lookahead) {
        planner::PlanOptions po = planner::rules_of(o);
        po.goal_height = o.goal_height;
        po.finish = o.finish_holds;
        score_ = planner::moves_to_goal(m, wall, po);
    }
}

// lookahead: the lowest score among limb k's candidates on leaving `left`.
int ArbitratedRelease::best_score(int k, int left, double waist_y) const {
    int best = planner::kUnreachable;
    for (std::size_t j = 0; j < wall_.size(); ++j)
        if (((wall_[j].mask >> k) & 1u) && candidate(k, static_cast<int>(j), left, waist_y))
            best = std::min(best, score_[k][j]);
    return best;
}

// A candidate of the moving limb, and with lookahead one of the best-scored
// (flying_best_: best_score once per update, not once per hold).
bool ArbitratedRelease::best_candidate(int k, int j, int left, double waist_y) const {
    if (!candidate(k, j, left, waist_y)) return false;
    return score_.empty() || score_[k][j] <= flying_best_;
}

// Each limb starts attached to the hold nearest its tip.
void ArbitratedRelease::start(const LoopState& s, Ocp& ocp) {
    for (int k = 0; k < m_.ntips; ++k) own_[k] = nearest_hold(wall_, k, s.tips);
    if (o_.guide_step > 0) {
        // One more hold in the OCP, after the wall's: the guide well (no limb's yet).
        guide_ = ocp.n_holds();
        ocp.holds.insert(ocp.holds.end(), {0.0, 0.0, 0.0, 0.0});
    }
    update(s, ocp);
}

// Decide fields and weights for this update; writes the hold masks and the
// Sm/Smf/Sh blocks of p.
void ArbitratedRelease::update(const LoopState& s, Ocp& ocp) {
    const double t = s.t, waist_y = s.x[m_.nlinks + 1];
    m_.link_points(s.x, points_.data());
    detect_grasp(t, s.tips, waist_y);
    // A limb whose hold is gone (the controller was told: its mask no longer has the
    // limb) holds nothing: it is let go at once, from that hold, before any other
    // choice (left to choose_limb it would wait for itself to be back on its hold).
    for (int k = 0; flying_ < 0 && k < m_.ntips; ++k)
        if (own_[k] >= 0 && !((wall_[own_[k]].mask >> k) & 1u)) designate(k, t);
    if (flying_ < 0) choose_limb(t, s.tips, waist_y, s.qh);
    // A moving limb whose field has emptied (the waist moved, a hold was taken)
    // would be pulled by nothing but its speed reward: it settles at once.
    if (flying_ >= 0 && t - since_ < o_.regrasp_timeout && !has_candidate(flying_, waist_y))
        since_ = t - o_.regrasp_timeout;
    if (!score_.empty() && flying_ >= 0) flying_best_ = best_score(flying_, left_, waist_y);
    for (std::size_t j = 0; j < wall_.size(); ++j) {
        unsigned mask = 0;
        for (int k = 0; k < m_.ntips; ++k)
            if (visible(k, static_cast<int>(j), t, waist_y)) mask |= 1u << k;
        ocp.holds[j * CLIMB_HOLD_STRIDE + 3] = static_cast<double>(mask & wall_[j].mask);
    }
    if (guide_ >= 0) place_guide(t, s.tips, waist_y, ocp);
    if (follow_plan_) place_pose(ocp);
    for (int k = 0; k < m_.ntips; ++k) {
        // Only a limb that is looking for a higher hold is free of the holding
        // weight and rewarded for rising; one that settles after its timeout is
        // held like the others (it may have to go back down). Holding limbs get
        // no speed reward: with every Qh near its clamp, the rewards of four limbs
        // and the waist outweigh every well and the whole body lunges up the wall
        // off its holds (watched near the top of both walls); the waist's reward
        // alone lifts the body between the holds.
        const bool searching = k == flying_ && t - since_ < o_.regrasp_timeout;
        const double w = searching ? 1.0 : o_.holding_weight;
        ocp.p[m_.p_sm + k] = o_.sm(m_, k) * w;
        ocp.p[m_.p_smf + k] = o_.smf(m_, k) * w;
        ocp.p[m_.p_sh + k] = searching ? o_.sh(m_, k) : 0.0;
    }
}

// The guide well of the searching limb: guide_step from its tip towards the nearest
// hold its field offers, while that hold is farther than guide_step (nearer, its own
// well pulls). Only the OCP sees it: grasps are of the wall's holds.
void ArbitratedRelease::place_guide(double t, const double* tips, double waist_y, Ocp& ocp) const {
    double* g = &ocp.holds[static_cast<std::size_t>(guide_) * CLIMB_HOLD_STRIDE];
    g[3] = 0.0;  // no limb's
    const int k = flying_;
    if (k < 0) return;
    int target = -1;
    double best = std::numeric_limits<double>::infinity();
    // Settling after its timeout: towards the one hold it may take (a limb stuck
    // between holds, 0.3 m from the nearest, is pulled by no well at all).
    if (t - since_ >= o_.regrasp_timeout) {
        target = fallback_ >= 0 ? fallback_ : left_;
        best = distance(k, tips, target);
    }
    for (std::size_t j = 0; target < 0 && j < wall_.size(); ++j) {
        if (!((wall_[j].mask >> k) & 1u) || !visible(k, static_cast<int>(j), t, waist_y)) continue;
        const double d = distance(k, tips, static_cast<int>(j));
        if (d < best) {
            best = d;
            target = static_cast<int>(j);
        }
    }
    if (target < 0 || best <= o_.guide_step) return;
    const double f = o_.guide_step / best;
    g[0] = tips[2 * k] + f * (wall_[target].x - tips[2 * k]);
    g[1] = tips[2 * k + 1] + f * (wall_[target].y - tips[2 * k + 1]);
    g[2] = wall_[target].s;
    g[3] = static_cast<double>(1u << k);
}

// The planner's pose as the cost's reference: the move's `before` while every
// limb holds, its `reach` while its limb is in flight; none after the last move.
void ArbitratedRelease::place_pose(Ocp& ocp) const {
    const std::vector<double>* pose = nullptr;
    if (o_.pose_weight > 0 && next_move_ < o_.planned_moves.size()) {
        const auto& mv = o_.planned_moves[next_move_];
        pose = flying_ >= 0 ? &mv.reach : &mv.before;
        if (pose->size() != static_cast<std::size_t>(m_.nq)) pose = nullptr;
    }
    ocp.p[m_.p_pose_weight] = pose ? o_.pose_weight : 0.0;
    for (int i = 0; i < m_.nq; ++i) ocp.p[m_.p_pose + i] = pose ? (*pose)[i] : 0.0;
}

// Clamps and leak belong to the arbitration; the patent's rule has neither.
void ArbitratedRelease::adjust_qh(double dt, std::vector<double>& qh) const {
    if (o_.qh_leak > 0)
        for (double& q : qh) q -= o_.qh_leak * dt * q;
    if (o_.qh_max > 0)
        for (double& q : qh) q = std::clamp(q, 0.0, o_.qh_max);
}

// Within reach_fraction of the limb's length from its root, in the current pose.
bool ArbitratedRelease::reachable(int k, int j) const {
    const int r = root_link_[k] + 1;  // index into link_points: 0 = waist
    const double d = std::hypot(wall_[j].x - points_[2 * r], wall_[j].y - points_[2 * r + 1]);
    return d <= o_.reach_fraction * reach_[k];
}

double ArbitratedRelease::distance(int k, const double* tips, int j) const {
    return std::hypot(tips[2 * k] - wall_[j].x, tips[2 * k + 1] - wall_[j].y);
}

// Free for limb `self`: no other limb holds it, or (match_hands) only the other hand.
bool ArbitratedRelease::free_hold(int j, int self) const {
    const bool matching = o_.match_hands && !is_foot(m_, self);
    for (int k = 0; k < m_.ntips; ++k)
        if (k != self && own_[k] == j && !(matching && !is_foot(m_, k))) return false;
    return true;
}

// A hold limb k may reach for when it lets go of hold `left`.
bool ArbitratedRelease::candidate(int k, int j, int left, double waist_y) const {
    if (follow_plan_) {
        if (next_move_ >= o_.planned_moves.size()) return false;
        const auto& mv = o_.planned_moves[next_move_];
        return mv.limb == k && mv.hold == j;
    }
    const bool above = wall_[j].y > wall_[left].y + 1e-9;
    const bool foot_ok = !is_foot(m_, k) || wall_[j].y < waist_y + o_.foot_above;
    return j != left && above && foot_ok && free_hold(j, k) && reachable(k, j);
}

// Whether hold j is in limb k's field now.
bool ArbitratedRelease::visible(int k, int j, double t, double waist_y) const {
    if (k != flying_) return own_[k] == j;
    if (t - since_ >= o_.regrasp_timeout) return j == (fallback_ >= 0 ? fallback_ : left_);
    return best_candidate(k, j, left_, waist_y);
}

// A grasp: the designated limb within r_grasp of a hold of its field other than
// the one it left, for t_grasp_min.
void ArbitratedRelease::detect_grasp(double t, const double* tips, double waist_y) {
    if (flying_ < 0) return;
    const int k = flying_;
    // Any free hold no lower than the one it left counts, in its field or not
    // (a foot that reaches a hold just above the waist has climbed); one another
    // limb holds, or a lower one, does not: passing over it is not a grasp.
    int j = -1;
    double grasp_d = o_.metrics.r_grasp;
    for (std::size_t i = 0; i < wall_.size(); ++i) {
        const double d = distance(k, tips, static_cast<int>(i));
        bool ok = wall_[i].y >= wall_[left_].y - 1e-9 && free_hold(static_cast<int>(i), k);
        if (follow_plan_) ok = static_cast<int>(i) == left_ || candidate(k, static_cast<int>(i), left_, waist_y);
        if (d <= grasp_d && ok && ((wall_[i].mask >> k) & 1u)) {
            grasp_d = d;
            j = static_cast<int>(i);
        }
    }
    if (j >= 0 && j == near_hold_[k]) ++near_count_[k];
    else near_count_[k] = j >= 0 ? 1 : 0;
    near_hold_[k] = j;
    const bool timed_out = t - since_ >= o_.regrasp_timeout;
    const bool allowed = j >= 0 && (timed_out || j != left_);
    if (allowed && near_count_[k] * o_.dt_ctrl >= o_.metrics.t_grasp_min - 1e-9) {
        own_[k] = j;
        flying_ = -1;
        if (follow_plan_ && j != left_) ++next_move_;
    }
    // Every regrasp_timeout in flight: the nearest free hold no lower than the
    // one it left (that hold included) within reach; the old hold when none is.
    // Re-chosen at each timeout: a limb pushed away from its choice (the body
    // moved on) is not left chasing a well too far to pull it.
    const int period = static_cast<int>((t - since_) / o_.regrasp_timeout + 1e-9);
    if (period > fallback_period_) {
        fallback_period_ = period;
        int best = -1;
        double best_d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < wall_.size(); ++i) {
            const int h = static_cast<int>(i);
            if (wall_[i].y < wall_[left_].y - 1e-9 || !free_hold(h, k) || !((wall_[i].mask >> k) & 1u)) continue;
            if (h != left_ && ((is_foot(m_, k) && wall_[i].y >= waist_y + o_.foot_above) || !reachable(k, h))) continue;
            const double d = distance(k, tips, h);
            if (d < best_d) {
                best_d = d;
                best = h;
            }
        }
        fallback_ = best >= 0 && !follow_plan_ ? best : left_;
    }
}

bool ArbitratedRelease::has_candidate(int k, double waist_y) const {
    for (std::size_t j = 0; j < wall_.size(); ++j)
        if (((wall_[j].mask >> k) & 1u) && candidate(k, static_cast<int>(j), own_[k], waist_y)) return true;
    return false;
}

// Designate the holding limb with the largest Qh; only limbs at their own hold count.
void ArbitratedRelease::choose_limb(double t, const double* tips, double waist_y, const double* qh) {
    int best = -1;
    for (int k = 0; k < m_.ntips; ++k) {
        if (own_[k] < 0 || distance(k, tips, own_[k]) > o_.metrics.r_grasp) continue;
        if (!has_candidate(k, waist_y)) continue;
        if (!score_.empty()) {
            // A limb whose move gains goes before one whose move does not.
            const bool gains = best_score(k, own_[k], waist_y) < score_[k][own_[k]];
            const bool best_gains = best >= 0 && best_score(best, own_[best], waist_y) < score_[best][own_[best]];
            if (best >= 0 && gains != best_gains) {
                if (gains) best = k;
                continue;
            }
        }
        if (best < 0 || qh[k] > qh[best] || (qh[k] == qh[best] && tips[2 * k + 1] < tips[2 * best + 1])) best = k;
    }
    // Every limb must be holding before one may go (none is still returning).
    for (int k = 0; k < m_.ntips; ++k)
        if (own_[k] < 0 || distance(k, tips, own_[k]) > o_.metrics.r_grasp) return;
    if (best < 0) return;
    designate(best, t);
}

void ArbitratedRelease::designate(int k, double t) {
    flying_ = k;
    left_ = own_[k];
    since_ = t;
    fallback_ = -1;
    fallback_period_ = 0;
    near_count_[k] = 0;
    near_hold_[k] = -1;
}

}  // namespace climb::solver
