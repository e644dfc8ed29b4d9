// The one quantile of the project: Hyndman-Fan type 7 (numpy's default, Excel's
// PERCENTILE.INC) on values already sorted. The solver's solve-time statistics and the
// reports' figures both use it, each with its own policy for empty or bad input.
#pragma once

#include <vector>

namespace climb::common {

// With the values sorted x_0 <= ... <= x_{n-1} (n >= 1) and h = q (n - 1):
// x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)); x_floor(h) itself where h is
// whole or the last value. q is taken as given (the callers check or clamp it).
double quantile_sorted(const std::vector<double>& sorted, double q);

// The same at h = num (n - 1) / den, positioned exactly in integer arithmetic (the
// median is num/den = 1/2, the 95th percentile 95/100); 0 <= num <= den.
double quantile_sorted(const std::vector<double>& sorted, long long num, long long den);

}  // namespace climb::common
