// The bench's reading of the Embree reference: its speed-ups, and its error curve, on
// which a GPU method's error is matched to the sample count the reference needs for it.
#pragma once

#include <vector>

#include "viewer/bench/report.h"

namespace wedge::viewer {

/// The speed-ups of a method whose frame takes `frame_ms`, of which `shadow_ms` is its
/// shadow pass (the rest, clamped at 0, is the geometry pass), over a reference whose
/// tracing took `tracing_ms`. whole_frame always lies between 1 and shadow_work.
ReferenceSpeedup reference_speedup(double frame_ms, double shadow_ms, double tracing_ms);

/// The reference at RMS `target`, read off the error curve of `runs` (the reference
/// series, kind "reference", steps by 4x in samples): between the two series runs that
/// bracket that error, the sample count where log RMS, interpolated linearly in log
/// samples, meets it, and the tracing time there, interpolated linearly in samples.
/// Skipped, with why, when no two series runs bracket the error.
Measured<ReferencePoint> reference_at_error(const std::vector<BenchRun>& runs, double target);

/// The reference at the error of the bench's target method (wedge-batched), with its
/// speed-ups over the tracing time there.
Measured<ReferenceComparison> reference_at_equal_error(const std::vector<BenchRun>& runs);

/// wedge-batched against the reference at no larger error: the cheapest series run with
/// an RMS of at most wedge-batched's, and the point at its error (reference_at_equal_error).
ReferenceTarget reference_target(const std::vector<BenchRun>& runs);

/// The run labelled `label` in `runs`; throws std::logic_error when there is none.
const BenchRun& run_labelled(const std::vector<BenchRun>& runs, const std::string& label);

}  // namespace wedge::viewer
