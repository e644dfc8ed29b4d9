// One climb to run: which wall, robot, solver, integrator, parameters, seed and
// repeat. Its id is a hash of all of that (the wall by its content hash), so the
// same run has the same id in every sweep that contains it: --resume and
// `climb compare` match runs by it.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "cli/wall.h"

namespace climb::cli {

struct RunSpec {
    std::string run_id;
    std::string wall_file;                        // as the sweep or --wall named it
    std::shared_ptr<const climb::walls::Wall> wall;
    std::string wall_hash;
    std::string robot = "patent10", solver = "rti", integrator = "discrete";
    std::map<std::string, std::string> parameters;  // as given; the rest are defaults
    unsigned seed = 0;
    int repeat = 0;
    bool trace = false;                           // write trace/<run_id>.csv
};

// "<wall>-<solver>-<16 hex digits>" from everything that defines the run.
std::string make_run_id(const RunSpec& spec);

}  // namespace climb::cli
