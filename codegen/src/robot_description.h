// A robot as data: the limb tree read from a robot file (codegen/robots/*.yaml).
// The generator builds every symbolic function from this description alone, so
// nothing about a particular robot is written in code.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace climb::codegen {

// One rigid link. Its joint angle phi is relative to the parent link; a link whose
// parent is the base ("waist") has an absolute angle, measured from +x, CCW.
struct Link {
    std::string name;
    int parent = -1;          // index into RobotDescription::links; -1 = the base
    double length = 0.0;      // m, > 0
    double lower = 0.0;       // joint-angle limits (rad), lower < upper
    double upper = 0.0;
    double nominal = 0.0;     // joint angle of the nominal start pose (rad)
};

// A limb tip: the far end of one link (a hand or a foot).
struct Tip {
    std::string name;
    int link = -1;            // index into RobotDescription::links
};

enum class DynamicsModel {
    Kinematic,    // x = [phi, base], u = xdot           (patent: dynamics ignored)
    ActuatorLag,  // x = [phi, base, v], u = commanded v, vdot = (u - v) / tau
};

// How the speed-lag weights Qh_k (k = 0..ntips, ntips the waist) enter the OCP.
enum class QhModel {
    Frozen,     // parameters p, constant over one prediction (the patent's p(t))
    Predicted,  // states z (ntips+1) and s appended to x: z_k' = -v_k,y, s' = 1, and
                // Qh_k(tau) = z_k + v_ref s in the cost (kinematic dynamics only)
};

struct RobotDescription {
    std::string name;          // C identifier: [A-Za-z_][A-Za-z0-9_]*
    std::string source_file;   // path it was read from (for messages)
    std::vector<Link> links;   // in file order; this order is the state order
    std::vector<Tip> tips;     // in file order; this order is the tip index k
    double base_x = 0.0;       // nominal base (waist) position, m
    double base_y = 0.0;
    DynamicsModel dynamics = DynamicsModel::Kinematic;
    double tau = 0.0;          // s, > 0 for ActuatorLag
    int substeps = 1;          // RK4 substeps of the generated discrete step, >= 1
    QhModel qh = QhModel::Frozen;

    int n_config() const { return static_cast<int>(links.size()) + 2; }  // phi..., base x, y
};

// Thrown for any problem in a robot file; what() reads "FILE:LINE: field 'F': message".
class RobotFileError : public std::runtime_error {
public:
    RobotFileError(const std::string& file, int line, const std::string& field,
                   const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& field() const { return field_; }

private:
    std::string file_;
    int line_;
    std::string field_;
};

// Reads and validates a robot file. Throws RobotFileError naming file, line and field.
RobotDescription load_robot(const std::string& path);
// The same from the file's text (`path_for_messages` names it in errors).
RobotDescription parse_robot(const std::string& text, const std::string& path_for_messages);

// What a robot file may hold at most: beyond these the generated model (its code size,
// its step) would not be worth generating.
constexpr std::size_t kMaxRobotFileBytes = 1u << 20;
constexpr std::size_t kMaxLinks = 64;
constexpr int kMaxSubsteps = 1000;

// Links in an order where every parent comes before its children (for building
// absolute angles). The description must be valid (acyclic).
std::vector<int> links_parent_first(const RobotDescription& robot);

}  // namespace climb::codegen
