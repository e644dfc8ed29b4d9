#include "cli/plan_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <map>
#include <set>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/parameters.h"
#include "cli/plan_wall.h"
#include "cli/run_climb.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"

namespace climb::cli {

namespace {

using namespace climb::solver::planner;

constexpr int kOk = 0, kBadInput = 2;

std::string stance_text(const climb_model& m, const std::vector<int>& ids) {
    std::string s;
    for (std::size_t k = 0; k < ids.size(); ++k) s += fmt::format("{}{} {}", k ? ", " : "", m.tip_names[k], ids[k]);
    return s;
}

void print_plan(const climb::walls::Wall& wall, const std::string& file, const climb_model& m, const PlanResult& r,
                const std::vector<int>& finish, double seconds) {
    std::printf("%s (%s) · %s\n", wall.name.c_str(), file.c_str(), m.name);
    std::string goal = finish.empty() ? fmt::format("waist {:.2f} m", wall.goal_height) : "a hand on hold";
    for (std::size_t i = 0; i < finish.size(); ++i) goal += fmt::format("{}{}", i ? ", " : " ", finish[i]);
    std::printf("start: %s\n", stance_text(m, r.start_stance).c_str());
    if (!r.start_feasible) {
        std::printf("unclimbable: no pose holds the start stance (every tip within r_grasp); goal %s\n", goal.c_str());
    } else if (r.verdict == Verdict::Climbable) {
        std::printf("climbable in %d moves (goal %s)\n", r.moves, goal.c_str());
        for (std::size_t i = 0; i < r.sequence.size(); ++i) {
            const PlanMove& mv = r.sequence[i];
            std::printf("  %3zu  %-12s %4d -> %-4d  waist %.2f m\n", i + 1, m.tip_names[mv.limb], mv.from, mv.to, mv.waist_y);
        }
        std::printf("goal stance: %s\n", stance_text(m, r.goal_stance).c_str());
    } else if (r.verdict == Verdict::Unclimbable) {
        std::printf("unclimbable: every stance reachable from the start searched, none reaches the goal (%s)\n", goal.c_str());
    } else {
        std::printf("search_limit: %d stances expanded without reaching the goal (%s); --max-expanded searches further\n",
                    r.expanded, goal.c_str());
    }
    std::printf("highest waist %.2f m (stance: %s)\n", r.highest_waist, stance_text(m, r.highest_stance).c_str());
    std::printf("%d stances expanded, %d found, %.2f s\n", r.expanded, r.stances, seconds);
}

}  // namespace

void add_plan_command(CLI::App& app, int* exit_code) {
    auto* cmd = app.add_subcommand(
        "plan", "the reachability planner: whether the robot's geometry can climb a wall under the arbitration's rules");
    struct Args {
        std::vector<std::string> walls;
        std::string robot;  // empty: each wall's own (climb::walls::robot_for)
        std::vector<int> finish;
        int max_expanded = PlanOptions{}.max_expanded;
        std::vector<std::string> set;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("WALL", args->walls, "wall file(s)")->required();
    cmd->add_option("--robot", args->robot, "robot (climb robots; default: the wall's robot, else patent10)");
    cmd->add_option("--finish", args->finish, "finish hold ids: the goal is a hand on one of them (default: the wall's finish holds, else the waist at goal_height)");
    cmd->add_option("--max-expanded", args->max_expanded, "stances expanded before the search gives up")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--set", args->set,
                    "a rule parameter, key=value (repeatable): r_grasp, reach_fraction, match_hands, foot_above "
                    "(default: the runs' defaults, which the plannable column uses)")
        ->allow_extra_args(false);  // one key=value per --set: the walls follow
    cmd->footer("exit codes: 0 every wall planned (whatever the verdict), 2 bad input");
    cmd->callback([args, exit_code] {
        *exit_code = kOk;
        climb::solver::ClimbOptions rules;
        try {
            std::map<std::string, std::string> values;
            for (const std::string& a : args->set) {
                auto [key, value] = split_assignment(a);
                static const std::set<std::string> allowed = {"r_grasp", "reach_fraction", "match_hands", "foot_above"};
                if (!allowed.count(key))
                    throw std::invalid_argument("--set " + key + ": the planner takes r_grasp, reach_fraction, match_hands, foot_above");
                values[key] = value;
            }
            rules = make_run_options("rti", 3.0, nullptr, values).climb;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "climb plan: %s\n", e.what());
            *exit_code = kBadInput;
            return;
        }
        for (std::size_t i = 0; i < args->walls.size(); ++i) {
            const std::string& file = args->walls[i];
            try {
                const climb::walls::Wall wall = climb::walls::load_wall(file);
                const std::string robot = climb::walls::robot_for(wall, args->robot);
                const climb_model* m = climb_model_find(robot.c_str());
                if (!m) throw std::invalid_argument("unknown robot '" + robot + "' (climb robots)");
                PlanOptions o = plan_options(wall, *m, args->finish, rules);
                o.max_expanded = args->max_expanded;
                const auto begin = std::chrono::steady_clock::now();
                const PlanResult r = plan(*m, solver_wall(wall), o);
                const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                if (i) std::printf("\n");
                print_plan(wall, file, *m, r, args->finish.empty() ? wall.finish : args->finish, s);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "climb plan: %s\n", e.what());
                *exit_code = kBadInput;
            }
        }
    });
}

}  // namespace climb::cli
