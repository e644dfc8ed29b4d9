// Loading YAML text from outside (wall, sweep and robot files) within bounds, before
// yaml-cpp builds a node of it. Debian's yaml-cpp 0.7 has inputs it cannot be trusted
// with: YAML::LoadAll never returns (allocating a null document per turn) when its
// parser stops advancing on some malformed text (a line that starts with ',' — the file
// ",\n" alone — or a quoted scalar at column 0 inside a block followed by ','); nesting
// deeper than its own guard (about 500) throws "bad file"; and aliases are shared nodes,
// so a small file of anchors and aliases (the "billion laughs") is a tree of billions of
// nodes to anything that walks it. load_yaml refuses all of these first, with the line
// they start on.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>

namespace climb::common {

struct YamlLimits {
    std::size_t max_bytes = 8u << 20;           // the whole text
    int max_depth = 64;                          // sequences and maps inside each other
    std::size_t max_nodes = 1000000;             // nodes, every alias expanded
    int max_documents = 64;                      // "---" separated documents
    std::string kind = "YAML file";              // what the size message calls the text
};

// What load_yaml refuses; line 1-based, 0 for the whole text (its size).
class YamlLimitError : public std::runtime_error {
public:
    YamlLimitError(int line, const std::string& message) : std::runtime_error(message), line_(line) {}
    int line() const { return line_; }

private:
    int line_;
};

struct YamlDocuments {
    YAML::Node first;            // the first document (null for an empty text)
    int second_document_line = 0;  // the line of a second document with content; 0: none
};

// The first document of `text`, after checking: its size, UTF-8 (every byte sequence
// valid, no overlong forms or surrogates), nesting, the node count with aliases
// expanded, the number of documents, and that the parser advances. Throws
// YamlLimitError for these, YAML::Exception (with its mark) for YAML syntax errors.
YamlDocuments load_yaml(const std::string& text, const YamlLimits& limits = {});

// The 1-based line and column of the first byte of `text` that is not valid UTF-8;
// line 0 when it is all valid.
struct TextPosition {
    int line = 0, column = 0;
    unsigned char byte = 0;
};
TextPosition first_invalid_utf8(const std::string& text);

// At most limit + 1 bytes of `in` (so a caller can tell "more than limit" without reading a
// device or a pipe that never ends, like /dev/zero).
std::string read_at_most(std::istream& in, std::size_t limit);

// "8 MiB", "1 MiB", "512 KiB", "300 bytes"
std::string byte_size(std::size_t bytes);

}  // namespace climb::common
