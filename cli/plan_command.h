// `climb plan WALL... [--robot R] [--finish ID...] [--max-expanded N]`: the
// reachability planner's verdict per wall (README "The reachability planner").
#pragma once

namespace CLI {
class App;
}

namespace climb::cli {

// Registers the subcommand on `app`; its callback sets *exit_code (0 whatever the
// verdicts, 2 bad input: a wall file that does not load, an unknown robot, a
// finish hold that is not on the wall).
void add_plan_command(CLI::App& app, int* exit_code);

}  // namespace climb::cli
