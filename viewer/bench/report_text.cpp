#include "viewer/bench/report_text.h"

#include <string>

#include "viewer/bench/limits.h"
#include "viewer/methods/method_registry.h"

namespace wedge::viewer {

namespace {

void print_planar(const PlanarTargets& planar, std::FILE* out) {
  const auto& table = planar.table_pass;
  std::fprintf(out,
               "planar: %s wedge pass with the 4D table %.2f ms against the sphere light's %.2f "
               "ms: %.2fx (target <= %gx)\n",
               table.light.c_str(), table.table_ms, table.sphere_ms, table.ratio,
               kPlanarTablePassLimit);
  const auto& analytic = planar.analytic_pass;
  std::fprintf(out, "planar: %s wedge pass with E from %s over the 4D table's: %.2fx\n",
               analytic.light.c_str(), analytic.coverage.c_str(), analytic.ratio);
}

void print_reference(const ReferenceTarget& target, std::FILE* out) {
  const std::string batched(bench_target_method().name);
  if (!target.equal_error.value)
    std::fprintf(out, "equal-error reference skipped: %s\n", target.equal_error.skipped.c_str());
  const auto print = [&](const ReferenceComparison& against, const char* how) {
    std::fprintf(out,
                 "%s (RMS %.4f) against %s (RMS %.4f, %.1f ms, %s): %.1fx faster in shadow "
                 "work, %.1fx in whole frames (target >= %gx)\n",
                 batched.c_str(), target.batched_rms, against.reference.c_str(), against.rms,
                 against.tracing_ms, how, against.speedup.shadow_work, against.speedup.whole_frame,
                 kReferenceSpeedupLimit);
  };
  if (target.series)
    print(*target.series, "cheapest series run at no larger error");
  else
    std::fprintf(out, "%s is more accurate than every reference run\n", batched.c_str());
  if (target.equal_error.value) print(*target.equal_error.value, "interpolated on its error curve");
}

void print_fused(const FusedTargets& fused, std::FILE* out) {
  const std::string name(light_sampling_method().name), batched(bench_target_method().name);
  for (const FusedSampleRow& row : fused.by_samples) {
    std::fprintf(out,
                 "%s-%-3d shadow pass %.2f ms, %.2fx %s's frame by frame (target <= %gx; %.2fx "
                 "between the runs), RMS %+.4f against it (target <= %+g)",
                 name.c_str(), row.samples, row.shadow_pass_ms, row.pass_over_batched,
                 batched.c_str(), kFusedPassOverBatchedLimit, row.pass_over_batched_separate,
                 row.rms_over_batched, kFusedRmsRiseLimit);
    if (row.reference)
      std::fprintf(out,
                   ", %.1fx faster than the reference at its error (%.0f rays, interpolated)\n",
                   row.reference_speedup, row.reference->samples);
    else
      std::fprintf(out, ", more accurate than every reference run\n");
  }
}

}  // namespace

void print_bench_summary(const BenchReport& report, std::FILE* out) {
  for (const BenchRun& run : report.runs)
    std::fprintf(out, "%-38s %9.2f ms  RMS %.4f  max %.3f  %6.2f%% over 0.05  %4zu draw calls\n",
                 run.label.c_str(), run.frame_ms.median, run.rms, run.max,
                 100 * run.share_over_0_05, run.draw_calls);
  print_planar(report.targets.planar, out);
  const HardPassTarget& hard = report.targets.hard_pass;
  std::fprintf(out, "wedge pass %.2f ms against hard pass %.2f ms: %.2fx (target <= %gx)\n",
               hard.wedge_pass_ms, hard.hard_pass_ms, hard.ratio(), kWedgePassOverHardPassLimit);
  print_reference(report.targets.reference, out);
  print_fused(report.targets.fused, out);
}

void print_growth_summary(const BenchReport& report, std::FILE* out) {
  for (const GrowthRow& row : report.growth)
    std::fprintf(out,
                 "growth: %-14s %3zu casters %5zu wedges %9.2f ms (shadow pass %8.2f ms) %5zu "
                 "draw calls\n",
                 row.method.c_str(), row.casters, row.wedges, row.frame_ms, row.shadow_pass_ms,
                 row.draw_calls);
  if (!report.shadow_lod) return;
  for (const LodComparison& lod : report.shadow_lod->methods) {
    const double fewer = lod.wedges_off_over_auto();
    std::fprintf(out,
                 "shadow LOD, %-13s %zu wedges off, %zu auto (%.2fx fewer, target >= %gx: %s), "
                 "shadow pass %.2f against %.2f ms: %.2fx faster\n",
                 lod.method.c_str(), lod.off.wedges, lod.on.wedges, fewer, kLodWedgesTarget,
                 fewer >= kLodWedgesTarget ? "met" : "MISSED", lod.off.shadow_pass_ms,
                 lod.on.shadow_pass_ms, lod.shadow_pass_off_over_auto());
  }
}

}  // namespace wedge::viewer
