// The smallest, median and largest of a benchmark's repeated measurements: how the drivers report
// a figure on a host whose rounds differ (bench_host_ceiling, bench_scaling_interleaved).
#pragma once

#include <algorithm>
#include <vector>

namespace bench {

struct Spread {
  double min = 0, median = 0, max = 0;
};

/// Of a non-empty list; the median of an even count is the mean of the middle two.
inline Spread spreadOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {v.front(), n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.back()};
}

}  // namespace bench
