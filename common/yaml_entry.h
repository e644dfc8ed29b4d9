// What the readers of wall files (cli/wall_file.cpp) and robot files
// (codegen/src/robot_description.cpp) need to say where a problem is and what they
// found: a node with its field path and line, the items of a sequence, plain
// (unquoted) numbers, and the words for a node in a message.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace climb::common {

// A YAML node with what a message about it must say: its field path
// ("holds[3].x") and its 1-based line.
struct YamlEntry {
    YAML::Node node;
    std::string field;
    int line = 0;
};

// The line a message about `value` names: its own, except for a null value, whose
// mark is wherever the next token starts; then `fallback` (its key's or its list's).
int value_line(const YAML::Node& value, int fallback);

// The items of a sequence entry, as entries "field[i]" (a null item on the list's line).
std::vector<YamlEntry> sequence_items(const YamlEntry& sequence);

// A plain scalar that reads as a number; none for anything else (a quoted "0.3" is a
// string, not a number). Non-finite values (.nan, .inf) are numbers here.
std::optional<double> plain_number(const YAML::Node& node);
std::optional<int> plain_integer(const YAML::Node& node);

// The node as a message names it: 'text', the quoted string 'text', a sequence, a map,
// `null_words` for null, nothing for an absent node.
std::string describe(const YAML::Node& node, const char* null_words = "null");

// "a, b, c"
std::string join(std::initializer_list<const char*> names);

}  // namespace climb::common
