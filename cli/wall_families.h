// Wall families: walls made from a few parameters and a seed, the same on every standard
// library (std::mt19937_64 is fully specified; its integers become doubles by our own map,
// not by std::uniform_real_distribution, whose algorithm each library chooses).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/wall.h"

namespace climb::walls {

// Every family's parameters, with their defaults; each family reads only its own
// (family_parameters() says which). Positions are rounded to 0.1 mm and stabilities to
// 0.001 as they are made, so files stay readable and every property holds after rounding.
struct FamilyParams {
    // all families
    double width = 1.6;        // m, the wall spans x in [-width/2, width/2]
    double height = 4.2;       // m, y in [0, height]
    double goal = 3.0;         // m, goal_height
    double s_min = 0.5;        // stabilities uniform in [s_min, s_max], within (0, 1]
    double s_max = 1.0;
    // uniform, poisson, ladder: holds stay this far inside the sides and the top (not the
    // bottom: the feet start at y = 0)
    double margin = 0.1;       // m
    // grid, crux: columns centred on x = 0, rows from y = 0
    int columns = 5;
    int rows = 14;
    double dx = 0.3;           // m, column spacing
    double dy = 0.3;           // m, row spacing
    // uniform
    int count = 60;            // holds (none closer than 1 mm to another)
    // poisson (Bridson's algorithm)
    double min_distance = 0.3; // m, no two holds closer
    int attempts = 30;         // candidates tried around each active hold (Bridson's k)
    // ladder: a rail at x = -rail_gap/2 and one at +rail_gap/2, a hold on each every spacing
    double rail_gap = 0.6;     // m
    double spacing = 0.25;     // m
    double stagger = 0.0;      // the right rail's holds sit this fraction of `spacing` higher
    // crux: the grid without its holds in band_low < y < band_high, plus one hold there
    double band_low = 1.6;     // m
    double band_high = 2.0;    // m
    double crux_x = 0.15;      // m; the hold sits at mid-band height
    double crux_stability = 0.95;
};

// One parameter: its name (the YAML key in the provenance and the --name option), which
// field holds it (exactly one of the two pointers is set) and what it means.
struct FamilyParam {
    const char* name;
    double FamilyParams::*real;
    int FamilyParams::*integer;
    const char* help;
};

// grid, uniform, poisson, ladder, crux.
const std::vector<std::string>& family_names();

// The parameters a family reads, common ones first; empty for an unknown family.
std::vector<FamilyParam> family_parameters(const std::string& family);

// Every parameter of any family (for command lines).
const std::vector<FamilyParam>& all_family_parameters();

// A valid wall of the family (it passes parse_wall), named "<family>_<seed>", with its
// family, seed and parameters in `generator`. Throws std::invalid_argument for an unknown
// family or parameters that cannot make a wall.
Wall generate_wall(const std::string& family, const FamilyParams& params, std::uint64_t seed);

}  // namespace climb::walls
