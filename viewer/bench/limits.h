// The targets `wedgeview bench` measures, each defined here once: to_json writes them as
// the report's limit fields, missed_bench_targets checks the report's figures against
// them, and the CLI's summary prints them (viewer/bench/report.h).
#pragma once

namespace wedge::viewer {

/// wedge-batched's shadow pass over the hard pass: at most.
inline constexpr double kWedgePassOverHardPassLimit = 3;
/// wedge-batched's speed-up over the reference at no larger error: at least.
inline constexpr double kReferenceSpeedupLimit = 100;
/// wedge-fused's shadow pass over wedge-batched's: at most.
inline constexpr double kFusedPassOverBatchedLimit = 2;
/// wedge-fused's RMS over wedge-batched's: at most this much more.
inline constexpr double kFusedRmsRiseLimit = 0.002;
/// wedge-fused's speed-up over the reference at its error, on an overlap-heavy scene: at
/// least.
inline constexpr double kFusedReferenceSpeedupLimit = 50;
/// A planar light's wedge pass with its 4D table over a sphere light's: at most.
inline constexpr double kPlanarTablePassLimit = 1.5;
/// A planar light's RMS with any but the endpoints tables: at most.
inline constexpr double kPlanarRmsLimit = 0.02;
/// How many times fewer wedges `--shadow-lod auto` should leave on dense scans than LOD
/// off: the growth bench's LOD target, reported beside each method's figure.
inline constexpr double kLodWedgesTarget = 2;

}  // namespace wedge::viewer
