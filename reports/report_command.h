// The `report` and `compare` subcommands of the `climb` program.
#pragma once

namespace CLI {
class App;
}

namespace climb::reports {

// Registers `climb report RESULTS_DIR` (exit 0, or 2 on bad input) and
// `climb compare BASELINE_DIR CANDIDATE_DIR` (0 no regression, 1 regression, 2 bad
// input); the chosen command's exit code goes to *exit_code.
void add_report_commands(CLI::App& app, int* exit_code);

}  // namespace climb::reports
