// The release arbitration (docs/method.md §8 with this project's changes, README
// "Release rules"): one limb at a time lets go, its field sums only the free
// holds it may climb to, every other limb's field holds only its own hold.
#pragma once

#include "solver/release/release_rule.h"

namespace climb::solver {

class ArbitratedRelease final : public ReleaseRule {
public:
    // follow_plan: the "planned" rule (ClimbOptions::planned_moves chooses limb and hold).
    ArbitratedRelease(const climb_model& m, const std::vector<WallHold>& wall, const ClimbOptions& o,
                      bool follow_plan = false);

    const char* name() const override { return follow_plan_ ? "planned" : "arbitrated"; }
    void start(const LoopState& s, Ocp& ocp) override;
    void update(const LoopState& s, Ocp& ocp) override;
    void adjust_qh(double dt, std::vector<double>& qh) const override;
    int flying() const override { return flying_; }

private:
    const climb_model& m_;
    const std::vector<WallHold>& wall_;
    const ClimbOptions& o_;
    bool follow_plan_ = false;
    std::size_t next_move_ = 0;    // follow_plan_: the planned move to make next
    std::vector<int> own_;         // the hold each limb is attached to
    std::vector<int> near_count_;  // consecutive updates near near_hold_
    std::vector<int> near_hold_;
    int flying_ = -1;              // the designated limb, or -1
    int left_ = -1;                // the hold it left
    double since_ = 0.0;           // when it was designated
    int fallback_ = -1;            // after the timeout: the one hold it may take
    int fallback_period_ = 0;      // timeouts elapsed when fallback_ was chosen
    int guide_ = -1;               // the guide well's index in the OCP's holds, or -1 (no guide)
    std::vector<int> root_link_;   // per limb: the link its chain hangs off (-1 = waist)
    std::vector<double> reach_;    // per limb: length of its chain
    std::vector<double> points_;   // link_points of the current state
    std::vector<std::vector<int>> score_;  // lookahead: per limb, per hold, moves to the goal
    int flying_best_ = 0;          // lookahead: this update's best score of the moving limb's candidates
    bool best_candidate(int k, int j, int left, double waist_y) const;
    int best_score(int k, int left, double waist_y) const;

    bool reachable(int k, int j) const;
    double distance(int k, const double* tips, int j) const;
    bool free_hold(int j, int self) const;
    bool candidate(int k, int j, int left, double waist_y) const;
    bool visible(int k, int j, double t, double waist_y) const;
    void detect_grasp(double t, const double* tips, double waist_y);
    bool has_candidate(int k, double waist_y) const;
    void choose_limb(double t, const double* tips, double waist_y, const double* qh);
    void designate(int k, double t);
    void place_guide(double t, const double* tips, double waist_y, Ocp& ocp) const;
    void place_pose(Ocp& ocp) const;
};

}  // namespace climb::solver
