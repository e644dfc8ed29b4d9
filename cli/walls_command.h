// `climb walls ...`: list, validate and generate wall files.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli/wall.h"
#include "cli/wall_file.h"

namespace CLI {
class App;
}

namespace climb::walls {

// What `walls validate --strict --robot R` checks beyond the file itself (the
// start pose, which needs the robot and the solver core: given by the caller).
using StrictCheck = std::function<std::vector<WallIssue>(const Wall& wall, const std::string& robot)>;

// Registers the subcommand `walls` on `app`:
//   walls list [DIR|FILE...]       one aligned line per wall (default: the source tree's walls/)
//   walls validate [--strict [--robot R]] FILE...
//                                  "ok  FILE (N holds, HASH)" or every problem of the file;
//                                  --strict adds `strict`'s issues (R: patent10 by default)
//   walls generate FAMILY --seed S [--name N] [--description D] [--PARAM VALUE...]
//                  [-o FILE [--force]]
//   walls import moonboard --holds FILE --problems FILE --out DIR [--force]
//                                  one wall file per problem (cli/moonboard_import.h); a
//                                  bad problem is skipped and named on stderr
// Its callbacks set *exit_code (which must outlive app.parse): 0 all ok, 2 bad input (a bad
// wall file, an unknown family, a parameter the family does not read, a file that exists;
// for import: a file that cannot be read, a missing column, a bad row of the holds file,
// an output file with other content), 3 for import: some problems skipped, the rest written.
// Results go to stdout, every error to stderr. Malformed command lines are CLI11's
// ParseError, for the caller's app.exit().
void add_walls_command(CLI::App& app, int* exit_code, StrictCheck strict = {});

}  // namespace climb::walls
