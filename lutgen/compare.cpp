#include "lutgen/compare.h"

#include <tbb/parallel_for.h>

#include <cstdio>
#include <sstream>

#include "core/progress.h"
#include "lutgen/fused_coverage.h"

namespace wedge {

namespace {

std::string describe_point(glm::dvec3 p) {
  char text[100];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", p.x, p.y, p.z);
  return text;
}

bool in_penumbra(double visible) { return visible > 0.001 && visible < 0.999; }

ErrorStats errors_over(const CompareResult& result, const std::vector<double>& values,
                       const std::vector<size_t>& indices) {
  return measure_errors(
      indices.size(),
      [&](size_t i) {
        return ProbeResult{values[indices[i]], result.truth[indices[i]].visible};
      },
      [&](size_t i) { return describe_point(result.points[indices[i]]); });
}

}  // namespace

MethodSet build_method_set(const std::vector<std::filesystem::path>& table_files) {
  MethodSet set;
  set.terms.push_back(make_exact_edge_term());
  set.terms.push_back(make_alu_edge_term());
  set.terms.push_back(make_solid_angle_edge_term());
  set.terms.push_back(make_solid_angle_alu_edge_term());
  for (const std::filesystem::path& file : table_files) {
    set.terms.push_back(make_table_edge_term(load_table(file), file.stem().string()));
  }
  for (const auto& term : set.terms) {
    set.methods.emplace_back(Projection::common_plane, *term);
    set.methods.emplace_back(Projection::thesis, *term);
  }
  // Occluder fusion: the exact union of the projected loops, with the exact term.
  set.methods.emplace_back(Projection::common_plane, *set.terms.front(), Combination::exact_union);
  return set;
}

namespace {

std::vector<ComparedMethod> compared(const std::vector<CoverageEstimator>& methods) {
  std::vector<ComparedMethod> result;
  for (const CoverageEstimator& method : methods) {
    result.push_back({method.name(), [&method](const Scene& s, glm::dvec3 receiver) {
                        return method.visible_fraction(s, receiver);
                      }});
  }
  return result;
}

}  // namespace

void add_fused_method(std::vector<ComparedMethod>& methods, const Scene& scene, int fused_samples) {
  auto fused = std::make_shared<const FusedEstimator>(scene, fused_samples);
  methods.push_back({fused->name(), [fused](const Scene&, glm::dvec3 receiver) {
                       return fused->estimate(receiver).visible;
                     }});
}

std::vector<ComparedMethod> sphere_light_methods(const Scene& scene, const MethodSet& set,
                                                 int fused_samples) {
  std::vector<ComparedMethod> result = compared(set.methods);
  add_fused_method(result, scene, fused_samples);
  return result;
}

CompareResult run_compare(const Scene& scene, const std::vector<CoverageEstimator>& methods,
                          int strata) {
  return run_compare(scene, compared(methods), strata);
}

CompareResult run_compare(const Scene& scene, const std::vector<ComparedMethod>& methods,
                          int strata) {
  CompareResult result;
  result.points = scene.receivers;
  result.samples_per_point = strata * strata;
  const size_t n = result.points.size();
  std::vector<Triangle> occluders = scene.mesh_triangles;
  for (const Loop3& loop : scene.loops) {
    const std::vector<Triangle> triangles = triangulate_polygon(loop);
    occluders.insert(occluders.end(), triangles.begin(), triangles.end());
  }
  result.truth.resize(n);
  result.values.assign(methods.size(), std::vector<double>(n));
  for (const ComparedMethod& method : methods) result.method_names.push_back(method.name);
  const std::optional<PlanarLightSampler> sampler =
      scene.planar_light ? std::optional<PlanarLightSampler>(*scene.planar_light) : std::nullopt;
  Progress progress("compare", n);
  tbb::parallel_for(size_t(0), n, [&](size_t i) {
    // Seed per point, so the jitter is the same whatever the thread count.
    const std::uint64_t seed = 0x9E3779B97F4A7C15ull * (i + 1);
    result.truth[i] =
        scene.planar_light
            ? planar_ground_truth(result.points[i], *scene.planar_light, *sampler, occluders,
                                  strata, seed)
            : ground_truth_visibility(result.points[i], scene.light, occluders, strata, seed);
    for (size_t m = 0; m < methods.size(); ++m) {
      result.values[m][i] = methods[m].visible_fraction(scene, result.points[i]);
    }
    progress.advance();
  });
  std::vector<size_t> all(n), penumbra;
  double stderr_sum = 0;
  for (size_t i = 0; i < n; ++i) {
    all[i] = i;
    if (in_penumbra(result.truth[i].visible)) {
      penumbra.push_back(i);
      stderr_sum += result.truth[i].standard_error;
    }
  }
  result.penumbra_points = penumbra.size();
  result.mean_truth_stderr =
      penumbra.empty() ? 0.0 : stderr_sum / static_cast<double>(penumbra.size());
  for (size_t m = 0; m < methods.size(); ++m) {
    result.errors.push_back({result.method_names[m], errors_over(result, result.values[m], all),
                             errors_over(result, result.values[m], penumbra)});
  }
  return result;
}

std::string CompareResult::csv() const {
  std::ostringstream out;
  out << "x,y,z,truth,truth_stderr";
  for (const std::string& name : method_names) out << "," << name;
  out << "\n";
  char cell[96];
  for (size_t i = 0; i < points.size(); ++i) {
    std::snprintf(cell, sizeof cell, "%.9g,%.9g,%.9g", points[i].x, points[i].y, points[i].z);
    out << cell;
    std::snprintf(cell, sizeof cell, ",%.9g,%.9g", truth[i].visible, truth[i].standard_error);
    out << cell;
    for (const auto& column : values) {
      std::snprintf(cell, sizeof cell, ",%.9g", column[i]);
      out << cell;
    }
    out << "\n";
  }
  return out.str();
}

nlohmann::json CompareResult::to_json() const {
  nlohmann::json methods = nlohmann::json::array();
  for (const MethodErrors& e : errors) {
    methods.push_back(
        {{"name", e.name}, {"all", e.all.to_json()}, {"penumbra", e.penumbra.to_json()}});
  }
  return {{"points", points.size()},
          {"penumbraPoints", penumbra_points},
          {"samplesPerPoint", samples_per_point},
          {"meanTruthStderr", mean_truth_stderr},
          {"methods", methods}};
}

std::string CompareResult::to_text() const {
  std::ostringstream out;
  char line[300];
  std::snprintf(
      line, sizeof line,
      "%zu points, %zu in penumbra; truth: %d light samples per point, mean stderr %.2e\n",
      points.size(), penumbra_points, samples_per_point, mean_truth_stderr);
  out << line;
  std::snprintf(line, sizeof line, "%-34s %12s %12s %12s %12s  %s\n", "method", "rms(penum.)",
                "max(penum.)", "rms(all)", "max(all)", "worst at");
  out << line;
  for (const MethodErrors& e : errors) {
    std::snprintf(line, sizeof line, "%-34s %12.3e %12.3e %12.3e %12.3e  %s\n", e.name.c_str(),
                  e.penumbra.rms, e.penumbra.max, e.all.rms, e.all.max, e.all.worst_at.c_str());
    out << line;
  }
  return out.str();
}

}  // namespace wedge
