#include "robot_description.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "common/yaml_entry.h"
#include "common/yaml_load.h"

namespace climb::codegen {

RobotFileError::RobotFileError(const std::string& file, int line, const std::string& field,
                               const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": field '" + field + "': " + message),
      file_(file),
      line_(line),
      field_(field) {}

namespace {

constexpr std::size_t kMaxTips = 32;
const char* const kRootField = "<root>";

// A YAML node together with what an error about it must say: its dotted field
// path and its 1-based line.
using Entry = climb::common::YamlEntry;
using climb::common::describe;
using climb::common::join;

// The values of one YAML map, in file order.
struct Fields {
    Entry map;
    std::vector<std::pair<std::string, Entry>> values;
};

std::string format_number(double value) {
    std::ostringstream out;
    out.precision(12);
    out << value;
    return out.str();
}

bool is_identifier(const std::string& s) {
    // Spelled out rather than std::isalpha/std::regex: those follow the locale.
    const auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (s.empty() || !letter(s[0])) return false;
    for (char c : s) {
        if (!letter(c) && !digit(c)) return false;
    }
    return true;
}

std::optional<Entry> find(const Fields& fields, const std::string& key) {
    for (const auto& [name, entry] : fields.values) {
        if (name == key) return entry;
    }
    return std::nullopt;
}

// The entry for `key` of a map before its value is known; a missing key is reported
// like this, on the enclosing map's line.
Entry at_key(const Fields& fields, const std::string& key) {
    const std::string prefix = fields.map.field == kRootField ? "" : fields.map.field + ".";
    return Entry{YAML::Node(), prefix + key, fields.map.line};
}

class Loader {
public:
    explicit Loader(std::string file) : file_(std::move(file)) {}
    Loader(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)), has_text_(true) {}

    RobotDescription load() const {
        const YAML::Node doc = read_document();
        const Fields top = fields(Entry{doc, kRootField, doc.Mark().line + 1},
                                  {"name", "base", "dynamics", "links", "tips"});
        RobotDescription robot;
        robot.source_file = file_;
        robot.name = identifier(required(top, "name"));
        const std::string base_name = read_base(required(top, "base"), robot);
        if (const auto dynamics = find(top, "dynamics")) read_dynamics(*dynamics, robot);
        const std::map<std::string, int> link_index =
            read_links(required(top, "links"), base_name, robot);
        read_tips(required(top, "tips"), link_index, robot);
        return robot;
    }

private:
    [[noreturn]] void fail(const Entry& at, const std::string& message) const {
        throw RobotFileError(file_, at.line, at.field, message);
    }

    YAML::Node read_document() const {
        const Entry whole_file{YAML::Node(), "<file>", 0};
        std::error_code ignored;
        // An ifstream "opens" a directory and reads nothing from it.
        if (std::filesystem::is_directory(file_, ignored)) fail(whole_file, "is a directory");
        std::string text = text_;
        if (!has_text_) {
            std::ifstream in(file_, std::ios::binary);
            if (!in) fail(whole_file, "cannot open for reading");
            const auto size = std::filesystem::file_size(file_, ignored);
            if (!ignored && size > kMaxRobotFileBytes)
                fail(whole_file, "is " + std::to_string(size) + " bytes, more than the " +
                                     climb::common::byte_size(kMaxRobotFileBytes) + " a robot file may have");
            text = climb::common::read_at_most(in, kMaxRobotFileBytes);
            if (text.size() > kMaxRobotFileBytes)  // not a regular file (a pipe, a device)
                fail(whole_file, "is more than the " + climb::common::byte_size(kMaxRobotFileBytes) + " a robot file may have");
        }
        climb::common::YamlDocuments docs;
        try {
            // Not YAML::LoadAll, which yaml-cpp 0.7 can send into an endless loop:
            // bounded first (common/yaml_load.h).
            climb::common::YamlLimits limits;
            limits.max_bytes = kMaxRobotFileBytes;
            limits.kind = "robot file";
            docs = climb::common::load_yaml(text, limits);
        } catch (const climb::common::YamlLimitError& e) {
            fail(Entry{YAML::Node(), e.line() > 0 ? "<yaml>" : "<file>", e.line()}, e.what());
        } catch (const YAML::Exception& e) {
            fail(Entry{YAML::Node(), "<yaml>", e.mark.is_null() ? 0 : e.mark.line + 1}, e.msg);
        }
        if (docs.first.IsNull()) fail(Entry{YAML::Node(), kRootField, 1}, "empty file: no YAML document");
        // A trailing "---" yields an empty second document; only real content is an error.
        if (docs.second_document_line > 0)
            fail(Entry{YAML::Node(), "<yaml>", docs.second_document_line}, "more than one YAML document");
        return docs.first;
    }

    // The entries of a map; any key not in `allowed`, or given twice, is an error.
    Fields fields(const Entry& map, std::initializer_list<const char*> allowed) const {
        if (!map.node.IsMap()) fail(map, "expected a map, got " + describe(map.node));
        Fields result{map, {}};
        for (const auto& kv : map.node) {
            const int key_line = kv.first.Mark().line + 1;
            if (!kv.first.IsScalar()) {
                fail(Entry{kv.first, map.field, key_line}, "keys must be plain names");
            }
            const std::string key = kv.first.Scalar();
            Entry value = at_key(result, key);
            value.node = kv.second;
            // A null value's mark is wherever the next token starts; its key's line is the useful one.
            value.line = climb::common::value_line(kv.second, key_line);
            if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
                fail(value, "unknown key '" + key + "' (expected one of: " + join(allowed) + ")");
            }
            if (find(result, key)) fail(value, "duplicate key '" + key + "'");
            result.values.emplace_back(key, std::move(value));
        }
        return result;
    }

    Entry required(const Fields& fields, const std::string& key) const {
        const auto entry = find(fields, key);
        if (!entry) fail(at_key(fields, key), "missing required key");
        return *entry;
    }

    std::vector<Entry> sequence(const Entry& seq) const {
        if (!seq.node.IsSequence()) fail(seq, "expected a sequence, got " + describe(seq.node));
        return climb::common::sequence_items(seq);
    }

    std::vector<Entry> nonempty_sequence(const Entry& seq) const {
        std::vector<Entry> items = sequence(seq);
        if (items.empty()) fail(seq, "must not be empty");
        return items;
    }

    std::string string(const Entry& e) const {
        if (!e.node.IsScalar()) fail(e, "expected a string, got " + describe(e.node));
        if (e.node.Scalar().empty()) fail(e, "must not be empty");
        return e.node.Scalar();
    }

    std::string identifier(const Entry& e) const {
        std::string s = string(e);
        if (!is_identifier(s)) {
            fail(e, "'" + s + "' is not a C identifier ([A-Za-z_][A-Za-z0-9_]*)");
        }
        return s;
    }

    double finite(const Entry& e) const {
        const std::optional<double> value = climb::common::plain_number(e.node);
        if (!value) fail(e, "expected a number, got " + describe(e.node));
        if (!std::isfinite(*value)) fail(e, "must be finite, got " + e.node.Scalar());
        return *value;
    }

    int integer(const Entry& e) const {
        const std::optional<int> value = climb::common::plain_integer(e.node);
        if (!value) fail(e, "expected an integer, got " + describe(e.node));
        return *value;
    }

    std::pair<double, double> pair(const Entry& e) const {
        const std::vector<Entry> items = sequence(e);
        if (items.size() != 2) {
            fail(e, "expected 2 numbers, got " + std::to_string(items.size()));
        }
        return {finite(items[0]), finite(items[1])};
    }

    // Returns the base name, which links name as their parent.
    std::string read_base(const Entry& e, RobotDescription& robot) const {
        const Fields base = fields(e, {"name", "nominal"});
        std::string name = string(required(base, "name"));
        std::tie(robot.base_x, robot.base_y) = pair(required(base, "nominal"));
        return name;
    }

    void read_dynamics(const Entry& e, RobotDescription& robot) const {
        const Fields dynamics = fields(e, {"model", "tau", "substeps", "qh"});
        if (const auto model = find(dynamics, "model")) {
            const std::string name = string(*model);
            if (name == "kinematic") {
                robot.dynamics = DynamicsModel::Kinematic;
            } else if (name == "actuator_lag") {
                robot.dynamics = DynamicsModel::ActuatorLag;
            } else {
                fail(*model, "unknown model '" + name + "' (expected kinematic or actuator_lag)");
            }
        }
        const auto tau = find(dynamics, "tau");
        if (robot.dynamics == DynamicsModel::ActuatorLag) {
            if (!tau) fail(at_key(dynamics, "tau"), "missing, required for model actuator_lag");
            robot.tau = finite(*tau);
            if (!(robot.tau > 0.0)) fail(*tau, "must be > 0, got " + format_number(robot.tau));
        } else if (tau) {
            fail(*tau, "only allowed for model actuator_lag");
        }
        if (const auto substeps = find(dynamics, "substeps")) {
            robot.substeps = integer(*substeps);
            if (robot.substeps > kMaxSubsteps) {
                fail(*substeps, "must be <= " + std::to_string(kMaxSubsteps) + ", got " + std::to_string(robot.substeps));
            }
            if (robot.substeps < 1) {
                fail(*substeps, "must be >= 1, got " + std::to_string(robot.substeps));
            }
        }
        if (const auto qh = find(dynamics, "qh")) {
            const std::string name = string(*qh);
            if (name == "frozen") {
                robot.qh = QhModel::Frozen;
            } else if (name == "predicted") {
                robot.qh = QhModel::Predicted;
            } else {
                fail(*qh, "unknown qh '" + name + "' (expected frozen or predicted)");
            }
            // The predicted weights integrate the tip speeds; only xdot = u builds them from u.
            if (robot.qh == QhModel::Predicted && robot.dynamics != DynamicsModel::Kinematic) {
                fail(*qh, "predicted is only supported for model kinematic");
            }
        }
    }

    // Returns link name -> index.
    std::map<std::string, int> read_links(const Entry& e, const std::string& base_name,
                                          RobotDescription& robot) const {
        std::map<std::string, int> index;
        // Parents are resolved once all names are known: a parent may come later in the file.
        std::vector<Entry> parents;
        std::vector<std::string> parent_names;
        const std::vector<Entry> items = nonempty_sequence(e);
        if (items.size() > kMaxLinks) fail(items[kMaxLinks], "too many links: at most " + std::to_string(kMaxLinks));
        for (const Entry& item : items) {
            const Fields fs = fields(item, {"name", "parent", "length", "limits", "nominal"});
            Link link;
            const Entry name = required(fs, "name");
            link.name = identifier(name);
            if (link.name == base_name) fail(name, "'" + link.name + "' is the base's name");
            const int i = static_cast<int>(robot.links.size());
            if (const auto [it, added] = index.emplace(link.name, i); !added) {
                fail(name, "duplicate link name '" + link.name + "' (also links[" +
                               std::to_string(it->second) + "])");
            }
            parents.push_back(required(fs, "parent"));
            parent_names.push_back(string(parents.back()));

            const Entry length = required(fs, "length");
            link.length = finite(length);
            if (!(link.length > 0.0)) fail(length, "must be > 0, got " + format_number(link.length));

            const Entry limits = required(fs, "limits");
            std::tie(link.lower, link.upper) = pair(limits);
            const std::string range = "[" + format_number(link.lower) + ", " + format_number(link.upper) + "]";
            if (!(link.lower < link.upper)) fail(limits, "lower limit must be below upper, got " + range);

            // The default 0 must obey the limits too: it is the start pose.
            const auto nominal = find(fs, "nominal");
            if (nominal) link.nominal = finite(*nominal);
            if (link.nominal < link.lower || link.nominal > link.upper) {
                fail(nominal ? *nominal : at_key(fs, "nominal"),
                     (nominal ? "" : "default ") + format_number(link.nominal) +
                         " lies outside limits " + range);
            }
            robot.links.push_back(link);
        }

        for (std::size_t i = 0; i < parents.size(); ++i) {
            const std::string& parent = parent_names[i];
            if (parent == base_name) continue;
            const auto it = index.find(parent);
            if (it == index.end()) {
                fail(parents[i], "unknown parent '" + parent + "' (neither the base '" + base_name +
                                     "' nor a link)");
            }
            robot.links[i].parent = it->second;
        }
        check_acyclic(robot.links, parents);
        return index;
    }

    void check_acyclic(const std::vector<Link>& links, const std::vector<Entry>& parents) const {
        enum class State { Unseen, OnPath, Done };
        std::vector<State> state(links.size(), State::Unseen);
        for (std::size_t start = 0; start < links.size(); ++start) {
            // Walk towards the base; meeting a link of this same walk again closes a cycle.
            std::vector<int> path;
            int j = static_cast<int>(start);
            while (j >= 0 && state[j] == State::Unseen) {
                state[j] = State::OnPath;
                path.push_back(j);
                j = links[j].parent;
            }
            if (j >= 0 && state[j] == State::OnPath) {
                std::string cycle = links[j].name;
                for (int k = links[j].parent;; k = links[k].parent) {
                    cycle += " -> " + links[k].name;
                    if (k == j) break;
                }
                fail(parents[j], "link '" + links[j].name + "' is in a parent cycle: " + cycle);
            }
            for (int k : path) state[k] = State::Done;
        }
    }

    void read_tips(const Entry& e, const std::map<std::string, int>& link_index,
                   RobotDescription& robot) const {
        const std::vector<Entry> items = nonempty_sequence(e);
        if (items.size() > kMaxTips) {
            fail(items[kMaxTips], "too many tips: at most " + std::to_string(kMaxTips));
        }
        std::map<std::string, int> tip_index;
        std::vector<int> tip_on_link(robot.links.size(), -1);
        for (const Entry& item : items) {
            const Fields fs = fields(item, {"name", "link"});
            Tip tip;
            const Entry name = required(fs, "name");
            tip.name = identifier(name);
            const int k = static_cast<int>(robot.tips.size());
            if (const auto [it, added] = tip_index.emplace(tip.name, k); !added) {
                fail(name, "duplicate tip name '" + tip.name + "' (also tips[" +
                               std::to_string(it->second) + "])");
            }
            const Entry link = required(fs, "link");
            const std::string link_name = string(link);
            const auto it = link_index.find(link_name);
            if (it == link_index.end()) fail(link, "unknown link '" + link_name + "'");
            tip.link = it->second;
            if (const int other = tip_on_link[tip.link]; other >= 0) {
                fail(link, "link '" + link_name + "' already has tip '" + robot.tips[other].name + "'");
            }
            tip_on_link[tip.link] = k;
            robot.tips.push_back(tip);
        }
    }

    std::string file_;
    std::string text_;       // the file's text, when given (parse_robot)
    bool has_text_ = false;
};

}  // namespace

RobotDescription load_robot(const std::string& path) { return Loader(path).load(); }

RobotDescription parse_robot(const std::string& text, const std::string& path_for_messages) {
    return Loader(path_for_messages, text).load();
}

std::vector<int> links_parent_first(const RobotDescription& robot) {
    const int n = static_cast<int>(robot.links.size());
    std::vector<bool> placed(n, false);
    std::vector<int> order;
    // Each step takes the first link in file order whose parent is placed, so a file
    // that is already parent-first keeps its order.
    while (static_cast<int>(order.size()) < n) {
        int next = -1;
        for (int i = 0; i < n && next < 0; ++i) {
            const int p = robot.links[i].parent;
            if (!placed[i] && (p < 0 || (p < n && placed[p]))) next = i;
        }
        if (next < 0) throw std::invalid_argument("links_parent_first: parents are cyclic or out of range");
        placed[next] = true;
        order.push_back(next);
    }
    return order;
}

}  // namespace climb::codegen
