// The shadow asset: one glTF 2.0 binary (.glb) per scene, whose casters are ordinary
// primitives (their welded meshes, or, in version 3, their shadow meshes with
// _FACE_NORMAL) and whose adjacency, silhouette loops, scene tree and bounds live in
// buffer views described by the WEDGE_shadow_asset extension.
// The format is specified, with its version history, in formats/WEDGE_shadow_asset.md.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aabb.h"
#include "light_shape.h"

namespace wedge {

/// The newest version of the WEDGE_shadow_asset extension, which this code writes unless
/// told to store the shadow meshes (ShadowMeshLayout::stored writes version 3). Readers
/// also read kOldestShadowAssetVersion and every version between.
inline constexpr int kShadowAssetVersion = 4;
/// The version ShadowMeshLayout::stored writes: the newest that stores shadow meshes.
inline constexpr int kStoredShadowMeshAssetVersion = 3;
/// The oldest version readers still read (version 1: sphere lights only).
inline constexpr int kOldestShadowAssetVersion = 1;

/// Marks a missing face on an edge of an open mesh (written only with --allow-open).
inline constexpr std::uint32_t kNoFace = 0xffffffffu;

/// One undirected edge: its welded vertices (v0 < v1), the faces on either side, and
/// whether f0 runs v0 -> v1 (true) or v1 -> v0 (false). In a consistently oriented
/// closed mesh f1 runs the other way.
struct EdgeRecord {
  std::uint32_t v0 = 0, v1 = 0, f0 = 0, f1 = 0;
  bool f0_forward = true;
  bool operator==(const EdgeRecord&) const = default;
};

/// The vertex-shader shadow mesh of thesis 3.3.3 and 6.5: every triangle with its own
/// three vertices carrying its face normal, then two zero-area triangles per edge.
struct ShadowMeshData {
  std::vector<std::array<float, 3>> positions;     ///< 3t: corner k of face f at 3f + k
  std::vector<std::array<float, 3>> face_normals;  ///< the same 3t vertices
  std::vector<std::uint32_t> indices;              ///< t caps, then 2 triangles per edge
  bool operator==(const ShadowMeshData&) const = default;
};

/// A caster whose tables are those of a shadow proxy (`meshprep build --shadow-lod`,
/// version 3): the full-detail mesh it is drawn with, and the tolerance the proxy kept.
struct AssetShadowLod {
  std::vector<std::array<float, 3>> render_positions;          ///< welded vertices
  std::vector<std::array<std::uint32_t, 3>> render_triangles;  ///< outward, counter-clockwise
  /// The proxy's tolerance, metres, over the render mesh's vertices (equal for a fixed one).
  double min_tolerance = 0, max_tolerance = 0;
  bool operator==(const AssetShadowLod&) const = default;
};

/// A caster and all of its tables.
struct AssetMesh {
  std::string name;
  bool closed = true;                           ///< false only for meshes written with --allow-open
  std::vector<std::array<float, 3>> positions;  ///< welded vertices
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< over the welded vertices
  std::vector<EdgeRecord> edges;
  std::vector<std::array<std::uint32_t, 3>> face_edges;  ///< edge of corners (k, k + 1)
  ShadowMeshData shadow;
  Aabb bounds;
  std::uint32_t tree_node = 0;  ///< the scene-tree node that holds the mesh
  /// The quantization step of `shadow.positions` when they were stored with Draco: each
  /// lies within half a step of the exact `positions` it copies (coincident copies stay
  /// coincident). 0 when stored exactly. Set by the reader.
  double shadow_position_step = 0;
  /// Set when `positions` and `triangles` (and every table from them) are a shadow proxy
  /// inside the render mesh; unset when the caster is its own shadow mesh.
  std::optional<AssetShadowLod> lod;
  bool operator==(const AssetMesh&) const = default;
};

/// The vertices a caster is drawn and ray traced with: its render mesh's.
inline const std::vector<std::array<float, 3>>& render_positions(const AssetMesh& mesh) {
  return mesh.lod ? mesh.lod->render_positions : mesh.positions;
}
/// The triangles a caster is drawn and ray traced with, over render_positions.
inline const std::vector<std::array<std::uint32_t, 3>>& render_triangles(const AssetMesh& mesh) {
  return mesh.lod ? mesh.lod->render_triangles : mesh.triangles;
}
/// The box of render_positions: `bounds` grown by the render mesh around a shadow proxy.
inline Aabb render_bounds(const AssetMesh& mesh) {
  Aabb box = mesh.bounds;
  if (mesh.lod)
    for (const auto& p : mesh.lod->render_positions)
      box.add(std::array<double, 3>{p[0], p[1], p[2]});
  return box;
}

/// Geometry that receives shadows but casts none (glTF `extras.castShadows` false): an
/// ordinary glTF mesh in the asset, with no shadow mesh or tables.
struct AssetReceiver {
  std::string name;
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  bool operator==(const AssetReceiver&) const = default;
};

/// A planar light's emission texture, embedded in the asset as a glTF image.
struct AssetLightTexture {
  std::string file_name;          ///< the source texture's file name (docs/dumps.md)
  std::string sha256;             ///< SHA-256 of `png`, hex
  std::vector<std::uint8_t> png;  ///< the PNG file's bytes; empty for a uniform light
  bool operator==(const AssetLightTexture&) const = default;
};

/// A static light: a sphere (KHR_lights_punctual point light with a radius) or, from
/// version 2, a rectangle (docs/scenes.md section 9), uniform or textured.
struct AssetLight {
  std::string name;
  AssetLightShape shape = AssetLightShape::sphere;
  std::array<double, 3> position{};  ///< the centre
  /// The sphere's radius; for a rectangle, its bounding sphere's, |half_size|.
  double radius = 0;
  double range = 0;            ///< 0: unlimited, as in KHR_lights_punctual
  double effective_range = 0;  ///< the extrusion length the bounds assume (range or scene-wide)
  /// rect: unit orthogonal world axes; it emits towards -(axis_u x axis_v).
  std::array<double, 3> axis_u{1, 0, 0}, axis_v{0, 1, 0};
  std::array<double, 2> half_size{};  ///< rect: half width and height, metres
  AssetLightTexture texture;          ///< rect: its texture, when textured
  bool operator==(const AssetLight&) const = default;
};

/// The silhouette loops of one caster as seen from one light.
struct AssetLoops {
  std::uint32_t light = 0, mesh = 0;
  std::vector<std::uint32_t> offsets;  ///< loop i is edges[offsets[i] .. offsets[i + 1])
  /// Edge id << 1, plus 1 when the loop runs the edge v1 -> v0.
  std::vector<std::uint32_t> edges;
  std::vector<std::uint8_t> flags;  ///< per loop: bit 0 = convex as seen from the light
  Aabb shadow_bounds;               ///< thesis 5.2: the eight corners extruded
  bool operator==(const AssetLoops&) const = default;
};

/// The preallocated scene tree of thesis 5.3: subdivided along X and Z down to the leaf
/// size; node n of level l has index (4^l - 1) / 3 + iz * 2^l + ix.
struct AssetTree {
  Aabb bounds;
  double leaf_size = 5;
  std::uint32_t depth = 0;
  bool operator==(const AssetTree&) const = default;
};

/// A whole scene's asset.
struct ShadowAsset {
  /// The WEDGE_shadow_asset version it was read from (the reader sets it); the writer
  /// writes the version of its layout (AssetWriteOptions).
  int version = kShadowAssetVersion;
  std::string generator;
  std::vector<AssetMesh> meshes;
  std::vector<AssetReceiver> receivers;
  std::vector<AssetLight> lights;
  std::vector<AssetLoops> loops;
  AssetTree tree;
  bool operator==(const ShadowAsset&) const = default;
};

/// How an asset holds each caster's edge table and shadow mesh.
enum class ShadowMeshLayout {
  /// Version 4: the welded mesh alone, as the caster's glTF primitive; a reader derives
  /// the edge table and the shadow mesh from it by the documented rules (about a tenth
  /// of the bytes of `stored`).
  derived,
  /// Version 3: the edge table, the face edges and the 3t-vertex, 4t-triangle shadow
  /// mesh stored as they are drawn, for readers that upload them without deriving.
  stored,
};

/// Options of the writer.
struct AssetWriteOptions {
  /// Shadow meshes as KHR_draco_mesh_compression (sequential, order-preserving); Draco
  /// compresses the stored shadow mesh, so it implies ShadowMeshLayout::stored.
  bool draco = false;
  ShadowMeshLayout layout = ShadowMeshLayout::derived;
  /// The layout written: `stored` with Draco, else `layout`.
  ShadowMeshLayout written_layout() const { return draco ? ShadowMeshLayout::stored : layout; }
};

/// Writes `asset` to `file` atomically and returns its size in bytes. Throws OutputError
/// when it cannot be written.
size_t write_shadow_asset(const ShadowAsset& asset, const std::filesystem::path& file,
                          const AssetWriteOptions& options);

class GlbBuilder;

/// An asset encoded as a GLB ready to stream to disk (glb_builder.h): the JSON is made,
/// Draco has run, and the binary views point into the asset's own arrays, so the asset
/// must outlive it. write_shadow_asset is an EncodedAsset written at once.
class EncodedAsset {
 public:
  EncodedAsset(const ShadowAsset& asset, const AssetWriteOptions& options);
  ~EncodedAsset();
  EncodedAsset(const EncodedAsset&) = delete;
  EncodedAsset& operator=(const EncodedAsset&) = delete;
  /// Streams the GLB to `file` atomically and returns its size in bytes. Throws
  /// OutputError when it cannot be written.
  size_t write(const std::filesystem::path& file) const;

 private:
  std::unique_ptr<GlbBuilder> glb_;
};

/// The bytes of the .glb that write_shadow_asset writes.
std::vector<std::uint8_t> encode_shadow_asset(const ShadowAsset& asset,
                                              const AssetWriteOptions& options);

/// Reads an asset. Throws InputError naming the file and the problem for a truncated,
/// corrupt or foreign file, a wrong version, or any size or index out of bounds. From a
/// version 4 asset it derives each caster's edges, face edges and shadow mesh
/// (adjacency.h, shadow_mesh.h), and refuses a welded mesh that they do not fit (an edge
/// of three faces, an edge count other than `edgeCount`).
ShadowAsset read_shadow_asset(const std::filesystem::path& file);

/// Decodes asset bytes; `name` is used in error messages.
ShadowAsset decode_shadow_asset(const std::uint8_t* data, size_t size, const std::string& name);

}  // namespace wedge
