#include "meshprep/light_placement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>

#include "meshprep/detail/solid_orientation.h"
#include "meshprep/scene_build.h"

namespace wedge::meshprep {

namespace {

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g m", value);
  return text;
}

std::string point(const std::array<double, 3>& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", p[0], p[1], p[2]);
  return text;
}

}  // namespace

std::vector<std::string> light_placement_warnings(const ShadowAsset& asset,
                                                  const std::string& source) {
  std::vector<std::string> warnings;
  Aabb box;
  for (const AssetMesh& mesh : asset.meshes) box.add(render_bounds(mesh));
  if (asset.lights.empty() || box.empty()) return warnings;

  // Each caster widened once, for the first light in its box.
  std::vector<std::optional<TriangleMesh>> solids(asset.meshes.size());
  for (const AssetLight& light : asset.lights) {
    Aabb at;
    at.add(light.position);
    for (size_t m = 0; m < asset.meshes.size(); ++m) {
      const AssetMesh& mesh = asset.meshes[m];
      if (!mesh.closed || !mesh.bounds.contains(at)) continue;
      if (!solids[m]) solids[m] = stored_mesh(mesh);
      std::vector<std::uint32_t> faces(solids[m]->triangles.size());
      std::iota(faces.begin(), faces.end(), 0u);
      if (winding_number(*solids[m], faces, light.position) > 0.5)
        warnings.push_back(source + ": light '" + light.name + "' at " + point(light.position) +
                           " lies inside caster '" + mesh.name +
                           "', so it lights nothing outside it (is the light misplaced, or the "
                           "model not in metres?)");
    }
  }

  const double size =
      std::hypot(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]);
  // Each light's distance from the casters' box (0 inside it).
  double nearest = INFINITY, farthest = 0;
  for (const AssetLight& light : asset.lights) {
    double gap[3];
    for (int a = 0; a < 3; ++a)
      gap[a] = std::max({box.min[a] - light.position[a], 0.0, light.position[a] - box.max[a]});
    const double d = std::hypot(gap[0], gap[1], gap[2]);
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  if (size > kUnitsRatio * farthest && size > kLargeScene)
    warnings.push_back(source + ": the casters span " + metres(size) +
                       " but every light lies within " + metres(farthest) +
                       " of them; glTF's unit is the metre, so if the model is in "
                       "millimetres or centimetres, scale it to metres before the build");
  else if (size * kUnitsRatio * kUnitsRatio < nearest)
    warnings.push_back(source + ": the casters span only " + metres(size) +
                       " while the nearest light is " + metres(nearest) +
                       " from them; their penumbrae will be too small to see (are the model's "
                       "units, or the lights', other than metres?)");
  return warnings;
}

}  // namespace wedge::meshprep
