// `climb-render`: the render command on its own (`climb-render render RESULTS_DIR ...`), for
// re-rendering results folders before `climb render` is wired into the climb binary and for
// measuring render cost apart from runs.
#include <CLI/CLI.hpp>

#include "cli/render/render_command.h"

int main(int argc, char** argv) {
    CLI::App app{"climb-render: climb images from a results folder"};
    app.require_subcommand(1);
    int exit_code = 0;
    climb::render::add_render_command(app, &exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    return exit_code;
}
