// The Markdown writer (GitHub-flavoured): the same document for terminals, diffs and
// issue comments. Tones become coloured squares (best green, bad red, changed yellow).
#include <string>

#include "reports/document.h"

namespace climb::reports {

namespace {

// Characters Markdown would read as markup, and the table's pipe.
std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '|' || c == '*' || c == '_' || c == '`' || c == '[' || c == ']' || c == '<' || c == '>' || c == '\\') o += '\\';
        if (c == '\n') {
            o += ' ';
            continue;
        }
        o += c;
    }
    return o;
}

std::string text_md(const Text& t) {
    std::string o;
    for (const Span& s : t) {
        std::string inner;
        switch (s.style) {
            case Span::Style::Plain: inner = esc(s.text); break;
            case Span::Style::Bold: inner = s.text.empty() ? "" : "**" + esc(s.text) + "**"; break;
            case Span::Style::Mark: inner = s.text.empty() ? "" : "**" + esc(s.text) + "**"; break;
            case Span::Style::Break: inner = " · "; break;
            case Span::Style::Code: {
                std::string c = s.text;
                for (char& ch : c)
                    if (ch == '`' || ch == '\n') ch = ' ';
                inner = "`" + c + "`";
                break;
            }
        }
        if (!s.href.empty()) inner = "[" + inner + "](" + s.href + ")";
        if (!s.id.empty()) inner = "<a id=\"" + s.id + "\"></a>" + inner;
        o += inner;
    }
    return o;
}

}  // namespace

std::string to_markdown(const Document& doc) {
    std::string o = "# " + esc(doc.title) + "\n\n";
    for (const Block& b : doc.blocks) {
        switch (b.kind) {
            case Block::Kind::Heading:
                if (!b.id.empty()) o += "<a id=\"" + b.id + "\"></a>\n\n";
                o += std::string(static_cast<std::size_t>(b.level), '#') + " " + text_md(b.text) + "\n\n";
                break;
            case Block::Kind::Paragraph: o += text_md(b.text) + "\n\n"; break;
            case Block::Kind::Table: {
                if (b.header.empty()) break;
                o += "|";
                for (const std::string& h : b.header) o += " " + esc(h) + " |";
                o += "\n|";
                for (std::size_t i = 0; i < b.header.size(); ++i) o += "---|";
                o += "\n";
                for (const auto& row : b.rows) {
                    o += "|";
                    for (const Cell& c : row) {
                        std::string t = text_md(c.text);
                        // Marks rather than emphasis: cells may hold bold spans already.
                        if (!t.empty() && c.tone == "best") t = "🟩 " + t;
                        if (!t.empty() && c.tone == "bad") t = "🟥 " + t;
                        if (!t.empty() && c.tone == "changed") t = "🟨 " + t;
                        o += " " + t + " |";
                    }
                    o += "\n";
                }
                if (!b.text.empty()) o += "\n" + text_md(b.text) + "\n";
                o += "\n";
                break;
            }
            case Block::Kind::Figures:
                for (const Figure& f : b.figures) o += "![" + esc(f.caption) + "](" + f.src + ")\n";
                o += "\n";
                break;
            case Block::Kind::Preformatted: o += "```\n" + b.pre + (b.pre.empty() || b.pre.back() != '\n' ? "\n" : "") + "```\n\n"; break;
        }
    }
    return o;
}

}  // namespace climb::reports
