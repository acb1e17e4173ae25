#include "viewer/bench/bench.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include "core/atomic_file.h"
#include "lutgen/gnuplot.h"
#include "viewer/bench/planar.h"
#include "viewer/bench/reference_curve.h"
#include "viewer/frame/metrics.h"
#include "viewer/methods/method_registry.h"
#include "viewer/render.h"
#include "viewer_charts.h"

namespace wedge::viewer {

namespace {

struct Run {
  std::string label;
  RenderOptions render;
};

// The light sample counts the bench runs wedge-fused at, and the reference's series.
constexpr int kFusedBenchSamples[] = {8, 16, 32, 64};
constexpr int kReferenceBenchSamples[] = {1, 4, 16, 64, 256, 1024};

// "8 to 64": the span of a sample series, for the chart's key.
template <size_t count>
std::string sample_range(const int (&samples)[count]) {
  return std::to_string(samples[0]) + " to " + std::to_string(samples[count - 1]);
}

// Every registered method in its order: each method that takes a coverage on every one
// (wedge-thesis is the baseline with its own projection and the disk term), wedge-fused
// with the analytic term at each of kFusedBenchSamples, and the ray-traced reference
// from 1 to 1024 samples.
std::vector<Run> bench_runs(const RenderOptions& base, const BenchOptions& options,
                            const std::vector<std::unique_ptr<CoverageTable>>& tables) {
  std::vector<Run> runs;
  auto gpu = [&](const MethodEntry& entry, const CoverageMode& coverage) {
    Run run{std::string(entry.name), base};
    if (coverage.kind != CoverageMode::Kind::disk) run.label.append(" ").append(coverage.name());
    run.render.method = &entry;
    run.render.frames = options.frames;
    run.render.settings.coverage = coverage;
    runs.push_back(run);
  };
  for (const MethodEntry& entry : shadow_methods()) {
    const std::string name(entry.name);
    if (entry.family == MethodFamily::ray_traced) {
      for (int samples : kReferenceBenchSamples) {
        Run run{name + "-" + std::to_string(samples), base};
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

// "hard, wedge-thesis": the words of a legend line.
std::string listed(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text.append(text.empty() ? "" : ", ").append(word);
  return text;
}

// The chart's variables: the CSV, the truth's samples, the GPU methods (colours) and the
// coverage evaluations (markers) in run order, with a legend line per coverage.
std::vector<GnuplotVariable> chart_variables(const std::vector<BenchRun>& runs,
                                             const std::filesystem::path& csv, int truth_samples) {
  std::vector<std::string> methods, coverages;
  std::vector<std::string> own;  // the GPU methods without a --coverage, for the "own" legend
  const auto add = [](std::vector<std::string>& list, const std::string& word) {
    if (std::find(list.begin(), list.end(), word) == list.end()) list.push_back(word);
  };
  for (const BenchRun& run : runs) {
    if (!run.shadow_pass_ms) continue;  // the reference is the chart's own series
    add(methods, run.series());
    add(coverages, run.coverage);
    if (run.coverage == "own") add(own, run.series());
  }
  std::vector<GnuplotVariable> variables = {
      {"csv", gnuplot_string(readable_path(csv).string())},
      {"truth", std::to_string(truth_samples)},
      {"methods", gnuplot_words(methods)},
      {"coverages", gnuplot_words(coverages)},
      {"fused", gnuplot_string(std::string(light_sampling_method().name))},
      {"fused_range", gnuplot_string(sample_range(kFusedBenchSamples))},
      {"reference_range", gnuplot_string(sample_range(kReferenceBenchSamples))}};
  for (size_t c = 0; c < coverages.size(); ++c) {
    const std::string& coverage = coverages[c];
    const std::string legend = coverage == "own"        ? "the method's own (" + listed(own) + ")"
                               : coverage == "analytic" ? "analytic term (disk, or rectangle)"
                               : coverage == "solid"    ? "solid-angle cap term"
                                                        : "table " + coverage;
    variables.emplace_back("coverage" + std::to_string(c + 1), gnuplot_string(legend));
  }
  return variables;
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
// error, read off the reference's error curve (reference_at_error). The limits are
// limits.h's: the shadow pass (kFusedPassOverBatchedLimit), the RMS (kFusedRmsRiseLimit)
// and, on an overlap-heavy scene, the speed-up (kFusedReferenceSpeedupLimit).
FusedTargets fused_targets(const std::vector<BenchRun>& runs,
                           const std::vector<double>& paired_cost) {
  const BenchRun& batched = run_labelled(runs, std::string(bench_target_method().name));
  FusedTargets targets{batched.shadow_pass_ms->median, batched.rms, {}, FusedSampling{}.samples};
  for (size_t k = 0; k < std::size(kFusedBenchSamples); ++k) {
    const int count = kFusedBenchSamples[k];
    const BenchRun& fused =
        run_labelled(runs, std::string(light_sampling_method().name) + "-" + std::to_string(count));
    FusedSampleRow row;
    row.samples = count;
    row.rms = fused.rms;
    row.shadow_pass_ms = fused.shadow_pass_ms->median;
    row.pass_over_batched = paired_cost[k];
    row.pass_over_batched_separate = row.shadow_pass_ms / targets.batched_shadow_pass_ms;
    row.rms_over_batched = row.rms - targets.batched_rms;
    row.reference = reference_at_error(runs, row.rms).value;
    if (row.reference) row.reference_speedup = row.reference->tracing_ms / row.shadow_pass_ms;
    targets.by_samples.push_back(row);
  }
  return targets;
}

}  // namespace

BenchRun bench_row(const RenderOptions& render, const FrameResult& frame,
                   const ErrorMetrics& metrics) {
  const MethodEntry& method = *render.method;
  BenchRun row;
  row.label = method.name;
  row.kind = method_kind(method);
  row.method = method.name;
  row.coverage = method.takes_coverage ? render.settings.coverage.name() : "own";
  if (method.family == MethodFamily::ray_traced)
    row.samples = render.settings.samples;
  else if (method.samples_the_light)
    row.samples = render.settings.fused.samples;
  row.frame_ms = spread_of(frame.frame_milliseconds);
  if (method.family != MethodFamily::ray_traced)
    row.shadow_pass_ms = spread_of(frame.shadow_milliseconds);
  row.rms = metrics.rms;
  row.max = metrics.max;
  row.share_over_0_05 = metrics.share_over_0_05;
  row.draw_calls = frame.counters.draw_calls;
  row.wedges = frame.counters.wedges;
  return row;
}

BenchReport run_bench(const ShadowAsset& asset, const BenchOptions& options) {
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
  BenchReport report;
  report.truth_samples = options.truth_samples;
  report.width = options.width;
  report.height = options.height;
  for (const Run& run : bench_runs(render, options, tables)) {
    const FrameResult frame = render_frame(asset, scene, run.render);
    const ErrorMetrics metrics = compare_visibility(frame, truth_image, asset.lights, "truth");
    report.runs.push_back(bench_row(run.render, frame, metrics));
    report.runs.back().label = run.label;
  }
  report.targets.planar =
      run_planar_bench(options.width, options.height, options.frames, options.planar_texture_png,
                       options.planar_texture_name, report.runs);
  std::ostringstream csv;
  csv << "method,kind,frame_ms,rms,max,share_over_0.05,draw_calls,wedges,shadow_ms,family,"
         "coverage\n";
  for (const BenchRun& run : report.runs) {
    csv << run.label << ',' << run.kind << ',' << run.frame_ms.median << ',' << run.rms << ','
        << run.max << ',' << run.share_over_0_05 << ',' << run.draw_calls << ',' << run.wedges
        << ',' << (run.shadow_pass_ms ? run.shadow_pass_ms->median : 0.0) << ',' << run.series()
        << ',' << run.coverage << '\n';
  }
  const std::filesystem::path csv_file = options.output / "speed_vs_accuracy.csv";
  write_text_atomically(csv_file, csv.str());
  render_gnuplot(options.output / "speed_vs_accuracy.png", charts::speed_vs_accuracy,
                 chart_variables(report.runs, csv_file, options.truth_samples));
  const BenchRun& hard =
      run_labelled(report.runs, std::string(first_of(MethodFamily::shadow_volumes).name));
  const BenchRun& batched = run_labelled(report.runs, std::string(bench_target_method().name));
  // Medians on both sides of every ratio (minima are in the rows too).
  report.targets.hard_pass = {hard.shadow_pass_ms->median, batched.shadow_pass_ms->median};
  report.targets.reference = reference_target(report.runs);
  report.targets.fused =
      fused_targets(report.runs, interleaved_fused_cost(asset, scene, render, options.frames));
  return report;
}

}  // namespace wedge::viewer
