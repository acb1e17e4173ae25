// to_json for `wedgeview bench`'s report: the one place its JSON fields are named, each
// limit written from viewer/bench/limits.h beside the figure it bounds.
#include "viewer/bench/limits.h"
#include "viewer/bench/report.h"

namespace wedge::viewer {

namespace {

using nlohmann::json;

json run_json(const BenchRun& run) {
  json row = {{"method", run.label},
              {"kind", run.kind},
              {"frameMilliseconds", run.frame_ms.median},
              {"frameMillisecondsMin", run.frame_ms.min},
              {"rms", run.rms},
              {"max", run.max},
              {"shareOver0.05", run.share_over_0_05},
              {"drawCalls", run.draw_calls},
              {"wedges", run.wedges}};
  if (!run.light.empty()) row["light"] = run.light;
  if (run.shadow_pass_ms) {
    row["shadowPassMilliseconds"] = run.shadow_pass_ms->median;
    row["shadowPassMillisecondsMin"] = run.shadow_pass_ms->min;
  }
  return row;
}

json interpolation_json(const std::array<std::string, 2>& between) {
  return {{"between", between}, {"how", "log RMS linear in log samples, time linear in samples"}};
}

json comparison_json(const ReferenceComparison& comparison) {
  json out = {{"reference", comparison.reference},
              {"samples", comparison.samples},
              {"rms", comparison.rms},
              {"tracingMilliseconds", comparison.tracing_ms},
              {"speedupShadowWork", comparison.speedup.shadow_work},
              {"speedupWholeFrame", comparison.speedup.whole_frame}};
  if (comparison.interpolated_between)
    out["interpolated"] = interpolation_json(*comparison.interpolated_between);
  return out;
}

json reference_json(const ReferenceTarget& target) {
  json out = {{"wedgeBatchedRms", target.batched_rms},
              {"wedgeBatchedMilliseconds", target.batched_frame_ms},
              {"wedgeBatchedShadowMilliseconds", target.batched_shadow_ms},
              {"limit", kReferenceSpeedupLimit}};
  if (target.series) out["series"] = comparison_json(*target.series);
  out["equalError"] = target.equal_error.value ? comparison_json(*target.equal_error.value)
                                               : json{{"skipped", target.equal_error.skipped}};
  return out;
}

json fused_json(const FusedTargets& fused) {
  json rows = json::array();
  for (const FusedSampleRow& row : fused.by_samples) {
    json out = {{"samples", row.samples},
                {"rms", row.rms},
                {"shadowPassMilliseconds", row.shadow_pass_ms},
                {"shadowPassOverWedgeBatched", row.pass_over_batched},
                {"shadowPassOverWedgeBatchedSeparateRuns", row.pass_over_batched_separate},
                {"rmsOverWedgeBatched", row.rms_over_batched}};
    if (row.reference)
      out["reference"] = {{"samples", row.reference->samples},
                          {"rms", row.reference->rms},
                          {"tracingMilliseconds", row.reference->tracing_ms},
                          {"interpolated", interpolation_json(row.reference->between)},
                          {"speedupShadowWork", row.reference_speedup}};
    rows.push_back(out);
  }
  return {{"wedgeBatchedShadowPassMilliseconds", fused.batched_shadow_pass_ms},
          {"wedgeBatchedRms", fused.batched_rms},
          {"bySamples", rows},
          {"defaultSamples", fused.default_samples},
          {"costLimit", kFusedPassOverBatchedLimit},
          {"rmsLimit", kFusedRmsRiseLimit},
          {"speedupLimit", kFusedReferenceSpeedupLimit}};
}

json planar_json(const PlanarTargets& planar) {
  const auto& table = planar.table_pass;
  const auto& analytic = planar.analytic_pass;
  return {
      {"rms", planar.rms},
      {"rmsLimit", kPlanarRmsLimit},
      {"rmsTargets", "analytic and sector-triangle of every rectangle; endpoints reported only"},
      {"wedgePassWith4dTable",
       {{"light", table.light},
        {"tableMilliseconds", table.table_ms},
        {"sphereMilliseconds", table.sphere_ms},
        {"ratio", table.ratio},
        {"ratioBetweenTheRuns", table.ratio_between_runs},
        {"limit", kPlanarTablePassLimit}}},
      {"analyticAgainst4dTable",
       {{"light", analytic.light}, {"coverage", analytic.coverage}, {"ratio", analytic.ratio}}}};
}

json growth_json(const GrowthRow& row) {
  return {{"method", row.method},
          {"casters", row.casters},
          {"wedges", row.wedges},
          {"frameMilliseconds", row.frame_ms},
          {"shadowPassMilliseconds", row.shadow_pass_ms},
          {"drawCalls", row.draw_calls}};
}

json lod_json(const LodComparison& lod) {
  return {{"method", lod.method},
          {"off", growth_json(lod.off)},
          {"auto", growth_json(lod.on)},
          {"wedgesOffOverAuto", lod.wedges_off_over_auto()},
          {"shadowPassOffOverAuto", lod.shadow_pass_off_over_auto()},
          {"wedgesTarget", kLodWedgesTarget}};
}

}  // namespace

json to_json(const BenchReport& report) {
  json runs = json::array(), growth = json::array(), skipped = json::array();
  for (const BenchRun& run : report.runs) runs.push_back(run_json(run));
  for (const GrowthRow& row : report.growth) growth.push_back(growth_json(row));
  for (const SkippedTable& table : report.skipped_tables)
    skipped.push_back({{"file", table.file}, {"reason", table.reason}});
  json out = {{"truthSamples", report.truth_samples},
              {"width", report.width},
              {"height", report.height},
              {"renderer", report.renderer},
              {"runs", runs},
              {"targets",
               {{"wedgePassOverHardPass",
                 {{"hardPassMilliseconds", report.targets.hard_pass.hard_pass_ms},
                  {"wedgeBatchedPassMilliseconds", report.targets.hard_pass.wedge_pass_ms},
                  {"ratio", report.targets.hard_pass.ratio()},
                  {"limit", kWedgePassOverHardPassLimit}}},
                {"wedgeBatchedAgainstReference", reference_json(report.targets.reference)},
                {"planarLights", planar_json(report.targets.planar)},
                {"wedgeFused", fused_json(report.targets.fused)}}},
              {"skippedTables", skipped},
              {"growth", growth}};
  if (report.shadow_lod) {
    json lod = lod_json(report.shadow_lod->target);
    lod["methods"] = json::array();
    for (const LodComparison& method : report.shadow_lod->methods)
      lod["methods"].push_back(lod_json(method));
    out["shadowLod"] = lod;
  }
  return out;
}

}  // namespace wedge::viewer
