// A report as data — headings, paragraphs, tables, figures — so that one builder
// feeds two writers: HTML (one self-contained file, inline CSS) and Markdown.
#pragma once

#include <string>
#include <vector>

namespace climb::reports {

struct Span {
    enum class Style { Plain, Bold, Mark, Code, Break };  // Break: a line break in a cell
    std::string text;
    Style style = Style::Plain;
    std::string href;  // a link when not empty (relative to the document)
    std::string id;    // an anchor when not empty
};
using Text = std::vector<Span>;

inline Text plain(std::string s) { return {Span{std::move(s), Span::Style::Plain, "", ""}}; }
inline Text bold(std::string s) { return {Span{std::move(s), Span::Style::Bold, "", ""}}; }
inline Text code(std::string s) { return {Span{std::move(s), Span::Style::Code, "", ""}}; }
inline Text link(std::string s, std::string href) { return {Span{std::move(s), Span::Style::Plain, std::move(href), ""}}; }
inline Text mark(std::string s) { return {Span{std::move(s), Span::Style::Mark, "", ""}}; }
inline Text line_break() { return {Span{"", Span::Style::Break, "", ""}}; }
inline Text target(std::string id) { return {Span{"", Span::Style::Plain, "", std::move(id)}}; }
inline Text operator+(Text a, const Text& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

struct Cell {
    Text text;
    // How the cell reads: "" plain, "best" (best figure of its row), "bad" (regressed,
    // failed), "good" (improved), "changed", "fail" (did not climb), "muted" (not applicable).
    std::string tone;
    Cell() = default;
    Cell(Text t, std::string k = "") : text(std::move(t)), tone(std::move(k)) {}
    Cell(std::string s, std::string k = "") : text(plain(std::move(s))), tone(std::move(k)) {}
    Cell(const char* s, std::string k = "") : text(plain(s)), tone(std::move(k)) {}
};

struct Figure {
    std::string src;      // image file, relative to the document
    std::string caption;  // also the alt text
    int width_px = 0;     // 0: natural size
    std::string id;       // an anchor when not empty
};

struct Block {
    enum class Kind { Heading, Paragraph, Table, Figures, Preformatted };
    Kind kind = Kind::Paragraph;
    int level = 2;                         // Heading
    std::string id;                        // Heading: anchor
    Text text;                             // Heading, Paragraph; Table: caption
    std::vector<std::string> header;       // Table
    std::vector<std::vector<Cell>> rows;   // Table
    std::vector<Figure> figures;           // Figures
    std::string pre;                       // Preformatted
};

struct Document {
    std::string title;
    std::vector<Block> blocks;

    void heading(int level, std::string text, std::string id = "");
    void paragraph(Text text);
    void table(std::vector<std::string> header, std::vector<std::vector<Cell>> rows, Text caption = {});
    void figures(std::vector<Figure> figs);
    void preformatted(std::string text);
};

// One HTML file: doctype, inline style, escaped text; images by relative path.
std::string to_html(const Document& doc);
// GitHub-flavoured Markdown: pipe tables, tones as coloured squares, anchors as <a id>.
std::string to_markdown(const Document& doc);

// "grid-rti-519626fe" -> "grid-rti-519626fe" made safe as an HTML id / file name.
std::string anchor(const std::string& s);

}  // namespace climb::reports
