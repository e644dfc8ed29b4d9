#include "common/quantile.h"

#include <cmath>
#include <cstddef>

namespace climb::common {

namespace {

// x_lo + frac (x_lo+1 - x_lo), or x_lo where there is no next value or frac is 0.
double interpolate(const std::vector<double>& sorted, std::size_t lo, double frac) {
    if (lo + 1 >= sorted.size() || frac == 0.0) return sorted[lo];
    return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

}  // namespace

double quantile_sorted(const std::vector<double>& sorted, double q) {
    const double h = q * static_cast<double>(sorted.size() - 1);
    const double lo = std::floor(h);
    return interpolate(sorted, static_cast<std::size_t>(lo), h - lo);
}

double quantile_sorted(const std::vector<double>& sorted, long long num, long long den) {
    const long long scaled = num * (static_cast<long long>(sorted.size()) - 1);
    return interpolate(sorted, static_cast<std::size_t>(scaled / den),
                       static_cast<double>(scaled % den) / static_cast<double>(den));
}

}  // namespace climb::common
