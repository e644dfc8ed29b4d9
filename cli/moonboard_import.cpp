#include "cli/moonboard_import.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "cli/wall_file.h"

namespace climb::walls {

namespace {

using climb::cli::CsvFile;
using climb::cli::CsvRow;

// Rounded to 0.1 mm (positions) or 0.001 (stabilities): the nearest double to a short
// decimal, so the files read cleanly and the shift's round-off (0.4 - 1.2) is gone.
double rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit + 0.0; }
double metres(double v) { return rounded(v, 1e4); }

std::optional<double> parse_number(const std::string& s) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<int> parse_integer(const std::string& s) {
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

// The columns of a file by name; throws naming the file and the missing column.
class Columns {
public:
    Columns(const CsvFile& f, const std::string& file, std::initializer_list<const char*> required) {
        if (f.rows.empty()) throw std::runtime_error(file + ": empty (no header row)");
        for (std::size_t i = 0; i < f.rows[0].size(); ++i) index_.emplace(f.rows[0][i], i);
        width_ = f.rows[0].size();
        for (const char* c : required)
            if (!index_.count(c)) throw std::runtime_error(file + ": no column '" + c + "' in its header");
    }
    const std::string& of(const CsvRow& row, const char* column) const { return row[index_.at(column)]; }
    bool has(const char* column) const { return index_.count(column) > 0; }
    std::size_t width() const { return width_; }

private:
    std::map<std::string, std::size_t> index_;
    std::size_t width_ = 0;
};

struct BoardHold {
    std::string label;
    double x = 0.0, y = 0.0, stability = 0.0;  // in the wall frame
};

// The holds file: every row must be good (a bad row would silently change problems).
std::map<std::string, BoardHold> read_board(const CsvFile& f, const std::string& file, const MoonboardGeometry& g) {
    const Columns c(f, file, {"hold_id", "x_m", "y_m", "ease_left_0_9", "ease_right_0_9"});
    std::map<std::string, BoardHold> board;
    std::vector<std::string> problems;
    for (std::size_t r = 1; r < f.rows.size(); ++r) {
        const CsvRow& row = f.rows[r];
        const std::string where = file + ": row " + std::to_string(r);
        if (row.size() != c.width()) {
            problems.push_back(where + ": has " + std::to_string(row.size()) + " fields, the header " +
                               std::to_string(c.width()));
            continue;
        }
        const std::string& id = c.of(row, "hold_id");
        const std::string at = where + ": hold " + id + ": ";
        if (id.empty()) {
            problems.push_back(where + ": hold_id: empty");
            continue;
        }
        bool ok = true;
        const auto number = [&](const char* column, double lo, double hi) {
            const auto v = parse_number(c.of(row, column));
            if (!v || *v < lo || *v > hi) {
                problems.push_back(at + column + ": '" + c.of(row, column) + "' is not a number in [" + format_number(lo) +
                                   ", " + format_number(hi) + "]");
                ok = false;
                return 0.0;
            }
            return *v;
        };
        const double x_m = number("x_m", -1e3, 1e3), y_m = number("y_m", -1e3, 1e3);
        const double left = number("ease_left_0_9", 0, 9), right = number("ease_right_0_9", 0, 9);
        if (!ok) continue;
        // Ease 0..9 per hand (9 easiest): the mean of the two hands + 1, over 10, is in
        // [0.1, 1] — the poorest hold keeps a well, the easiest is a full one.
        const BoardHold h{id, metres(x_m + g.x_shift), metres(y_m + g.y_shift), rounded((left + right + 2) / 20, 1e3)};
        if (!board.emplace(id, h).second) problems.push_back(at + "hold_id: given twice");
    }
    if (!problems.empty()) {
        std::string all;
        for (const std::string& p : problems) all += (all.empty() ? "" : "\n") + p;
        throw std::runtime_error(all);
    }
    return board;
}

// One problem, or why not: the first problem found in its row.
class ProblemReader {
public:
    ProblemReader(const std::map<std::string, BoardHold>& board, const Columns& columns, const MoonboardGeometry& g,
                  std::string holds_name, std::string problems_name)
        : board_(board), c_(columns), g_(g), holds_name_(std::move(holds_name)), problems_name_(std::move(problems_name)) {}

    // The wall, or a SkippedProblem in `why`.
    std::optional<Wall> read(const CsvRow& row, int r, SkippedProblem& why) const {
        why = SkippedProblem{problems_name_, r, "", "", ""};
        const auto fail = [&](const std::string& field, const std::string& message) {
            why.field = field, why.message = message;
            return std::nullopt;
        };
        if (row.size() != c_.width())
            return fail("<row>", "has " + std::to_string(row.size()) + " fields, the header " + std::to_string(c_.width()));
        const std::string& id_text = c_.of(row, "problem_id");
        why.problem_id = id_text;
        const auto id = parse_integer(id_text);
        if (!id || *id < 0) return fail("problem_id", "'" + id_text + "' is not a non-negative integer");

        Route route;
        route.problem_id = *id;
        route.board = c_.has("board") ? c_.of(row, "board") : "";
        route.name = c_.of(row, "name");
        route.setter = c_.of(row, "setter");
        route.grade = c_.of(row, "grade_font");
        const std::string& gi = c_.of(row, "grade_index");
        if (!gi.empty()) {
            const auto g = parse_integer(gi);
            if (!g || *g < 0) return fail("grade_index", "'" + gi + "' is not a non-negative integer");
            route.grade_index = *g;
        }

        // The problem's holds: start, mid, finish, each named once and known to the board.
        std::vector<std::string> start, mid, finish;
        std::map<std::string, std::string> seen;  // hold -> the column that named it
        for (auto [column, out] : {std::pair{"start_holds", &start}, {"mid_holds", &mid}, {"finish_holds", &finish}}) {
            for (const std::string& h : climb::cli::split_list(c_.of(row, column), ';')) {
                if (h.empty()) return fail(column, "an empty hold id in '" + c_.of(row, column) + "'");
                if (!board_.count(h)) return fail(column, "unknown hold " + h + " (not in " + holds_name_ + ")");
                const auto [it, added] = seen.emplace(h, column);
                if (!added) return fail(column, "hold " + h + " named twice (also in " + it->second + ")");
                out->push_back(h);
            }
        }
        if (start.empty()) return fail("start_holds", "no start hold");
        if (start.size() > 2) return fail("start_holds", std::to_string(start.size()) + " start holds (two hands: at most 2)");
        if (finish.empty()) return fail("finish_holds", "no finish hold");

        Wall wall = make_wall(route, row, start, mid, finish);
        try {
            // Through the file format and back: the wall is exactly what its file will hold.
            return parse_wall(write_wall(wall), moonboard_file_name(wall));
        } catch (const WallError& e) {
            return fail("wall", e.what());
        }
    }

private:
    Wall make_wall(const Route& route, const CsvRow& row, const std::vector<std::string>& start,
                   const std::vector<std::string>& mid, const std::vector<std::string>& finish) const {
        Wall w;
        w.name = "moonboard_" + std::to_string(route.problem_id);
        w.route = route;
        w.width = g_.width;
        w.height = g_.height;
        // Kickboard footholds, lower row first, then the problem's holds in the file's order.
        for (std::size_t r = 0; r < g_.kickboard_y.size(); ++r)
            for (std::size_t i = 0; i < g_.kickboard_x.size(); ++i) {
                Hold h;
                h.id = static_cast<int>(w.holds.size());
                h.x = g_.kickboard_x[i], h.y = g_.kickboard_y[r], h.stability = g_.kickboard_stability;
                h.limb_mask = (1u << 2) | (1u << 3);  // the feet of a four-limbed robot
                h.label = "kickboard " + g_.kickboard_columns[i] + std::to_string(r + 1);
                w.holds.push_back(h);
            }
        std::map<std::string, int> hold_id;
        for (const auto* list : {&start, &mid, &finish})
            for (const std::string& label : *list) {
                const BoardHold& b = board_.at(label);
                hold_id[label] = static_cast<int>(w.holds.size());
                w.holds.push_back(Hold{static_cast<int>(w.holds.size()), b.x, b.y, b.stability, kAllLimbs, label});
            }
        // Hands on the start holds (one: both on it; two: the right hand on the right-most,
        // the higher on a tie), feet on the lower kickboard row at +-foot_start_x.
        std::vector<std::string> hands = start;
        std::stable_sort(hands.begin(), hands.end(), [&](const std::string& a, const std::string& b) {
            const BoardHold &p = board_.at(a), &q = board_.at(b);
            return p.x > q.x || (p.x == q.x && p.y > q.y);
        });
        w.start[0] = hold_id.at(hands.front());
        w.start[1] = hold_id.at(hands.back());
        const auto kickboard_at = [&](double x) {
            for (const Hold& h : w.holds)
                if (h.y == g_.kickboard_y.front() && std::abs(h.x - x) < 1e-9) return h.id;
            throw std::logic_error("no kickboard foothold at x = " + format_number(x));
        };
        w.start[2] = kickboard_at(g_.foot_start_x);
        w.start[3] = kickboard_at(-g_.foot_start_x);
        double top = -HUGE_VAL;
        for (const std::string& f : finish) {
            w.finish.push_back(hold_id.at(f));
            top = std::max(top, board_.at(f).y);
        }
        w.goal_height = metres(top - g_.hands_above_waist);
        w.robot = g_.robot;

        const auto joined = [](const std::vector<std::string>& v) {
            std::string s;
            for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
            return s.empty() ? std::string("none") : s;
        };
        const std::string holdsets = c_.has("holdsets") ? c_.of(row, "holdsets") : "";
        w.description = (route.board.empty() ? "MoonBoard" : route.board) + " problem " + std::to_string(route.problem_id) +
                        " '" + route.name + "' by " + route.setter + ", Font " + route.grade +
                        (holdsets.empty() ? "" : " (" + holdsets + ")") + ": start " + joined(start) + ", mid " +
                        joined(mid) + ", finish " + joined(finish) +
                        "; bolt-hole positions, kickboard footholds for the feet, stability from the ease scores, "
                        "done when a hand holds a finish hold (walls/README.md, MoonBoard walls)";
        // Provenance: file names only, so the wall does not depend on where the dataset lies.
        YAML::Node generator;
        generator["family"] = "moonboard";
        generator["holds"] = holds_name_;
        generator["problems"] = problems_name_;
        generator["x_shift"] = format_number(g_.x_shift);
        generator["y_shift"] = format_number(g_.y_shift);
        generator["kickboard_stability"] = format_number(g_.kickboard_stability);
        generator["command"] = "climb walls import moonboard --holds " + holds_name_ + " --problems " + problems_name_ +
                               " --out DIR";
        YAML::Emitter flow;
        flow << YAML::Flow << generator;
        w.generator = flow.c_str();
        return w;
    }

    const std::map<std::string, BoardHold>& board_;
    const Columns& c_;
    const MoonboardGeometry& g_;
    std::string holds_name_, problems_name_;
};

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace

std::string SkippedProblem::to_string() const {
    return file + ": row " + std::to_string(row) + ": problem " + (problem_id.empty() ? "?" : problem_id) + ": " + field +
           ": " + message;
}

std::string moonboard_file_name(const Wall& wall) { return wall.name + ".yaml"; }

MoonboardImport import_moonboard(const CsvFile& holds, const std::string& holds_name, const CsvFile& problems,
                                 const std::string& problems_name, const MoonboardGeometry& geometry) {
    const std::map<std::string, BoardHold> board = read_board(holds, holds_name, geometry);
    const Columns columns(problems, problems_name,
                          {"problem_id", "name", "setter", "grade_font", "grade_index", "start_holds", "mid_holds",
                           "finish_holds"});
    const ProblemReader reader(board, columns, geometry, holds_name, problems_name);
    MoonboardImport out;
    std::map<int, int> row_of_id;  // a problem given twice would overwrite the first's file
    for (std::size_t r = 1; r < problems.rows.size(); ++r) {
        SkippedProblem why;
        std::optional<Wall> wall = reader.read(problems.rows[r], static_cast<int>(r), why);
        if (wall) {
            const auto [it, added] = row_of_id.emplace(wall->route->problem_id, static_cast<int>(r));
            if (!added) {
                why.field = "problem_id";
                why.message = "given twice (also row " + std::to_string(it->second) + ")";
                wall.reset();
            }
        }
        if (wall) out.walls.push_back(std::move(*wall));
        else out.skipped.push_back(std::move(why));
    }
    return out;
}

MoonboardImport import_moonboard(const std::string& holds_path, const std::string& problems_path,
                                 const MoonboardGeometry& geometry) {
    return import_moonboard(climb::cli::read_csv(holds_path), file_name(holds_path), climb::cli::read_csv(problems_path),
                            file_name(problems_path), geometry);
}

}  // namespace climb::walls
