#include "common/yaml_entry.h"

namespace climb::common {

int value_line(const YAML::Node& value, int fallback) { return value.IsNull() ? fallback : value.Mark().line + 1; }

std::vector<YamlEntry> sequence_items(const YamlEntry& sequence) {
    std::vector<YamlEntry> items;
    for (std::size_t i = 0; i < sequence.node.size(); ++i) {
        const YAML::Node item = sequence.node[i];
        items.push_back(YamlEntry{item, sequence.field + "[" + std::to_string(i) + "]", value_line(item, sequence.line)});
    }
    return items;
}

std::optional<double> plain_number(const YAML::Node& node) {
    double value = 0.0;
    // Tag "!" marks a quoted scalar.
    if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<double>::decode(node, value)) return std::nullopt;
    return value;
}

std::optional<int> plain_integer(const YAML::Node& node) {
    int value = 0;
    if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<int>::decode(node, value)) return std::nullopt;
    return value;
}

std::string describe(const YAML::Node& node, const char* null_words) {
    switch (node.Type()) {
        case YAML::NodeType::Null: return null_words;
        case YAML::NodeType::Scalar: return (node.Tag() == "!" ? "the quoted string '" : "'") + node.Scalar() + "'";
        case YAML::NodeType::Sequence: return "a sequence";
        case YAML::NodeType::Map: return "a map";
        case YAML::NodeType::Undefined: break;
    }
    return "nothing";
}

std::string join(std::initializer_list<const char*> names) {
    std::string out;
    for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
}

}  // namespace climb::common
