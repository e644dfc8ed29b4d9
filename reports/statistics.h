// Small statistics the reports need: quantiles, the Mann-Whitney U test and the
// edit distance between hold sequences. Written here because they are a few lines
// each; everything else comes from libraries.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace climb::reports {

// Quantile q in [0, 1] by linear interpolation between order statistics (numpy's
// default, "type 7"); NaN for an empty sample. Takes a copy: it sorts.
double quantile(std::vector<double> sample, double q);
inline double median(const std::vector<double>& sample) { return quantile(sample, 0.5); }

struct MannWhitney {
    double u = 0;        // U of the first sample (scipy's `statistic`)
    double z = 0;        // normal approximation, continuity-corrected
    double p = 1;        // two-sided p-value
};

// Two-sided Mann-Whitney U test by the normal approximation with tie correction and
// continuity correction, as scipy.stats.mannwhitneyu(x, y, alternative="two-sided",
// method="asymptotic") — the test Google Benchmark's compare.py applies. Runs have
// hundreds of updates, where the approximation is exact enough. p = 1 when either
// sample is empty or every value is tied.
MannWhitney mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y);

// Ranks 1..n of a sample, tied values given the mean of the ranks they span
// (scipy.stats.rankdata's "average").
std::vector<double> average_ranks(const std::vector<double>& sample);

struct Spearman {
    std::optional<double> rho;  // nullopt: fewer than 3 pairs, or one side constant
    std::size_t n = 0;          // pairs
};

// Spearman's rank correlation: Pearson's correlation of the two samples' average
// ranks (scipy.stats.spearmanr on data with ties). x and y are pairs, same length.
Spearman spearman(const std::vector<double>& x, const std::vector<double>& y);

// Levenshtein distance (insert, delete, substitute, each 1).
std::size_t edit_distance(const std::vector<int>& a, const std::vector<int>& b);

// Index of the first element where a and b differ (one ending before the other
// counts); -1 when equal.
long first_difference(const std::vector<int>& a, const std::vector<int>& b);

}  // namespace climb::reports

namespace climb::reports {

// For each element of `b`: true when an optimal alignment with `a` (the edit distance's)
// does not match it to an equal element of `a` — the holds to mark as different.
std::vector<bool> unmatched_in_b(const std::vector<int>& a, const std::vector<int>& b);

}  // namespace climb::reports
