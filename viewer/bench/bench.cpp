#include "viewer/bench/bench.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "core/atomic_file.h"
#include "lutgen/gnuplot.h"
#include "viewer/bench/planar.h"
#include "viewer/frame/metrics.h"
#include "viewer/methods/method_registry.h"
#include "viewer/render.h"
#include "viewer_charts.h"

namespace wedge::viewer {

namespace {

struct Run {
  std::string label, kind;
  std::string coverage;  ///< the chart's marker: "analytic", "solid", a table, or "own"
  RenderOptions render;
};

// The light sample counts the bench runs wedge-fused at.
constexpr int kFusedBenchSamples[] = {8, 16, 32, 64};

// Every registered method in its order: each method that takes a coverage on every one
// (wedge-thesis is the baseline with its own projection and the disk term), wedge-fused
// with the analytic term at each of kFusedBenchSamples, and the ray-traced reference
// from 1 to 1024 samples.
std::vector<Run> bench_runs(const RenderOptions& base, const BenchOptions& options,
                            const std::vector<std::unique_ptr<CoverageTable>>& tables) {
  std::vector<Run> runs;
  auto gpu = [&](const MethodEntry& entry, const CoverageMode& coverage) {
    Run run{std::string(entry.name), std::string(method_kind(entry)),
            entry.takes_coverage ? coverage.name() : "own", base};
    if (coverage.kind != CoverageMode::Kind::disk) run.label.append(" ").append(coverage.name());
    run.render.method = &entry;
    run.render.frames = options.frames;
    run.render.settings.coverage = coverage;
    runs.push_back(run);
  };
  for (const MethodEntry& entry : shadow_methods()) {
    const std::string name(entry.name);
    if (entry.family == MethodFamily::ray_traced) {
      for (int samples : {1, 4, 16, 64, 256, 1024}) {
        Run run{name + "-" + std::to_string(samples), std::string(method_kind(entry)), "own", base};
        run.render.method = &entry;
        run.render.settings.samples = samples;
        runs.push_back(run);
      }
      continue;
    }
    if (entry.samples_the_light) {
      for (int samples : kFusedBenchSamples) {
        gpu(entry, {});
        runs.back().label.append("-").append(std::to_string(samples));
        runs.back().render.settings.fused.samples = samples;
      }
      continue;
    }
    gpu(entry, {});
    if (!entry.takes_coverage) continue;
    gpu(entry, {CoverageMode::Kind::solid_angle, {}});
    for (const auto& table : tables) gpu(entry, {CoverageMode::Kind::table, {table.get()}});
  }
  return runs;
}

// The chart's variables: the CSV, the truth's samples, the GPU methods (colours) and the
// coverage evaluations (markers) in run order, with a legend line per coverage.
std::vector<GnuplotVariable> chart_variables(const std::vector<Run>& runs,
                                             const std::vector<PlanarBenchRow>& planar,
                                             const std::filesystem::path& csv, int truth_samples) {
  std::vector<std::string> methods, coverages;
  const auto add = [](std::vector<std::string>& list, const std::string& word) {
    if (std::find(list.begin(), list.end(), word) == list.end()) list.push_back(word);
  };
  for (const Run& run : runs) {
    if (run.kind != "gpu") continue;
    add(methods, std::string(run.render.method->name));
    add(coverages, run.coverage);
  }
  for (const PlanarBenchRow& row : planar) {  // each light its own series
    add(methods, row.series);
    add(coverages, row.coverage);
  }
  std::vector<GnuplotVariable> variables = {{"csv", gnuplot_string(readable_path(csv).string())},
                                            {"truth", std::to_string(truth_samples)},
                                            {"methods", gnuplot_words(methods)},
                                            {"coverages", gnuplot_words(coverages)}};
  std::string own;  // the GPU methods without a --coverage, for the "own" legend line
  for (const std::string& method : methods)
    if (method.find('(') == std::string::npos && !find_method(method).takes_coverage)
      own += (own.empty() ? "" : ", ") + method;
  for (size_t c = 0; c < coverages.size(); ++c) {
    const std::string& coverage = coverages[c];
    const std::string legend = coverage == "own"        ? "the method's own (" + own + ")"
                               : coverage == "analytic" ? "analytic term (disk, or rectangle)"
                               : coverage == "solid"    ? "solid-angle cap term"
                                                        : "table " + coverage;
    variables.emplace_back("coverage" + std::to_string(c + 1), gnuplot_string(legend));
  }
  return variables;
}

const nlohmann::json& run_named(const nlohmann::json& runs, const std::string& label) {
  for (const auto& run : runs)
    if (run["method"] == label) return run;
  throw std::logic_error("bench: no run " + label);
}

// wedge-batched against a reference run that traced in `tracing_ms`. The reference starts
// from the positions of the GL geometry pass, so the consistent ratios either leave that
// pass out on both sides (shadow work) or count it on both (whole frames).
nlohmann::json against_reference(const nlohmann::json& batched, const std::string& label,
                                 double samples, double rms, double tracing_ms) {
  const ReferenceSpeedup speedup = reference_speedup(batched["frameMilliseconds"],
                                                     batched["shadowPassMilliseconds"], tracing_ms);
  return {{"reference", label},
          {"samples", samples},
          {"rms", rms},
          {"tracingMilliseconds", tracing_ms},
          {"speedupShadowWork", speedup.shadow_work},
          {"speedupWholeFrame", speedup.whole_frame}};
}

int samples_of(const nlohmann::json& reference_run) {
  return std::stoi(reference_run["method"].get<std::string>().substr(
      first_of(MethodFamily::ray_traced).name.size() + 1));
}

// The cheapest run of the reference's series with an RMS of at most `rms`, or null: the
// series goes up in samples, so the first that is good enough is the cheapest.
const nlohmann::json* cheapest_reference_within(const nlohmann::json& runs, double rms) {
  for (const auto& run : runs)
    if (run["kind"] == "reference" && run["rms"].get<double>() <= rms) return &run;
  return nullptr;
}

// The cost targets from one run's rows: the wedge pass against the hard pass, and
// wedge-batched against the cheapest series run of the reference with no larger error.
nlohmann::json cost_targets(const nlohmann::json& runs) {
  const auto& hard = run_named(runs, std::string(first_of(MethodFamily::shadow_volumes).name));
  const auto& batched = run_named(runs, std::string(bench_target_method().name));
  // Medians on both sides of every ratio (minima are in the rows too).
  const double hard_pass = hard["shadowPassMilliseconds"];
  const double wedge_pass = batched["shadowPassMilliseconds"];
  nlohmann::json targets = {{"wedgePassOverHardPass",
                             {{"hardPassMilliseconds", hard_pass},
                              {"wedgeBatchedPassMilliseconds", wedge_pass},
                              {"ratio", wedge_pass / hard_pass},
                              {"limit", kWedgePassOverHardPassLimit}}}};
  const double batched_rms = batched["rms"];
  nlohmann::json reference = {{"wedgeBatchedRms", batched_rms},
                              {"wedgeBatchedMilliseconds", batched["frameMilliseconds"]},
                              {"wedgeBatchedShadowMilliseconds", wedge_pass},
                              {"limit", kReferenceSpeedupLimit}};
  if (const nlohmann::json* run = cheapest_reference_within(runs, batched_rms)) {
    reference["series"] = against_reference(batched, (*run)["method"], samples_of(*run),
                                            (*run)["rms"], (*run)["frameMilliseconds"]);
  }
  targets["wedgeBatchedAgainstReference"] = reference;
  return targets;
}

// wedge-fused's shadow pass over wedge-batched's at each of kFusedBenchSamples, measured
// frame by frame in `frames` pairs (paired_shadow_pass_ratio), by sample count.
std::vector<double> interleaved_fused_cost(const ShadowAsset& asset, const GpuScene& scene,
                                           const RenderOptions& base, int frames) {
  RenderOptions options = base;
  options.method = &bench_target_method();
  const std::unique_ptr<ShadowMethod> batched = prepared_method(options, scene);
  options.method = &light_sampling_method();
  std::vector<double> medians;
  for (int samples : kFusedBenchSamples) {
    options.settings.fused.samples = samples;
    const std::unique_ptr<ShadowMethod> fused = prepared_method(options, scene);
    medians.push_back(
        paired_shadow_pass_ratio({asset, scene, *batched}, {asset, scene, *fused}, base, frames));
  }
  return medians;
}

// wedge-fused at each sample count against wedge-batched (shadow pass, measured in pairs:
// `paired_cost`, from interleaved_fused_cost; and RMS) and against the reference at its
// error, read off the reference's error curve (reference_at_error). The targets: at most
// 2x wedge-batched's shadow pass, at most 0.002 more RMS, and on an overlap-heavy scene at
// least 50x faster than the reference at equal error.
nlohmann::json fused_targets(const nlohmann::json& runs, const std::vector<double>& paired_cost) {
  const auto& batched = run_named(runs, std::string(bench_target_method().name));
  const double batched_pass = batched["shadowPassMilliseconds"], batched_rms = batched["rms"];
  nlohmann::json samples = nlohmann::json::array();
  for (size_t k = 0; k < std::size(kFusedBenchSamples); ++k) {
    const int count = kFusedBenchSamples[k];
    const auto& fused =
        run_named(runs, std::string(light_sampling_method().name) + "-" + std::to_string(count));
    const double pass = fused["shadowPassMilliseconds"], rms = fused["rms"];
    nlohmann::json row = {{"samples", count},
                          {"rms", rms},
                          {"shadowPassMilliseconds", pass},
                          {"shadowPassOverWedgeBatched", paired_cost[k]},
                          {"shadowPassOverWedgeBatchedSeparateRuns", pass / batched_pass},
                          {"rmsOverWedgeBatched", rms - batched_rms}};
    nlohmann::json reference = reference_at_error(runs, rms);
    if (!reference.contains("skipped")) {
      reference["speedupShadowWork"] = reference["tracingMilliseconds"].get<double>() / pass;
      row["reference"] = reference;
    }
    samples.push_back(row);
  }
  return {{"wedgeBatchedShadowPassMilliseconds", batched_pass},
          {"wedgeBatchedRms", batched_rms},
          {"bySamples", samples},
          {"defaultSamples", FusedSampling{}.samples},
          {"costLimit", kFusedPassOverBatchedLimit},
          {"rmsLimit", kFusedRmsRiseLimit},
          {"speedupLimit", kFusedReferenceSpeedupLimit}};
}

}  // namespace

nlohmann::json reference_at_error(const nlohmann::json& runs, double target) {
  const nlohmann::json* worse = nullptr;   // the last series run above the target
  const nlohmann::json* better = nullptr;  // the first at or below it
  for (const auto& run : runs) {
    if (run["kind"] != "reference") continue;
    if (run["rms"].get<double>() > target) {
      worse = &run;
      continue;
    }
    better = &run;
    break;
  }
  if (worse == nullptr) return {{"skipped", "reference-1 already has no larger error"}};
  if (better == nullptr) return {{"skipped", "no reference run has an error as small"}};
  // The reference's error falls as a power of its sample count between two runs
  // (owen_sobol.h: it falls with every step in the count), so log RMS is interpolated
  // linearly in log samples; tracing is linear in the rays, so its time linearly in them.
  const double fewer = samples_of(*worse), more = samples_of(*better);
  const double fewer_rms = (*worse)["rms"], more_rms = (*better)["rms"];
  const double along = more_rms < fewer_rms && more_rms > 0
                           ? std::log(target / fewer_rms) / std::log(more_rms / fewer_rms)
                           : 1.0;
  const double samples = fewer * std::pow(more / fewer, std::clamp(along, 0.0, 1.0));
  const double fewer_ms = (*worse)["frameMilliseconds"], more_ms = (*better)["frameMilliseconds"];
  return {
      {"samples", samples},
      {"rms", target},
      {"tracingMilliseconds", fewer_ms + (more_ms - fewer_ms) * (samples - fewer) / (more - fewer)},
      {"interpolated",
       {{"between", {(*worse)["method"], (*better)["method"]}},
        {"how", "log RMS linear in log samples, time linear in samples"}}}};
}

nlohmann::json reference_at_equal_error(const nlohmann::json& runs) {
  const auto& batched = run_named(runs, std::string(bench_target_method().name));
  const nlohmann::json at = reference_at_error(runs, batched["rms"].get<double>());
  if (at.contains("skipped"))
    return {{"skipped", at["skipped"].get<std::string>() + " than wedge-batched"}};
  nlohmann::json equal = against_reference(
      batched, std::string(first_of(MethodFamily::ray_traced).name) + " at wedge-batched's error",
      at["samples"], at["rms"], at["tracingMilliseconds"]);
  equal["interpolated"] = at["interpolated"];
  return equal;
}

ReferenceSpeedup reference_speedup(double frame_ms, double shadow_ms, double tracing_ms) {
  // A frame shorter than its own shadow pass (two medians of different samples) counts
  // as all shadow pass, so the geometry share is never negative.
  const double shadow = std::min(shadow_ms, frame_ms);
  const double geometry = frame_ms - shadow;
  return {tracing_ms / shadow, (tracing_ms + geometry) / frame_ms};
}

std::vector<std::string> missed_bench_targets(const nlohmann::json& targets) {
  std::vector<std::string> missed;
  if (targets.contains("planarLights")) missed = missed_planar_targets(targets["planarLights"]);
  if (targets.contains("wedgeFused")) {
    const auto& fused = targets["wedgeFused"];
    for (const auto& row : fused["bySamples"]) {
      if (row["samples"] != fused["defaultSamples"]) continue;
      const std::string name = "wedge-fused-" + std::to_string(row["samples"].get<int>());
      if (row["shadowPassOverWedgeBatched"].get<double>() > fused["costLimit"].get<double>())
        missed.push_back(name + " shadow pass over wedge-batched's: " +
                         std::to_string(row["shadowPassOverWedgeBatched"].get<double>()) + "x > " +
                         std::to_string(fused["costLimit"].get<double>()) + "x");
      if (row["rmsOverWedgeBatched"].get<double>() > fused["rmsLimit"].get<double>())
        missed.push_back(name + " RMS over wedge-batched's: +" +
                         std::to_string(row["rmsOverWedgeBatched"].get<double>()) + " > +" +
                         std::to_string(fused["rmsLimit"].get<double>()));
    }
  }
  const auto& cost = targets["wedgePassOverHardPass"];
  if (cost["ratio"].get<double>() > cost["limit"].get<double>())
    missed.push_back("wedge pass over hard pass: " + std::to_string(cost["ratio"].get<double>()) +
                     "x > " + std::to_string(cost["limit"].get<double>()) + "x");
  const auto& against = targets["wedgeBatchedAgainstReference"];
  const nlohmann::json* measured = nullptr;
  if (against.contains("equalError") && !against["equalError"].contains("skipped"))
    measured = &against["equalError"];
  else if (against.contains("series"))
    measured = &against["series"];
  if (measured != nullptr) {
    for (const char* ratio : {"speedupShadowWork", "speedupWholeFrame"}) {
      if ((*measured)[ratio].get<double>() < against["limit"].get<double>())
        missed.push_back(std::string("wedge-batched against ") +
                         (*measured)["reference"].get<std::string>() + ", " + ratio + ": " +
                         std::to_string((*measured)[ratio].get<double>()) + "x < " +
                         std::to_string(against["limit"].get<double>()) + "x");
    }
  }
  return missed;
}

nlohmann::json run_bench(const ShadowAsset& asset, const BenchOptions& options) {
  const GpuScene scene = upload_scene(asset);
  RenderOptions render;
  render.width = options.width;
  render.height = options.height;
  render.camera = options.camera;
  render.method = &first_of(MethodFamily::ray_traced);
  render.settings.samples = options.truth_samples;
  const FrameResult truth = render_frame(asset, scene, render);
  const FloatImage truth_image = visibility_image(truth);
  std::vector<std::unique_ptr<CoverageTable>> tables;
  for (const auto& file : options.tables) tables.push_back(std::make_unique<CoverageTable>(file));
  std::ostringstream csv;
  csv << "method,kind,frame_ms,rms,max,share_over_0.05,draw_calls,wedges,shadow_ms,family,"
         "coverage\n";
  nlohmann::json report = nlohmann::json::array();
  const std::vector<Run> runs = bench_runs(render, options, tables);
  for (const Run& run : runs) {
    const FrameResult frame = render_frame(asset, scene, run.render);
    const ErrorMetrics metrics = compare_visibility(frame, truth_image, asset.lights, "truth");
    const Spread frame_times = spread_of(frame.frame_milliseconds);
    const Spread shadow_times = spread_of(frame.shadow_milliseconds);
    const double milliseconds = frame_times.median, shadow = shadow_times.median;
    csv << run.label << ',' << run.kind << ',' << milliseconds << ',' << metrics.rms << ','
        << metrics.max << ',' << metrics.share_over_0_05 << ',' << frame.counters.draw_calls << ','
        << frame.counters.wedges << ',' << shadow << ',' << run.render.method->name << ','
        << run.coverage << '\n';
    nlohmann::json row = {{"method", run.label},
                          {"kind", run.kind},
                          {"frameMilliseconds", milliseconds},
                          {"frameMillisecondsMin", frame_times.min},
                          {"rms", metrics.rms},
                          {"max", metrics.max},
                          {"shareOver0.05", metrics.share_over_0_05},
                          {"drawCalls", frame.counters.draw_calls},
                          {"wedges", frame.counters.wedges}};
    if (run.kind == "gpu") {
      row["shadowPassMilliseconds"] = shadow;
      row["shadowPassMillisecondsMin"] = shadow_times.min;
    }
    report.push_back(row);
  }
  std::vector<PlanarBenchRow> planar;
  const nlohmann::json planar_targets =
      run_planar_bench(options.width, options.height, options.frames, options.planar_texture_png,
                       options.planar_texture_name, planar);
  for (const PlanarBenchRow& row : planar) {
    csv << row.label << ",gpu," << row.frame_ms << ',' << row.rms << ',' << row.max << ','
        << row.share_over_0_05 << ',' << row.draw_calls << ',' << row.wedges << ',' << row.shadow_ms
        << ',' << row.series << ',' << row.coverage << '\n';
    report.push_back({{"method", row.label},
                      {"kind", "gpu"},
                      {"light", row.series},
                      {"frameMilliseconds", row.frame_ms},
                      {"rms", row.rms},
                      {"max", row.max},
                      {"shareOver0.05", row.share_over_0_05},
                      {"drawCalls", row.draw_calls},
                      {"wedges", row.wedges},
                      {"shadowPassMilliseconds", row.shadow_ms}});
  }
  const std::filesystem::path csv_file = options.output / "speed_vs_accuracy.csv";
  write_text_atomically(csv_file, csv.str());
  render_gnuplot(options.output / "speed_vs_accuracy.png", charts::speed_vs_accuracy,
                 chart_variables(runs, planar, csv_file, options.truth_samples));
  nlohmann::json targets = cost_targets(report);
  targets["planarLights"] = planar_targets;
  targets["wedgeFused"] =
      fused_targets(report, interleaved_fused_cost(asset, scene, render, options.frames));
  const nlohmann::json equal = reference_at_equal_error(report);
  targets["wedgeBatchedAgainstReference"]["equalError"] = equal;
  return {{"truthSamples", options.truth_samples},
          {"width", options.width},
          {"height", options.height},
          {"runs", report},
          {"targets", targets}};
}

}  // namespace wedge::viewer
