// Wall files: parse_wall on any bytes either returns a wall that passes its own checks
// and round-trips through write_wall, or throws WallError with at least one issue.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/wall_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    climb::walls::Wall wall;
    try {
        wall = climb::walls::parse_wall(text, "fuzz.yaml");
    } catch (const climb::walls::WallError& e) {
        if (e.issues().empty()) std::abort();  // an error must say what is wrong
        return 0;
    }
    if (wall.holds.empty() || wall.holds.size() > climb::walls::kMaxHolds) std::abort();
    // What the reader accepted, its canonical form reads back the same.
    const std::string canonical = climb::walls::write_wall(wall);
    const climb::walls::Wall again = climb::walls::parse_wall(canonical, "fuzz.yaml");
    if (climb::walls::wall_hash(again) != climb::walls::wall_hash(wall)) std::abort();
    return 0;
}
