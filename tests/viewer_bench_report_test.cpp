// The bench report's arithmetic and its JSON, on fixed numbers (no GL): the medians, the
// speed-ups over the reference, the reference's error curve, the missed targets that make
// `wedgeview bench --check-targets` exit 3, and the fields to_json names.
#include <gtest/gtest.h>

#include <cmath>

#include "viewer/bench/limits.h"
#include "viewer/bench/reference_curve.h"
#include "viewer/bench/report.h"

namespace wedge::viewer {
namespace {

TEST(WedgeviewBench, SpreadIsATrueMedian) {
  // Two frames: the median is their mean, not the larger.
  const Spread two = spread_of({4.0, 2.0});
  EXPECT_EQ(two.median, 3.0);
  EXPECT_EQ(two.min, 2.0);
  EXPECT_EQ(two.max, 4.0);
  EXPECT_EQ(spread_of({5.0, 1.0, 3.0}).median, 3.0);
  EXPECT_EQ(spread_of({7.0, 1.0, 3.0, 5.0}).median, 4.0);
  EXPECT_EQ(spread_of({}).median, 0.0);
}

// The ratios against the reference: a 10 ms frame with a 4 ms shadow pass (so a 6 ms
// geometry pass) against 100 ms of tracing.
TEST(WedgeviewBench, SpeedupArithmeticOnFixedNumbers) {
  const ReferenceSpeedup s = reference_speedup(10, 4, 100);
  EXPECT_DOUBLE_EQ(s.shadow_work, 25.0);        // 100 / 4
  EXPECT_DOUBLE_EQ(s.whole_frame, 106.0 / 10);  // (100 + 6) / (4 + 6)
  // Whole frames lie between 1 and the shadow-work ratio, on either side of 1: when the
  // trace is the slower (above) and when it is the faster (below).
  const ReferenceSpeedup slower_trace = reference_speedup(10, 9, 2);
  EXPECT_DOUBLE_EQ(slower_trace.shadow_work, 2.0 / 9);
  EXPECT_DOUBLE_EQ(slower_trace.whole_frame, 3.0 / 10);
  EXPECT_GT(slower_trace.whole_frame, slower_trace.shadow_work);
  EXPECT_LT(slower_trace.whole_frame, 1.0);
  EXPECT_LT(s.whole_frame, s.shadow_work);
  // A shadow-pass median above the frame median counts as the whole frame.
  const ReferenceSpeedup clamped = reference_speedup(5, 6, 50);
  EXPECT_DOUBLE_EQ(clamped.shadow_work, 10.0);
  EXPECT_DOUBLE_EQ(clamped.whole_frame, 10.0);
}

BenchRun timed(const std::string& label, double rms, double frame_ms) {
  BenchRun run;
  run.label = label;
  run.rms = rms;
  run.frame_ms = {frame_ms, frame_ms, frame_ms};
  return run;
}

BenchRun reference_run(int samples, double rms, double frame_ms) {
  BenchRun run = timed("reference-" + std::to_string(samples), rms, frame_ms);
  run.kind = "reference";
  run.method = "reference";
  run.samples = samples;
  return run;
}

// wedge-batched at RMS `rms` in a 10 ms frame with a 4 ms shadow pass, and the reference
// at 4, 16 and 64 rays: 0.04 in 2.5 ms, 0.02 in 10 ms, 0.005 in 40 ms.
std::vector<BenchRun> error_curve_runs(double rms) {
  BenchRun batched = timed("wedge-batched", rms, 10.0);
  batched.kind = "gpu";
  batched.method = "wedge-batched";
  batched.shadow_pass_ms = Spread{4.0, 4.0, 4.0};
  return {batched, reference_run(4, 0.04, 2.5), reference_run(16, 0.02, 10.0),
          reference_run(64, 0.005, 40.0)};
}

// The equal-error reference is read off the series' error curve: wedge-batched's RMS
// 0.01 lies halfway, in log, between 16 rays (0.02) and 64 (0.005), so at 32 rays, whose
// tracing time is interpolated linearly in the rays: 20 ms.
TEST(WedgeviewBench, EqualErrorIsInterpolatedOnTheReferencesErrorCurve) {
  const std::vector<BenchRun> runs = error_curve_runs(0.01);
  const Measured<ReferenceComparison> equal = reference_at_equal_error(runs);
  ASSERT_TRUE(equal.value) << equal.skipped;
  EXPECT_NEAR(equal.value->samples, 32.0, 1e-9);
  EXPECT_NEAR(equal.value->tracing_ms, 10.0 + 30.0 * 16 / 48, 1e-9);
  EXPECT_EQ(equal.value->rms, 0.01);
  EXPECT_NEAR(equal.value->speedup.shadow_work, 20.0 / 4, 1e-9);
  EXPECT_NEAR(equal.value->speedup.whole_frame, (20.0 + 6) / 10, 1e-9);
  ASSERT_TRUE(equal.value->interpolated_between);
  EXPECT_EQ((*equal.value->interpolated_between)[0], "reference-16");
  EXPECT_EQ((*equal.value->interpolated_between)[1], "reference-64");
  // wedge-fused's rows read the same curve at their own errors: 0.02 is reference-16's,
  // and 0.02 / sqrt(2) lies a quarter of the way, in log, from 16 rays' 0.02 to 64's 0.005,
  // so at 16 * 4^(1/4) rays.
  EXPECT_NEAR(reference_at_error(runs, 0.02).value->samples, 16.0, 1e-9);
  EXPECT_NEAR(reference_at_error(runs, 0.02).value->tracing_ms, 10.0, 1e-9);
  EXPECT_NEAR(reference_at_error(runs, 0.02 / std::sqrt(2.0)).value->samples,
              16.0 * std::pow(4.0, 0.25), 1e-9);
  EXPECT_FALSE(reference_at_error(runs, 0.001).value);
  // More accurate than every reference run; and the cheapest reference run already as good.
  for (const double rms : {0.001, 0.05}) {
    const Measured<ReferenceComparison> skipped = reference_at_equal_error(error_curve_runs(rms));
    EXPECT_FALSE(skipped.value);
    EXPECT_NE(skipped.skipped.find("than wedge-batched"), std::string::npos) << skipped.skipped;
  }
}

// The cost target against the reference takes the cheapest series run with no larger
// error: at 0.01 that is 64 rays (40 ms over a 4 ms pass, 10x); at 0.001 there is none.
TEST(WedgeviewBench, ReferenceTargetTakesTheCheapestSeriesRunAsGood) {
  const ReferenceTarget target = reference_target(error_curve_runs(0.01));
  ASSERT_TRUE(target.series);
  EXPECT_EQ(target.series->reference, "reference-64");
  EXPECT_DOUBLE_EQ(target.series->speedup.shadow_work, 10.0);
  EXPECT_EQ(target.deciding(), &*target.equal_error.value);  // the interpolated point decides
  const ReferenceTarget none = reference_target(error_curve_runs(0.001));
  EXPECT_FALSE(none.series);
  EXPECT_EQ(none.deciding(), nullptr);
}

// Targets just within every limit of limits.h, and a comparison against the reference.
BenchTargets targets_within_limits() {
  BenchTargets targets;
  targets.hard_pass = {2.0, 2.0 * kWedgePassOverHardPassLimit};
  ReferenceComparison series{"reference-256", 256, 0.01, 100, {90, 80}, std::nullopt};
  ReferenceComparison equal{"reference at wedge-batched's error",
                            189,
                            0.01,
                            90,
                            {150, 120},
                            std::array<std::string, 2>{"reference-64", "reference-256"}};
  targets.reference.series = series;
  targets.reference.equal_error.value = equal;
  targets.fused.default_samples = 16;
  for (const int samples : {8, 16}) {
    FusedSampleRow row;
    row.samples = samples;
    row.pass_over_batched = kFusedPassOverBatchedLimit;
    row.rms_over_batched = kFusedRmsRiseLimit;
    targets.fused.by_samples.push_back(row);
  }
  targets.planar.rms["sphere"]["analytic"] = 1.0;  // the sphere light is reported only
  targets.planar.rms["rect"]["analytic"] = kPlanarRmsLimit;
  targets.planar.rms["rect"]["endpoints-32"] = 1.0;  // reported only
  targets.planar.table_pass.ratio = kPlanarTablePassLimit;
  return targets;
}

TEST(WedgeviewBench, MissedTargetsOnFixedNumbers) {
  BenchTargets targets = targets_within_limits();
  EXPECT_TRUE(missed_bench_targets(targets).empty());  // the interpolated point decides
  targets.reference.equal_error.value->speedup.whole_frame = 99.0;
  ASSERT_EQ(missed_bench_targets(targets).size(), 1u);
  EXPECT_NE(missed_bench_targets(targets)[0].find(
                "reference at wedge-batched's error, speedupWholeFrame: 99.000000x < 100"),
            std::string::npos)
      << missed_bench_targets(targets)[0];
  // Without an interpolated point, the series run decides: both its ratios are under 100.
  targets.reference.equal_error = {std::nullopt, "no bracket"};
  EXPECT_EQ(missed_bench_targets(targets).size(), 2u);
  targets.hard_pass.wedge_pass_ms *= 1.01;
  EXPECT_EQ(missed_bench_targets(targets).size(), 3u);
  // More accurate than every reference run: nothing to compare against.
  targets.reference.series.reset();
  EXPECT_EQ(missed_bench_targets(targets).size(), 1u);
  // wedge-fused: only the default sample count's row is a target.
  targets = targets_within_limits();
  targets.fused.by_samples[0].pass_over_batched = 10;
  EXPECT_TRUE(missed_bench_targets(targets).empty());
  targets.fused.by_samples[1].pass_over_batched = 10;
  targets.fused.by_samples[1].rms_over_batched = 0.01;
  const std::vector<std::string> fused = missed_bench_targets(targets);
  ASSERT_EQ(fused.size(), 2u);
  EXPECT_EQ(fused[0].rfind("wedge-fused-16 shadow pass over wedge-batched's: 10.000000x > 2", 0),
            0u)
      << fused[0];
  EXPECT_EQ(fused[1].rfind("wedge-fused-16 RMS over wedge-batched's: +0.010000 > +0.002", 0), 0u)
      << fused[1];
  // Planar: every rectangle's coverage but the endpoints tables, and the table's pass.
  targets = targets_within_limits();
  targets.planar.rms["rect"]["analytic"] = 0.03;
  targets.planar.table_pass.ratio = 2;
  const std::vector<std::string> planar = missed_bench_targets(targets);
  ASSERT_EQ(planar.size(), 2u);
  EXPECT_EQ(planar[0].rfind("planar rect analytic RMS: 0.030000 > 0.02", 0), 0u) << planar[0];
  EXPECT_EQ(planar[1].rfind("planar wedge pass with the 4D table", 0), 0u) << planar[1];
}

// to_json names each figure once, writes each target's limit from limits.h, and leaves
// out what was not measured.
TEST(WedgeviewBench, ReportJsonCarriesEveryFigureAndLimit) {
  BenchReport report;
  report.truth_samples = 256;
  report.width = 160;
  report.height = 120;
  report.renderer = "llvmpipe";
  report.runs = error_curve_runs(0.01);
  report.targets = targets_within_limits();
  report.targets.fused.by_samples[0].reference = ReferencePoint{40, 0.003, 33, {"a", "b"}};
  report.targets.fused.by_samples[0].reference_speedup = 7;
  report.skipped_tables.push_back({"disk8.exr", "serves no light"});
  report.growth.push_back({"wedge-batched", 1, 12, 6, 3.0, 2.0});
  const nlohmann::json json = to_json(report);
  EXPECT_EQ(json["truthSamples"], 256);
  EXPECT_EQ(json["renderer"], "llvmpipe");
  ASSERT_EQ(json["runs"].size(), 4u);
  EXPECT_EQ(json["runs"][0]["method"], "wedge-batched");
  EXPECT_EQ(json["runs"][0]["shadowPassMilliseconds"], 4.0);
  EXPECT_FALSE(json["runs"][1].contains("shadowPassMilliseconds"));  // the reference has none
  EXPECT_EQ(json["runs"][2]["frameMilliseconds"], 10.0);
  EXPECT_FALSE(json["runs"][0].contains("light"));
  const nlohmann::json& targets = json["targets"];
  EXPECT_EQ(targets["wedgePassOverHardPass"]["ratio"], kWedgePassOverHardPassLimit);
  EXPECT_EQ(targets["wedgePassOverHardPass"]["limit"], kWedgePassOverHardPassLimit);
  const nlohmann::json& against = targets["wedgeBatchedAgainstReference"];
  EXPECT_EQ(against["limit"], kReferenceSpeedupLimit);
  EXPECT_EQ(against["series"]["reference"], "reference-256");
  EXPECT_FALSE(against["series"].contains("interpolated"));
  EXPECT_EQ(against["equalError"]["speedupWholeFrame"], 120.0);
  EXPECT_EQ(against["equalError"]["interpolated"]["between"][1], "reference-256");
  EXPECT_EQ(targets["wedgeFused"]["costLimit"], kFusedPassOverBatchedLimit);
  EXPECT_EQ(targets["wedgeFused"]["rmsLimit"], kFusedRmsRiseLimit);
  EXPECT_EQ(targets["wedgeFused"]["speedupLimit"], kFusedReferenceSpeedupLimit);
  EXPECT_EQ(targets["wedgeFused"]["bySamples"][0]["reference"]["speedupShadowWork"], 7.0);
  EXPECT_FALSE(targets["wedgeFused"]["bySamples"][1].contains("reference"));
  EXPECT_EQ(targets["planarLights"]["rms"]["rect"]["analytic"], kPlanarRmsLimit);
  EXPECT_EQ(targets["planarLights"]["rmsLimit"], kPlanarRmsLimit);
  EXPECT_EQ(targets["planarLights"]["wedgePassWith4dTable"]["limit"], kPlanarTablePassLimit);
  EXPECT_EQ(json["skippedTables"][0]["reason"], "serves no light");
  EXPECT_EQ(json["growth"][0]["wedges"], 12);
  EXPECT_FALSE(json.contains("shadowLod"));
  // Skipped parts say why; LOD, when compared, carries its target.
  report.targets.reference.equal_error = {std::nullopt, "no bracket"};
  report.targets.reference.series.reset();
  GrowthRow on = report.growth[0];
  on.wedges = 4;
  report.shadow_lod = ShadowLodSummary{{"wedge-batched", report.growth[0], on}, {}};
  const nlohmann::json skipped = to_json(report);
  EXPECT_EQ(skipped["targets"]["wedgeBatchedAgainstReference"]["equalError"]["skipped"],
            "no bracket");
  EXPECT_FALSE(skipped["targets"]["wedgeBatchedAgainstReference"].contains("series"));
  EXPECT_EQ(skipped["shadowLod"]["wedgesOffOverAuto"], 3.0);
  EXPECT_EQ(skipped["shadowLod"]["wedgesTarget"], kLodWedgesTarget);
  EXPECT_TRUE(skipped["shadowLod"]["methods"].empty());
}

}  // namespace
}  // namespace wedge::viewer
