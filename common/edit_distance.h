// Levenshtein distance between two sequences (insert, delete, substitute: 1 each),
// for anything indexable with ==: hold sequences in the reports, key names in the
// wall files' "did you mean" messages.
#pragma once

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace climb::common {

template <class Sequence>
std::size_t edit_distance(const Sequence& a, const Sequence& b) {
    // One row of the Wagner-Fischer table.
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

}  // namespace climb::common
