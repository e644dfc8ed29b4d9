#include "cli/wall_families.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "cli/wall_file.h"

namespace climb::walls {

namespace {

using P = FamilyParams;

const std::vector<FamilyParam> kCommon = {
    {"width", &P::width, nullptr, "m, wall width (x in [-width/2, width/2])"},
    {"height", &P::height, nullptr, "m, wall height (y in [0, height])"},
    {"goal", &P::goal, nullptr, "m, goal height of the waist"},
    {"s_min", &P::s_min, nullptr, "lowest hold stability, in (0, 1]"},
    {"s_max", &P::s_max, nullptr, "highest hold stability, in (0, 1]"},
};
const FamilyParam kMargin{"margin", &P::margin, nullptr, "m, holds keep this far inside the sides and top"};
const std::vector<FamilyParam> kGrid = {
    {"columns", nullptr, &P::columns, "grid columns, centred on x = 0"},
    {"rows", nullptr, &P::rows, "grid rows, from y = 0"},
    {"dx", &P::dx, nullptr, "m, column spacing"},
    {"dy", &P::dy, nullptr, "m, row spacing"},
};
const std::vector<FamilyParam> kOwn[] = {
    /* uniform */ {{"count", nullptr, &P::count, "number of holds"}, kMargin},
    /* poisson */
    {{"min_distance", &P::min_distance, nullptr, "m, no two holds closer (Poisson disc radius)"},
     {"attempts", nullptr, &P::attempts, "candidates per active hold (Bridson's k)"},
     kMargin},
    /* ladder */
    {{"rail_gap", &P::rail_gap, nullptr, "m, distance between the two rails"},
     {"spacing", &P::spacing, nullptr, "m, vertical spacing of the holds on a rail"},
     {"stagger", &P::stagger, nullptr, "right rail raised by this fraction of spacing"},
     kMargin},
    /* crux */
    {{"band_low", &P::band_low, nullptr, "m, bottom of the gap band (exclusive)"},
     {"band_high", &P::band_high, nullptr, "m, top of the gap band (exclusive)"},
     {"crux_x", &P::crux_x, nullptr, "m, x of the one hold in the band (at mid-band)"},
     {"crux_stability", &P::crux_stability, nullptr, "stability of that hold"}},
};

// Bits to a double in [0, 1): the top 53 bits of one draw, exact and library-independent.
class Draw {
public:
    explicit Draw(std::uint64_t seed) : rng_(seed) {}
    double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
    double in(double lo, double hi) { return lo + (hi - lo) * unit(); }
    std::size_t index(std::size_t n) { return std::min(n - 1, static_cast<std::size_t>(unit() * static_cast<double>(n))); }

private:
    std::mt19937_64 rng_;
};

// Rounded to 0.1 mm: the nearest double to a 4-decimal number, so files read cleanly.
double position(double v) { return std::round(v * 1e4) / 1e4 + 0.0; }  // + 0.0: no "-0"
double stability(double s) { return std::clamp(std::round(s * 1e3) / 1e3, 1e-3, 1.0); }

void require(bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument("walls generate: " + message);
}

void check_common(const P& p) {
    require(std::isfinite(p.width) && p.width > 0, "width must be > 0");
    require(std::isfinite(p.height) && p.height > 0, "height must be > 0");
    require(p.goal > 0 && p.goal <= p.height, "goal must be in (0, height]");
    require(p.s_min > 0 && p.s_max <= 1 && p.s_min <= p.s_max, "need 0 < s_min <= s_max <= 1");
}

// The field random holds are drawn in.
struct Field {
    double x_lo, x_hi, y_lo, y_hi;
};
Field field(const P& p) {
    require(p.margin >= 0 && 2 * p.margin < p.width && p.margin < p.height, "margin leaves no room for holds");
    return {-0.5 * p.width + p.margin, 0.5 * p.width - p.margin, 0.0, p.height - p.margin};
}

// Ids from 0 upward in (y, x) order, so ids grow with height.
void number_by_height(std::vector<Hold>& holds) {
    std::stable_sort(holds.begin(), holds.end(),
                     [](const Hold& a, const Hold& b) { return a.y < b.y || (a.y == b.y && a.x < b.x); });
    for (std::size_t i = 0; i < holds.size(); ++i) holds[i].id = static_cast<int>(i);
}

std::vector<Hold> grid_holds(const P& p, Draw& draw, double skip_lo, double skip_hi) {
    require(p.columns >= 1 && p.rows >= 1, "columns and rows must be >= 1");
    require(p.dx > 0 && p.dy > 0, "dx and dy must be > 0");
    std::vector<Hold> holds;
    for (int r = 0; r < p.rows; ++r) {
        const double y = position(r * p.dy);
        for (int c = 0; c < p.columns; ++c) {
            // Drawn for every site, kept or not, so the band does not shift the others' draws.
            const double s = stability(draw.in(p.s_min, p.s_max));
            if (y > skip_lo && y < skip_hi) continue;
            holds.push_back({0, position((c - 0.5 * (p.columns - 1)) * p.dx), y, s, kAllLimbs, {}});
        }
    }
    return holds;
}

std::vector<Hold> uniform_holds(const P& p, Draw& draw) {
    require(p.count >= 1, "count must be >= 1");
    const Field f = field(p);
    std::vector<Hold> holds;
    const long tries_max = 1000L * p.count;
    for (long tries = 0; static_cast<int>(holds.size()) < p.count; ++tries) {
        require(tries < tries_max, "cannot place " + std::to_string(p.count) + " holds 1 mm apart");
        const double x = position(draw.in(f.x_lo, f.x_hi)), y = position(draw.in(f.y_lo, f.y_hi));
        const double s = stability(draw.in(p.s_min, p.s_max));
        // A wall file may not have two holds at one spot (1 mm): draw again.
        if (std::any_of(holds.begin(), holds.end(), [&](const Hold& h) { return std::hypot(h.x - x, h.y - y) < 1e-3; }))
            continue;
        holds.push_back({0, x, y, s, kAllLimbs, {}});
    }
    return holds;
}

// Bridson, "Fast Poisson disk sampling in arbitrary dimensions" (SIGGRAPH 2007): a background
// grid of cells r/sqrt(2) wide holds at most one sample each; new samples are tried in the
// annulus [r, 2r] around a random active one, which retires after k failures.
std::vector<Hold> poisson_holds(const P& p, Draw& draw) {
    require(p.min_distance > 0, "min_distance must be > 0");
    require(p.attempts >= 1, "attempts must be >= 1");
    const Field f = field(p);
    const double r = p.min_distance, cell = r / std::sqrt(2.0);
    const int nx = static_cast<int>(std::ceil((f.x_hi - f.x_lo) / cell)) + 1;
    const int ny = static_cast<int>(std::ceil((f.y_hi - f.y_lo) / cell)) + 1;
    require(static_cast<double>(nx) * ny < 1e7, "min_distance too small for this wall");
    std::vector<int> grid(static_cast<std::size_t>(nx) * ny, -1);
    std::vector<Hold> holds;
    std::vector<std::size_t> active;
    const auto cell_of = [&](double x, double y) {
        return std::pair<int, int>{static_cast<int>((x - f.x_lo) / cell), static_cast<int>((y - f.y_lo) / cell)};
    };
    const auto fits = [&](double x, double y) {
        if (x < f.x_lo || x > f.x_hi || y < f.y_lo || y > f.y_hi) return false;
        const auto [cx, cy] = cell_of(x, y);
        for (int j = std::max(0, cy - 2); j <= std::min(ny - 1, cy + 2); ++j) {
            for (int i = std::max(0, cx - 2); i <= std::min(nx - 1, cx + 2); ++i) {
                const int k = grid[static_cast<std::size_t>(j) * nx + i];
                if (k >= 0 && std::hypot(holds[k].x - x, holds[k].y - y) < r) return false;
            }
        }
        return true;
    };
    const auto add = [&](double x, double y) {
        const auto [cx, cy] = cell_of(x, y);
        grid[static_cast<std::size_t>(cy) * nx + cx] = static_cast<int>(holds.size());
        active.push_back(holds.size());
        holds.push_back({0, x, y, stability(draw.in(p.s_min, p.s_max)), kAllLimbs, {}});
    };
    // Rounding to 0.1 mm happens before the distance test, so the rounded holds keep it.
    add(position(draw.in(f.x_lo, f.x_hi)), position(draw.in(f.y_lo, f.y_hi)));
    while (!active.empty()) {
        const std::size_t a = draw.index(active.size());
        const Hold centre = holds[active[a]];
        bool placed = false;
        for (int t = 0; t < p.attempts && !placed; ++t) {
            // Uniform in the annulus by rejection from its bounding square: no trigonometry,
            // whose last bits differ between C libraries.
            double ox, oy, d2;
            do {
                ox = draw.in(-2 * r, 2 * r), oy = draw.in(-2 * r, 2 * r), d2 = ox * ox + oy * oy;
            } while (d2 < r * r || d2 > 4 * r * r);
            const double x = position(centre.x + ox), y = position(centre.y + oy);
            if (fits(x, y)) add(x, y), placed = true;
        }
        if (!placed) active.erase(active.begin() + static_cast<std::ptrdiff_t>(a));
    }
    return holds;
}

std::vector<Hold> ladder_holds(const P& p, Draw& draw) {
    require(p.spacing > 0, "spacing must be > 0");
    require(p.rail_gap > 0 && p.rail_gap <= p.width - 2 * p.margin, "rail_gap must fit inside the margins");
    require(p.stagger >= 0 && p.stagger < 1, "stagger must be in [0, 1)");
    const Field f = field(p);
    std::vector<Hold> holds;
    for (int side = 0; side < 2; ++side) {
        const double x = position((side == 0 ? -0.5 : 0.5) * p.rail_gap);
        const double offset = side == 0 ? 0.0 : p.stagger * p.spacing;
        for (int k = 0;; ++k) {
            const double y = position(offset + k * p.spacing);
            if (y > f.y_hi) break;
            holds.push_back({0, x, y, stability(draw.in(p.s_min, p.s_max)), kAllLimbs, {}});
        }
    }
    return holds;
}

std::vector<Hold> crux_holds(const P& p, Draw& draw) {
    require(p.band_low < p.band_high, "band_low must be below band_high");
    const double y = position(0.5 * (p.band_low + p.band_high));
    require(y > p.band_low && y < p.band_high, "the band is too narrow for a hold inside it");
    require(std::abs(p.crux_x) <= 0.5 * p.width, "crux_x is outside the wall");
    require(p.crux_stability > 0 && p.crux_stability <= 1, "crux_stability must be in (0, 1]");
    std::vector<Hold> holds = grid_holds(p, draw, p.band_low, p.band_high);
    holds.push_back({0, position(p.crux_x), y, stability(p.crux_stability), kAllLimbs, {}});
    return holds;
}

}  // namespace

const std::vector<std::string>& family_names() {
    static const std::vector<std::string> names = {"grid", "uniform", "poisson", "ladder", "crux"};
    return names;
}

std::vector<FamilyParam> family_parameters(const std::string& family) {
    const auto& names = family_names();
    const auto it = std::find(names.begin(), names.end(), family);
    if (it == names.end()) return {};
    std::vector<FamilyParam> out = kCommon;
    if (family == "grid" || family == "crux") out.insert(out.end(), kGrid.begin(), kGrid.end());
    if (family != "grid") {
        const auto& own = kOwn[it - names.begin() - 1];
        out.insert(out.end(), own.begin(), own.end());
    }
    return out;
}

const std::vector<FamilyParam>& all_family_parameters() {
    static const std::vector<FamilyParam> all = [] {
        std::vector<FamilyParam> out = kCommon;
        out.insert(out.end(), kGrid.begin(), kGrid.end());
        for (const auto& own : kOwn) {
            for (const FamilyParam& q : own) {
                if (std::none_of(out.begin(), out.end(), [&](const FamilyParam& o) { return std::string(o.name) == q.name; }))
                    out.push_back(q);
            }
        }
        return out;
    }();
    return all;
}

Wall generate_wall(const std::string& family, const FamilyParams& params, std::uint64_t seed) {
    const std::vector<FamilyParam> used = family_parameters(family);
    require(!used.empty(), "unknown family '" + family + "' (known: grid, uniform, poisson, ladder, crux)");
    check_common(params);
    Draw draw(seed);
    std::vector<Hold> holds;
    if (family == "grid") holds = grid_holds(params, draw, 0.0, 0.0);
    if (family == "uniform") holds = uniform_holds(params, draw);
    if (family == "poisson") holds = poisson_holds(params, draw);
    if (family == "ladder") holds = ladder_holds(params, draw);
    if (family == "crux") holds = crux_holds(params, draw);
    require(!holds.empty(), "the parameters leave no hold on the wall");
    number_by_height(holds);

    Wall wall;
    wall.name = family + "_" + std::to_string(seed);
    wall.description = family + " family, seed " + std::to_string(seed);
    wall.width = params.width;
    wall.height = params.height;
    wall.goal_height = params.goal;
    wall.holds = std::move(holds);
    // Provenance as flow YAML; parse_wall below turns it into the canonical block form.
    std::string values;
    for (const FamilyParam& q : used) {
        values += (values.empty() ? "" : ", ") + std::string(q.name) + ": " +
                  (q.real ? format_number(params.*q.real) : std::to_string(params.*q.integer));
    }
    wall.generator = "{family: " + family + ", seed: " + std::to_string(seed) + ", params: {" + values + "}}";
    // Through the file format and back: the wall is exactly what its file will hold, and
    // anything the checks refuse (a hold outside a too-narrow wall...) is refused here.
    return parse_wall(write_wall(wall), "<generated " + family + ">");
}

}  // namespace climb::walls
