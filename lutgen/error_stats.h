// Error statistics of a table against its closed form over a set of probe points:
// max, RMS and p99.9 of |table - exact|, and where the worst case lies.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wedge {

/// Statistics of one category of probe points.
struct ErrorStats {
  size_t count = 0;
  double max = 0;
  double rms = 0;
  double p999 = 0;         ///< 99.9th percentile of the absolute error
  std::string worst_at;    ///< the worst probe's coordinates, in words
  double worst_table = 0;  ///< the table's value there
  double worst_exact = 0;  ///< the closed form's value there

  /// {"count", "max", "rms", "p99.9", "worst": {"at", "table", "exact"}}.
  nlohmann::json to_json() const;
};

/// Value pair of one probe: what the table gives and what the closed form gives.
struct ProbeResult {
  double table = 0;
  double exact = 0;
};

/// Evaluates `evaluate(i)` for i in [0, count) in parallel (deterministic: results are
/// written by index) and reduces them; `describe(i)` names the worst probe.
template <typename Evaluate, typename Describe>
ErrorStats measure_errors(size_t count, const Evaluate& evaluate, const Describe& describe);

/// The reduction step of measure_errors, exposed for reuse and testing.
ErrorStats reduce_errors(const std::vector<ProbeResult>& results, const std::vector<double>& errors,
                         size_t& worst_index);

}  // namespace wedge

#include <tbb/parallel_for.h>

namespace wedge {

template <typename Evaluate, typename Describe>
ErrorStats measure_errors(size_t count, const Evaluate& evaluate, const Describe& describe) {
  std::vector<ProbeResult> results(count);
  std::vector<double> errors(count);
  tbb::parallel_for(size_t(0), count, [&](size_t i) {
    results[i] = evaluate(i);
    errors[i] = std::abs(results[i].table - results[i].exact);
  });
  size_t worst = 0;
  ErrorStats stats = reduce_errors(results, errors, worst);
  if (count > 0) stats.worst_at = describe(worst);
  return stats;
}

}  // namespace wedge
