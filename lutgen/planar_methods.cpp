#include "lutgen/planar_methods.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <memory>

#include "core/errors.h"
#include "core/sha256.h"
#include "lutgen/loop_coverage.h"

namespace wedge {

namespace {

// As for sphere-light tables (methods.cpp): a shader cannot take one-sided limits, so a
// table method moves O off exact ties by (delta, delta^2) in the square frame, which
// changes the covered fraction by at most about 2 delta.
constexpr double kTieBreakDelta = 1.0 / (1 << 12);
const glm::dvec2 kTieBreakOffset(kTieBreakDelta, kTieBreakDelta* kTieBreakDelta);

using PlanarEdgeTerm = std::function<double(glm::dvec2 a, glm::dvec2 b)>;

// 1 - clamp(sum of loop coverages, 0, 1) over the scene's loops and the faces of its
// meshes turned towards the receiver, as the sphere-light methods sum them.
double planar_visible_fraction(const Scene& scene, glm::dvec3 receiver, const PlanarEdgeTerm& term,
                               bool tie_break) {
  const PlanarLight& light = *scene.planar_light;
  if (!light.lights(receiver)) return 0.0;
  double coverage = 0;
  const auto add_loop = [&](const Loop3& loop) {
    Polygon2 projected = project_to_light_plane(light, receiver, loop);
    if (projected.size() < 3) return;
    if (tie_break) {
      for (glm::dvec2& vertex : projected) vertex -= kTieBreakOffset;
    }
    coverage +=
        loop_coverage(projected, [&](size_t, glm::dvec2 a, glm::dvec2 b) { return term(a, b); });
  };
  for (const Loop3& loop : scene.loops) add_loop(loop);
  for (const Triangle& t : scene.mesh_triangles) {
    if (glm::dot(glm::cross(t.b - t.a, t.c - t.a), receiver - t.a) > 0) add_loop({t.a, t.b, t.c});
  }
  return 1.0 - std::clamp(coverage, 0.0, 1.0);
}

ComparedMethod method(const std::string& term_name, PlanarEdgeTerm term, bool tie_break) {
  return {"common-" + term_name,
          [term = std::move(term), tie_break](const Scene& scene, glm::dvec3 receiver) {
            return planar_visible_fraction(scene, receiver, term, tie_break);
          }};
}

std::shared_ptr<const LoadedTable> matching_table(const PlanarLight& light,
                                                  const std::filesystem::path& file) {
  auto loaded = std::make_shared<LoadedTable>(load_table(file));
  const auto* ama = std::get_if<Ama4dTable>(&loaded->table);
  if (!ama) {
    throw InputError(file.string() + ": attribute wedge.kind: a " + light.shape_name() +
                     " light needs an ama4d table, found " + loaded->image.attributes.kind);
  }
  if (ama->light != light.shape_name()) {
    throw InputError(file.string() + ": attribute wedge.light: the table is for a '" + ama->light +
                     "' light, the scene's light is '" + light.shape_name() + "'");
  }
  if (light.texture) {
    const std::string sha = sha256_of_file(light.texture_file);
    if (sha != ama->texture_sha256) {
      throw InputError(file.string() +
                       ": attribute wedge.textureSha256: the table was baked "
                       "from texture " +
                       ama->texture_sha256 + ", the scene's " + light.texture_file + " is " + sha);
    }
  }
  return loaded;
}

}  // namespace

std::vector<ComparedMethod> build_planar_methods(const PlanarLight& light,
                                                 const std::vector<std::filesystem::path>& tables) {
  std::vector<ComparedMethod> methods;
  std::shared_ptr<const LightShape> shape = light.shape();
  methods.push_back(method(
      "exact", [shape](glm::dvec2 a, glm::dvec2 b) { return perturbed_edge_term(*shape, a, b); },
      false));
  for (const std::filesystem::path& file : tables) {
    const std::shared_ptr<const LoadedTable> loaded = matching_table(light, file);
    methods.push_back(method(
        file.stem().string(),
        [loaded](glm::dvec2 a, glm::dvec2 b) {
          if (a == b || !clip_edge_to_square(a, b)) return 0.0;
          return std::get<Ama4dTable>(loaded->table).lookup(a, b);
        },
        true));
  }
  return methods;
}

}  // namespace wedge
