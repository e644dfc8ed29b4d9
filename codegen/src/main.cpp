// climb-codegen: robot files in, specialised C out. Run by the build (see
// codegen/CMakeLists.txt); also useful by hand to check a new robot file.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "climbing_model.h"
#include "robot_description.h"

namespace fs = std::filesystem;
using namespace climb::codegen;

namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Write through a temporary and rename, so a failed run never leaves a half file
// that make would take for up to date.
void write_file(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out) throw std::runtime_error("cannot write " + tmp);
    }
    fs::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"climb-codegen: generate allocation-free C for a robot's model, cost and derivatives"};
    app.require_subcommand(1);

    std::string robot_file, c_out, h_out;
    auto* robot = app.add_subcommand("robot", "generate <robot>.c and <robot>.h for one robot file");
    robot->add_option("robot_file", robot_file, "robot description (YAML)")->required();
    robot->add_option("--c", c_out, "C file to write")->required();
    robot->add_option("--h", h_out, "header to write")->required();

    std::vector<std::string> robot_files;
    std::string registry_out;
    auto* registry = app.add_subcommand("registry", "generate climb_models.c, the table of every robot");
    registry->add_option("robot_files", robot_files, "robot descriptions; headers are named after their stems")->required();
    registry->add_option("--out", registry_out, "C file to write")->required();
    std::string sizes_out;
    registry->add_option("--sizes", sizes_out,
                         "also write a header listing every robot's (nx, nu), for solvers with fixed-size matrices");

    std::vector<std::string> check_files;
    auto* check = app.add_subcommand("check", "validate robot files and summarise what would be generated");
    check->add_option("robot_files", check_files, "robot descriptions")->required();

    CLI11_PARSE(app, argc, argv);
    try {
        if (*robot) {
            const RobotDescription desc = load_robot(robot_file);
            const GeneratedRobot gen = generate_robot(desc, read_file(robot_file), fs::path(h_out).filename().string());
            write_file(h_out, gen.h_file);
            write_file(c_out, gen.c_file);
        } else if (*registry) {
            std::vector<std::string> names, headers;
            std::vector<std::pair<int, int>> sizes;
            for (const auto& f : robot_files) {
                const RobotDescription desc = load_robot(f);
                names.push_back(desc.name);
                headers.push_back(fs::path(f).stem().string() + ".h");
                const ClimbingModel model(desc);
                sizes.emplace_back(model.nx(), model.nu());
            }
            write_file(registry_out, generate_registry(names, headers));
            if (!sizes_out.empty()) write_file(sizes_out, generate_sizes(sizes));
        } else if (*check) {
            for (const auto& f : check_files) {
                const RobotDescription desc = load_robot(f);
                const ClimbingModel model(desc);
                std::cout << f << ": robot " << desc.name << ", " << desc.links.size() << " links, "
                          << desc.tips.size() << " tips, nx " << model.nx() << ", nu " << model.nu()
                          << ", np " << model.params().np
                          << (desc.qh == QhModel::Predicted ? ", Qh predicted" : "") << ", " << model.graph().size()
                          << " expression nodes, " << model.functions().size() << " functions\n";
            }
        }
    } catch (const RobotFileError& e) {
        std::cerr << "climb-codegen: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "climb-codegen: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
