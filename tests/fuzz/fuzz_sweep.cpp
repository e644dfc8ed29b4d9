// Sweep files: parse_sweep on any bytes either returns blocks whose runs per wall are
// within kMaxSweepRuns, or throws SweepError naming the file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/sweep_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const climb::cli::Sweep s = climb::cli::parse_sweep(text, "fuzz.yaml");
        if (s.blocks.empty()) std::abort();
        for (const climb::cli::SweepBlock& b : s.blocks) {
            if (b.walls.empty() || climb::cli::block_runs_per_wall(b) > climb::cli::kMaxSweepRuns) std::abort();
            if (b.parameter_lines.size() != b.parameters.size()) std::abort();
            (void)climb::cli::describe_block_runs(b, 1, climb::cli::block_runs_per_wall(b));
        }
    } catch (const climb::cli::SweepError& e) {
        if (std::string(e.what()).rfind("fuzz.yaml", 0) != 0) std::abort();  // names the file
    }
    return 0;
}
