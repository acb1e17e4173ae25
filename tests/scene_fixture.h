// Small glTF scenes built by meshprep with its defaults, for the GL tests that need real
// assets: parts over a ground that receives, under sphere lights given as `--light` gives
// them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gltf_fixture.h"
#include "meshprep/scene_build.h"
#include "scratch_folder.h"

namespace wedge::testing {

/// A ground quad from (x0, z0) to (x1, z1) at height `y`, facing up, that casts nothing
/// (castShadows false).
inline GltfPart ground_part(double x0, double z0, double x1, double z1, double y = 0) {
  TriangleMesh ground;
  ground.positions = {{x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}};
  ground.triangles = {{0, 2, 1}, {0, 3, 2}};
  return {"ground", ground, R"(,"extras":{"castShadows":false})"};
}

/// A static sphere light, as `meshprep build --light` adds one.
inline ImportedLight sphere_light_at(const std::string& name, std::array<double, 3> position,
                                     double radius) {
  ImportedLight light;
  light.name = name;
  light.position = position;
  light.radius = radius;
  light.radius_source = "--light";
  return light;
}

/// `parts` written as `name`.gltf into the scratch folder `folder` and built by meshprep
/// with its defaults and `lights`.
inline ShadowAsset build_parts(const std::string& folder, const std::string& name,
                               const std::vector<GltfPart>& parts,
                               const std::vector<ImportedLight>& lights) {
  const auto file = scratch_folder(folder) / (name + ".gltf");
  write_gltf_parts(file, parts);
  meshprep::BuildOptions options;
  options.lights = lights;
  meshprep::SceneReport report;
  return meshprep::build_scene(file, options, report);
}

}  // namespace wedge::testing
