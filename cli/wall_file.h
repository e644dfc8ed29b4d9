// Reading, checking and writing wall files (YAML; the format is walls/README.md).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/wall.h"

namespace climb::walls {

// What a wall file may hold at most (walls/README.md, "Limits"): checked before anything
// else reads it, so that no file makes a reader, a run or a picture take unbounded time
// or memory.
constexpr std::size_t kMaxWallFileBytes = 8u << 20;  // the file
constexpr std::size_t kMaxHolds = 10000;              // holds of one wall
constexpr double kMaxWallSize = 100.0;                // m, width and height

// One problem found in a wall file.
struct WallIssue {
    std::string file;
    int line = 0;         // 1-based; 0 when it concerns the whole file (cannot open it)
    std::string field;    // e.g. "holds[3].stability", "goal_height", "<yaml>" for syntax
    std::string message;

    // "FILE:LINE: FIELD: MESSAGE" (no ":LINE" for line 0).
    std::string to_string() const;
};

// Every problem of one file; what() lists them one per line.
class WallError : public std::runtime_error {
public:
    explicit WallError(std::vector<WallIssue> issues);
    const std::vector<WallIssue>& issues() const { return issues_; }

private:
    std::vector<WallIssue> issues_;
};

// Reads and checks a wall file; throws WallError with every problem found.
Wall load_wall(const std::string& path);

// The same from text; `path_for_messages` names the file in errors and becomes Wall::path.
Wall parse_wall(const std::string& yaml_text, const std::string& path_for_messages);

// The canonical file for a wall: fixed key order, one hold per line as a flow map, numbers
// in their shortest exact round-trip form, so parse_wall(write_wall(w), p) == w.
// `limbs` is written only for holds that not every limb may use.
std::string write_wall(const Wall& wall);

// 16 lowercase hex digits: XXH3-64 of a canonical text of what a climb depends on — width,
// height, goal_height, sigma, start, finish (only when there are finish holds, so older
// walls keep their hashes), and every hold (id, x, y, stability, limb mask) in file order.
// Not name, description, route, generator, hold labels or path, nor the file's layout or
// comments.
std::string wall_hash(const Wall& wall);

// Shortest decimal text that reads back as exactly `value` (std::to_chars).
std::string format_number(double value);

}  // namespace climb::walls
