#include "cli/run_spec.h"

#include <fmt/format.h>
#include <xxhash.h>

#include <cctype>

namespace climb::cli {

std::string make_run_id(const RunSpec& s) {
    // Fields separated by a byte that no name or value contains.
    std::string key = fmt::format("{}\x1f{}\x1f{}\x1f{}\x1f{}\x1f{}", s.wall_hash, s.robot, s.solver, s.integrator,
                                  s.seed, s.repeat);
    for (const auto& [name, value] : s.parameters) key += fmt::format("\x1f{}={}", name, value);
    const XXH64_hash_t h = XXH3_64bits(key.data(), key.size());
    // The id names files (trace/<id>.csv): only safe characters.
    std::string wall = s.wall ? s.wall->name : std::string("wall");
    for (char& c : wall)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.') c = '_';
    return fmt::format("{}-{}-{:016x}", wall, s.solver, static_cast<unsigned long long>(h));
}

}  // namespace climb::cli
