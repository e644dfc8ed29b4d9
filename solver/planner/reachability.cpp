#include "solver/planner/reachability.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "solver/limbs.h"
#include "solver/planner/stance_ik.h"
#include "solver/start_pose.h"

namespace climb::solver::planner {

const char* verdict_name(Verdict v) {
    switch (v) {
        case Verdict::Climbable: return "climbable";
        case Verdict::Unclimbable: return "unclimbable";
        case Verdict::SearchLimit: return "search_limit";
    }
    return "?";
}

namespace {

// The robot's limbs as the arbitration measures them (ArbitratedRelease's
// constructor): a limb is the chain from its tip up to the first link shared with
// another limb; its root is where that chain starts, its reach the chain's length.
// Besides: each tip's path length to the waist, and between every two tips along
// the link tree (bounds that reject impossible stances before any IK).
struct Anatomy {
    std::vector<int> root_link;   // per tip: the link its chain hangs off (-1 = waist)
    std::vector<double> reach;    // per tip: its chain's length
    std::vector<double> to_waist; // per tip: path length to the waist
    std::vector<double> span;     // ntips x ntips: path length between two tips
    std::vector<double> root_up;  // per tip: path length from the waist to its root
    std::vector<bool> foot;

    explicit Anatomy(const climb_model& m) {
        const int nt = m.ntips;
        std::vector<int> children(m.nlinks, 0);
        for (int i = 0; i < m.nlinks; ++i)
            if (m.link_parent[i] >= 0) ++children[m.link_parent[i]];
        // Per tip: the links from its tip to the waist, tip first.
        std::vector<std::vector<int>> path(nt);
        for (int k = 0; k < nt; ++k) {
            for (int l = m.tip_link[k]; l >= 0; l = m.link_parent[l]) path[k].push_back(l);
            int link = m.tip_link[k];
            double r = m.link_length[link];
            while (m.link_parent[link] >= 0 && children[m.link_parent[link]] == 1) {
                link = m.link_parent[link];
                r += m.link_length[link];
            }
            root_link.push_back(m.link_parent[link]);
            double up = 0.0;
            for (int l = m.link_parent[link]; l >= 0; l = m.link_parent[l]) up += m.link_length[l];
            root_up.push_back(up);
            reach.push_back(r);
            double w = 0.0;
            for (int l : path[k]) w += m.link_length[l];
            to_waist.push_back(w);
            foot.push_back(is_foot(m, k));
        }
        span.assign(nt * nt, 0.0);
        for (int a = 0; a < nt; ++a)
            for (int b = 0; b < nt; ++b) {
                double s = 0.0;
                for (int l : path[a])
                    if (std::find(path[b].begin(), path[b].end(), l) == path[b].end()) s += m.link_length[l];
                for (int l : path[b])
                    if (std::find(path[a].begin(), path[a].end(), l) == path[a].end()) s += m.link_length[l];
                span[a * nt + b] = s;
            }
    }
};

// A stance found: its holds, and once closed (its move checked, its pose known)
// the move that reached it with the fewest moves.
// An estimate for stances from which the goal is out of reach (searched last).
constexpr int kNever = kUnreachable;

struct Node {
    std::vector<int> holds;  // per tip: index into the wall
    int estimate = 0;        // a lower bound of the moves still needed
    int best = 0;            // the fewest moves of an open entry for it
    bool closed = false;
    std::vector<double> x;   // closed: a holding pose (the one the moves from here start from)
    std::vector<double> reach;  // closed: the pose its move's IK ended in (before the waist's raise)
    int parent = -1;
    int limb = -1, from = -1, to = -1;  // closed: the move that reached it (hold indices)
    int moves = 0;           // closed: the fewest moves
};

// A move not yet checked (lazy A*: the IK of a move runs only when it is the
// best open one, most moves found are never checked). Best first: fewest moves +
// estimate; on a tie the deeper entry (more moves made, fewer to go: A* then
// walks one promising line instead of every equally good one, 2-10x fewer
// expansions on the bundled walls), then the higher waist of the stance it
// leaves, then the order the stances were found in (deterministic).
struct Entry {
    int f, moves;
    double waist;
    int node, parent, limb;
    bool operator<(const Entry& o) const {
        if (f != o.f) return f < o.f;
        if (moves != o.moves) return moves > o.moves;
        if (waist != o.waist) return waist > o.waist;
        if (node != o.node) return node < o.node;
        return parent < o.parent;
    }
};

class Search {
public:
    Search(const climb_model& m, const std::vector<WallHold>& wall, const PlanOptions& o)
        : m_(m), wall_(wall), o_(o), body_(m), nt_(m.ntips), wy_(m.nlinks + 1),
          ik_(m, StanceIkOptions{o.r_grasp, o.floor_y, o.floor_tolerance}), targets_(2 * m.ntips),
          weights_(m.ntips, 1.0), points_(2 * (m.nlinks + 1)) {
        for (int h : o.finish)
            if (h < 0 || h >= static_cast<int>(wall.size())) throw std::invalid_argument("climb plan: a finish hold is not on the wall");
        limb_distances();
    }

    PlanResult run();
    const std::vector<std::vector<int>>& distances() const { return dist_; }

private:
    const climb_model& m_;
    const std::vector<WallHold>& wall_;
    const PlanOptions& o_;
    Anatomy body_;
    int nt_, wy_;
    StanceIk ik_;
    std::vector<double> targets_, weights_, points_;
    std::vector<std::vector<int>> dist_;  // per limb, per hold: limb_distances
    std::vector<Node> nodes_;
    std::map<std::vector<int>, int> index_;  // stance -> node
    std::set<Entry> open_;

    void set_targets(const std::vector<int>& holds) {
        for (int k = 0; k < nt_; ++k) targets_[2 * k] = wall_[holds[k]].x, targets_[2 * k + 1] = wall_[holds[k]].y;
    }
    std::vector<int> ids(const std::vector<int>& holds) const {
        std::vector<int> v;
        for (int h : holds) v.push_back(wall_[h].id);
        return v;
    }
    double rise(int k) const;
    void limb_distances();
    int estimate(const std::vector<int>& holds) const;
    bool start_pose(const std::vector<int>& holds, std::vector<double>& x);
    bool compatible(const std::vector<int>& holds, int k) const;
    bool move(const std::vector<double>& from, const std::vector<int>& holds, int k, int j, std::vector<double>& x);
    bool finished(const Node& n) const;
    void expand(int node);
};

// How far one move can raise limb k's hold. Two bounds, the smaller holds:
//  * the tip leaves from within r_grasp of its hold and within its reach of its
//    root, and the new hold is within reach_fraction x reach of that root;
//  * the waist is at most any hold + that limb's path to the waist + r_grasp
//    above it (so at most y_k + path_k + r_grasp, whichever limb is lowest in
//    this sense), and a hand's new hold is at most its root's path above the
//    waist plus reach_fraction x reach, a foot's below the waist.
double Search::rise(int k) const {
    const double above = body_.foot[k] ? o_.foot_above : body_.root_up[k] + o_.reach_fraction * body_.reach[k];
    return std::min(body_.to_waist[k] + o_.r_grasp + above, (1 + o_.reach_fraction) * body_.reach[k] + o_.r_grasp);
}

// Per limb and hold: the fewest moves that limb alone needs from that hold to a
// goal hold, over the holds its mask allows, each move rising by at most rise(k)
// and spanning at most (1 + reach_fraction) x reach + r_grasp. A goal hold: for
// the waist goal, one at least goal_height - path_k - r_grasp high (the waist
// stays within that of every hold); for finish holds, a finish hold (hands only).
// Moves go strictly up: the holds from the top down, each after those above it.
void Search::limb_distances() {
    const int n = static_cast<int>(wall_.size());
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return wall_[a].y > wall_[b].y; });
    dist_.assign(nt_, std::vector<int>(n, kNever));
    for (int k = 0; k < nt_; ++k) {
        const double up = rise(k), span = (1 + o_.reach_fraction) * body_.reach[k] + o_.r_grasp;
        for (int i : order) {
            const bool usable = (wall_[i].mask >> k) & 1u;
            bool goal = false;
            if (o_.finish.empty())
                goal = wall_[i].y >= o_.goal_height - body_.to_waist[k] - o_.r_grasp;
            else
                goal = !body_.foot[k] && std::find(o_.finish.begin(), o_.finish.end(), i) != o_.finish.end();
            if (goal && usable) {
                dist_[k][i] = 0;
                continue;
            }
            for (int j = 0; j < n; ++j) {
                const double dy = wall_[j].y - wall_[i].y;
                if (dist_[k][j] >= kNever || !((wall_[j].mask >> k) & 1u) || !(dy > 1e-9) || dy > up) continue;
                if (std::hypot(wall_[j].x - wall_[i].x, dy) > span) continue;
                dist_[k][i] = std::min(dist_[k][i], dist_[k][j] + 1);
            }
        }
    }
}

// A lower bound of the moves from a stance to the goal (A*'s heuristic): for the
// waist goal every limb must get to a goal hold of its own, so the sum of the
// limbs' distances; for finish holds one hand, so the smallest hand distance. It
// never overestimates and drops by at most 1 per move (consistent), so the first
// goal stance expanded has the fewest moves. kNever: the goal cannot be reached
// from here (such stances are still searched last, for the highest waist).
int Search::estimate(const std::vector<int>& holds) const {
    if (!o_.finish.empty()) {
        int best = kNever;
        for (int k = 0; k < nt_; ++k)
            if (!body_.foot[k]) best = std::min(best, dist_[k][holds[k]]);
        return best;
    }
    int n = 0;
    for (int k = 0; k < nt_; ++k) {
        if (dist_[k][holds[k]] >= kNever) return kNever;
        n += dist_[k][holds[k]];
    }
    return n;
}

// The start stance's pose: the closed loop's own start fit (lifted out of the
// floor), else the IK from it, from the nominal pose moved under the holds, and
// from that pose moved up or down.
bool Search::start_pose(const std::vector<int>& holds, std::vector<double>& x) {
    set_targets(holds);
    if (ik_.holds(targets_.data(), weights_.data(), x)) return true;
    std::vector<double> fitted = x;
    if (ik_.solve(targets_.data(), weights_.data(), fitted)) return x = fitted, true;
    // The nominal pose translated so that its tips' centroid sits on the holds'.
    std::vector<double> seed = nominal_under(m_, targets_.data());
    if (ik_.solve(targets_.data(), weights_.data(), seed)) return x = seed, true;
    // That seed raised or lowered: the IK from one seed is local, and a start low
    // on the wall (MoonBoard starts at 0.57 m with the feet on the floor) needs the
    // waist well below the centroid's (a stance with no pose in reach of the seeds
    // but one was refused on 11 of the 262 MoonBoard walls, 4 of them needlessly).
    for (const double dy : {-0.2, -0.4, -0.6, -0.8, 0.2, 0.4}) {
        std::vector<double> moved = seed;
        moved[wy_] += dy;
        if (ik_.solve(targets_.data(), weights_.data(), moved)) return x = moved, true;
    }
    return false;
}

// Every two holds of the stance no farther apart than the link tree lets the
// tips be (a necessary condition, before any IK), checked for limb k's hold.
bool Search::compatible(const std::vector<int>& holds, int k) const {
    const WallHold& a = wall_[holds[k]];
    for (int l = 0; l < nt_; ++l) {
        if (l == k) continue;
        const WallHold& b = wall_[holds[l]];
        if (std::hypot(a.x - b.x, a.y - b.y) > body_.span[k * nt_ + l] + 2 * o_.r_grasp) return false;
    }
    return true;
}

// Limb k moves from its hold to hold j, the others holding all the way: its tip's
// target follows the straight line between the two holds in steps of move_step,
// each pose the IK from the one before (the moving tip weighted lightly until the
// last step, so a point of the line it cannot reach does not pull the others off);
// after every step the others must hold, and at the end every tip. An
// approximation of "one continuous family of poses": the line is one path of the
// tip among many, and the IK may miss a family that exists.
bool Search::move(const std::vector<double>& from, const std::vector<int>& holds, int k, int j, std::vector<double>& x) {
    x = from;
    set_targets(holds);  // holds[k] is still the one it leaves
    const double x0 = targets_[2 * k], y0 = targets_[2 * k + 1];
    const double dx = wall_[j].x - x0, dy = wall_[j].y - y0;
    const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(dx, dy) / o_.move_step)));
    for (int s = 1; s <= steps; ++s) {
        const bool last = s == steps;
        targets_[2 * k] = x0 + dx * s / steps;
        targets_[2 * k + 1] = y0 + dy * s / steps;
        weights_[k] = last ? 1.0 : 0.1;
        ik_.solve(targets_.data(), weights_.data(), x, 1e-4);
        if (!last) {
            weights_[k] = 0.0;
            const bool others = ik_.holds(targets_.data(), weights_.data(), x);
            weights_[k] = 1.0;
            if (!others) return false;
        }
    }
    weights_[k] = 1.0;
    return ik_.holds(targets_.data(), weights_.data(), x);
}

bool Search::finished(const Node& n) const {
    for (int k = 0; k < nt_; ++k)
        if (!body_.foot[k] && std::find(o_.finish.begin(), o_.finish.end(), n.holds[k]) != o_.finish.end()) return true;
    return false;
}

// The moves the arbitration would allow from node `i` (solver/release/arbitrated.cpp,
// ArbitratedRelease::candidate), in the pose the stance was reached in: a limb
// leaves its hold for a hold its mask allows, strictly higher, free of the others,
// for a foot below the waist, within reach_fraction of the limb's reach from its
// root. Each is opened unchecked (its IK runs when it is the best open entry),
// unless its stance is closed or open with fewer moves.
void Search::expand(int i) {
    const std::vector<double>& x = nodes_[i].x;
    const std::vector<int> holds = nodes_[i].holds;
    const int moves = nodes_[i].moves + 1;
    m_.link_points(x.data(), points_.data());
    const double waist_y = x[wy_];
    for (int k = 0; k < nt_; ++k) {
        const int left = holds[k], r = body_.root_link[k] + 1;  // link_points index: 0 = waist
        for (int j = 0; j < static_cast<int>(wall_.size()); ++j) {
            const WallHold& h = wall_[j];
            if (j == left || !((h.mask >> k) & 1u) || !(h.y > wall_[left].y + 1e-9)) continue;
            if (body_.foot[k] && !(h.y < waist_y + o_.foot_above)) continue;
            if (std::hypot(h.x - points_[2 * r], h.y - points_[2 * r + 1]) > o_.reach_fraction * body_.reach[k]) continue;
            bool taken = false;
            for (int l = 0; l < nt_; ++l)
                taken |= l != k && holds[l] == j && !(o_.match_hands && !body_.foot[k] && !body_.foot[l]);
            if (taken) continue;
            std::vector<int> stance = holds;
            stance[k] = j;
            if (!compatible(stance, k)) continue;
            int n = -1;
            if (const auto found = index_.find(stance); found != index_.end()) {
                n = found->second;
                if (nodes_[n].closed || nodes_[n].best < moves) continue;
            } else {
                n = static_cast<int>(nodes_.size());
                nodes_.emplace_back();
                nodes_[n].holds = stance;
                nodes_[n].estimate = estimate(stance);
                index_.emplace(std::move(stance), n);
            }
            nodes_[n].best = moves;
            open_.insert({moves + nodes_[n].estimate, moves, waist_y, n, i, k});
        }
    }
}

PlanResult Search::run() {
    PlanResult res;
    StartPose start = fit_start_pose(m_, wall_, o_.start, true, WallBounds{o_.floor_y}, start_lift_weight);
    res.start_stance = ids(start.holds);
    res.highest_stance = res.start_stance;
    res.highest_waist = start.x[wy_];
    res.start_feasible = start_pose(start.holds, start.x);
    if (!res.start_feasible) return res;  // nothing may let go: the arbitration needs every limb holding
    res.start_pose.assign(start.x.begin(), start.x.begin() + m_.nq);
    nodes_.emplace_back();
    nodes_[0].holds = start.holds;
    nodes_[0].x = start.x;
    nodes_[0].estimate = estimate(start.holds);
    index_[start.holds] = 0;
    open_.insert({nodes_[0].estimate, 0, start.x[wy_], 0, -1, -1});
    res.highest_waist = -HUGE_VAL;
    std::vector<double> to;
    while (!open_.empty()) {
        if (res.expanded >= o_.max_expanded) {
            res.verdict = Verdict::SearchLimit;
            res.stances = static_cast<int>(nodes_.size());
            return res;
        }
        const Entry e = *open_.begin();
        open_.erase(open_.begin());
        const int i = e.node;
        if (nodes_[i].closed) continue;
        if (e.parent >= 0) {
            const Node& p = nodes_[e.parent];
            const int j = nodes_[i].holds[e.limb];
            ++res.moves_checked;
            if (!move(p.x, p.holds, e.limb, j, to)) continue;  // another entry may still reach the stance
            Node& n = nodes_[i];
            n.x = to;
            n.reach = to;
            n.parent = e.parent;
            n.limb = e.limb;
            n.from = p.holds[e.limb];
            n.to = j;
        }
        Node& n = nodes_[i];
        n.closed = true;
        n.moves = e.moves;
        ++res.expanded;
        bool goal = !o_.finish.empty() && finished(n);
        // The waist's highest holding pose: only where it could matter (the tips
        // bound the waist to min over limbs of hold y + path + r_grasp).
        double bound = HUGE_VAL;
        for (int k = 0; k < nt_; ++k) bound = std::min(bound, wall_[n.holds[k]].y + body_.to_waist[k] + o_.r_grasp);
        {
            std::vector<double> x = n.x;
            set_targets(n.holds);
            const double y = std::max(n.x[wy_], ik_.raise_waist(targets_.data(), x));
            n.x = x;
            if (y > res.highest_waist) {
                res.highest_waist = y;
                res.highest_stance = ids(n.holds);
            }
            goal |= o_.finish.empty() && y >= o_.goal_height;
        }
        if (goal) {
            res.verdict = Verdict::Climbable;
            res.moves = n.moves;
            res.goal_stance = ids(n.holds);
            res.highest_stance = res.goal_stance;
            for (int c = i; nodes_[c].parent >= 0; c = nodes_[c].parent) {
                const Node& s = nodes_[c];
                const auto nq = static_cast<std::ptrdiff_t>(m_.nq);
                res.sequence.push_back({s.limb, wall_[s.from].id, wall_[s.to].id, s.x[wy_],
                                        std::vector<double>(s.reach.begin(), s.reach.begin() + nq),
                                        std::vector<double>(s.x.begin(), s.x.begin() + nq)});
            }
            std::reverse(res.sequence.begin(), res.sequence.end());
            res.start_raised.assign(nodes_[0].x.begin(), nodes_[0].x.begin() + m_.nq);
            res.stances = static_cast<int>(nodes_.size());
            return res;
        }
        expand(i);
    }
    res.verdict = Verdict::Unclimbable;
    res.stances = static_cast<int>(nodes_.size());
    return res;
}

}  // namespace

PlanOptions rules_of(const ClimbOptions& o) {
    PlanOptions p;
    p.r_grasp = o.metrics.r_grasp;
    p.reach_fraction = o.reach_fraction;
    p.match_hands = o.match_hands;
    p.foot_above = o.foot_above;
    p.floor_y = o.bounds.floor_y;
    p.floor_tolerance = o.floor_tolerance;
    return p;
}

std::vector<std::vector<int>> moves_to_goal(const climb_model& m, const std::vector<WallHold>& wall, const PlanOptions& o) {
    return Search(m, wall, o).distances();
}

PlanResult plan(const climb_model& m, const std::vector<WallHold>& wall, const PlanOptions& o) {
    Search s(m, wall, o);
    return s.run();
}

}  // namespace climb::solver::planner
