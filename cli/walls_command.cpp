#include "cli/walls_command.h"

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/moonboard_import.h"
#include "cli/wall_families.h"
#include "cli/wall_file.h"

#ifndef CLIMB_SOURCE_DIR
#define CLIMB_SOURCE_DIR "."
#endif

namespace climb::walls {

namespace fs = std::filesystem;

namespace {

constexpr int kOk = 0;
constexpr int kBadInput = 2;
constexpr int kSomeSkipped = 3;  // `import`: some rows skipped, the others written

// Wall files named by the arguments: files as given, folders' *.yaml in name order.
std::vector<std::string> wall_files(const std::vector<std::string>& args, bool& missing) {
    std::vector<std::string> files;
    for (const std::string& a : args) {
        std::error_code ec;
        if (fs::is_directory(a, ec)) {
            std::vector<std::string> found;
            for (const auto& entry : fs::directory_iterator(a, ec)) {
                if (entry.is_regular_file() && entry.path().extension() == ".yaml") found.push_back(entry.path().string());
            }
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else if (fs::exists(a, ec)) {
            files.push_back(a);
        } else {
            std::cerr << "climb walls: " << a << ": no such file or folder\n";
            missing = true;
        }
    }
    return files;
}

int run_list(std::vector<std::string> dirs) {
    if (dirs.empty()) dirs.push_back(std::string(CLIMB_SOURCE_DIR) + "/walls");
    bool bad = false;
    const std::vector<std::string> files = wall_files(dirs, bad);
    std::vector<std::vector<std::string>> rows = {{"name", "holds", "size_m", "goal_m", "hash", "path"}};
    for (const std::string& f : files) {
        try {
            const Wall w = load_wall(f);
            rows.push_back({w.name, std::to_string(w.holds.size()),
                            format_number(w.width) + "x" + format_number(w.height), format_number(w.goal_height),
                            wall_hash(w), f});
        } catch (const WallError& e) {
            std::cerr << e.what() << "\n";
            bad = true;
        }
    }
    std::vector<std::size_t> widths(rows.front().size(), 0);
    for (const auto& r : rows) {
        for (std::size_t i = 0; i < r.size(); ++i) widths[i] = std::max(widths[i], r[i].size());
    }
    for (const auto& r : rows) {
        std::string line;
        for (std::size_t i = 0; i < r.size(); ++i) {
            line += r[i];
            if (i + 1 < r.size()) line += std::string(widths[i] - r[i].size() + 2, ' ');
        }
        std::cout << line << "\n";
    }
    return bad ? kBadInput : kOk;
}

int run_validate(const std::vector<std::string>& files, const StrictCheck& strict, const std::string& robot) {
    bool bad = false;
    for (const std::string& f : files) {
        try {
            const Wall w = load_wall(f);
            if (strict) {
                std::vector<WallIssue> issues;
                try {
                    issues = strict(w, robot_for(w, robot));
                } catch (const std::exception& e) {
                    issues.push_back({f, 0, "start", e.what()});
                }
                if (!issues.empty()) throw WallError(issues);
            }
            std::cout << "ok  " << f << " (" << w.holds.size() << " holds, " << wall_hash(w) << ")\n";
        } catch (const WallError& e) {
            std::cerr << e.what() << "\n";
            bad = true;
        }
    }
    return bad ? kBadInput : kOk;
}

// As a POSIX shell reads it back: plain words bare, anything else in single quotes.
std::string shell_quoted(const std::string& s) {
    const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
               c == '-' || c == '.' || c == '/';
    });
    if (plain) return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

struct GenerateArgs {
    std::string family;
    std::uint64_t seed = 0;
    std::string name, description, output;
    bool force = false;
    FamilyParams params;
    std::vector<std::pair<std::string, CLI::Option*>> param_options;
};

int run_generate(GenerateArgs& a) {
    const std::vector<FamilyParam> used = family_parameters(a.family);
    if (used.empty()) {
        std::cerr << "climb walls generate: unknown family '" << a.family << "' (known:";
        for (const auto& n : family_names()) std::cerr << " " << n;
        std::cerr << ")\n";
        return kBadInput;
    }
    // The command that makes this wall again: the given parameters, in table order.
    std::string command = "climb walls generate " + a.family + " --seed " + std::to_string(a.seed);
    for (const auto& [name, option] : a.param_options) {
        if (option->count() == 0) continue;
        const bool read = std::any_of(used.begin(), used.end(), [&](const FamilyParam& q) { return name == q.name; });
        if (!read) {
            std::cerr << "climb walls generate: family " << a.family << " has no parameter --" << name << " (its parameters:";
            for (const FamilyParam& q : used) std::cerr << " --" << q.name;
            std::cerr << ")\n";
            return kBadInput;
        }
        command += " --" + name + " " + option->as<std::string>();
    }
    Wall wall;
    try {
        wall = generate_wall(a.family, a.params, a.seed);
        if (!a.name.empty()) wall.name = a.name;
        if (!a.description.empty()) wall.description = a.description;
        if (!a.name.empty()) command += " --name " + shell_quoted(a.name);
        if (!a.description.empty()) command += " --description " + shell_quoted(a.description);
        YAML::Node generator = YAML::Load(wall.generator);
        generator["command"] = command;
        YAML::Emitter flow;
        flow << YAML::Flow << generator;
        wall.generator = flow.c_str();
        wall = parse_wall(write_wall(wall), a.output.empty() ? "<stdout>" : a.output);  // canonical provenance
    } catch (const std::exception& e) {
        std::cerr << "climb " << e.what() << "\n";
        return kBadInput;
    }
    const std::string text = write_wall(wall);
    if (a.output.empty()) {
        std::cout << text;
        return kOk;
    }
    std::error_code ec;
    if (fs::exists(a.output, ec) && !a.force) {
        std::cerr << "climb walls generate: " << a.output << " exists (--force to overwrite)\n";
        return kBadInput;
    }
    std::ofstream out(a.output, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
        std::cerr << "climb walls generate: cannot write " << a.output << "\n";
        return kBadInput;
    }
    std::cout << "wrote " << a.output << " (" << wall.holds.size() << " holds, " << wall_hash(wall) << ")\n";
    return kOk;
}

struct ImportArgs {
    std::string holds, problems, out;
    bool force = false;
};

// Text to a file unless it already holds exactly that (a re-run changes nothing); a file
// with other content is replaced only with --force. False (and a message) when refused.
bool write_unless_same(const std::string& path, const std::string& text, bool force) {
    std::error_code ec;
    if (fs::exists(path, ec)) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream old;
        old << in.rdbuf();
        if (old.str() == text) return true;
        if (!force) {
            std::cerr << "climb walls import: " << path << " exists with other content (--force to overwrite)\n";
            return false;
        }
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) std::cerr << "climb walls import: cannot write " << path << "\n";
    return static_cast<bool>(out);
}

int run_import_moonboard(const ImportArgs& a) {
    MoonboardImport imported;
    try {
        imported = import_moonboard(a.holds, a.problems);
    } catch (const std::exception& e) {
        std::cerr << "climb walls import: " << e.what() << "\n";
        return kBadInput;
    }
    for (const SkippedProblem& s : imported.skipped) std::cerr << "climb walls import: skipped " << s.to_string() << "\n";
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) {
        std::cerr << "climb walls import: cannot create " << a.out << ": " << ec.message() << "\n";
        return kBadInput;
    }
    bool written = true;
    for (const Wall& w : imported.walls)
        written &= write_unless_same((fs::path(a.out) / moonboard_file_name(w)).string(), write_wall(w), a.force);
    const std::size_t total = imported.walls.size() + imported.skipped.size();
    std::cout << "imported " << imported.walls.size() << " of " << total << " problems into " << a.out << " ("
              << imported.skipped.size() << " skipped)\n";
    if (!written) return kBadInput;
    return imported.skipped.empty() ? kOk : kSomeSkipped;
}

}  // namespace

void add_walls_command(CLI::App& app, int* exit_code, StrictCheck strict) {
    CLI::App* walls = app.add_subcommand("walls", "List, validate and generate wall files (walls/README.md)");
    walls->require_subcommand(1);

    auto dirs = std::make_shared<std::vector<std::string>>();
    CLI::App* list = walls->add_subcommand("list", "One line per wall: name, holds, size, goal, hash, path");
    list->add_option("DIR", *dirs, "Folders (their *.yaml) or files; default: the source tree's walls/");
    list->callback([dirs, exit_code] { *exit_code = run_list(*dirs); });

    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* validate = walls->add_subcommand("validate", "Check wall files; exit code 2 if any is bad");
    validate->add_option("FILES", *files, "Wall files")->required();
    auto strict_on = std::make_shared<bool>(false);
    auto robot = std::make_shared<std::string>();  // empty: each wall's own
    if (strict) {
        validate->add_flag("--strict", *strict_on, "also check that the robot's start pose puts every tip on its start hold");
        validate->add_option("--robot", *robot, "the robot of --strict (default: the wall's robot, else patent10)");
    }
    validate->callback([files, exit_code, strict, strict_on, robot] {
        *exit_code = run_validate(*files, *strict_on ? strict : StrictCheck{}, *robot);
    });

    auto gen = std::make_shared<GenerateArgs>();
    CLI::App* generate = walls->add_subcommand("generate", "Make a wall of a family from a seed (YAML to stdout or -o)");
    generate->add_option("FAMILY", gen->family, "grid, uniform, poisson, ladder or crux")->required();
    generate->add_option("--seed", gen->seed, "Seed of std::mt19937_64")->required();
    generate->add_option("--name", gen->name, "Wall name (default FAMILY_SEED)");
    generate->add_option("--description", gen->description, "Wall description");
    generate->add_option("-o,--output", gen->output, "Write to this file instead of stdout");
    generate->add_flag("--force", gen->force, "Overwrite an existing output file");
    for (const FamilyParam& q : all_family_parameters()) {
        CLI::Option* o = q.real ? generate->add_option("--" + std::string(q.name), gen->params.*q.real, q.help)
                                : generate->add_option("--" + std::string(q.name), gen->params.*q.integer, q.help);
        gen->param_options.emplace_back(q.name, o);
    }
    generate->callback([gen, exit_code] { *exit_code = run_generate(*gen); });

    CLI::App* import = walls->add_subcommand("import", "Make wall files from a dataset of routes (walls/README.md)");
    import->require_subcommand(1);
    auto imp = std::make_shared<ImportArgs>();
    CLI::App* moon = import->add_subcommand(
        "moonboard", "Every problem of a MoonBoard holds + problems CSV pair as DIR/moonboard_<problem_id>.yaml; "
                     "exit 3 if some problems were skipped (each on stderr, the others written)");
    moon->add_option("--holds", imp->holds, "Holds file (hold_id, x_m, y_m, ease_left_0_9, ease_right_0_9, ...)")->required();
    moon->add_option("--problems", imp->problems, "Problems file (problem_id, name, setter, grade_font, grade_index, "
                                                  "start_holds, mid_holds, finish_holds, ...)")->required();
    moon->add_option("--out", imp->out, "Folder for the wall files (made if missing)")->required();
    moon->add_flag("--force", imp->force, "Overwrite wall files that exist with other content");
    moon->callback([imp, exit_code] { *exit_code = run_import_moonboard(*imp); });
}

}  // namespace climb::walls
