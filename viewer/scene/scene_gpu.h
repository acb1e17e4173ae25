// The asset on the GPU: flat-shaded render geometry of every caster and receiver, and
// each caster's degenerate-quad shadow mesh (thesis 3.3.3) with its face normals.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "formats/shadow_asset.h"
#include "meshprep/scene_tree.h"
#include "viewer/geometry/penumbra_wedges.h"
#include "viewer/gl/program.h"
#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {

/// A vertex array with its buffers, drawn with glDrawArrays or glDrawElements.
struct GpuMesh {
  GLuint vertex_array = 0;
  Buffer positions, normals, indices;
  GLsizei count = 0;  ///< vertices (arrays) or indices (elements)
  bool indexed = false;
  GpuMesh() = default;
  GpuMesh(GpuMesh&& other) noexcept;
  GpuMesh& operator=(GpuMesh&&) = delete;
  ~GpuMesh();
  /// Issues one draw call.
  void draw() const;
};

/// Everything the methods draw.
struct GpuScene {
  const ShadowAsset* asset = nullptr;  ///< what was uploaded; must outlive the scene
  GpuMesh geometry;                    ///< all triangles, unindexed, with face normals
  /// Every caster's shadow mesh in one vertex array, so any subset of them is one
  /// multi-draw (a constant number of draw calls per light, whatever the caster count).
  GpuMesh shadow_volumes;
  /// Per asset mesh: its indices in `shadow_volumes`, from `first_index` on, `index_count`
  /// of them, over vertices from `base_vertex` on.
  struct ShadowRange {
    size_t first_index = 0;
    GLsizei index_count = 0;
    GLint base_vertex = 0;
  };
  std::vector<ShadowRange> shadow_ranges;
  size_t shadow_triangles = 0;

  /// Draws the shadow meshes of `meshes` in one glMultiDrawElementsBaseVertex call;
  /// returns their triangle count.
  size_t draw_shadow_meshes(const std::vector<std::uint32_t>& meshes) const;
  Aabb bounds;  ///< of every caster and receiver
  /// The asset's scene tree (thesis 5.3), built once at upload for the culling queries.
  std::unique_ptr<meshprep::SceneTree> tree;
  /// Per light: a textured rectangle's own coverage (own_coverage_of: its exact texels, or
  /// for a large texture its sector-triangle table) for its "analytic" E; null for every
  /// other light.
  std::vector<std::unique_ptr<CoverageTable>> light_tables;

  /// How far shadow volumes are extruded from `light`: past everything in the scene, so
  /// the light-intensity buffer holds the geometric visible fraction everywhere. (A
  /// light's range only decides where it shines; the metrics skip pixels out of range.)
  double extrusion_length(const AssetLight& light) const;
  /// What the wedges of `light` must reach: the extrusion length and the scene's bounds,
  /// grown by a millimetre-scale margin so surfaces on the box stay inside.
  WedgeReach wedge_reach(const AssetLight& light) const;
  /// The wedges of light `light_index` for the meshes in `casters`, with their loops, built
  /// to this scene's wedge_reach().
  LightWedges wedges_of(std::uint32_t light_index, const std::vector<std::uint32_t>& casters) const;
};

/// Uploads `asset`. Needs a current GL context.
GpuScene upload_scene(const ShadowAsset& asset);

}  // namespace wedge::viewer
