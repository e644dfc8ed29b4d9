// `climb render RESULTS_DIR [--run ID]...`: images from a results folder's saved traces.
#pragma once

namespace CLI {
class App;
}

namespace climb::render {

// Registers the subcommand `render` on `app`:
//   render RESULTS_DIR [--run ID]... [--width W --height H --frame-width W --frame-height H
//          --scale S --supersample N --frame-interval T --no-frames --no-gif --no-field -j N --timing]
// Without --run: every run of runs.csv that has a trace. Its callback sets *exit_code (which
// must outlive app.parse): 0 all rendered, 2 bad input (no results folder, an unknown run,
// a run without a trace, bad options), 3 some render failed (each is named on stderr).
void add_render_command(CLI::App& app, int* exit_code);

}  // namespace climb::render
