// The HTML writer: one file a browser opens from disk, no scripts, no server.
#include <string>

#include "reports/document.h"

namespace climb::reports {

namespace {

std::string esc(const std::string& s) {
    std::string o;
    o.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            case '\'': o += "&#39;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string text_html(const Text& t) {
    std::string o;
    for (const Span& s : t) {
        std::string inner = esc(s.text);
        switch (s.style) {
            case Span::Style::Bold: inner = "<strong>" + inner + "</strong>"; break;
            case Span::Style::Mark: inner = "<mark>" + inner + "</mark>"; break;
            case Span::Style::Code: inner = "<code>" + inner + "</code>"; break;
            case Span::Style::Break: inner = "<br>"; break;
            case Span::Style::Plain: break;
        }
        if (!s.id.empty()) inner = "<span id=\"" + esc(s.id) + "\"></span>" + inner;
        if (!s.href.empty()) inner = "<a href=\"" + esc(s.href) + "\">" + inner + "</a>";
        o += inner;
    }
    return o;
}

const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; margin: 2em auto; max-width: 1400px; padding: 0 1em; color: #1d1d1f; line-height: 1.4; }
h1 { font-size: 1.7em; margin-bottom: .2em; }
h2 { font-size: 1.35em; margin-top: 2em; border-bottom: 1px solid #ddd; padding-bottom: .2em; }
h3 { font-size: 1.1em; margin-top: 1.5em; }
table { border-collapse: collapse; margin: .6em 0 1.2em; font-size: .9em; }
caption { caption-side: bottom; text-align: left; color: #555; font-size: .9em; padding-top: .4em; }
th, td { border: 1px solid #d0d0d0; padding: .3em .55em; vertical-align: top; text-align: left; }
th { background: #f2f2f4; position: sticky; top: 0; }
tr:nth-child(even) td { background: #fafafa; }
td.best { background: #cdeccd !important; }
td.good { background: #e3f4e3 !important; }
td.bad { background: #fadbd8 !important; font-weight: 600; }
td.changed { background: #fff3cd !important; }
td.muted { color: #888; }
td.fail { background: #fdecea !important; }
mark { background: #ffd54f; padding: 0 .15em; border-radius: 2px; }
code, pre { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: .9em; }
pre { background: #f6f8fa; padding: .8em; overflow-x: auto; border: 1px solid #e1e4e8; }
.figs { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; }
figure img { border: 1px solid #ddd; max-width: 100%; background: #fff; }
figcaption { font-size: .85em; color: #444; max-width: 660px; }
)";

}  // namespace

std::string to_html(const Document& doc) {
    std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + esc(doc.title) +
                    "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" + esc(doc.title) + "</h1>\n";
    for (const Block& b : doc.blocks) {
        switch (b.kind) {
            case Block::Kind::Heading: {
                const std::string h = "h" + std::to_string(b.level);
                o += "<" + h + (b.id.empty() ? "" : " id=\"" + esc(b.id) + "\"") + ">" + text_html(b.text) + "</" + h + ">\n";
                break;
            }
            case Block::Kind::Paragraph: o += "<p>" + text_html(b.text) + "</p>\n"; break;
            case Block::Kind::Table: {
                o += "<table>\n";
                if (!b.text.empty()) o += "<caption>" + text_html(b.text) + "</caption>\n";
                o += "<thead><tr>";
                for (const std::string& h : b.header) o += "<th>" + esc(h) + "</th>";
                o += "</tr></thead>\n<tbody>\n";
                for (const auto& row : b.rows) {
                    o += "<tr>";
                    for (const Cell& c : row)
                        o += (c.tone.empty() ? std::string("<td>") : "<td class=\"" + esc(c.tone) + "\">") + text_html(c.text) + "</td>";
                    o += "</tr>\n";
                }
                o += "</tbody>\n</table>\n";
                break;
            }
            case Block::Kind::Figures: {
                o += "<div class=\"figs\">\n";
                for (const Figure& f : b.figures) {
                    o += std::string("<figure") + (f.id.empty() ? "" : " id=\"" + esc(f.id) + "\"") + "><a href=\"" + esc(f.src) + "\"><img src=\"" + esc(f.src) + "\" alt=\"" + esc(f.caption) + "\"" +
                         (f.width_px ? " width=\"" + std::to_string(f.width_px) + "\"" : "") + "></a><figcaption>" +
                         esc(f.caption) + "</figcaption></figure>\n";
                }
                o += "</div>\n";
                break;
            }
            case Block::Kind::Preformatted: o += "<pre>" + esc(b.pre) + "</pre>\n"; break;
        }
    }
    o += "</body>\n</html>\n";
    return o;
}

}  // namespace climb::reports
