#include "cli/csv.h"

#include <csv.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace climb::cli {

namespace {

bool needs_quotes(const std::string& s) {
    if (s.empty()) return false;
    if (s.front() == ' ' || s.back() == ' ' || s.front() == '\t' || s.back() == '\t') return true;
    return s.find_first_of(",\"\r\n") != std::string::npos;
}

struct Collector {
    std::vector<CsvRow> rows;
    CsvRow current;
};

void on_field(void* data, std::size_t len, void* out) {
    static_cast<Collector*>(out)->current.emplace_back(static_cast<const char*>(data), len);
}

void on_row(int, void* out) {
    auto* c = static_cast<Collector*>(out);
    c->rows.push_back(std::move(c->current));
    c->current.clear();
}

// Where each row starts, as libcsv splits them: rows end at a line break outside quotes,
// and blank lines make no row.
std::vector<int> row_lines(const std::string& text, std::size_t length) {
    std::vector<int> lines;
    int line = 1;
    bool in_row = false, in_quotes = false;
    for (std::size_t i = 0; i < length; ++i) {
        const char ch = text[i];
        if (!in_row) {
            if (ch == '\n') {
                ++line;
                continue;
            }
            if (ch == '\r') continue;
            in_row = true;
            lines.push_back(line);
        }
        if (ch == '"') {
            in_quotes = !in_quotes;
        } else if (ch == '\n') {
            ++line;
            if (!in_quotes) in_row = false;
        } else if (ch == '\r' && !in_quotes) {
            in_row = false;
        }
    }
    return lines;
}

}  // namespace

std::string csv_line(const CsvRow& fields) {
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i) line += ',';
        const std::string& f = fields[i];
        if (!needs_quotes(f)) {
            line += f;
            continue;
        }
        // libcsv's writer: quotes around, inner quotes doubled (at most 2 len + 2 bytes).
        std::string quoted(2 * f.size() + 2, '\0');
        quoted.resize(csv_write(quoted.data(), quoted.size(), f.data(), f.size()));
        line += quoted;
    }
    line += '\n';
    return line;
}

CsvFile parse_csv(const std::string& text, const std::string& name) {
    CsvFile file;
    // Only whole lines count: a last line without its newline was cut short. (A
    // newline inside a quoted field is not a line end; libcsv tells us by the rows
    // it completes, so the complete part is the text up to the last newline that
    // ends a row.)
    const std::size_t last_newline = text.rfind('\n');
    file.ends_in_newline = text.empty() || text.back() == '\n';
    const std::size_t complete = last_newline == std::string::npos ? 0 : last_newline + 1;
    file.complete_bytes = complete;

    csv_parser p;
    if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL) != 0)
        throw std::runtime_error(name + ": cannot initialise the CSV parser");
    // Keep spaces: fields are written as they are.
    csv_set_space_func(&p, [](unsigned char) { return 0; });
    Collector c;
    const bool ok = csv_parse(&p, text.data(), complete, on_field, on_row, &c) == complete &&
                    csv_fini(&p, on_field, on_row, &c) == 0;
    const int error = csv_error(&p);
    csv_free(&p);
    if (!ok) throw std::runtime_error(name + ": not valid CSV (" + csv_strerror(error) + ")");
    file.rows = std::move(c.rows);
    file.lines = row_lines(text, complete);
    if (file.lines.size() != file.rows.size()) file.lines.clear();
    file.cut_line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(complete), '\n'));
    return file;
}

CsvFile read_csv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw std::runtime_error(path + ": read error");
    return parse_csv(s.str(), path);
}

std::vector<std::string> split_list(const std::string& field, char separator) {
    std::vector<std::string> out;
    if (field.empty()) return out;
    std::string item;
    for (char c : field) {
        if (c == separator) {
            out.push_back(item);
            item.clear();
        } else {
            item += c;
        }
    }
    out.push_back(item);
    return out;
}

}  // namespace climb::cli
