// `climb walls ...`: list, validate and generate wall files.
#pragma once

namespace CLI {
class App;
}

namespace climb::walls {

// Registers the subcommand `walls` on `app`:
//   walls list [DIR|FILE...]       one aligned line per wall (default: the source tree's walls/)
//   walls validate FILE...         "ok  FILE (N holds, HASH)" or every problem of the file
//   walls generate FAMILY --seed S [--name N] [--description D] [--PARAM VALUE...]
//                  [-o FILE [--force]]
// Its callbacks set *exit_code (which must outlive app.parse): 0 all ok, 2 bad input (a bad
// wall file, an unknown family, a parameter the family does not read, a file that exists).
// Results go to stdout, every error to stderr. Malformed command lines are CLI11's
// ParseError, for the caller's app.exit().
void add_walls_command(CLI::App& app, int* exit_code);

}  // namespace climb::walls
