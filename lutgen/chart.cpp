#include "lutgen/chart.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "core/atomic_file.h"
#include "core/progress.h"
#include "lutgen/compare.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/fused_coverage.h"
#include "lutgen/gnuplot.h"
#include "lutgen/verify.h"
#include "lutgen_charts.h"

namespace wedge {

namespace {

namespace fs = std::filesystem;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// The fastest of several timed runs of `body` over `count` items, in ns per item.
// Timing is a report here, never a test (benchmarks live in bench/).
template <typename Body>
double ns_per_item(size_t count, const Body& body) {
  double best = 1e300;
  for (int run = 0; run < 5; ++run) {
    const auto start = std::chrono::steady_clock::now();
    body();
    const auto stop = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() /
                              static_cast<double>(count));
  }
  return best;
}

// A chart's data and the variables its .gp script takes besides `csv`.
struct ChartData {
  std::string csv;
  std::vector<GnuplotVariable> variables;
};

// ---- error against bytes ----------------------------------------------------------------

ChartData error_vs_bytes(const ChartOptions& options, Progress& progress) {
  VerifyOptions verify;
  verify.random_points = options.verify_points;
  std::ostringstream csv;
  csv << "kind,param,light,n,bytes,max_error,rms_error,series\n";
  std::vector<std::string> series;
  const auto row = [&](const std::string& kind, const std::string& param, const std::string& light,
                       int n, const VerifyReport& report) {
    const std::string name = kind + "/" + param + (kind == "ama4d" ? "/" + light : "");
    if (std::find(series.begin(), series.end(), name) == series.end()) series.push_back(name);
    csv << kind << "," << param << "," << light << "," << n << "," << report.bytes << ","
        << number(report.max_error()) << "," << number(report.random.rms) << "," << name << "\n";
    progress.advance();
  };
  for (const std::string& name : sphere3d_parameterization_names()) {
    for (int n : {8, 12, 16, 24, 32, 48, 64}) {
      row("sphere3d", name, "disk", n,
          verify_sphere3d(
              bake_sphere3d(sphere3d_parameterization(name), {n, n, n}, PixelStorage::half),
              verify));
    }
  }
  std::vector<std::unique_ptr<LightShape>> shapes;
  shapes.push_back(make_light_shape("disk", nullptr));
  shapes.push_back(make_light_shape("rect", nullptr));
  if (options.texture) shapes.push_back(make_light_shape("textured", &*options.texture));
  for (const std::string& layout : ama4d_layout_names()) {
    for (const auto& shape : shapes) {
      for (int n : {4, 8, 12, 16, 24, 30, 32}) {
        row("ama4d", layout, shape->name(), n,
            verify_ama4d(bake_ama4d(*shape, n, PixelStorage::half, ama4d_layout(layout)), *shape,
                         verify));
      }
    }
  }
  return {csv.str(), {{"series", gnuplot_words(series)}}};
}

// ---- error against lookup cost ------------------------------------------------------------

ChartData error_vs_cost(const ChartOptions&, Progress& progress) {
  // Random edges in the light frame, as the common-plane method produces them.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.2, 1.2);
  const size_t count = 200000;
  std::vector<glm::dvec2> a(count), b(count);
  for (size_t i = 0; i < count; ++i) {
    a[i] = {unit(random), unit(random)};
    b[i] = {unit(random), unit(random)};
  }
  std::vector<std::pair<std::string, std::unique_ptr<EdgeTerm>>> terms;
  terms.emplace_back("analytic (float ALU)", make_alu_edge_term());
  const auto bake_into = [&](const std::string& label, AnyTable table) {
    terms.emplace_back(label, make_table_edge_term(std::move(table), label));
  };
  bake_into("3D table thesis 32^3",
            bake_sphere3d(sphere3d_parameterization("thesis"), {32, 32, 32}, PixelStorage::half));
  bake_into("3D table angle-sorted 32^3", bake_sphere3d(sphere3d_parameterization("angle-sorted"),
                                                        {32, 32, 32}, PixelStorage::half));
  bake_into("3D table angle-sorted 16^3", bake_sphere3d(sphere3d_parameterization("angle-sorted"),
                                                        {16, 16, 16}, PixelStorage::half));
  bake_into("4D table endpoints 32^4", bake_ama4d(DiskLight(), 32, PixelStorage::half));
  bake_into("4D table sector-triangle 8^4",
            bake_ama4d(DiskLight(), 8, PixelStorage::half, Ama4dLayout::sector_triangle));
  // Disk terms ignore the frame; any fragment's will do.
  const CommonPlaneFrame frame = *common_plane_frame({0, 0, 0}, {{0, 0, 4}, 0.5});
  const DiskLight disk;
  std::vector<double> exact(count);
  for (size_t i = 0; i < count; ++i) exact[i] = disk.edge_term(a[i], b[i]);
  std::ostringstream csv;
  csv << "method,ns_per_lookup,max_error,rms_error\n";
  for (const auto& entry : terms) {
    // Named, not a structured binding: clang 14 (make fuzz) cannot capture those.
    const auto& label = entry.first;
    const auto& term = *entry.second;
    std::vector<double> values(count);
    const double ns = ns_per_item(count, [&] {
      for (size_t i = 0; i < count; ++i) values[i] = term.evaluate(a[i], b[i], frame);
    });
    double max = 0, sum = 0;
    for (size_t i = 0; i < count; ++i) {
      const double e = std::abs(values[i] - exact[i]);
      max = std::max(max, e);
      sum += e * e;
    }
    csv << label << "," << number(ns) << "," << number(max) << ","
        << number(std::sqrt(sum / static_cast<double>(count))) << "\n";
    progress.advance();
  }
  ChartData data{csv.str(), {{"terms", std::to_string(terms.size())}}};
  for (size_t t = 0; t < terms.size(); ++t)
    data.variables.emplace_back("term" + std::to_string(t + 1), gnuplot_string(terms[t].first));
  return data;
}

// ---- method error against cost -----------------------------------------------------------

ChartData method_error_vs_cost(const ChartOptions& options, Progress& progress) {
  Scene scene;
  // docs/accuracy.md's square under the large light (R = 1.5), where the flat disk's
  // area measure and the cap's solid angle differ visibly.
  scene.light = {{0, 0, 4}, 1.5};
  scene.loops = {{{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}}};
  for (int i = 0; i < 49; ++i)
    for (int j = 0; j < 49; ++j) scene.receivers.emplace_back(-4 + i / 6.0, -4 + j / 6.0, 0);
  MethodSet set = build_method_set({});
  const auto add_table = [&](const std::string& label, AnyTable table) {
    set.terms.push_back(make_table_edge_term(std::move(table), label));
    set.methods.emplace_back(Projection::common_plane, *set.terms.back());
    set.methods.emplace_back(Projection::thesis, *set.terms.back());
  };
  add_table("sphere3d-thesis-32",
            bake_sphere3d(sphere3d_parameterization("thesis"), {32, 32, 32}, PixelStorage::half));
  add_table("sphere3d-angle-sorted-32", bake_sphere3d(sphere3d_parameterization("angle-sorted"),
                                                      {32, 32, 32}, PixelStorage::half));
  add_table("ama4d-endpoints-32", bake_ama4d(DiskLight(), 32, PixelStorage::half));
  add_table("ama4d-sector-triangle-8",
            bake_ama4d(DiskLight(), 8, PixelStorage::half, Ama4dLayout::sector_triangle));
  const CompareResult result = run_compare(scene, set.methods, options.strata);
  std::ostringstream csv;
  csv << "method,ns_per_point,penumbra_rms_error,penumbra_max_error,projection,term\n";
  std::vector<std::string> terms;  // the edge terms, in order
  for (size_t m = 0; m < set.methods.size(); ++m) {
    const std::string& name = result.errors[m].name;
    const std::string projection =
        set.methods[m].projection() == Projection::common_plane ? "common" : "thesis";
    // The exact union is its own series: its cost is the polygon union, not the term.
    const std::string term =
        set.methods[m].edge_term().name() +
        (set.methods[m].combination() == Combination::exact_union ? "-union" : "");
    if (std::find(terms.begin(), terms.end(), term) == terms.end()) terms.push_back(term);
    std::vector<double> values(scene.receivers.size());
    const double ns = ns_per_item(scene.receivers.size(), [&] {
      for (size_t i = 0; i < values.size(); ++i)
        values[i] = set.methods[m].visible_fraction(scene, scene.receivers[i]);
    });
    csv << name << "," << number(ns) << "," << number(result.errors[m].penumbra.rms) << ","
        << number(result.errors[m].penumbra.max) << "," << projection << "," << term << "\n";
    progress.advance();
  }
  return {csv.str(), {{"terms", gnuplot_words(terms)}}};
}

// ---- fused error against samples -----------------------------------------------------------

// The sample counts the fused chart shows.
constexpr int kFusedSampleCounts[] = {4, 8, 16, 32, 64, 128, 256};

ChartData fused_error_vs_samples(const ChartOptions& options, Progress& progress) {
  Scene scene;
  // data/scenes/two_squares.json: two overlapping squares whose penumbrae overlap under a
  // 1 m light, on a coarser grid.
  scene.light = {{0, 0, 4}, 1.0};
  scene.loops = {{{-1.5, -1, 2}, {0.3, -1, 2}, {0.3, 1, 2}, {-1.5, 1, 2}},
                 {{-0.3, -1, 2.5}, {1.5, -1, 2.5}, {1.5, 1, 2.5}, {-0.3, 1, 2.5}}};
  for (int i = 0; i < 41; ++i)
    for (int j = 0; j < 41; ++j) scene.receivers.emplace_back(-4 + i / 5.0, -4 + j / 5.0, 0);
  const auto exact_term = make_exact_edge_term();
  const std::vector<CoverageEstimator> references = {
      CoverageEstimator(Projection::common_plane, *exact_term),
      CoverageEstimator(Projection::common_plane, *exact_term, Combination::exact_union)};
  std::vector<ComparedMethod> methods;
  for (const CoverageEstimator& reference : references) {
    methods.push_back({reference.name(), [&reference](const Scene& s, glm::dvec3 p) {
                         return reference.visible_fraction(s, p);
                       }});
  }
  std::vector<std::shared_ptr<const FusedEstimator>> estimators;
  std::vector<const char*> rule_names;
  for (const auto& [rule, rule_name] : {std::pair(FusedRule::regression, "regression"),
                                        std::pair(FusedRule::control_variate, "control-variate"),
                                        std::pair(FusedRule::share, "share")}) {
    for (int samples : kFusedSampleCounts) {
      rule_names.push_back(rule_name);
      estimators.push_back(std::make_shared<const FusedEstimator>(scene, samples, rule));
      methods.push_back({"", [fused = estimators.back()](const Scene&, glm::dvec3 p) {
                           return fused->estimate(p).visible;
                         }});
    }
  }
  const CompareResult result = run_compare(scene, methods, options.strata);
  std::ostringstream csv;
  csv << "rule,samples,penumbra_rms_error,penumbra_max_error\n";
  for (size_t m = references.size(); m < methods.size(); ++m) {
    const FusedEstimator& fused = *estimators[m - references.size()];
    csv << rule_names[m - references.size()] << "," << fused.samples() << ","
        << number(result.errors[m].penumbra.rms) << "," << number(result.errors[m].penumbra.max)
        << "\n";
  }
  progress.advance(12);
  return {csv.str(),
          {{"additive_rms", number(result.errors[0].penumbra.rms)},
           {"union_rms", number(result.errors[1].penumbra.rms)}}};
}

}  // namespace

nlohmann::json write_charts(const ChartOptions& options) {
  Progress progress("chart", 3 * 7 + 2 * 3 * 7 + 6 + 12 + 12);
  nlohmann::json index = nlohmann::json::array();
  const struct {
    const char* stem;
    ChartData (*make)(const ChartOptions&, Progress&);
    std::string_view script;
  } charts[] = {{"error_vs_bytes", error_vs_bytes, charts::error_vs_bytes},
                {"error_vs_cost", error_vs_cost, charts::error_vs_cost},
                {"method_error_vs_cost", method_error_vs_cost, charts::method_error_vs_cost},
                {"fused_error_vs_samples", fused_error_vs_samples, charts::fused_error_vs_samples}};
  for (const auto& chart : charts) {
    const fs::path csv = options.output / (std::string(chart.stem) + ".csv");
    const fs::path png = options.output / (std::string(chart.stem) + ".png");
    ChartData data = chart.make(options, progress);
    write_text_atomically(csv, data.csv);
    data.variables.emplace_back("csv", gnuplot_string(readable_path(csv).string()));
    render_gnuplot(png, chart.script, data.variables);
    index.push_back({{"chart", chart.stem}, {"csv", csv.string()}, {"png", png.string()}});
  }
  return index;
}

}  // namespace wedge
