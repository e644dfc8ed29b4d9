// The climbing model of docs/method.md §2-3, built
// symbolically from a robot description: limb-tree kinematics, dynamics and its
// fixed-step discretisation, the potential-field cost, and every derivative the
// solvers use, each as a CFunction ready for the emitter.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "emit_c.h"
#include "expr.h"
#include "robot_description.h"

namespace climb::codegen {

// Offsets of the parameter blocks in p; vref is -1 unless Qh is predicted.
// floor, floor_y, wall_xmin, wall_xmax: the boundary penalty's weight and bounds;
// pose_weight, pose (nq): the reference pose's weight and the pose.
struct ParamLayout {
    int qh, sm, smf, sh, su, sigma, floor, floor_y, wall_xmin, wall_xmax, pose_weight, pose, vref, np;
};

class ClimbingModel {
public:
    explicit ClimbingModel(const RobotDescription& robot);

    const RobotDescription& robot() const { return robot_; }
    int nx() const { return nx_; }
    int nu() const { return nu_; }
    int nq() const { return nq_; }
    // Offset of the predicted weights z (ntips+1 entries, then s) in x; -1 when Qh is frozen.
    int x_qh() const { return x_qh_; }
    int ntips() const { return static_cast<int>(robot_.tips.size()); }
    const ParamLayout& params() const { return layout_; }
    const Graph& graph() const { return g_; }

    // Every function of the model table, named <robot>_<function>.
    const std::vector<CFunction>& functions() const { return functions_; }

private:
    using Vec = std::vector<int>;

    // Symbolic building blocks, as functions of symbolic vectors.
    Vec tips(const Vec& x);
    Vec link_points(const Vec& x);
    Vec configuration_speed(const Vec& x, const Vec& u);
    // v_k,y (k < ntips) and the waist's vertical speed (index ntips), from qdot.
    Vec vertical_speeds(const Vec& x, const Vec& qdot);
    // The speed-lag weight Qh_k in the cost: a parameter, or z_k + v_ref s.
    int qh_weight(const Vec& x, int k);
    Vec dynamics(const Vec& x, const Vec& u);
    Vec discrete_step(const Vec& x, const Vec& u, int h);
    int well(int tip, int px, int py, std::vector<int> derivative = {});
    int stage_cost(const Vec& x, const Vec& u);
    int terminal_cost(const Vec& x);
    // The boundary penalty S_floor sum over every joint point of h(y - floor_y) +
    // h(x - x_min) + h(x_max - x), h the smooth min(0, d)^2 (climbmpc/model.h).
    int boundary_penalty(const Vec& x);
    // S_pose |q - r|^2 (climbmpc/model.h) and its curvature on the q diagonal of an n x n matrix.
    int pose_penalty(const Vec& x);
    void add_pose_curvature(int n, Vec& H);
    // Its tip-space curvature: sum S_floor max(h''(d), 0) r' r over the same terms,
    // r the point coordinate's Jacobian row, added into the x block of an n x n matrix.
    void add_boundary_curvature(const Vec& x, int n, Vec& H);
    // sum_k weight_k J_k' PSD(H_Wk) J_k over the x block of an n x n matrix
    Vec tipspace_curvature(const Vec& x, int weight_offset, int n);

    void build_functions();
    using Outputs = std::vector<std::pair<std::string, int>>;  // lvalue, node
    void add(const std::string& function, const std::string& doc, std::vector<std::string> params, Outputs outs);
    static Outputs outputs(const std::string& array, const Vec& values);
    static Outputs join(std::initializer_list<Outputs> parts);

    RobotDescription robot_;
    int nx_, nu_, nq_, x_qh_;
    ParamLayout layout_;
    Graph g_;
    int well_kernel_;
    Vec x_, u_, p_, lambda_;
    int h_;
    std::vector<CFunction> functions_;
};

// The generated translation unit and header for one robot. `source_text` is the
// robot file's content (hashed into the table, so results can name the robot version).
struct GeneratedRobot {
    std::string c_file;
    std::string h_file;
};
GeneratedRobot generate_robot(const RobotDescription& robot, const std::string& source_text,
                              const std::string& header_name);

// climb_models.c: the registry of every robot (names sorted), from their header names.
std::string generate_registry(const std::vector<std::string>& robot_names,
                              const std::vector<std::string>& header_names);

// climb_model_sizes.h: CLIMB_FOR_EACH_MODEL_SIZE(X) expands X(nx, nu) once per
// distinct size among the robots, so a solver can instantiate its fixed-size
// matrices for every robot the build knows, and none other.
std::string generate_sizes(std::vector<std::pair<int, int>> sizes);

}  // namespace climb::codegen
