// CSV through libcsv (Debian's libcsv-dev): rows formatted for writing, files read
// back (resume, reports, tests). RFC 4180: a field is quoted when it holds a comma,
// a quote, a line break or surrounding spaces; lines end in "\n".
#pragma once

#include <string>
#include <vector>

namespace climb::cli {

using CsvRow = std::vector<std::string>;

// One line, "\n" included.
std::string csv_line(const CsvRow& fields);

struct CsvFile {
    std::vector<CsvRow> rows;   // the header first, if the file has one
    bool ends_in_newline = true;  // false: the last line was cut short (a crash mid-write)
    std::size_t complete_bytes = 0;  // bytes up to the end of the last complete line
    // The 1-based line each row starts on (a quoted field may hold line breaks), and the
    // line of the cut-short part when !ends_in_newline; empty if they could not be told.
    std::vector<int> lines;
    int cut_line = 0;
};

// Throws std::runtime_error naming the file on I/O or parse errors.
CsvFile read_csv(const std::string& path);
CsvFile parse_csv(const std::string& text, const std::string& name_for_errors);

// The items of a list column (runs.csv's `limbs` and `hold_sequences` are
// `;`-separated), empty ones kept; none for an empty field.
std::vector<std::string> split_list(const std::string& field, char separator);

}  // namespace climb::cli
