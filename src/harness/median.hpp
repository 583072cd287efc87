// The median of a set of times (the mean of the middle two for an even count), as every timed
// figure of the harness reports it.
#pragma once

#include <algorithm>
#include <vector>

namespace cb {

inline double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace cb
