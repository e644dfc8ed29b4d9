// The disturbances of ClimbOptions::disturb (README "Disturbances"), injected into
// the closed loop: the plant's holds (give way, slip), the measurement (noise, delay),
// the plant's input (speed-gain errors, a push, the limbs a lost or slipping hold
// drags). The loop owns two walls: the plant's (what a tip can hold: the loop's
// HoldingTracker and the metrics) and the controller's (its OCP and release rule),
// which learns of a hold event only after detect_delay, if ever.
//
// Deterministic: every draw from one std::mt19937_64 seeded from ClimbOptions::seed
// (mixed with a constant: a stream apart from the start perturbation's), in a fixed
// order (the gains at construction; per grasp, in tip order; the noise per update).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "climbmpc/model.h"
#include "solver/closed_loop.h"
#include "solver/metrics.h"

namespace climb::solver {

class Disturber {
public:
    // plant_holds and controller_wall are the loop's (changed in place: the tracker and
    // the release rule hold references to them); ocp's holds follow controller_wall.
    Disturber(const climb_model& m, const ClimbOptions& o, std::vector<HoldPoint>& plant_holds,
              std::vector<WallHold>& controller_wall, Ocp& ocp);

    // At sample time t (update `step`), before the loop's tracker takes the sample:
    // the hold events due (by time, or at grasps the tracker shows established since
    // its last sample), slips in progress, and what the controller is told now.
    void before_sample(double t, const HoldingTracker& holding);
    // The state the controller measures at update `step` from the plant's state x
    // (nx): the plant's state measure_delay ago, plus noise on the configuration.
    void measure(const std::vector<double>& x, std::vector<double>& measured);
    // The plant's input over the update from t: the command u with the gains, the
    // push, and the limbs dragged by a lost or slipping hold (their own joints).
    void plant_input(double t, const double* x, const double* u, double* u_plant);
    // What was injected, into the result.
    void finish(ClimbResult& r) const;

private:
    void give_way(int j, double t, const HoldingTracker& holding);
    void slip(int j, double t, const HoldingTracker& holding);
    int steps_of(double duration) const;

    struct Drag {
        int tip;
        double until;  // s (exclusive)
        double vx, vy; // the tip's velocity (m/s, absolute)
    };
    struct Slip {
        int hold;
        double start, y0;
    };
    struct Pending {
        double t;
        int hold;
        bool gone;
        double x, y;
    };

    const climb_model& m_;
    const ClimbOptions& o_;
    const Disturbances& d_;
    std::vector<HoldPoint>& plant_;
    std::vector<WallHold>& controller_;
    Ocp& ocp_;
    std::mt19937_64 rng_;
    std::vector<double> gain_;
    std::vector<std::vector<int>> own_joints_;  // per tip: the links only its limb moves
    std::vector<unsigned char> failed_, slipped_;
    std::vector<double> drawn_since_;  // per tip: the holding interval (its start) already drawn for
    bool fired_ = false;               // "time" and "grasp": the one hold has given way
    std::vector<Drag> drags_;
    std::vector<Slip> slips_;
    std::vector<Pending> pending_;
    std::vector<std::vector<double>> history_;  // the plant's states, for the delay
    int delay_steps_ = 0;
    std::vector<DisturbanceEvent> events_;
    std::vector<HoldChange> changes_;
    std::vector<double> tips_, jac_;
};

}  // namespace climb::solver
