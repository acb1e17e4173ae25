#include "viewer/bench/reference_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "viewer/methods/method_registry.h"

namespace wedge::viewer {

namespace {

bool is_reference(const BenchRun& run) {
  return run.kind == method_kind(first_of(MethodFamily::ray_traced));
}

// `batched` against a reference that traced in `tracing_ms`.
ReferenceComparison against_reference(const BenchRun& batched, std::string reference,
                                      double samples, double rms, double tracing_ms) {
  return {std::move(reference),
          samples,
          rms,
          tracing_ms,
          reference_speedup(batched.frame_ms.median, batched.shadow_pass_ms->median, tracing_ms),
          std::nullopt};
}

}  // namespace

const BenchRun& run_labelled(const std::vector<BenchRun>& runs, const std::string& label) {
  for (const BenchRun& run : runs)
    if (run.label == label) return run;
  throw std::logic_error("bench: no run " + label);
}

ReferenceSpeedup reference_speedup(double frame_ms, double shadow_ms, double tracing_ms) {
  // A frame shorter than its own shadow pass (two medians of different samples) counts
  // as all shadow pass, so the geometry share is never negative.
  const double shadow = std::min(shadow_ms, frame_ms);
  const double geometry = frame_ms - shadow;
  return {tracing_ms / shadow, (tracing_ms + geometry) / frame_ms};
}

Measured<ReferencePoint> reference_at_error(const std::vector<BenchRun>& runs, double target) {
  const BenchRun* worse = nullptr;   // the last series run above the target
  const BenchRun* better = nullptr;  // the first at or below it
  for (const BenchRun& run : runs) {
    if (!is_reference(run)) continue;
    if (run.rms > target) {
      worse = &run;
      continue;
    }
    better = &run;
    break;
  }
  const std::string reference(first_of(MethodFamily::ray_traced).name);
  if (worse == nullptr) return {std::nullopt, reference + "-1 already has no larger error"};
  if (better == nullptr) return {std::nullopt, "no " + reference + " run has an error as small"};
  // The reference's error falls as a power of its sample count between two runs
  // (owen_sobol.h: it falls with every step in the count), so log RMS is interpolated
  // linearly in log samples; tracing is linear in the rays, so its time linearly in them.
  const double fewer = worse->samples, more = better->samples;
  const double along = better->rms < worse->rms && better->rms > 0
                           ? std::log(target / worse->rms) / std::log(better->rms / worse->rms)
                           : 1.0;
  const double samples = fewer * std::pow(more / fewer, std::clamp(along, 0.0, 1.0));
  const double fewer_ms = worse->frame_ms.median, more_ms = better->frame_ms.median;
  return {ReferencePoint{samples,
                         target,
                         fewer_ms + (more_ms - fewer_ms) * (samples - fewer) / (more - fewer),
                         {worse->label, better->label}},
          {}};
}

Measured<ReferenceComparison> reference_at_equal_error(const std::vector<BenchRun>& runs) {
  const std::string target(bench_target_method().name);
  const BenchRun& batched = run_labelled(runs, target);
  const Measured<ReferencePoint> at = reference_at_error(runs, batched.rms);
  if (!at.value) return {std::nullopt, at.skipped + " than " + target};
  ReferenceComparison equal = against_reference(
      batched, std::string(first_of(MethodFamily::ray_traced).name) + " at " + target + "'s error",
      at.value->samples, at.value->rms, at.value->tracing_ms);
  equal.interpolated_between = at.value->between;
  return {equal, {}};
}

ReferenceTarget reference_target(const std::vector<BenchRun>& runs) {
  const BenchRun& batched = run_labelled(runs, std::string(bench_target_method().name));
  ReferenceTarget target{batched.rms, batched.frame_ms.median, batched.shadow_pass_ms->median,
                         std::nullopt, reference_at_equal_error(runs)};
  // The series goes up in samples, so the first run that is good enough is the cheapest.
  for (const BenchRun& run : runs) {
    if (!is_reference(run) || run.rms > batched.rms) continue;
    target.series =
        against_reference(batched, run.label, run.samples, run.rms, run.frame_ms.median);
    break;
  }
  return target;
}

}  // namespace wedge::viewer
