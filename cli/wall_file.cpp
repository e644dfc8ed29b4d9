#include "cli/wall_file.h"

#include <xxhash.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "common/edit_distance.h"
#include "common/yaml_entry.h"
#include "common/yaml_load.h"

namespace climb::walls {

std::string WallIssue::to_string() const {
    std::string out = file;
    if (line > 0) out += ":" + std::to_string(line);
    return out + ": " + field + ": " + message;
}

namespace {

std::string join_issues(const std::vector<WallIssue>& issues) {
    std::string out;
    for (const WallIssue& i : issues) out += (out.empty() ? "" : "\n") + i.to_string();
    return out;
}

// Two holds nearer than this are one spot: a potential field cannot tell them apart.
constexpr double kSameSpot = 1e-3;  // m

const std::initializer_list<const char*> kTopKeys = {
    "name", "description", "route", "robot", "width", "height", "goal_height", "sigma", "start", "finish", "generator", "holds"};
const std::initializer_list<const char*> kHoldKeys = {"id", "x", "y", "stability", "limbs", "label"};
const std::initializer_list<const char*> kRouteKeys = {"board", "problem_id", "name", "setter", "grade", "grade_index"};

using climb::common::join;
using Entry = climb::common::YamlEntry;

std::string describe(const YAML::Node& node) { return climb::common::describe(node, "nothing (null)"); }

// Checks one document, collecting every problem rather than stopping at the first.
class Checker {
public:
    explicit Checker(std::string file) : file_(std::move(file)) {}

    Wall check(const YAML::Node& doc) {
        Wall wall;
        wall.path = file_;
        const Entry root{doc, "<root>", doc.Mark().line + 1};
        if (!doc.IsMap()) {
            report(root, "a wall file is a map of keys (name, width, ...), got " + describe(doc));
            return wall;
        }
        const auto top = keys(root, "", kTopKeys, "key");

        if (auto e = required(top, root, "name")) {
            if (auto s = text(*e)) {
                if (s->empty()) report(*e, "must not be empty");
                wall.name = *s;
            }
        }
        if (auto e = find(top, "description")) {
            if (auto s = text(*e)) wall.description = *s;
        }
        if (auto e = find(top, "route")) read_route(*e, wall);
        if (auto e = find(top, "robot")) {
            if (auto s = text(*e)) {
                if (s->empty()) report(*e, "must not be empty (leave the key out for " + std::string(default_robot) + ")");
                wall.robot = *s;
            }
        }
        const auto width = at_most(positive(required(top, root, "width")), kMaxWallSize, "m");
        const auto height = at_most(positive(required(top, root, "height")), kMaxWallSize, "m");
        if (width) wall.width = *width;
        if (height) wall.height = *height;
        if (auto e = required(top, root, "goal_height")) {
            if (auto g = number(*e)) {
                wall.goal_height = *g;
                if (!(*g > 0.0)) {
                    report(*e, format_number(*g) + " must be > 0");
                } else if (height && *g > *height) {
                    report(*e, format_number(*g) + " is above the wall (height " + format_number(*height) + ")");
                }
            }
        }
        if (auto e = find(top, "sigma")) wall.sigma = positive(*e);

        if (auto e = required(top, root, "holds")) read_holds(*e, wall, width, height);
        if (auto e = find(top, "start")) read_start(*e, wall);
        if (auto e = find(top, "finish")) read_finish(*e, wall);
        if (auto e = find(top, "generator")) read_generator(*e, wall);
        return wall;
    }

    void report(const Entry& at, const std::string& message) {
        issues_.push_back(WallIssue{file_, at.line, at.field, message});
    }
    void report(int line, const std::string& field, const std::string& message) {
        issues_.push_back(WallIssue{file_, line, field, message});
    }
    const std::vector<WallIssue>& issues() const { return issues_; }

private:
    using Keys = std::vector<std::pair<std::string, Entry>>;

    static std::optional<Entry> find(const Keys& keys, const std::string& key) {
        for (const auto& [name, entry] : keys) {
            if (name == key) return entry;
        }
        return std::nullopt;
    }

    std::optional<Entry> required(const Keys& keys, const Entry& map, const std::string& key) {
        auto e = find(keys, key);
        if (!e) report(map.line, prefixed(map.field, key), "missing required key");
        return e;
    }

    static std::string prefixed(const std::string& parent, const std::string& key) {
        return parent.empty() || parent == "<root>" ? key : parent + "." + key;
    }

    // The entries of a map, in file order; unknown and repeated keys are reported (and skipped).
    Keys keys(const Entry& map, const std::string& prefix, std::initializer_list<const char*> allowed,
              const char* what) {
        Keys out;
        for (const auto& kv : map.node) {
            const int key_line = kv.first.Mark().line + 1;
            const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
            // A null value's mark is where the next token starts: its key's line is the useful one.
            Entry value{kv.second, prefixed(prefix, key), climb::common::value_line(kv.second, key_line)};
            if (!kv.first.IsScalar()) {
                report(key_line, prefix.empty() ? "<root>" : prefix, "keys must be plain names");
                continue;
            }
            if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
                std::string best;
                std::size_t best_distance = std::numeric_limits<std::size_t>::max();
                for (const char* a : allowed) {
                    const std::size_t d = common::edit_distance(key, std::string(a));
                    if (d < best_distance) best_distance = d, best = a;
                }
                const bool close = best_distance <= 2 && best_distance < key.size();
                report(key_line, value.field,
                       "unknown " + std::string(what) + " '" + key + "'" +
                           (close ? " (did you mean '" + best + "'?)" : " (known: " + join(allowed) + ")"));
                continue;
            }
            if (find(out, key)) {
                report(key_line, value.field, "key '" + key + "' given twice");
                continue;
            }
            out.emplace_back(key, std::move(value));
        }
        return out;
    }

    std::optional<std::string> text(const Entry& e) {
        if (!e.node.IsScalar()) {
            report(e, "expected a string, got " + describe(e.node));
            return std::nullopt;
        }
        return e.node.Scalar();
    }

    std::optional<double> number(const Entry& e) {
        last_number_ = e;
        const std::optional<double> value = climb::common::plain_number(e.node);
        if (!value) {
            report(e, "expected a number, got " + describe(e.node));
            return std::nullopt;
        }
        if (!std::isfinite(*value)) {
            report(e, "must be a finite number, got " + e.node.Scalar());
            return std::nullopt;
        }
        return value;
    }

    std::optional<double> positive(const std::optional<Entry>& e) {
        if (!e) return std::nullopt;
        auto v = number(*e);
        if (v && !(*v > 0.0)) {
            report(*e, format_number(*v) + " must be > 0");
            return std::nullopt;
        }
        return v;
    }

    // A value above `limit` is reported (and dropped: what depends on it is not checked).
    std::optional<double> at_most(std::optional<double> v, double limit, const char* unit) {
        if (!v || *v <= limit) return v;
        report(last_number_, format_number(*v) + " " + unit + " is more than the " + format_number(limit) + " " + unit +
                                 " a wall may have");
        return std::nullopt;
    }

    std::optional<int> integer(const Entry& e) {
        const std::optional<int> value = climb::common::plain_integer(e.node);
        if (!value) report(e, "expected an integer, got " + describe(e.node));
        return value;
    }

    std::optional<int> limb(const Entry& e) {
        auto k = integer(e);
        if (k && (*k < 0 || *k >= kMaxLimbs)) {
            report(e, "unknown limb " + std::to_string(*k) + " (limbs are 0.." + std::to_string(kMaxLimbs - 1) + ")");
            return std::nullopt;
        }
        return k;
    }

    std::vector<Entry> sequence(const Entry& e) {
        if (!e.node.IsSequence()) {
            report(e, "expected a sequence, got " + describe(e.node));
            return {};
        }
        return climb::common::sequence_items(e);
    }

    // One hold as read, with what cross-checks need to know about it.
    struct HoldRead {
        Hold hold;
        Entry entry;
        bool has_id = false, has_xy = false;
    };

    void read_holds(const Entry& e, Wall& wall, std::optional<double> width, std::optional<double> height) {
        if (e.node.IsSequence() && e.node.size() > kMaxHolds) {
            // Checked at all, so many holds would only make a run too slow to wait for.
            report(e, std::to_string(e.node.size()) + " holds, more than the " + std::to_string(kMaxHolds) +
                          " a wall may have");
            return;
        }
        const std::vector<Entry> items = sequence(e);
        if (e.node.IsSequence() && items.empty()) report(e, "must list at least one hold");
        std::vector<HoldRead> read;
        for (const Entry& item : items) {
            if (!item.node.IsMap()) {
                report(item, "expected a hold {id, x, y, stability}, got " + describe(item.node));
                continue;
            }
            const Keys fs = keys(item, item.field, kHoldKeys, "hold key");
            HoldRead r{Hold{}, item, false, false};
            if (auto f = required(fs, item, "id")) {
                if (auto id = integer(*f)) r.hold.id = *id, r.has_id = true;
            }
            bool has_x = false, has_y = false;
            if (auto f = required(fs, item, "x")) {
                if (auto x = number(*f)) {
                    r.hold.x = *x, has_x = true;
                    if (width && std::abs(*x) > 0.5 * *width) {
                        report(*f, format_number(*x) + " is outside the wall (x in [" + format_number(-0.5 * *width) +
                                       ", " + format_number(0.5 * *width) + "])");
                    }
                }
            }
            if (auto f = required(fs, item, "y")) {
                if (auto y = number(*f)) {
                    r.hold.y = *y, has_y = true;
                    if (height && (*y < 0.0 || *y > *height)) {
                        report(*f, format_number(*y) + " is outside the wall (y in [0, " + format_number(*height) + "])");
                    }
                }
            }
            r.has_xy = has_x && has_y;
            if (auto f = required(fs, item, "stability")) {
                if (auto s = number(*f)) {
                    r.hold.stability = *s;
                    if (!(*s > 0.0 && *s <= 1.0)) report(*f, format_number(*s) + " is outside (0, 1]");
                }
            }
            if (auto f = find(fs, "limbs")) {
                const std::vector<Entry> limbs = sequence(*f);
                unsigned mask = 0;
                for (const Entry& l : limbs) {
                    if (auto k = limb(l)) {
                        const unsigned bit = 1u << *k;
                        if (mask & bit) report(l, "limb " + std::to_string(*k) + " listed twice");
                        mask |= bit;
                    }
                }
                if (f->node.IsSequence() && limbs.empty()) {
                    report(*f, "must name at least one limb (leave the key out for every limb)");
                }
                if (mask != 0) r.hold.limb_mask = mask;
            }
            if (auto f = find(fs, "label")) {
                if (auto s = text(*f)) {
                    if (s->empty()) report(*f, "must not be empty (leave the key out for no label)");
                    r.hold.label = *s;
                }
            }
            wall.holds.push_back(r.hold);
            wall.hold_lines.push_back(item.line);
            read.push_back(r);
        }

        std::map<int, std::size_t> first_with_id;
        for (std::size_t i = 0; i < read.size(); ++i) {
            if (!read[i].has_id) continue;
            const auto [it, added] = first_with_id.emplace(read[i].hold.id, i);
            if (!added) {
                report(read[i].entry.line, read[i].entry.field + ".id",
                       "duplicate id " + std::to_string(read[i].hold.id) + " (also " + read[it->second].entry.field + ")");
            }
        }

        // Holds at one spot: each hold is reported once, against the first hold (in file
        // order) it is closer than 1 mm to, so a pile of n holds is n - 1 lines, not n^2 / 2.
        // Found through a grid of 1 mm cells: a hold's partners are in its 3 x 3 cells.
        std::map<std::pair<long long, long long>, std::vector<std::size_t>> cells;
        // (Clamped: a hold far out of a wall whose size did not read is still a cell.)
        const auto cell_of = [](double v) { return static_cast<long long>(std::clamp(std::floor(v / kSameSpot), -1e15, 1e15)); };
        for (std::size_t j = 0; j < read.size(); ++j) {
            if (!read[j].has_xy) continue;
            const Hold& q = read[j].hold;
            const long long cx = cell_of(q.x), cy = cell_of(q.y);
            std::size_t first = read.size();
            for (long long dx = -1; dx <= 1; ++dx) {
                for (long long dy = -1; dy <= 1; ++dy) {
                    const auto it = cells.find({cx + dx, cy + dy});
                    if (it == cells.end()) continue;
                    // In file order: the first close one of a cell is its earliest.
                    for (std::size_t i : it->second) {
                        if (i >= first) break;
                        if (std::hypot(q.x - read[i].hold.x, q.y - read[i].hold.y) < kSameSpot) {
                            first = i;
                            break;
                        }
                    }
                }
            }
            cells[{cx, cy}].push_back(j);
            if (first == read.size()) continue;
            const Hold& p = read[first].hold;
            const auto id_of = [&](const HoldRead& r) {
                return r.has_id ? "hold " + std::to_string(r.hold.id) : r.entry.field;
            };
            char apart[32];
            std::snprintf(apart, sizeof apart, "%.3g", 1e3 * std::hypot(q.x - p.x, q.y - p.y));
            report(read[j].entry, id_of(read[j]) + " is at the same spot as " + id_of(read[first]) + " (" +
                                      read[first].entry.field + "): " + apart + " mm apart, closer than 1 mm");
        }
    }

    void read_start(const Entry& e, Wall& wall) {
        wall.start_line = e.line;
        if (!e.node.IsMap()) {
            report(e, "expected a map limb -> hold id (e.g. {0: 12, 1: 11}), got " + describe(e.node));
            return;
        }
        for (const auto& kv : e.node) {
            const int key_line = kv.first.Mark().line + 1;
            const Entry key{kv.first, e.field + "." + (kv.first.IsScalar() ? kv.first.Scalar() : "?"), key_line};
            const Entry value{kv.second, key.field, kv.second.IsNull() ? key_line : kv.second.Mark().line + 1};
            const auto k = limb(key);
            const auto id = integer(value);
            if (!k || !id) continue;
            if (wall.start.count(*k)) {
                report(key, "limb " + std::to_string(*k) + " given twice");
                continue;
            }
            const Hold* hold = wall.find_hold(*id);
            if (!hold) {
                report(value, "unknown hold " + std::to_string(*id) + " (no hold has this id)");
            } else if (!(hold->limb_mask & (1u << *k))) {
                report(value, "hold " + std::to_string(*id) + " is not for limb " + std::to_string(*k) +
                                  " (see its limbs)");
            }
            wall.start[*k] = *id;
        }
    }

    // Route metadata: only problem_id is required (it names the problem on its board).
    void read_route(const Entry& e, Wall& wall) {
        if (!e.node.IsMap()) {
            report(e, "expected a map (board, problem_id, name, setter, grade, grade_index), got " + describe(e.node));
            return;
        }
        const Keys fs = keys(e, e.field, kRouteKeys, "route key");
        Route route;
        if (auto f = required(fs, e, "problem_id")) {
            if (auto id = integer(*f)) route.problem_id = *id;
        }
        for (auto [key, out] : {std::pair{"board", &route.board}, {"name", &route.name}, {"setter", &route.setter},
                                {"grade", &route.grade}}) {
            if (auto f = find(fs, key)) {
                if (auto s = text(*f)) *out = *s;
            }
        }
        if (auto f = find(fs, "grade_index")) {
            if (auto g = integer(*f)) {
                if (*g < 0) report(*f, std::to_string(*g) + " must be >= 0");
                route.grade_index = *g;
            }
        }
        wall.route = route;
    }

    // Finish holds: ids of holds of this wall, each once.
    void read_finish(const Entry& e, Wall& wall) {
        wall.finish_line = e.line;
        if (!e.node.IsSequence()) {
            report(e, "expected a list of hold ids (e.g. [20, 21]), got " + describe(e.node));
            return;
        }
        const std::vector<Entry> items = sequence(e);
        if (items.empty()) report(e, "must name at least one hold (leave the key out for a goal_height climb)");
        // Sets, not searches of the lists: a long list against many holds stays n log n.
        std::set<int> ids, listed;
        for (const Hold& h : wall.holds) ids.insert(h.id);
        for (const Entry& item : items) {
            const auto id = integer(item);
            if (!id) continue;
            if (!ids.count(*id)) {
                report(item, "unknown hold " + std::to_string(*id) + " (no hold has this id)");
            } else if (!listed.insert(*id).second) {
                report(item, "hold " + std::to_string(*id) + " listed twice");
                continue;
            }
            wall.finish.push_back(*id);
        }
    }

    static void canonical_style(YAML::Node node, int depth) {
        if (node.IsMap() || node.IsSequence()) {
            // Top level of the provenance in block style, anything nested on one line.
            node.SetStyle(depth == 0 ? YAML::EmitterStyle::Block : YAML::EmitterStyle::Flow);
            if (node.IsMap()) {
                for (auto kv : node) canonical_style(kv.second, depth + 1);
            } else {
                for (auto item : node) canonical_style(item, depth + 1);
            }
        }
    }

    void read_generator(const Entry& e, Wall& wall) {
        if (!e.node.IsMap()) {
            report(e, "expected a map (family, seed, parameters...), got " + describe(e.node));
            return;
        }
        YAML::Node copy = YAML::Clone(e.node);
        canonical_style(copy, 0);
        YAML::Emitter out;
        out << copy;
        wall.generator = out.c_str();
    }

    std::string file_;
    std::vector<WallIssue> issues_;
    Entry last_number_;  // the entry number() read last (at_most's message names it)
};

// A scalar as YAML text that reads back as the same string.
std::string yaml_string(const std::string& s) {
    YAML::Emitter out;
    out << s;
    return out.c_str();
}

std::string pad(std::string s, std::size_t width) {
    if (s.size() < width) s.append(width - s.size(), ' ');
    return s;
}

}  // namespace

WallError::WallError(std::vector<WallIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

std::string format_number(double value) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, res.ptr);
}

Wall parse_wall(const std::string& yaml_text, const std::string& path_for_messages) {
    Checker checker(path_for_messages);
    climb::common::YamlDocuments docs;
    try {
        // Not YAML::LoadAll: bounded first (common/yaml_load.h says what it refuses).
        climb::common::YamlLimits limits;
        limits.max_bytes = kMaxWallFileBytes;
        limits.kind = "wall file";
        docs = climb::common::load_yaml(yaml_text, limits);
    } catch (const climb::common::YamlLimitError& e) {
        checker.report(e.line(), e.line() > 0 ? "<yaml>" : "<file>", e.what());
        throw WallError(checker.issues());
    } catch (const YAML::Exception& e) {
        checker.report(e.mark.is_null() ? 0 : e.mark.line + 1, "<yaml>", e.msg);
        throw WallError(checker.issues());
    }
    if (docs.first.IsNull()) {
        checker.report(1, "<root>", "empty file: no wall in it");
        throw WallError(checker.issues());
    }
    // A trailing "---" yields an empty second document; only real content is an error.
    if (docs.second_document_line > 0) checker.report(docs.second_document_line, "<yaml>", "more than one YAML document");
    Wall wall = checker.check(docs.first);
    if (!checker.issues().empty()) {
        // In file order, as a reader fixes them (cross-checks are found after the fields).
        std::vector<WallIssue> issues = checker.issues();
        std::stable_sort(issues.begin(), issues.end(),
                         [](const WallIssue& a, const WallIssue& b) { return a.line < b.line; });
        throw WallError(std::move(issues));
    }
    return wall;
}

Wall load_wall(const std::string& path) {
    std::error_code ignored;
    // An ifstream "opens" a directory and reads nothing from it.
    if (std::filesystem::is_directory(path, ignored)) {
        throw WallError({WallIssue{path, 0, "<file>", "is a directory, not a wall file"}});
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw WallError({WallIssue{path, 0, "<file>", "cannot open for reading"}});
    // Not read at all when it is too large to be a wall (parse_wall says the same of text).
    const auto size = std::filesystem::file_size(path, ignored);
    if (!ignored && size > kMaxWallFileBytes) {
        throw WallError({WallIssue{path, 0, "<file>", "is " + std::to_string(size) + " bytes, more than the " +
                                                          climb::common::byte_size(kMaxWallFileBytes) +
                                                          " a wall file may have"}});
    }
    const std::string text = climb::common::read_at_most(in, kMaxWallFileBytes);
    if (text.size() > kMaxWallFileBytes) {  // not a regular file (a pipe, a device)
        throw WallError({WallIssue{path, 0, "<file>", "is more than the " + climb::common::byte_size(kMaxWallFileBytes) +
                                                          " a wall file may have"}});
    }
    return parse_wall(text, path);
}

std::string write_wall(const Wall& wall) {
    std::string out = "# climbmpc wall file (format: walls/README.md)\n";
    out += "name: " + yaml_string(wall.name) + "\n";
    if (!wall.description.empty()) out += "description: " + yaml_string(wall.description) + "\n";
    if (wall.route) {
        const Route& r = *wall.route;
        out += "route:\n";
        if (!r.board.empty()) out += "  board: " + yaml_string(r.board) + "\n";
        out += "  problem_id: " + std::to_string(r.problem_id) + "\n";
        if (!r.name.empty()) out += "  name: " + yaml_string(r.name) + "\n";
        if (!r.setter.empty()) out += "  setter: " + yaml_string(r.setter) + "\n";
        if (!r.grade.empty()) out += "  grade: " + yaml_string(r.grade) + "\n";
        if (r.grade_index) out += "  grade_index: " + std::to_string(*r.grade_index) + "\n";
    }
    if (!wall.robot.empty()) out += "robot: " + yaml_string(wall.robot) + "\n";
    out += "width: " + format_number(wall.width) + "\n";
    out += "height: " + format_number(wall.height) + "\n";
    out += "goal_height: " + format_number(wall.goal_height) + "\n";
    if (wall.sigma) out += "sigma: " + format_number(*wall.sigma) + "\n";
    if (!wall.start.empty()) {
        std::string items;
        for (const auto& [limb, id] : wall.start) {
            items += (items.empty() ? "" : ", ") + std::to_string(limb) + ": " + std::to_string(id);
        }
        out += "start: {" + items + "}\n";
    }
    if (!wall.finish.empty()) {
        std::string items;
        for (int id : wall.finish) items += (items.empty() ? "" : ", ") + std::to_string(id);
        out += "finish: [" + items + "]\n";
    }
    if (!wall.generator.empty()) {
        if (wall.generator.front() == '{') {
            out += "generator: " + wall.generator + "\n";
        } else {
            out += "generator:\n";
            std::istringstream lines(wall.generator);
            for (std::string line; std::getline(lines, line);) out += "  " + line + "\n";
        }
    }

    // Columns aligned (spaces inside a flow map are free), so a reader can scan them.
    struct Cells {
        std::string id, x, y, s, limbs, label;
    };
    std::vector<Cells> rows;
    std::size_t wid = 0, wx = 0, wy = 0, ws = 0;
    for (const Hold& h : wall.holds) {
        Cells c{std::to_string(h.id) + ",", format_number(h.x) + ",", format_number(h.y) + ",",
                format_number(h.stability), "", h.label.empty() ? "" : "label: " + yaml_string(h.label)};
        if (h.limb_mask != kAllLimbs) {
            for (int k = 0; k < kMaxLimbs; ++k) {
                if (h.limb_mask & (1u << k)) c.limbs += (c.limbs.empty() ? "" : ", ") + std::to_string(k);
            }
            c.limbs = ", limbs: [" + c.limbs + "]";
        }
        wid = std::max(wid, c.id.size()), wx = std::max(wx, c.x.size());
        wy = std::max(wy, c.y.size()), ws = std::max(ws, c.s.size());
        rows.push_back(std::move(c));
    }
    std::vector<std::string> lines;
    std::size_t label_column = 0;  // labels, last, aligned among themselves
    for (const Cells& c : rows) {
        lines.push_back("  - {id: " + pad(c.id, wid) + " x: " + pad(c.x, wx) + " y: " + pad(c.y, wy) +
                        " stability: " + (c.limbs.empty() ? c.s : pad(c.s, ws) + c.limbs));
        if (!c.label.empty()) label_column = std::max(label_column, lines.back().size() + 2);
    }
    out += "holds:\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!rows[i].label.empty()) lines[i] = pad(lines[i] + ",", label_column) + rows[i].label;
        out += lines[i] + "}\n";
    }
    return out;
}

std::string wall_hash(const Wall& wall) {
    // Its own fixed text, not write_wall's: the file layout may change, the hash must not.
    std::string text = "climbmpc-wall-v1\n";
    text += "width " + format_number(wall.width) + "\nheight " + format_number(wall.height) + "\ngoal_height " +
            format_number(wall.goal_height) + "\nsigma " + (wall.sigma ? format_number(*wall.sigma) : "none") + "\n";
    text += "start";
    for (const auto& [limb, id] : wall.start) text += " " + std::to_string(limb) + ":" + std::to_string(id);
    text += "\n";
    // Only when there are finish holds, so that walls without them keep their hashes.
    if (!wall.finish.empty()) {
        text += "finish";
        for (int id : wall.finish) text += " " + std::to_string(id);
        text += "\n";
    }
    char mask[16];
    // + 0.0: -0 and 0 are one position (and compare equal), so one text.
    const auto number = [](double v) { return format_number(v + 0.0); };
    for (const Hold& h : wall.holds) {
        std::snprintf(mask, sizeof mask, "%08x", h.limb_mask);
        text += "hold " + std::to_string(h.id) + " " + number(h.x) + " " + number(h.y) + " " + number(h.stability) +
                " " + mask + "\n";
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(XXH3_64bits(text.data(), text.size())));
    return hex;
}

}  // namespace climb::walls
