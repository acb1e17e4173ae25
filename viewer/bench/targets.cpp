// missed_bench_targets: each target of viewer/bench/report.h against its limit in
// viewer/bench/limits.h.
#include <string>

#include "viewer/bench/limits.h"
#include "viewer/bench/report.h"
#include "viewer/methods/method_registry.h"

namespace wedge::viewer {

namespace {

// "what: measured > limit", with a unit after both figures.
std::string over(const std::string& what, double measured, const char* relation, double limit,
                 const char* unit = "", const char* sign = "") {
  return what + ": " + sign + std::to_string(measured) + unit + " " + relation + " " + sign +
         std::to_string(limit) + unit;
}

void add_missed_planar(const PlanarTargets& planar, std::vector<std::string>& missed) {
  for (const auto& [light, coverages] : planar.rms) {
    if (light == "sphere") continue;
    for (const auto& [coverage, rms] : coverages) {
      // The endpoints tables are reported only: the layout the sector-triangle one beats.
      if (coverage.rfind("endpoints", 0) == 0 || rms <= kPlanarRmsLimit) continue;
      missed.push_back(
          over("planar " + light + " " + coverage + " RMS", rms, ">", kPlanarRmsLimit));
    }
  }
  if (planar.table_pass.ratio > kPlanarTablePassLimit)
    missed.push_back(over("planar wedge pass with the 4D table over the sphere light's",
                          planar.table_pass.ratio, ">", kPlanarTablePassLimit, "x"));
}

void add_missed_fused(const FusedTargets& fused, std::vector<std::string>& missed) {
  const std::string batched(bench_target_method().name);
  for (const FusedSampleRow& row : fused.by_samples) {
    if (row.samples != fused.default_samples) continue;
    const std::string name =
        std::string(light_sampling_method().name) + "-" + std::to_string(row.samples);
    if (row.pass_over_batched > kFusedPassOverBatchedLimit)
      missed.push_back(over(name + " shadow pass over " + batched + "'s", row.pass_over_batched,
                            ">", kFusedPassOverBatchedLimit, "x"));
    if (row.rms_over_batched > kFusedRmsRiseLimit)
      missed.push_back(over(name + " RMS over " + batched + "'s", row.rms_over_batched, ">",
                            kFusedRmsRiseLimit, "", "+"));
  }
}

}  // namespace

std::vector<std::string> missed_bench_targets(const BenchTargets& targets) {
  std::vector<std::string> missed;
  add_missed_planar(targets.planar, missed);
  add_missed_fused(targets.fused, missed);
  if (targets.hard_pass.ratio() > kWedgePassOverHardPassLimit)
    missed.push_back(over("wedge pass over hard pass", targets.hard_pass.ratio(), ">",
                          kWedgePassOverHardPassLimit, "x"));
  if (const ReferenceComparison* measured = targets.reference.deciding()) {
    const std::string against =
        std::string(bench_target_method().name) + " against " + measured->reference + ", ";
    if (measured->speedup.shadow_work < kReferenceSpeedupLimit)
      missed.push_back(over(against + "speedupShadowWork", measured->speedup.shadow_work, "<",
                            kReferenceSpeedupLimit, "x"));
    if (measured->speedup.whole_frame < kReferenceSpeedupLimit)
      missed.push_back(over(against + "speedupWholeFrame", measured->speedup.whole_frame, "<",
                            kReferenceSpeedupLimit, "x"));
  }
  return missed;
}

}  // namespace wedge::viewer
