// Test helper: random states, inputs, parameters and walls for a generated
// robot, placed so that the wells are active (holds near the tips), which is
// where the cost's derivatives are large and easy to get wrong.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "climbmpc/model.h"

namespace climbtest {

struct Sample {
    std::vector<double> x, u, p, lambda, holds;  // holds: CLIMB_HOLD_STRIDE per hold
    int n_holds = 0;
};

enum class Masks { AllLimbs, Mixed };

class Sampler {
public:
    Sampler(const climb_model& m, unsigned seed) : m_(m), rng_(seed) {}

    Sample draw(int n_holds, Masks masks) {
        Sample s;
        s.x.assign(m_.x_nominal, m_.x_nominal + m_.nx);
        for (int i = 0; i < m_.nlinks; ++i) s.x[i] += uniform(-0.3, 0.3);
        s.x[m_.nlinks] += uniform(-0.1, 0.1);
        s.x[m_.nlinks + 1] += uniform(-0.1, 0.1);
        for (int i = m_.nq; i < m_.nx; ++i) s.x[i] = uniform(-1, 1);  // lag model: actual speeds; predicted Qh: z
        if (m_.x_qh >= 0) s.x[m_.x_qh + m_.ntips + 1] = uniform(0, 1);  // s: time into a 1 s prediction
        for (int i = 0; i < m_.nu; ++i) s.u.push_back(uniform(-2, 2));
        for (int i = 0; i < m_.nx; ++i) s.lambda.push_back(uniform(-1, 1));

        s.p.assign(m_.np, 0.0);
        for (int k = 0; k <= m_.ntips; ++k) {
            s.p[m_.p_qh + k] = uniform(-1, 1);
            s.p[m_.p_sh + k] = uniform(0, 10);
        }
        for (int k = 0; k < m_.ntips; ++k) {
            s.p[m_.p_sm + k] = uniform(0.5, 5);
            s.p[m_.p_smf + k] = uniform(0.5, 5);
        }
        for (int i = 0; i < m_.nu; ++i) s.p[m_.p_su + i] = uniform(0.1, 2);
        s.p[m_.p_sigma] = uniform(50, 150);
        if (m_.p_vref >= 0) s.p[m_.p_vref] = uniform(0, 0.3);
        // The boundary penalty: a floor and side edges that cut through the body (joint
        // points below the floor and outside the edges) or, half the time, pass within
        // a few eps of a joint point (the curved part of h). The weight is of the
        // wells' order, so that neither hides the other's errors.
        std::vector<double> pts(2 * (m_.nlinks + 1));
        m_.link_points(s.x.data(), pts.data());
        auto near_point = [&](int coordinate) {
            const int i = std::uniform_int_distribution<int>(0, m_.nlinks)(rng_);
            return pts[2 * i + coordinate] + uniform(-3, 3) * CLIMB_BOUNDARY_EPS;
        };
        s.p[m_.p_floor] = uniform(1, 100);
        s.p[m_.p_floor_y] = uniform(0, 1) < 0.5 ? near_point(1) : uniform(-0.1, 0.5);
        s.p[m_.p_wall_xmin] = uniform(0, 1) < 0.5 ? near_point(0) : uniform(-0.5, 0.0);
        s.p[m_.p_wall_xmax] = uniform(0, 1) < 0.5 ? near_point(0) : uniform(0.0, 0.5);
        // The reference pose: near x (the planner's pose a few cm and degrees away),
        // its weight of the wells' order.
        s.p[m_.p_pose_weight] = uniform(0.5, 5);
        for (int i = 0; i < m_.nq; ++i) s.p[m_.p_pose + i] = s.x[i] + uniform(-0.3, 0.3);

        std::vector<double> tips(2 * m_.ntips);
        m_.tips(s.x.data(), tips.data());
        const unsigned all = (1u << m_.ntips) - 1u;
        s.n_holds = n_holds;
        for (int j = 0; j < n_holds; ++j) {
            double hx, hy;
            if (j < m_.ntips) {  // one hold close to each tip: active wells
                hx = tips[2 * j] + uniform(-0.05, 0.05);
                hy = tips[2 * j + 1] + uniform(-0.05, 0.05);
            } else {
                hx = uniform(-1, 1);
                hy = uniform(-0.5, 2.5);
            }
            const unsigned mask = masks == Masks::AllLimbs
                                      ? all
                                      : static_cast<unsigned>(std::uniform_int_distribution<int>(0, static_cast<int>(all))(rng_));
            s.holds.insert(s.holds.end(), {hx, hy, uniform(0.3, 1.0), static_cast<double>(mask)});
        }
        return s;
    }

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

private:
    const climb_model& m_;
    std::mt19937_64 rng_;
};

// max |a - b| / max(1, max |b|): the error relative to the reference's scale.
inline double relative_error(const std::vector<double>& a, const std::vector<double>& b) {
    double err = 0, scale = 1;
    for (std::size_t i = 0; i < a.size(); ++i) {
        err = std::max(err, std::fabs(a[i] - b[i]));
        scale = std::max(scale, std::fabs(b[i]));
    }
    return err / scale;
}

inline std::vector<const climb_model*> all_models() {
    std::vector<const climb_model*> v;
    for (const climb_model* const* m = climb_models; *m; ++m) v.push_back(*m);
    return v;
}

}  // namespace climbtest
