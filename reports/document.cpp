#include "reports/document.h"

#include <cctype>

namespace climb::reports {

void Document::heading(int level, std::string text, std::string id) {
    Block b;
    b.kind = Block::Kind::Heading;
    b.level = level;
    b.text = plain(std::move(text));
    b.id = std::move(id);
    blocks.push_back(std::move(b));
}

void Document::paragraph(Text text) {
    Block b;
    b.kind = Block::Kind::Paragraph;
    b.text = std::move(text);
    blocks.push_back(std::move(b));
}

void Document::table(std::vector<std::string> header, std::vector<std::vector<Cell>> rows, Text caption) {
    Block b;
    b.kind = Block::Kind::Table;
    b.header = std::move(header);
    b.rows = std::move(rows);
    b.text = std::move(caption);
    blocks.push_back(std::move(b));
}

void Document::figures(std::vector<Figure> figs) {
    Block b;
    b.kind = Block::Kind::Figures;
    b.figures = std::move(figs);
    blocks.push_back(std::move(b));
}

void Document::preformatted(std::string text) {
    Block b;
    b.kind = Block::Kind::Preformatted;
    b.pre = std::move(text);
    blocks.push_back(std::move(b));
}

std::string anchor(const std::string& s) {
    std::string o;
    for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
    return o;
}

}  // namespace climb::reports
