#include "reports/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/edit_distance.h"
#include "common/quantile.h"

namespace climb::reports {

namespace {
// A strict weak order with NaN last: `<` alone is none once a NaN is in (std::sort may
// then run past the ends). The results-folder reader refuses non-finite figures; this
// keeps the statistics safe for any caller.
bool before(double a, double b) { return a < b || (!std::isnan(a) && std::isnan(b)); }
}  // namespace

double quantile(std::vector<double> s, double q) {
    if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(s.begin(), s.end(), before);
    return common::quantile_sorted(s, std::clamp(q, 0.0, 1.0));
}

MannWhitney mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y) {
    MannWhitney r;
    const double n1 = static_cast<double>(x.size()), n2 = static_cast<double>(y.size());
    if (x.empty() || y.empty()) return r;
    // Pool, sort, and give tied values their mean rank; collect sum(t^3 - t) of ties.
    std::vector<std::pair<double, int>> pooled;
    pooled.reserve(x.size() + y.size());
    for (double v : x) pooled.emplace_back(v, 0);
    for (double v : y) pooled.emplace_back(v, 1);
    std::sort(pooled.begin(), pooled.end(), [](const auto& a, const auto& b) { return before(a.first, b.first); });
    double rank_sum_x = 0, tie_term = 0;
    // (j starts past i: a NaN equals nothing, not even itself, and must not stall the loop.)
    for (std::size_t i = 0; i < pooled.size();) {
        std::size_t j = i + 1;
        while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
        const double t = static_cast<double>(j - i);
        const double mean_rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;
        for (std::size_t k = i; k < j; ++k)
            if (pooled[k].second == 0) rank_sum_x += mean_rank;
        tie_term += t * t * t - t;
        i = j;
    }
    r.u = rank_sum_x - n1 * (n1 + 1) / 2;
    const double n = n1 + n2;
    const double mu = n1 * n2 / 2;
    const double var = n1 * n2 / 12 * ((n + 1) - tie_term / (n * (n - 1)));
    if (!(var > 0)) return r;  // every value tied: no evidence either way
    // Continuity correction towards the mean, as scipy's use_continuity=True.
    const double d = std::fabs(r.u - mu);
    r.z = std::max(d - 0.5, 0.0) / std::sqrt(var);
    if (r.u < mu) r.z = -r.z;
    r.p = std::min(1.0, std::erfc(std::fabs(r.z) / std::sqrt(2.0)));
    return r;
}

std::vector<double> average_ranks(const std::vector<double>& v) {
    std::vector<std::size_t> order(v.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return before(v[a], v[b]); });
    std::vector<double> ranks(v.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i + 1;  // past i, as above
        while (j < order.size() && v[order[j]] == v[order[i]]) ++j;
        const double mean_rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;
        for (std::size_t k = i; k < j; ++k) ranks[order[k]] = mean_rank;
        i = j;
    }
    return ranks;
}

Spearman spearman(const std::vector<double>& x, const std::vector<double>& y) {
    Spearman s;
    s.n = std::min(x.size(), y.size());
    if (s.n < 3 || x.size() != y.size()) return s;
    const std::vector<double> rx = average_ranks(x), ry = average_ranks(y);
    // Both rank vectors have the mean (n + 1) / 2.
    const double mean = (static_cast<double>(s.n) + 1) / 2;
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < s.n; ++i) {
        const double dx = rx[i] - mean, dy = ry[i] - mean;
        sxy += dx * dy, sxx += dx * dx, syy += dy * dy;
    }
    if (!(sxx > 0) || !(syy > 0)) return s;  // a constant side: no ranks to correlate
    s.rho = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
    return s;
}

std::size_t edit_distance(const std::vector<int>& a, const std::vector<int>& b) { return common::edit_distance(a, b); }

long first_difference(const std::vector<int>& a, const std::vector<int>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
        if (a[i] != b[i]) return static_cast<long>(i);
    return a.size() == b.size() ? -1 : static_cast<long>(n);
}

}  // namespace climb::reports

namespace climb::reports {

std::vector<bool> unmatched_in_b(const std::vector<int>& a, const std::vector<int>& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j)
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::vector<bool> marks(m, true);
    // Walk back, preferring matches.
    std::size_t i = n, j = m;
    while (i > 0 && j > 0) {
        if (a[i - 1] == b[j - 1] && d[i][j] == d[i - 1][j - 1]) {
            marks[j - 1] = false;
            --i, --j;
        } else if (d[i][j] == d[i - 1][j - 1] + 1) {
            --i, --j;
        } else if (d[i][j] == d[i][j - 1] + 1) {
            --j;
        } else {
            --i;
        }
    }
    return marks;
}

}  // namespace climb::reports
