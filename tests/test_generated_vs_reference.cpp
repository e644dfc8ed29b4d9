// Generated values against the independent hand-written Eigen model of spec
// sections 2-3 (tests/reference), to 1e-12 relative to each quantity's scale.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "climbmpc/model.h"
#include "model_sampling.h"
#include "reference_model.h"

using climbtest::Masks;
using climbtest::relative_error;
using climbtest::Sample;
using Vec = std::vector<double>;

namespace {

constexpr double kTol = 1e-12;

Vec as_vec(const Eigen::MatrixXd& m) { return Vec(m.data(), m.data() + m.size()); }
Eigen::VectorXd as_eigen(const Vec& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()); }

climbref::Tree tree_of(const climb_model& m) {
    climbref::Tree t;
    t.parent.assign(m.link_parent, m.link_parent + m.nlinks);
    t.length.assign(m.link_length, m.link_length + m.nlinks);
    t.tip_link.assign(m.tip_link, m.tip_link + m.ntips);
    return t;
}

struct Reference {
    climbref::Params params;
    std::vector<climbref::Hold> holds;
};

Reference reference_inputs(const climb_model& m, const Sample& s) {
    Reference r;
    auto block = [&](int offset, int n) { return as_eigen(Vec(s.p.begin() + offset, s.p.begin() + offset + n)); };
    r.params.qh = block(m.p_qh, m.ntips + 1);
    r.params.sm = block(m.p_sm, m.ntips);
    r.params.smf = block(m.p_smf, m.ntips);
    r.params.sh = block(m.p_sh, m.ntips + 1);
    r.params.su = block(m.p_su, m.nu);
    r.params.sigma = s.p[m.p_sigma];
    r.params.floor = s.p[m.p_floor];
    r.params.floor_y = s.p[m.p_floor_y];
    r.params.wall_xmin = s.p[m.p_wall_xmin];
    r.params.wall_xmax = s.p[m.p_wall_xmax];
    r.params.eps = CLIMB_BOUNDARY_EPS;
    r.params.pose_weight = s.p[m.p_pose_weight];
    r.params.pose = block(m.p_pose, m.nq);
    for (int j = 0; j < s.n_holds; ++j) {
        const double* h = &s.holds[CLIMB_HOLD_STRIDE * j];
        r.holds.push_back({h[0], h[1], h[2], static_cast<unsigned>(h[3])});
    }
    return r;
}

TEST(GeneratedVsReference, Patent10IsTheSpecRobot) {
    const climb_model* m = climb_model_find("patent10");
    ASSERT_NE(m, nullptr);
    const climbref::Tree spec = climbref::patent10_tree();
    const climbref::Tree gen = tree_of(*m);
    EXPECT_EQ(gen.parent, spec.parent);
    EXPECT_EQ(gen.length, spec.length);
    EXPECT_EQ(gen.tip_link, spec.tip_link);
    EXPECT_EQ(Vec(m->x_nominal, m->x_nominal + m->nx), as_vec(climbref::patent10_nominal_x()));
}

class GeneratedVsReference : public testing::TestWithParam<const char*> {};

TEST_P(GeneratedVsReference, ValuesAndDerivativesAgree) {
    const climb_model* m = climb_model_find(GetParam());
    ASSERT_NE(m, nullptr);
    const int nx = m->nx, nu = m->nu, nz = nx + nu;
    const climbref::Model ref(tree_of(*m));
    climbtest::Sampler sampler(*m, 2024);
    for (int n_holds : {1, 20, 200})
        for (Masks masks : {Masks::AllLimbs, Masks::Mixed})
            for (int i = 0; i < 100; ++i) {
                const Sample s = sampler.draw(n_holds, masks);
                const Reference r = reference_inputs(*m, s);
                const Eigen::VectorXd x = as_eigen(s.x), u = as_eigen(s.u);
                SCOPED_TRACE(testing::Message() << n_holds << " holds, sample " << i);

                Eigen::VectorXd tips_ref;
                Eigen::MatrixXd J_ref;
                ref.tips(x, tips_ref);
                ref.tips_jacobian(x, J_ref);
                Vec tips(2 * m->ntips), J(2 * m->ntips * nx);
                m->tips(s.x.data(), tips.data());
                m->tips_jac(s.x.data(), J.data());
                EXPECT_LT(relative_error(tips, as_vec(tips_ref)), kTol);
                EXPECT_LT(relative_error(J, as_vec(J_ref)), kTol);

                Eigen::VectorXd pts_ref;
                Eigen::MatrixXd Jp_ref;
                ref.link_points(x, pts_ref);
                ref.link_points_jacobian(x, Jp_ref);
                Vec pts(2 * (m->nlinks + 1)), Jp(2 * (m->nlinks + 1) * nx);
                m->link_points(s.x.data(), pts.data());
                m->link_points_jac(s.x.data(), Jp.data());
                EXPECT_LT(relative_error(pts, as_vec(pts_ref)), kTol);
                EXPECT_LT(relative_error(Jp, as_vec(Jp_ref)), kTol);

                Eigen::VectorXd g_ref;
                Eigen::MatrixXd H_ref, Ht_ref;
                const double l_ref = ref.stage_cost(x, u, r.params, r.holds, &g_ref, &H_ref);
                ref.stage_cost_tipspace(x, u, r.params, r.holds, nullptr, &Ht_ref);
                double l;
                Vec g(nz), H(nz * nz), Ht(nz * nz);
                m->stage_cost_hess(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &l, g.data(), H.data());
                EXPECT_LT(relative_error({l}, {l_ref}), kTol);
                EXPECT_LT(relative_error(g, as_vec(g_ref)), kTol);
                EXPECT_LT(relative_error(H, as_vec(H_ref)), kTol);
                m->stage_cost_hess_tipspace(s.x.data(), s.u.data(), s.p.data(), s.holds.data(), s.n_holds, &l, g.data(), Ht.data());
                EXPECT_LT(relative_error(Ht, as_vec(Ht_ref)), kTol);

                Eigen::VectorXd gphi_ref;
                Eigen::MatrixXd Hphi_ref, Htphi_ref;
                const double phi_ref = ref.terminal_cost(x, r.params, r.holds, &gphi_ref, &Hphi_ref);
                ref.terminal_cost_tipspace(x, r.params, r.holds, nullptr, &Htphi_ref);
                double phi;
                Vec gphi(nx), Hphi(nx * nx), Htphi(nx * nx);
                m->terminal_cost_hess(s.x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi, gphi.data(), Hphi.data());
                EXPECT_LT(relative_error({phi}, {phi_ref}), kTol);
                EXPECT_LT(relative_error(gphi, as_vec(gphi_ref)), kTol);
                EXPECT_LT(relative_error(Hphi, as_vec(Hphi_ref)), kTol);
                m->terminal_cost_hess_tipspace(s.x.data(), s.p.data(), s.holds.data(), s.n_holds, &phi, gphi.data(), Htphi.data());
                EXPECT_LT(relative_error(Htphi, as_vec(Htphi_ref)), kTol);

                Eigen::VectorXd Hx_ref, Hu_ref;
                ref.hamiltonian_grad(x, u, as_eigen(s.lambda), r.params, r.holds, Hx_ref, Hu_ref);
                Vec Hx(nx), Hu(nu);
                m->hamiltonian_grad(s.x.data(), s.u.data(), s.lambda.data(), s.p.data(), s.holds.data(), s.n_holds,
                                    Hx.data(), Hu.data());
                EXPECT_LT(relative_error(Hx, as_vec(Hx_ref)), kTol);
                EXPECT_LT(relative_error(Hu, as_vec(Hu_ref)), kTol);
                if (HasFailure()) return;
            }
}

// The reference knows only the kinematic model (xdot = u), as in the spec.
INSTANTIATE_TEST_SUITE_P(KinematicRobots, GeneratedVsReference, testing::Values("patent10", "quad8"));

}  // namespace
