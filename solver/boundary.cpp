#include "solver/boundary.h"

#include "solver/joint_limits.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace climb::solver {

void set_boundary_parameters(const climb_model& m, const WallBounds& b, double weight, std::vector<double>& p) {
    auto finite = [](double v, double none) { return std::isfinite(v) ? v : none; };
    p[m.p_floor] = weight;
    p[m.p_floor_y] = finite(b.floor_y, -CLIMB_NO_EDGE);
    p[m.p_wall_xmin] = finite(b.x_min, -CLIMB_NO_EDGE);
    p[m.p_wall_xmax] = finite(b.x_max, CLIMB_NO_EDGE);
}

double boundary_depth(const climb_model& m, const double* x, const WallBounds& b, double* points) {
    m.link_points(x, points);
    double depth = 0.0;
    for (int i = 0; i <= m.nlinks; ++i) {
        const double px = points[2 * i], py = points[2 * i + 1];
        depth = std::max({depth, b.floor_y - py, b.x_min - px, px - b.x_max});
    }
    return depth;
}

void lift_into_bounds(const climb_model& m, const WallBounds& b, const double* targets, double pull, double lift,
                      std::vector<double>& x) {
    const int nt = m.ntips, nq = m.nq, np = 2 * (m.nlinks + 1);
    std::vector<double> pts(np), Jp(static_cast<std::size_t>(np) * m.nx), tips(2 * nt), J(2 * nt * m.nx);
    if (boundary_depth(m, x.data(), b, pts.data()) <= 1e-4) return;
    const Eigen::Map<const Eigen::VectorXd> nominal(m.x_nominal, nq);
    // Signed excess of joint-point coordinate i (x, y alternating) beyond its bounds.
    auto out = [&](int i) {
        if (i % 2) return std::min(0.0, pts[i] - b.floor_y);
        return std::min(0.0, pts[i] - b.x_min) + std::max(0.0, pts[i] - b.x_max);
    };
    auto objective = [&](const std::vector<double>& xx) {
        m.tips(xx.data(), tips.data());
        m.link_points(xx.data(), pts.data());
        double f = 0.0;
        for (int i = 0; i < 2 * nt; ++i) f += (tips[i] - targets[i]) * (tips[i] - targets[i]);
        for (int i = 0; i < nq; ++i) f += pull * (xx[i] - nominal[i]) * (xx[i] - nominal[i]);
        for (int i = 0; i < np; ++i) f += lift * out(i) * out(i);
        return f;
    };
    double f = objective(x), damping = 1e-2;
    std::vector<double> trial(x);
    for (int it = 0; it < 500; ++it) {
        m.tips(x.data(), tips.data());
        m.tips_jac(x.data(), J.data());
        m.link_points(x.data(), pts.data());
        m.link_points_jac(x.data(), Jp.data());
        const Eigen::MatrixXd Jq = Eigen::Map<const Eigen::MatrixXd>(J.data(), 2 * nt, m.nx).leftCols(nq);
        const Eigen::MatrixXd Jl = Eigen::Map<const Eigen::MatrixXd>(Jp.data(), np, m.nx).leftCols(nq);
        Eigen::VectorXd r(2 * nt);
        for (int i = 0; i < 2 * nt; ++i) r[i] = tips[i] - targets[i];
        const Eigen::Map<const Eigen::VectorXd> q(x.data(), nq);
        Eigen::MatrixXd H = Jq.transpose() * Jq + pull * Eigen::MatrixXd::Identity(nq, nq);
        Eigen::VectorXd g = Jq.transpose() * r + pull * (q - nominal);
        for (int i = 0; i < np; ++i)
            if (const double o = out(i); o != 0.0) {
                H += lift * Jl.row(i).transpose() * Jl.row(i);
                g += lift * o * Jl.row(i).transpose();
            }
        freeze_joints_at_limits(m, x.data(), nq, H, g);
        bool accepted = false;
        double step_size = 0.0;
        for (; damping < 1e12 && !accepted; damping *= 4) {
            const Eigen::VectorXd step = -(H + damping * Eigen::MatrixXd::Identity(nq, nq)).ldlt().solve(g);
            for (int i = 0; i < nq; ++i) trial[i] = std::clamp(x[i] + step[i], m.x_lower[i], m.x_upper[i]);
            const double ft = objective(trial);
            if (ft < f) {
                accepted = true;
                f = ft;
                step_size = step.lpNorm<Eigen::Infinity>();
                x = trial;
            }
        }
        if (!accepted || step_size < 1e-12) break;
        damping = std::max(damping / 16, 1e-9);  // undo the last *4, and a step towards Gauss-Newton
    }
}

}  // namespace climb::solver
