#include "lutgen/error_stats.h"

#include <algorithm>
#include <cmath>

namespace wedge {

nlohmann::json ErrorStats::to_json() const {
  return {{"count", count},
          {"max", max},
          {"rms", rms},
          {"p99.9", p999},
          {"worst", {{"at", worst_at}, {"table", worst_table}, {"exact", worst_exact}}}};
}

ErrorStats reduce_errors(const std::vector<ProbeResult>& results, const std::vector<double>& errors,
                         size_t& worst_index) {
  ErrorStats stats;
  stats.count = errors.size();
  if (errors.empty()) return stats;
  double sum_squares = 0;
  worst_index = 0;
  for (size_t i = 0; i < errors.size(); ++i) {
    // NaN compares false, so a NaN error would hide; count it as infinitely bad.
    const double e = std::isnan(errors[i]) ? INFINITY : errors[i];
    sum_squares += e * e;
    if (e > stats.max) {
      stats.max = e;
      worst_index = i;
    }
  }
  stats.rms = std::sqrt(sum_squares / static_cast<double>(errors.size()));
  std::vector<double> sorted = errors;
  const size_t rank =
      std::min(sorted.size() - 1,
               static_cast<size_t>(std::ceil(0.999 * static_cast<double>(sorted.size()))) - 1);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank),
                   sorted.end());
  stats.p999 = sorted[rank];
  stats.worst_table = results[worst_index].table;
  stats.worst_exact = results[worst_index].exact;
  return stats;
}

}  // namespace wedge
