// libFuzzer target for `lutgen compare`'s scene reader (docs/scenes.md section 7): any
// byte string must either parse to a scene or raise InputError. A parsed scene is one
// the comparison can run on: a positive finite sphere light or a finite rectangle with
// unit orthogonal axes and positive half sizes, loops of at least three finite
// points, finite mesh triangles and at least one finite receiver. Mesh files resolve
// against the bundled scenes' folder, so "../meshes/cube.obj" in a seed stays reachable.
// Built by `make fuzz`; replayed over a generated corpus in every `make test`.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/geometric.hpp>
#include <string>

#include "core/errors.h"
#include "fuzz/fuzz_check.h"
#include "lutgen/scene.h"

namespace {

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const wedge::Scene scene = wedge::parse_scene(text, "fuzz.json", WEDGE_FUZZ_SCENE_DIR);
    if (const auto& planar = scene.planar_light) {
      FUZZ_CHECK(finite(planar->center) && finite(planar->u) && finite(planar->v));
      FUZZ_CHECK(std::abs(glm::length(planar->u) - 1) <= 1e-6 &&
                 std::abs(glm::length(planar->v) - 1) <= 1e-6 &&
                 std::abs(glm::dot(planar->u, planar->v)) <= 1e-6);
      FUZZ_CHECK(planar->half_size.x > 0 && planar->half_size.y > 0 &&
                 std::isfinite(planar->half_size.x) && std::isfinite(planar->half_size.y));
      FUZZ_CHECK(!planar->texture || !planar->texture->texels.empty());
    } else {
      FUZZ_CHECK(finite(scene.light.center) && std::isfinite(scene.light.radius) &&
                 scene.light.radius > 0);
    }
    FUZZ_CHECK(!scene.loops.empty() || !scene.mesh_triangles.empty());
    for (const wedge::Loop3& loop : scene.loops) {
      FUZZ_CHECK(loop.size() >= 3);
      for (const glm::dvec3& p : loop) FUZZ_CHECK(finite(p));
    }
    for (const wedge::Triangle& t : scene.mesh_triangles)
      FUZZ_CHECK(finite(t.a) && finite(t.b) && finite(t.c));
    FUZZ_CHECK(!scene.receivers.empty());
    for (const glm::dvec3& p : scene.receivers) FUZZ_CHECK(finite(p));
  } catch (const wedge::InputError&) {
  }
  return 0;
}
