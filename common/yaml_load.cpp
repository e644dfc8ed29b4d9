#include "common/yaml_load.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

namespace climb::common {

namespace {

// Walks every event of every document without building nodes, counting what
// load_yaml bounds. Throws YamlLimitError from inside the parser, which unwinds it.
class Bounds : public YAML::EventHandler {
public:
    explicit Bounds(const YamlLimits& limits) : limits_(limits) {}

    void OnDocumentStart(const YAML::Mark& mark) override {
        // yaml-cpp 0.7's parser can stop advancing and hand out an empty document at
        // the same place for ever (its LoadAll then allocates without end).
        if (documents_ > 0 && mark.pos == last_start_) {
            throw YamlLimitError(mark.line + 1, "not YAML that can be read from column " + std::to_string(mark.column + 1) +
                                                    " on (the parser stops here: a syntax error)");
        }
        last_start_ = mark.pos;
        if (++documents_ > limits_.max_documents) {
            throw YamlLimitError(mark.line + 1, "more than " + std::to_string(limits_.max_documents) + " YAML documents");
        }
        stack_.assign(1, Frame{});
        sizes_.clear();  // anchors are a document's
        root_seen_ = false;
    }
    void OnDocumentEnd() override {}

    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        root(mark, false);
        leaf(mark, anchor, 1);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        root(mark, true);
        const auto it = sizes_.find(anchor);
        // An anchor not yet closed: the alias is inside it, a node that contains itself,
        // which nothing can walk to its end.
        if (it == sizes_.end()) throw YamlLimitError(mark.line + 1, "an alias inside the node it names (a cycle)");
        leaf(mark, 0, it->second);
    }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
        root(mark, true);
        leaf(mark, anchor, 1);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(mark, anchor);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
        open(mark, anchor);
    }
    void OnMapEnd() override { close(); }

    int second_document_line() const { return second_line_; }

private:
    struct Frame {
        YAML::anchor_t anchor = 0;
        std::uint64_t nodes = 0;  // this collection's nodes, itself included, aliases expanded
    };

    // The first node of a document: a document with content after the first is noted.
    void root(const YAML::Mark& mark, bool content) {
        if (root_seen_) return;
        root_seen_ = true;
        if (content && documents_ > 1 && second_line_ == 0) second_line_ = mark.line + 1;
    }

    void add(const YAML::Mark& mark, std::uint64_t n) {
        total_ = std::min<std::uint64_t>(total_ + n, UINT64_MAX / 4);
        stack_.back().nodes = std::min<std::uint64_t>(stack_.back().nodes + n, UINT64_MAX / 4);
        if (total_ > limits_.max_nodes) {
            throw YamlLimitError(mark.line + 1, "more than " + std::to_string(limits_.max_nodes) +
                                                    " YAML nodes with every alias expanded (aliases of aliases?)");
        }
    }

    void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, std::uint64_t n) {
        add(mark, n);
        if (anchor) sizes_[anchor] = n;
    }

    void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
        root(mark, true);
        add(mark, 1);
        if (static_cast<int>(stack_.size()) > limits_.max_depth) {
            throw YamlLimitError(mark.line + 1, "sequences and maps nested more than " + std::to_string(limits_.max_depth) +
                                                    " deep");
        }
        stack_.push_back(Frame{anchor, 1});
    }

    void close() {
        if (stack_.size() < 2) return;
        const Frame f = stack_.back();
        stack_.pop_back();
        // The collection's own node was counted when it opened: its content goes up.
        stack_.back().nodes = std::min<std::uint64_t>(stack_.back().nodes + f.nodes - 1, UINT64_MAX / 4);
        if (f.anchor) sizes_[f.anchor] = f.nodes;
    }

    const YamlLimits& limits_;
    std::vector<Frame> stack_{Frame{}};
    std::map<YAML::anchor_t, std::uint64_t> sizes_;
    std::uint64_t total_ = 0;
    int documents_ = 0;
    int last_start_ = 0;
    bool root_seen_ = false;
    int second_line_ = 0;
};

}  // namespace

std::string read_at_most(std::istream& in, std::size_t limit) {
    std::string text;
    char buffer[1 << 16];
    while (text.size() <= limit) {
        in.read(buffer, sizeof buffer);
        const std::streamsize got = in.gcount();
        if (got <= 0) break;
        text.append(buffer, static_cast<std::size_t>(got));
    }
    if (text.size() > limit + 1) text.resize(limit + 1);
    return text;
}

std::string byte_size(std::size_t bytes) {
    if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}

TextPosition first_invalid_utf8(const std::string& text) {
    int line = 1, column = 1;
    const auto* s = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n;) {
        const unsigned char c = s[i];
        std::size_t len = 0;
        std::uint32_t cp = 0;
        if (c < 0x80) len = 1, cp = c;
        else if ((c & 0xe0) == 0xc0) len = 2, cp = c & 0x1f;
        else if ((c & 0xf0) == 0xe0) len = 3, cp = c & 0x0f;
        else if ((c & 0xf8) == 0xf0) len = 4, cp = c & 0x07;
        bool ok = len > 0 && i + len <= n;
        for (std::size_t k = 1; ok && k < len; ++k) {
            ok = (s[i + k] & 0xc0) == 0x80;
            cp = (cp << 6) | (s[i + k] & 0x3f);
        }
        // No overlong forms, no surrogates, nothing past U+10FFFF.
        static const std::uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
        if (ok) ok = cp >= kMin[len] && !(cp >= 0xd800 && cp <= 0xdfff) && cp <= 0x10ffff;
        if (!ok) return TextPosition{line, column, c};
        if (c == '\n') ++line, column = 1;
        else ++column;
        i += len;
    }
    return TextPosition{};
}

YamlDocuments load_yaml(const std::string& text, const YamlLimits& limits) {
    if (text.size() > limits.max_bytes) {
        throw YamlLimitError(0, "is " + std::to_string(text.size()) + " bytes, more than the " + byte_size(limits.max_bytes) +
                                    " a " + limits.kind + " may have");
    }
    if (const TextPosition bad = first_invalid_utf8(text); bad.line > 0) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", bad.byte);
        throw YamlLimitError(bad.line, "not UTF-8: byte " + std::string(hex) + " at column " + std::to_string(bad.column) +
                                           " (save the file as UTF-8)");
    }
    YamlDocuments out;
    {
        std::istringstream in(text);
        YAML::Parser parser(in);
        Bounds bounds(limits);
        while (parser.HandleNextDocument(bounds)) {
        }
        out.second_document_line = bounds.second_document_line();
    }
    // Within bounds: the first document as a node (one document, so no LoadAll).
    out.first = YAML::Load(text);
    return out;
}

}  // namespace climb::common
