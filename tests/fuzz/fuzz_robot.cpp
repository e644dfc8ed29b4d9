// Robot files: parse_robot on any bytes either returns a robot within the limits or
// throws RobotFileError naming the file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "robot_description.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const climb::codegen::RobotDescription r = climb::codegen::parse_robot(text, "fuzz.yaml");
        if (r.links.empty() || r.links.size() > climb::codegen::kMaxLinks || r.tips.empty()) std::abort();
        (void)climb::codegen::links_parent_first(r);
    } catch (const climb::codegen::RobotFileError& e) {
        if (e.file() != "fuzz.yaml") std::abort();
    }
    return 0;
}
