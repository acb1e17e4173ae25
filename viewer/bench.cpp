#include "viewer/bench.h"

#include <memory>
#include <sstream>

#include "formats/atomic_file.h"
#include "lutgen/gnuplot.h"
#include "viewer/metrics.h"
#include "viewer/render.h"

namespace wedge::viewer {

namespace {

const char* const kChart = R"(set datafile separator ','
set key autotitle columnhead
set logscale xy
set grid
set format x '10^{%L}'
set xlabel 'frame time (ms, median; reference: CPU ray casting)'
set ylabel 'RMS error of the visible fraction against the truth'
set title 'Speed against accuracy (truth: the Embree reference at %TRUTH% samples)'
set offsets graph 0.05, graph 0.3, graph 0.2, graph 0.2
f = '%CSV%'
plot f u (strcol(2) eq 'gpu' ? $3 : 1/0):4 w p pt 7 ps 2 lc rgb '#1f77b4' t 'GPU methods', \
  f u (strcol(2) eq 'reference' ? $3 : 1/0):4 w lp pt 6 ps 1.5 lc rgb '#d62728' t 'reference, 1 to 256 samples', \
  f u 3:4:1 w labels left rotate by 30 offset 0.8,0.6 font ',8' noenhanced notitle
)";

std::string replaced(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

}  // namespace

nlohmann::json run_bench(const ShadowAsset& asset, const BenchOptions& options) {
  const GpuScene scene = upload_scene(asset);
  RenderOptions render;
  render.width = options.width;
  render.height = options.height;
  render.camera = options.camera;
  render.method = "reference";
  render.samples = options.truth_samples;
  const FrameResult truth = render_frame(asset, scene, render);
  const FloatImage truth_image = visibility_image(truth);
  struct Run {
    std::string label, kind;
    RenderOptions render;
  };
  std::vector<Run> runs;
  for (const char* method : {"hard", "wedge-thesis", "wedge-batched"}) {
    Run run{method, "gpu", render};
    run.render.method = method;
    run.render.frames = options.frames;
    runs.push_back(run);
  }
  {
    Run run{"wedge-batched solid", "gpu", render};
    run.render.method = "wedge-batched";
    run.render.frames = options.frames;
    run.render.coverage.kind = CoverageMode::Kind::solid_angle;
    runs.push_back(run);
  }
  std::vector<std::unique_ptr<CoverageTable>> tables;
  for (const auto& file : options.tables) {
    tables.push_back(std::make_unique<CoverageTable>(file));
    Run run{"wedge-batched table " + tables.back()->name(), "gpu", render};
    run.render.method = "wedge-batched";
    run.render.frames = options.frames;
    run.render.coverage = {CoverageMode::Kind::table, tables.back().get()};
    runs.push_back(run);
  }
  for (int samples : {1, 4, 16, 64, 256}) {
    Run run{"reference-" + std::to_string(samples), "reference", render};
    run.render.samples = samples;
    runs.push_back(run);
  }
  std::ostringstream csv;
  csv << "method,kind,frame_ms,rms,max,share_over_0.05,draw_calls,wedges\n";
  nlohmann::json report = nlohmann::json::array();
  for (const Run& run : runs) {
    const FrameResult frame = render_frame(asset, scene, run.render);
    const ErrorMetrics metrics = compare_visibility(frame, truth_image, asset.lights, "truth");
    const double milliseconds = spread_of(frame.frame_milliseconds).median;
    csv << run.label << ',' << run.kind << ',' << milliseconds << ',' << metrics.rms << ','
        << metrics.max << ',' << metrics.share_over_0_05 << ',' << frame.counters.draw_calls << ','
        << frame.counters.wedges << '\n';
    report.push_back({{"method", run.label},
                      {"frameMilliseconds", milliseconds},
                      {"rms", metrics.rms},
                      {"max", metrics.max},
                      {"shareOver0.05", metrics.share_over_0_05},
                      {"drawCalls", frame.counters.draw_calls},
                      {"wedges", frame.counters.wedges}});
  }
  const std::filesystem::path csv_file = options.output / "speed_vs_accuracy.csv";
  write_text_atomically(csv_file, csv.str());
  render_gnuplot(options.output / "speed_vs_accuracy.png",
                 replaced(replaced(kChart, "%CSV%", csv_file.string()), "%TRUTH%",
                          std::to_string(options.truth_samples)));
  return {{"truthSamples", options.truth_samples},
          {"width", options.width},
          {"height", options.height},
          {"runs", report}};
}

}  // namespace wedge::viewer
