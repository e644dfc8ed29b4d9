// The predicted-Qh variant (robot file `dynamics: qh: predicted`; conventions in
// codegen/include/climbmpc/model.h), on codegen/robots/patent10_qhp.yaml against
// patent10, its frozen twin: x = [phi, waist, z, s], z_k' = -v_k,y, s' = 1, and
// Qh_k = z_k + v_ref s in the cost.
//  * the table: z and s after phi and the waist, v_ref last in p, every other offset
//    the frozen model's; -1 for every frozen model;
//  * the step: with u held, z_k falls by the rise of tip k (to RK4's error), s
//    advances by h, phi and the waist move by h u;
//  * the cost: at s = 0, z = Qh it is patent10's frozen cost; in general, with
//    Qh = z + v_ref s, and the generated derivatives are patent10's plus the z and s
//    rows built from patent10's speed terms (patent10 itself is checked against the
//    hand-written reference in test_generated_vs_reference);
//  * the loader rejects `qh: predicted` with the actuator lag.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "climbing_model.h"
#include "climbmpc/model.h"
#include "model_sampling.h"
#include "robot_description.h"

using climbtest::Masks;
using climbtest::relative_error;
using climbtest::Sample;
using Vec = std::vector<double>;

namespace {

constexpr double kTol = 1e-12;

class QhPredicted : public testing::Test {
protected:
    void SetUp() override {
        qp = climb_model_find("patent10_qhp");
        fr = climb_model_find("patent10");
        ASSERT_NE(qp, nullptr);
        ASSERT_NE(fr, nullptr);
        ASSERT_EQ(qp->x_qh, qp->nq);
        ASSERT_EQ(fr->nx, fr->nq);
        ASSERT_EQ(qp->nq, fr->nq);
        ASSERT_EQ(qp->nu, fr->nu);
        ASSERT_EQ(qp->ntips, fr->ntips);
        nt = qp->ntips;
        nq = qp->nq;
        nx = qp->nx;
        nu = qp->nu;
        nz = nx + nu;
        s_index = qp->x_qh + nt + 1;
    }

    // patent10's parameters for a patent10_qhp sample, with Qh_k = z_k + v_ref s.
    Vec frozen_params(const Sample& s) const {
        Vec p(s.p.begin(), s.p.begin() + fr->np);
        for (int k = 0; k <= nt; ++k) p[fr->p_qh + k] = qh_effective(s, k);
        return p;
    }
    double qh_effective(const Sample& s, int k) const {
        return s.x[qp->x_qh + k] + s.p[qp->p_vref] * s.x[s_index];
    }
    // Index in patent10's z = [x; u] of index i in patent10_qhp's (phi, waist or u), or -1 (z, s).
    int frozen_index(int i) const {
        if (i < nq) return i;
        if (i >= nx) return nq + (i - nx);
        return -1;
    }

    // Gradient in patent10's [x; u] of -v_k,y (k = nt: the waist's -u_wy): patent10's
    // stage cost with only the speed term of k, Sh_k = Qh_k = 1.
    Vec minus_speed_gradient(const Sample& s, int k) const {
        Vec p(fr->np, 0.0);
        p[fr->p_sh + k] = 1.0;
        p[fr->p_qh + k] = 1.0;
        p[fr->p_sigma] = s.p[fr->p_sigma];
        double l;
        Vec g(fr->nx + fr->nu);
        fr->stage_cost_grad(s.x.data(), s.u.data(), p.data(), s.holds.data(), s.n_holds, &l, g.data());
        return g;
    }

    const climb_model* qp = nullptr;
    const climb_model* fr = nullptr;
    int nt = 0, nq = 0, nx = 0, nu = 0, nz = 0, s_index = 0;
};

TEST_F(QhPredicted, TableLayout) {
    EXPECT_EQ(qp->dynamics, CLIMB_DYNAMICS_KINEMATIC);
    EXPECT_EQ(nx, nq + nt + 2);
    EXPECT_EQ(qp->nlinks, fr->nlinks);
    EXPECT_EQ(qp->np, fr->np + 1);
    EXPECT_EQ(qp->p_vref, qp->np - 1);
    EXPECT_EQ(qp->p_qh, fr->p_qh);
    EXPECT_EQ(qp->p_sm, fr->p_sm);
    EXPECT_EQ(qp->p_smf, fr->p_smf);
    EXPECT_EQ(qp->p_sh, fr->p_sh);
    EXPECT_EQ(qp->p_su, fr->p_su);
    EXPECT_EQ(qp->p_sigma, fr->p_sigma);
    EXPECT_EQ(qp->p_floor, fr->p_floor);
    EXPECT_EQ(qp->p_floor_y, fr->p_floor_y);
    EXPECT_EQ(qp->p_wall_xmin, fr->p_wall_xmin);
    EXPECT_EQ(qp->p_wall_xmax, fr->p_wall_xmax);
    EXPECT_EQ(qp->p_pose_weight, fr->p_pose_weight);
    EXPECT_EQ(qp->p_pose, fr->p_pose);
    EXPECT_EQ(fr->p_pose + fr->nq, fr->np);
    for (int i = 0; i < nq; ++i) {
        EXPECT_EQ(qp->x_nominal[i], fr->x_nominal[i]);
        EXPECT_EQ(qp->x_lower[i], fr->x_lower[i]);
        EXPECT_EQ(qp->x_upper[i], fr->x_upper[i]);
    }
    for (int i = nq; i < nx; ++i) {
        EXPECT_EQ(qp->x_nominal[i], 0.0);
        EXPECT_EQ(qp->x_lower[i], -std::numeric_limits<double>::infinity());
        EXPECT_EQ(qp->x_upper[i], std::numeric_limits<double>::infinity());
    }
    for (const climb_model* m : climbtest::all_models()) {
        if (m == qp) continue;
        EXPECT_EQ(m->x_qh, -1) << m->name;
        EXPECT_EQ(m->p_vref, -1) << m->name;
    }
}

TEST_F(QhPredicted, KinematicsIgnoreTheWeightStates) {
    climbtest::Sampler sampler(*qp, 3);
    for (int i = 0; i < 100; ++i) {
        const Sample s = sampler.draw(1, Masks::AllLimbs);
        Vec t(2 * nt), tf(2 * nt), J(2 * nt * nx), Jf(2 * nt * nq), R((nt + 1) * nx), Rf((nt + 1) * nq);
        qp->tips(s.x.data(), t.data());
        fr->tips(s.x.data(), tf.data());
        EXPECT_EQ(t, tf);
        qp->tips_jac(s.x.data(), J.data());
        fr->tips_jac(s.x.data(), Jf.data());
        EXPECT_EQ(Vec(J.begin(), J.begin() + 2 * nt * nq), Jf);
        for (std::size_t e = 2 * nt * nq; e < J.size(); ++e) EXPECT_EQ(J[e], 0.0);  // z, s columns
        qp->vy_rows(s.x.data(), R.data());
        fr->vy_rows(s.x.data(), Rf.data());
        EXPECT_EQ(Vec(R.begin(), R.begin() + (nt + 1) * nq), Rf);
        for (std::size_t e = (nt + 1) * nq; e < R.size(); ++e) EXPECT_EQ(R[e], 0.0);
    }
}

TEST_F(QhPredicted, DynamicsAreTheNegatedVerticalSpeeds) {
    climbtest::Sampler sampler(*qp, 5);
    for (int i = 0; i < 100; ++i) {
        const Sample s = sampler.draw(1, Masks::AllLimbs);
        Vec f(nx), R((nt + 1) * nx);
        qp->dyn(s.x.data(), s.u.data(), f.data());
        qp->vy_rows(s.x.data(), R.data());
        for (int j = 0; j < nq; ++j) EXPECT_EQ(f[j], s.u[j]);
        for (int k = 0; k <= nt; ++k) {
            double v = 0;
            for (int c = 0; c < nq; ++c) v += R[k + (nt + 1) * c] * s.u[c];
            EXPECT_NEAR(f[qp->x_qh + k], -v, 1e-14 * (1 + std::fabs(v))) << "k = " << k;
        }
        EXPECT_EQ(f[s_index], 1.0);
    }
}

TEST_F(QhPredicted, StepLowersEachWeightByTheRiseOfItsTip) {
    const double h = 0.05;
    climbtest::Sampler sampler(*qp, 7);
    double worst = 0;
    for (int i = 0; i < 1000; ++i) {
        const Sample s = sampler.draw(1, Masks::AllLimbs);
        Vec xn(nx), xs(nx), A(nx * nx), B(nx * nu), t0(2 * nt), t1(2 * nt);
        qp->step(s.x.data(), s.u.data(), h, xn.data());
        qp->step_sens(s.x.data(), s.u.data(), h, xs.data(), A.data(), B.data());
        EXPECT_EQ(xs, xn);
        for (int j = 0; j < nq; ++j) EXPECT_NEAR(xn[j], s.x[j] + h * s.u[j], 1e-14);
        qp->tips(s.x.data(), t0.data());
        qp->tips(xn.data(), t1.data());
        for (int k = 0; k < nt; ++k) {
            const double expected = s.x[qp->x_qh + k] - (t1[2 * k + 1] - t0[2 * k + 1]);
            const double err = std::fabs(xn[qp->x_qh + k] - expected);
            worst = std::max(worst, err);
            EXPECT_LT(err, 1e-6) << "tip " << k << ", sample " << i;
        }
        EXPECT_NEAR(xn[qp->x_qh + nt], s.x[qp->x_qh + nt] - (xn[nq - 1] - s.x[nq - 1]), 1e-14);  // waist
        EXPECT_NEAR(xn[s_index], s.x[s_index] + h, 1e-15);
        if (HasFailure()) return;
    }
    std::ostringstream worst_text;
    worst_text << worst;
    RecordProperty("worst_rk4_error", worst_text.str());
}

TEST_F(QhPredicted, StageCostAtTheStartIsTheFrozenCost) {
    climbtest::Sampler sampler(*qp, 11);
    for (int n_holds : {1, 20, 200})
        for (int i = 0; i < 100; ++i) {
            Sample s = sampler.draw(n_holds, Masks::Mixed);
            // The start of a prediction: z = the measured Qh, s = 0.
            for (int k = 0; k <= nt; ++k) s.x[qp->x_qh + k] = s.p[qp->p_qh + k];
            s.x[s_index] = 0.0;
            const Vec pf(s.p.begin(), s.p.begin() + fr->np);
            double l, lf, phi, phif;
            qp->stage_cost(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &l);
            fr->stage_cost(s.x.data(), s.u.data(), pf.data(), s.holds.data(), s.n_holds, &lf);
            EXPECT_LT(relative_error({l}, {lf}), kTol) << n_holds << " holds, sample " << i;
            qp->terminal_cost(s.x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi);
            fr->terminal_cost(s.x.data(), pf.data(), s.holds.data(), s.n_holds, &phif);
            EXPECT_LT(relative_error({phi}, {phif}), kTol);
            if (HasFailure()) return;
        }
}

TEST_F(QhPredicted, StageCostIsTheFrozenCostWithQhFromTheStates) {
    climbtest::Sampler sampler(*qp, 13);
    for (int i = 0; i < 300; ++i) {
        Sample s = sampler.draw(20, Masks::Mixed);
        const Vec pf = frozen_params(s);
        double l, lf, l2;
        qp->stage_cost(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &l);
        fr->stage_cost(s.x.data(), s.u.data(), pf.data(), s.holds.data(), s.n_holds, &lf);
        EXPECT_LT(relative_error({l}, {lf}), kTol);
        // The Qh block of p is not read by a predicted model.
        for (int k = 0; k <= nt; ++k) s.p[qp->p_qh + k] = 1e6 * (k + 1);
        qp->stage_cost(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &l2);
        EXPECT_EQ(l2, l);
        if (HasFailure()) return;
    }
}

TEST_F(QhPredicted, DerivativesAreTheFrozenOnesPlusTheWeightRows) {
    climbtest::Sampler sampler(*qp, 17);
    const int nzf = fr->nx + fr->nu;
    for (int n_holds : {1, 20, 200})
        for (Masks masks : {Masks::AllLimbs, Masks::Mixed})
            for (int i = 0; i < 50; ++i) {
                const Sample s = sampler.draw(n_holds, masks);
                SCOPED_TRACE(testing::Message() << n_holds << " holds, sample " << i);
                const Vec pf = frozen_params(s);
                const double vref = s.p[qp->p_vref];
                std::vector<Vec> D;  // d(-v_k,y)/d[x; u] in patent10's indices
                for (int k = 0; k <= nt; ++k) D.push_back(minus_speed_gradient(s, k));

                // Expected gradient and exact Hessian in patent10_qhp's z = [x; u].
                double lf;
                Vec gf(nzf), Hf(nzf * nzf), gtf(nzf), Htf(nzf * nzf);
                fr->stage_cost_hess(s.x.data(), s.u.data(), pf.data(), s.holds.data(), s.n_holds, &lf, gf.data(), Hf.data());
                fr->stage_cost_hess_tipspace(s.x.data(), s.u.data(), pf.data(), s.holds.data(), s.n_holds, &lf,
                                             gtf.data(), Htf.data());
                Vec g(nz, 0.0), H(nz * nz, 0.0), Ht(nz * nz, 0.0);
                for (int r = 0; r < nz; ++r) {
                    const int fr_r = frozen_index(r);
                    if (fr_r >= 0) g[r] = gf[fr_r];
                    for (int c = 0; c < nz; ++c) {
                        const int fr_c = frozen_index(c);
                        if (fr_r >= 0 && fr_c >= 0) {
                            H[r + nz * c] = Hf[fr_r + nzf * fr_c];
                            Ht[r + nz * c] = Htf[fr_r + nzf * fr_c];
                        }
                    }
                }
                // l = ... + sum_k Sh_k (z_k + v_ref s) (-v_k,y): linear in z and s.
                for (int k = 0; k <= nt; ++k) {
                    const double sh = s.p[qp->p_sh + k];
                    const int zk = qp->x_qh + k;
                    for (int c = 0; c < nz; ++c) {
                        const int fr_c = frozen_index(c);
                        if (fr_c < 0) continue;
                        for (int row : {zk, s_index}) {
                            const double w = row == zk ? sh : vref * sh;
                            H[row + nz * c] += w * D[k][fr_c];
                            H[c + nz * row] += w * D[k][fr_c];
                        }
                    }
                    // -v_k,y = D_k . [x; u] restricted to u (v is linear in u)
                    double minus_v = 0;
                    for (int j = 0; j < nu; ++j) minus_v += D[k][fr->nx + j] * s.u[j];
                    g[zk] = sh * minus_v;
                    g[s_index] += vref * sh * minus_v;
                }

                double l, lt;
                Vec gq(nz), Hq(nz * nz), gt(nz), Htq(nz * nz);
                qp->stage_cost_hess(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &l, gq.data(), Hq.data());
                qp->stage_cost_hess_tipspace(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &lt,
                                             gt.data(), Htq.data());
                EXPECT_LT(relative_error({l}, {lf}), kTol);
                EXPECT_LT(relative_error(gq, g), kTol);
                EXPECT_LT(relative_error(Hq, H), kTol);
                EXPECT_LT(relative_error(gt, g), kTol);
                EXPECT_LT(relative_error(Htq, Ht), kTol);

                // Terminal cost: no Qh, so patent10's with zero z and s rows.
                double phi, phif;
                Vec gp(nx), Hp(nx * nx), gpf(nq), Hpf(nq * nq), Htp(nx * nx), Htpf(nq * nq);
                qp->terminal_cost_hess(s.x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi, gp.data(), Hp.data());
                fr->terminal_cost_hess(s.x.data(), pf.data(), s.holds.data(), s.n_holds, &phif, gpf.data(), Hpf.data());
                qp->terminal_cost_hess_tipspace(s.x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi, gp.data(), Htp.data());
                fr->terminal_cost_hess_tipspace(s.x.data(), pf.data(), s.holds.data(), s.n_holds, &phif, gpf.data(),
                                                Htpf.data());
                Vec gpe(nx, 0.0), Hpe(nx * nx, 0.0), Htpe(nx * nx, 0.0);
                for (int r = 0; r < nq; ++r) {
                    gpe[r] = gpf[r];
                    for (int c = 0; c < nq; ++c) {
                        Hpe[r + nx * c] = Hpf[r + nq * c];
                        Htpe[r + nx * c] = Htpf[r + nq * c];
                    }
                }
                EXPECT_LT(relative_error({phi}, {phif}), kTol);
                EXPECT_LT(relative_error(gp, gpe), kTol);
                EXPECT_LT(relative_error(Hp, Hpe), kTol);
                EXPECT_LT(relative_error(Htp, Htpe), kTol);

                // Hamiltonian H = l + lambda' f, f = [u, -v_0..-v_nt, 1].
                Vec Hx(nx), Hu(nu), Hxe(nx), Hue(nu);
                qp->hamiltonian_grad(s.x.data(), s.u.data(), s.lambda.data(), s.p.data(), s.holds.data(), s.n_holds,
                                     Hx.data(), Hu.data());
                for (int i2 = 0; i2 < nx; ++i2) Hxe[i2] = g[i2];
                for (int j = 0; j < nu; ++j) Hue[j] = g[nx + j] + s.lambda[j];
                for (int k = 0; k <= nt; ++k) {
                    const double lz = s.lambda[qp->x_qh + k];
                    for (int i2 = 0; i2 < nq; ++i2) Hxe[i2] += lz * D[k][i2];
                    for (int j = 0; j < nu; ++j) Hue[j] += lz * D[k][fr->nx + j];
                }
                EXPECT_LT(relative_error(Hx, Hxe), kTol);
                EXPECT_LT(relative_error(Hu, Hue), kTol);
                if (HasFailure()) return;
            }
}

TEST(QhPredictedRobotFile, RejectedWithTheActuatorLag) {
    const std::string path = std::string(CLIMB_SOURCE_DIR) + "/tests/robots_broken/qh_predicted_with_lag.yaml";
    try {
        climb::codegen::load_robot(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const climb::codegen::RobotFileError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), 9);
        EXPECT_EQ(e.field(), "dynamics.qh");
        EXPECT_NE(std::string(e.what()).find("predicted is only supported for model kinematic"), std::string::npos)
            << e.what();
    }
    // The generator refuses the combination too, should a description bypass the loader.
    climb::codegen::RobotDescription robot =
        climb::codegen::load_robot(std::string(CLIMB_SOURCE_DIR) + "/codegen/robots/patent10_lag.yaml");
    robot.qh = climb::codegen::QhModel::Predicted;
    EXPECT_THROW(climb::codegen::ClimbingModel{robot}, std::invalid_argument);
}

TEST(QhPredictedRobotFile, LoadsAsPatent10WithPredictedQh) {
    using namespace climb::codegen;
    const RobotDescription q = load_robot(std::string(CLIMB_SOURCE_DIR) + "/codegen/robots/patent10_qhp.yaml");
    const RobotDescription f = load_robot(std::string(CLIMB_SOURCE_DIR) + "/codegen/robots/patent10.yaml");
    EXPECT_EQ(q.qh, QhModel::Predicted);
    EXPECT_EQ(f.qh, QhModel::Frozen);
    EXPECT_EQ(q.dynamics, DynamicsModel::Kinematic);
    ASSERT_EQ(q.links.size(), f.links.size());
    for (std::size_t i = 0; i < q.links.size(); ++i) {
        EXPECT_EQ(q.links[i].name, f.links[i].name);
        EXPECT_EQ(q.links[i].parent, f.links[i].parent);
        EXPECT_EQ(q.links[i].length, f.links[i].length);
        EXPECT_EQ(q.links[i].lower, f.links[i].lower);
        EXPECT_EQ(q.links[i].upper, f.links[i].upper);
        EXPECT_EQ(q.links[i].nominal, f.links[i].nominal);
    }
    ASSERT_EQ(q.tips.size(), f.tips.size());
    for (std::size_t k = 0; k < q.tips.size(); ++k) EXPECT_EQ(q.tips[k].link, f.tips[k].link);
    EXPECT_EQ(q.base_x, f.base_x);
    EXPECT_EQ(q.base_y, f.base_y);
}

}  // namespace
