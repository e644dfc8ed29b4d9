// MoonBoard problems as wall files (`climb walls import moonboard`): a holds file (the
// board's hold positions and ease scores) and a problems file (each problem's start, mid
// and finish holds, grade, setter) become one wall per problem. The conventions (frame,
// kickboard footholds, stability, start, goal) are walls/README.md's "MoonBoard walls".
#pragma once

#include <string>
#include <vector>

#include "cli/csv.h"
#include "cli/wall.h"

namespace climb::walls {

// Where a MoonBoard's holds go in the wall frame, and what the data does not say.
// The defaults are the MoonBoard 2016 panel (the dataset's README, Moon's build guide).
struct MoonboardGeometry {
    double x_shift = -1.2;  // m: x = x_m + x_shift puts column F (the middle of A..K) at x = 0
    double y_shift = 0.27;  // m: y = y_m + y_shift puts the lower kickboard row at y = 0
    double width = 2.44;    // m, the panel's width
    double height = 3.9;    // m, the panel's top edge (y_m = 3.63) in the shifted frame
    // Kickboard footholds for the feet only (none are in the data): columns A, C, E, G, I,
    // K at the two kickboard rows.
    std::vector<double> kickboard_x = {-1.0, -0.6, -0.2, 0.2, 0.6, 1.0};
    std::vector<double> kickboard_y = {0.0, 0.2};
    std::vector<std::string> kickboard_columns = {"A", "C", "E", "G", "I", "K"};
    double kickboard_stability = 0.5;
    // The feet start on the lower kickboard row at x = +-foot_start_x.
    double foot_start_x = 0.2;
    // goal_height = the highest finish hold - this (the reference robot's hands ride about
    // 0.4 m above its waist). With finish holds the goal is drawn, not the verdict.
    double hands_above_waist = 0.4;
    // The robot the walls name (a board set for people; README "Robots are data").
    std::string robot = "patent10_board";
};

// A problem left out, and why: "FILE: row R: problem ID: FIELD: MESSAGE".
struct SkippedProblem {
    std::string file;
    int row = 0;             // data row, 1-based (the header is row 0)
    std::string problem_id;  // as written (it may be what is malformed)
    std::string field;       // the column (or "wall" for a check of the wall file format)
    std::string message;
    std::string to_string() const;
};

struct MoonboardImport {
    std::vector<Wall> walls;              // in the problems file's order, canonical (write_wall round trip)
    std::vector<SkippedProblem> skipped;  // in the problems file's order
};

// Reads both files (named in messages and provenance by their file names only, so the
// output does not depend on where the dataset lies). Throws std::runtime_error for a file
// that cannot be read, a missing column, or a bad row of the holds file (every problem
// depends on it): "FILE: row R: hold ID: FIELD: MESSAGE".
MoonboardImport import_moonboard(const std::string& holds_path, const std::string& problems_path,
                                 const MoonboardGeometry& geometry = {});
// The same on parsed files; `*_name` are the names written in messages and provenance.
MoonboardImport import_moonboard(const climb::cli::CsvFile& holds, const std::string& holds_name,
                                 const climb::cli::CsvFile& problems, const std::string& problems_name,
                                 const MoonboardGeometry& geometry = {});

// "moonboard_<problem_id>.yaml", the file of a wall the importer made (its name + ".yaml").
std::string moonboard_file_name(const Wall& wall);

}  // namespace climb::walls
