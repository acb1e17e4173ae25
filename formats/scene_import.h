// Scene import for meshprep: every model format the pipeline accepts, read through the
// library made for it (OpenMesh for OBJ/PLY/OFF/STL, tinygltf for glTF 2.0, Draco for .drc
// and KHR_draco_mesh_compression), flattened into world-space caster meshes and lights.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "light_shape.h"
#include "mesh_import.h"

namespace wedge {

/// One object of an imported scene, in world space (metres).
struct ImportedMesh {
  /// The node's name (glTF) or the file's stem; unique within the scene ("#1" is added
  /// to a repeated name, e.g. to a node's receiver part).
  std::string name;
  /// Welded triangles of the node's primitives of this kind (casting or not).
  TriangleMesh mesh;
  /// False for a receiver: primitives whose `extras.castShadows` is false (or 0) on the
  /// node, on any node above it, on its mesh or on the primitive itself; false at any of
  /// them wins. Receivers are drawn but cast no shadow.
  bool casts_shadows = true;
};

/// A KHR_lights_punctual point light, or a node's `extras.wedgeLight` (docs/scenes.md
/// section 9), placed by its node's world transform.
struct ImportedLight {
  std::string name;
  /// A sphere, or a rectangle for a planar light.
  AssetLightShape shape = AssetLightShape::sphere;
  /// The sphere's centre, or the rectangle's.
  std::array<double, 3> position{};
  /// Sphere radius in metres: the node's `extras.radius`, else the light's, else
  /// ImportOptions::default_light_radius (with a warning). For a rectangle, the radius of
  /// its bounding sphere, |half_size|.
  double radius = 0;
  /// Where the radius came from: "node extras.radius", "light extras.radius",
  /// "--light-radius", "--light", "extras.wedgeLight" or "extras.wedgeLight.size".
  std::string radius_source;
  /// rect: the images of the node's local X and Y, normalized; it emits towards
  /// -(axis_u x axis_v), the image of local -Z.
  std::array<double, 3> axis_u{1, 0, 0}, axis_v{0, 1, 0};
  /// rect: half the world-space width and height, metres.
  std::array<double, 2> half_size{};
  /// rect: the emission texture (a PNG inside the glTF's folder); empty for a uniform one.
  std::filesystem::path texture;
  /// Range in metres; 0 means unlimited, as in KHR_lights_punctual.
  double range = 0;
};

/// Everything one input file contributes to the asset.
struct ImportedScene {
  std::vector<ImportedMesh> meshes;
  std::vector<ImportedLight> lights;
  /// Parts of the file that were skipped (non-triangle primitives, non-point lights),
  /// extras that were not understood, and lights that fell back to the default radius.
  std::vector<std::string> warnings;
};

/// Limits and defaults of an import.
struct ImportOptions {
  /// Radius of a light that has no `extras.radius`, in metres.
  double default_light_radius = 0.1;
  /// Inputs with more triangles than this are refused before their data is read.
  size_t max_triangles = 20'000'000;
  /// Drop corrupt elements (non-finite coordinates, indices past the vertices, faces or
  /// vertices a header declares but the file lacks) with a warning that counts them,
  /// instead of refusing the file (`--lenient`).
  bool lenient = false;
};

/// Reads `file` by its extension: .obj .ply .off .stl .gltf .glb .drc. Throws InputError
/// naming the file and the problem for anything unreadable, inconsistent or over the limits.
ImportedScene import_scene(const std::filesystem::path& file, const ImportOptions& options);

/// Bytes of working memory that repairing and baking `triangles` input triangles needs,
/// an upper estimate used in refusals.
size_t estimated_memory_bytes(size_t triangles);

}  // namespace wedge
