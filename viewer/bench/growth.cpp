// `wedgeview bench`'s second chart: frame time against wedge count as the scene grows,
// after thesis 4.5, which measured the original algorithm against the per-loop one on
// scenes of 4 to 756 wedges. Here the scene grows by prefixes of its casters.
#include <algorithm>
#include <sstream>

#include "core/atomic_file.h"
#include "lutgen/gnuplot.h"
#include "viewer/bench/bench.h"
#include "viewer/frame/metrics.h"
#include "viewer/methods/method_registry.h"
#include "viewer/render.h"
#include "viewer_charts.h"

namespace wedge::viewer {

namespace {

// The asset with only its first `count` casters (and their loop tables); receivers and
// lights as they are.
ShadowAsset with_first_casters(const ShadowAsset& asset, size_t count) {
  ShadowAsset part = asset;
  part.meshes.resize(count);
  part.loops.clear();
  for (const AssetLoops& table : asset.loops)
    if (table.mesh < count) part.loops.push_back(table);
  return part;
}

}  // namespace

std::vector<GrowthRow> run_growth_bench(const ShadowAsset& asset, const BenchOptions& options,
                                        const ShadowAsset* lod) {
  std::vector<size_t> sizes;
  for (size_t count = 1; count < asset.meshes.size(); count *= 2) sizes.push_back(count);
  if (!asset.meshes.empty()) sizes.push_back(asset.meshes.size());
  std::vector<std::string> methods;  // every GPU method
  for (const MethodEntry& entry : shadow_methods())
    if (entry.family != MethodFamily::ray_traced) methods.emplace_back(entry.name);
  std::vector<std::vector<GrowthRow>> rows(methods.size());
  const auto measure = [&](const ShadowAsset& whole, size_t count, const std::string& method) {
    const ShadowAsset part = with_first_casters(whole, count);
    const GpuScene scene = upload_scene(part);
    RenderOptions render;
    render.width = options.width;
    render.height = options.height;
    render.camera = options.camera;
    render.method = &find_method(method);
    render.frames = options.frames;
    const FrameResult frame = render_frame(part, scene, render);
    return GrowthRow{method,
                     count,
                     frame.counters.wedges,
                     frame.counters.draw_calls,
                     spread_of(frame.frame_milliseconds).median,
                     spread_of(frame.shadow_milliseconds).median};
  };
  // One frame of each method first, unmeasured: a method's first frame in a process pays
  // for compiling its shaders (llvmpipe compiles each variant at its first draw and keeps
  // it), which would count against whichever series ran first.
  if (!sizes.empty())
    for (const std::string& method : methods) measure(asset, sizes.front(), method);
  for (size_t count : sizes)
    for (size_t m = 0; m < methods.size(); ++m)
      rows[m].push_back(measure(asset, count, methods[m]));
  // With LOD, every penumbra-wedge method again on the LOD asset's prefixes.
  const size_t plain_methods = methods.size();
  if (lod) {
    for (size_t m = 0; m < plain_methods; ++m) {
      if (find_method(methods[m]).family != MethodFamily::penumbra_wedges) continue;
      rows.emplace_back();
      for (size_t count : sizes) {
        rows.back().push_back(measure(*lod, std::min(count, lod->meshes.size()), methods[m]));
        rows.back().back().method = lod_series(methods[m]);
      }
      methods.push_back(lod_series(methods[m]));
    }
  }
  // Every method's x is its asset's silhouette wedge count, wedge-batched's (hard draws
  // none, wedge-fused draws the potential silhouettes' too).
  const auto row_of = [&](const std::string& name) {
    return size_t(std::find(methods.begin(), methods.end(), name) - methods.begin());
  };
  const std::string target(bench_target_method().name);
  for (size_t m = 0; m < methods.size(); ++m) {
    const size_t counted = row_of(m < plain_methods ? target : lod_series(target));
    if (m == counted) continue;
    for (size_t i = 0; i < rows[m].size(); ++i) rows[m][i].wedges = rows[counted][i].wedges;
  }
  // One block per method, so the chart's lines join only that method's points.
  std::ostringstream csv;
  csv << "casters,wedges,method,frame_ms,draw_calls,shadow_ms\n";
  std::vector<GrowthRow> report;
  for (const std::vector<GrowthRow>& series : rows) {
    for (const GrowthRow& row : series) {
      csv << row.casters << ',' << row.wedges << ',' << row.method << ',' << row.frame_ms << ','
          << row.draw_calls << ',' << row.shadow_pass_ms << '\n';
      report.push_back(row);
    }
  }
  const std::filesystem::path csv_file = options.output / "frame_time_vs_wedges.csv";
  write_text_atomically(csv_file, csv.str());
  // Each series' colour is its method's, LOD off or on.
  std::vector<std::string> bases;
  for (const std::string& method : methods) {
    size_t base = 0;
    while (base < plain_methods && lod_series(methods[base]) != method && methods[base] != method)
      ++base;
    bases.push_back(std::to_string(base + 1));
  }
  render_gnuplot(options.output / "frame_time_vs_wedges.png", charts::frame_time_vs_wedges,
                 {{"csv", gnuplot_string(readable_path(csv_file).string())},
                  {"methods", gnuplot_words(methods)},
                  {"bases", gnuplot_words(bases)}});
  return report;
}

ShadowLodSummary shadow_lod_summary(const std::vector<GrowthRow>& growth) {
  // Each series' rows go up in casters, so the last row of a method is the whole scene.
  const auto compare = [&growth](std::string_view method) {
    LodComparison lod{std::string(method), {}, {}};
    for (const GrowthRow& row : growth) {
      if (row.method == method) lod.off = row;
      if (row.method == lod_series(method)) lod.on = row;
    }
    return lod;
  };
  ShadowLodSummary summary{compare(bench_target_method().name), {}};
  for (const MethodEntry& entry : shadow_methods())
    if (entry.family == MethodFamily::penumbra_wedges)
      summary.methods.push_back(compare(entry.name));
  return summary;
}

}  // namespace wedge::viewer
