// Reader of the shadow asset (.glb), per formats/WEDGE_shadow_asset.md. Every size, offset
// and index is checked before it is used; errors name the file and the JSON path.
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "core/errors.h"
#include "core/file_io.h"
#include "core/sha256.h"
#include "formats/adjacency.h"
#include "formats/detail/draco_codec.h"
#include "formats/detail/gltf_accessors.h"
#include "formats/detail/gltf_load.h"
#include "formats/detail/gltf_values.h"
#include "formats/light_texture.h"
#include "formats/shadow_asset.h"
#include "formats/shadow_mesh.h"

namespace wedge {

namespace {

constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 31;
constexpr std::uint32_t kMaxTreeDepth = 16;

std::uint32_t read_u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// The GLB container header (glTF 2.0 section 4.4), checked before tinygltf parses it so
// that foreign and truncated files get a precise message.
void check_glb_header(const std::uint8_t* data, size_t size, const std::string& name) {
  if (size < 20)
    throw InputError(name + ": " + std::to_string(size) + " bytes is too short for a .glb header");
  if (std::memcmp(data, "glTF", 4) != 0)
    throw InputError(name + ": not a .glb file (expected magic 'glTF')");
  if (read_u32(data + 4) != 2)
    throw InputError(name + ": glTF container version " + std::to_string(read_u32(data + 4)) +
                     ", expected 2");
  if (read_u32(data + 8) != size) {
    throw InputError(name + ": the header gives " + std::to_string(read_u32(data + 8)) +
                     " bytes, the file has " + std::to_string(size) + " (truncated or padded)");
  }
  const std::uint32_t json_length = read_u32(data + 12);
  if (json_length > size - 20 || std::memcmp(data + 16, "JSON", 4) != 0)
    throw InputError(name + ": the first chunk is not a JSON chunk that fits the file");
}

class AssetDecoder {
 public:
  AssetDecoder(const tinygltf::Model& model, const std::string& name)
      : model_(model), name_(name) {}

  ShadowAsset decode() {
    const auto ext = model_.extensions.find("WEDGE_shadow_asset");
    if (ext == model_.extensions.end())
      throw InputError(name_ + ": not a wedgebake shadow asset (no WEDGE_shadow_asset extension)");
    const ValueReader root(ext->second, name_, "WEDGE_shadow_asset");
    const std::uint64_t version = root.count("version", 1u << 20);
    if (version < kOldestShadowAssetVersion || version > kShadowAssetVersion) {
      throw InputError(name_ + ": WEDGE_shadow_asset version " + std::to_string(version) +
                       "; this reader knows versions " + std::to_string(kOldestShadowAssetVersion) +
                       " to " + std::to_string(kShadowAssetVersion));
    }
    version_ = version;
    ShadowAsset asset;
    asset.version = static_cast<int>(version);
    asset.generator = model_.asset.generator;
    asset.tree = read_tree(root.object("sceneTree"));
    for (size_t i = 0; i < root.array_size("meshes"); ++i)
      asset.meshes.push_back(read_mesh(root.element("meshes", i), asset.tree));
    for (size_t i = 0; i < root.array_size("receivers"); ++i)
      asset.receivers.push_back(read_receiver(root.element("receivers", i)));
    for (size_t i = 0; i < root.array_size("lights"); ++i)
      asset.lights.push_back(read_light(root.element("lights", i)));
    for (size_t i = 0; i < root.array_size("loops"); ++i)
      asset.loops.push_back(read_loops(root.element("loops", i), asset));
    return asset;
  }

 private:
  // `count` records of N values of T from the view named by `key` (absent when count is 0).
  template <typename Record>
  std::vector<Record> read_records(const ValueReader& entry, const std::string& key,
                                   std::uint64_t count) const {
    std::vector<Record> records;
    if (count == 0) return records;
    const auto view = static_cast<int>(
        entry.count(key, model_.bufferViews.empty() ? 0 : model_.bufferViews.size() - 1));
    const std::vector<std::uint8_t> bytes = read_buffer_view(model_, view, entry.at(key));
    if (bytes.size() != count * sizeof(Record)) {
      throw InputError(entry.at(key) + ": buffer view of " + std::to_string(bytes.size()) +
                       " bytes; expected " + std::to_string(count) + " records of " +
                       std::to_string(sizeof(Record)) + " bytes");
    }
    records.resize(count);
    std::memcpy(records.data(), bytes.data(), bytes.size());
    return records;
  }

  // The same, naming `entry`'s `key`: the message is made only for a bad index (these run
  // once per stored index, and a message per index cost a third of reading an asset).
  static void check_below(std::uint32_t value, std::uint64_t limit, const ValueReader& entry,
                          const char* key) {
    if (value >= limit) check_below(value, limit, entry.at(key));
  }

  static void check_below(std::uint32_t value, std::uint64_t limit, const std::string& what) {
    if (value >= limit)
      throw InputError(what + ": index " + std::to_string(value) + " out of range [0, " +
                       std::to_string(limit) + ")");
  }

  AssetTree read_tree(const ValueReader& entry) const {
    AssetTree tree;
    tree.bounds = entry.aabb("bounds");
    tree.leaf_size = entry.number("leafSize");
    if (!(tree.leaf_size > 0))
      throw InputError(entry.at("leafSize") + ": expected a positive size");
    tree.depth = static_cast<std::uint32_t>(entry.count("depth", kMaxTreeDepth));
    return tree;
  }

  AssetMesh read_mesh(const ValueReader& entry, const AssetTree& tree) const {
    AssetMesh mesh;
    mesh.name = entry.string("name");
    mesh.closed = entry.boolean("closed");
    const std::uint64_t vertices = entry.count("vertexCount", kMaxElements);
    const std::uint64_t triangles = entry.count("triangleCount", kMaxElements / 4);
    const std::uint64_t edges = entry.count("edgeCount", kMaxElements);
    mesh.bounds = entry.aabb("bounds");
    const std::uint64_t nodes = ((std::uint64_t{1} << (2 * (tree.depth + 1))) - 1) / 3;
    mesh.tree_node = static_cast<std::uint32_t>(entry.count("treeNode", nodes - 1));
    mesh.positions = read_records<std::array<float, 3>>(entry, "positions", vertices);
    mesh.triangles = read_records<std::array<std::uint32_t, 3>>(entry, "triangles", triangles);
    for (const auto& t : mesh.triangles)
      for (std::uint32_t v : t) check_below(v, vertices, entry, "triangles");
    mesh.shadow_position_step = entry.number("shadowPositionStep");
    if (mesh.shadow_position_step < 0)
      throw InputError(entry.at("shadowPositionStep") + ": must not be negative");
    if (version_ >= 3 && entry.has("shadowLod")) mesh.lod = read_lod(entry.object("shadowLod"));
    if (version_ >= 4) {
      derive_tables(entry, mesh, edges);
      return mesh;
    }
    size_t quads = 0;
    for (const auto& w : read_records<std::array<std::uint32_t, 5>>(entry, "edges", edges)) {
      check_below(w[0], vertices, entry, "edges");
      check_below(w[1], vertices, entry, "edges");
      check_below(w[2], triangles, entry, "edges");
      if (w[3] != kNoFace || mesh.closed) check_below(w[3], triangles, entry, "edges");
      if (w[4] > 1) throw InputError(entry.at("edges") + ": orientation flag must be 0 or 1");
      quads += w[3] != kNoFace;
      mesh.edges.push_back({w[0], w[1], w[2], w[3], w[4] == 1});
    }
    mesh.face_edges = read_records<std::array<std::uint32_t, 3>>(entry, "faceEdges", triangles);
    for (const auto& fe : mesh.face_edges)
      for (std::uint32_t e : fe) check_below(e, edges, entry, "faceEdges");
    mesh.shadow = read_shadow_mesh(entry, triangles, quads);
    return mesh;
  }

  // Version 4: the edge table, the face edges and the shadow mesh, derived from the
  // welded mesh by the rules that built them (adjacency.h, shadow_mesh.h), so they are
  // the writer's bit for bit. The caster's primitive draws the welded mesh itself.
  void derive_tables(const ValueReader& entry, AssetMesh& mesh, std::uint64_t edges) const {
    single_primitive(entry);
    TriangleMesh welded;
    welded.positions.reserve(mesh.positions.size());
    for (const auto& p : mesh.positions) welded.positions.push_back({p[0], p[1], p[2]});
    welded.triangles = mesh.triangles;
    Adjacency adjacency = build_adjacency(welded, entry.at("triangles"), !mesh.closed);
    if (adjacency.edges.size() != edges) {
      throw InputError(entry.at("edgeCount") + ": " + std::to_string(edges) +
                       ", but the triangles have " + std::to_string(adjacency.edges.size()) +
                       " edges");
    }
    mesh.shadow = build_shadow_mesh(welded, adjacency);
    mesh.edges = std::move(adjacency.edges);
    mesh.face_edges = std::move(adjacency.face_edges);
  }

  // The one primitive of the glTF mesh that `entry[key]` names.
  const tinygltf::Primitive& single_primitive(const ValueReader& entry,
                                              const std::string& key = "mesh") const {
    const auto mesh_index =
        static_cast<size_t>(entry.count(key, model_.meshes.empty() ? 0 : model_.meshes.size() - 1));
    if (mesh_index >= model_.meshes.size() || model_.meshes[mesh_index].primitives.size() != 1)
      throw InputError(entry.at(key) + ": expected a glTF mesh with one primitive");
    return model_.meshes[mesh_index].primitives[0];
  }

  ShadowMeshData read_shadow_mesh(const ValueReader& entry, std::uint64_t triangles,
                                  size_t quads) const {
    const std::string where = entry.at("mesh");
    const tinygltf::Primitive& primitive = single_primitive(entry);
    ShadowMeshData shadow;
    const auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
    if (draco != primitive.extensions.end()) {
      const ValueReader ext(draco->second, name_, "KHR_draco_mesh_compression");
      const ValueReader attributes = ext.object("attributes");
      const auto view = static_cast<int>(ext.count("bufferView", model_.bufferViews.size()));
      const std::vector<std::uint8_t> bytes = read_buffer_view(model_, view, where);
      DracoMesh decoded = decode_draco_mesh(
          bytes.data(), bytes.size(), static_cast<int>(attributes.count("POSITION", 1u << 16)),
          static_cast<int>(attributes.count("_FACE_NORMAL", 1u << 16)), where);
      shadow.positions = std::move(decoded.positions);
      shadow.face_normals = std::move(decoded.extra);
      for (const auto& t : decoded.triangles)
        shadow.indices.insert(shadow.indices.end(), t.begin(), t.end());
    } else {
      const auto position = primitive.attributes.find("POSITION");
      const auto normal = primitive.attributes.find("_FACE_NORMAL");
      if (position == primitive.attributes.end() || normal == primitive.attributes.end() ||
          primitive.indices < 0)
        throw InputError(where + ": the shadow primitive needs POSITION, _FACE_NORMAL and indices");
      shadow.positions = read_vec3_accessor(model_, position->second, where);
      shadow.face_normals = read_vec3_accessor(model_, normal->second, where);
      shadow.indices = read_index_accessor(model_, primitive.indices, where);
    }
    if (shadow.positions.size() != 3 * triangles || shadow.face_normals.size() != 3 * triangles)
      throw InputError(where + ": the shadow mesh needs 3 vertices per triangle (" +
                       std::to_string(3 * triangles) + ")");
    if (shadow.indices.size() != 3 * (triangles + 2 * quads)) {
      throw InputError(where + ": the shadow mesh has " + std::to_string(shadow.indices.size()) +
                       " indices; expected " + std::to_string(3 * (triangles + 2 * quads)));
    }
    for (std::uint32_t index : shadow.indices) check_below(index, 3 * triangles, where);
    return shadow;
  }

  // An ordinary glTF mesh with one triangle primitive, named by `entry[key]`: a receiver,
  // or the render mesh of a caster with a shadow proxy.
  void read_triangle_mesh(const ValueReader& entry, const std::string& key,
                          std::vector<std::array<float, 3>>& positions,
                          std::vector<std::array<std::uint32_t, 3>>& triangles) const {
    const std::string where = entry.at(key);
    const tinygltf::Primitive& primitive = single_primitive(entry, key);
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end() || primitive.indices < 0)
      throw InputError(where + ": the primitive needs POSITION and indices");
    positions = read_vec3_accessor(model_, position->second, where);
    const std::vector<std::uint32_t> indices =
        read_index_accessor(model_, primitive.indices, where);
    if (indices.size() % 3 != 0) throw InputError(where + ": index count is not a multiple of 3");
    for (std::uint32_t index : indices) check_below(index, positions.size(), where);
    for (size_t i = 0; i < indices.size(); i += 3)
      triangles.push_back({indices[i], indices[i + 1], indices[i + 2]});
  }

  AssetReceiver read_receiver(const ValueReader& entry) const {
    AssetReceiver receiver;
    receiver.name = entry.string("name");
    read_triangle_mesh(entry, "mesh", receiver.positions, receiver.triangles);
    return receiver;
  }

  // Version 3: the render mesh and tolerance of a caster whose tables are a proxy's.
  AssetShadowLod read_lod(const ValueReader& entry) const {
    AssetShadowLod lod;
    read_triangle_mesh(entry, "renderMesh", lod.render_positions, lod.render_triangles);
    if (entry.count("fullTriangleCount", kMaxElements) != lod.render_triangles.size())
      throw InputError(entry.at("fullTriangleCount") + ": the render mesh has " +
                       std::to_string(lod.render_triangles.size()) + " triangles");
    const ValueReader tolerance = entry.object("tolerance");
    lod.min_tolerance = tolerance.number("min");
    lod.max_tolerance = tolerance.number("max");
    if (!(lod.min_tolerance >= 0 && lod.max_tolerance >= lod.min_tolerance))
      throw InputError(entry.at("tolerance") + ": expected 0 <= min <= max");
    return lod;
  }

  AssetLight read_light(const ValueReader& entry) const {
    AssetLight light;
    light.name = entry.string("name");
    // Version 1 has sphere lights only, and no `shape`.
    if (version_ >= 2) {
      const std::string shape = entry.string("shape");
      const std::optional<AssetLightShape> parsed = parse_light_shape(shape);
      if (!parsed)
        throw InputError(entry.at("shape") + ": expected \"sphere\" or \"rect\", found \"" + shape +
                         "\"");
      light.shape = *parsed;
    }
    light.position = entry.vec3("position");
    if (light.shape == AssetLightShape::rect) read_rectangle(entry, light);
    light.radius = entry.number("radius");
    light.range = entry.number("range");
    light.effective_range = entry.number("effectiveRange");
    if (!(light.radius > 0) || light.range < 0 || !(light.effective_range > 0))
      throw InputError(entry.at("radius") +
                       ": radius and effective range must be positive, range not negative");
    return light;
  }

  // A rectangle's frame (unit orthogonal axes, positive half sizes, the radius its
  // bounding sphere's) and its embedded texture.
  void read_rectangle(const ValueReader& entry, AssetLight& light) const {
    light.axis_u = entry.vec3("u");
    light.axis_v = entry.vec3("v");
    light.half_size = entry.vec2("halfSize");
    const auto& half = light.half_size;
    const auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    if (std::abs(dot(light.axis_u, light.axis_u) - 1) > 1e-6 ||
        std::abs(dot(light.axis_v, light.axis_v) - 1) > 1e-6 ||
        std::abs(dot(light.axis_u, light.axis_v)) > 1e-6)
      throw InputError(entry.at("u") + ": a rectangle light's u and v must be unit and orthogonal");
    if (!(half[0] > 0) || !(half[1] > 0))
      throw InputError(entry.at("halfSize") + ": expected two positive half sizes");
    if (!entry.has("texture")) return;
    const ValueReader texture = entry.object("texture");
    light.texture.file_name = texture.string("fileName");
    light.texture.sha256 = texture.string("sha256");
    const auto image = static_cast<size_t>(
        texture.count("image", model_.images.empty() ? 0 : model_.images.size() - 1));
    if (image >= model_.images.size())
      throw InputError(texture.at("image") + ": names an image that does not exist");
    const tinygltf::Image& gltf_image = model_.images[image];
    if (gltf_image.bufferView < 0 || gltf_image.mimeType != "image/png")
      throw InputError(texture.at("image") + ": expected a PNG image in a buffer view");
    light.texture.png = read_buffer_view(model_, gltf_image.bufferView, texture.at("image"));
    // The hash is what tables are matched by (a textured table serves the light whose
    // texture it records), so it must be the bytes', and the bytes must be a texture.
    const std::string actual = sha256_hex(light.texture.png.data(), light.texture.png.size());
    if (actual != light.texture.sha256)
      throw InputError(texture.at("sha256") + ": records " + light.texture.sha256 +
                       ", but the embedded PNG's SHA-256 is " + actual);
    decode_png_light_texture(light.texture.png, texture.at("image") + " (light '" + light.name +
                                                    "' texture " + light.texture.file_name + ")");
  }

  AssetLoops read_loops(const ValueReader& entry, const ShadowAsset& asset) const {
    AssetLoops loops;
    loops.light = static_cast<std::uint32_t>(
        entry.count("light", asset.lights.empty() ? 0 : asset.lights.size() - 1));
    loops.mesh = static_cast<std::uint32_t>(
        entry.count("mesh", asset.meshes.empty() ? 0 : asset.meshes.size() - 1));
    if (loops.light >= asset.lights.size() || loops.mesh >= asset.meshes.size())
      throw InputError(entry.at("light") + ": names a light or mesh that does not exist");
    const std::uint64_t loop_count = entry.count("loopCount", kMaxElements);
    const std::uint64_t edge_count = entry.count("edgeCount", kMaxElements);
    loops.offsets = read_records<std::uint32_t>(entry, "offsets", loop_count + 1);
    loops.edges = read_records<std::uint32_t>(entry, "edges", edge_count);
    loops.flags = read_records<std::uint8_t>(entry, "flags", loop_count);
    loops.shadow_bounds = entry.aabb("shadowBounds");
    if (loops.offsets.front() != 0 || loops.offsets.back() != edge_count)
      throw InputError(entry.at("offsets") + ": must run from 0 to edgeCount");
    // In 64 bits: offsets near 2^32 must not wrap round the "at least 3 edges" test.
    for (size_t i = 0; i + 1 < loops.offsets.size(); ++i)
      if (std::uint64_t{loops.offsets[i + 1]} < std::uint64_t{loops.offsets[i]} + 3)
        throw InputError(entry.at("offsets") + ": loop " + std::to_string(i) +
                         " has fewer than 3 edges, or the offsets go backwards");
    for (std::uint32_t e : loops.edges)
      check_below(e >> 1, asset.meshes[loops.mesh].edges.size(), entry, "edges");
    return loops;
  }

  const tinygltf::Model& model_;
  const std::string& name_;
  std::uint64_t version_ = kShadowAssetVersion;
};

}  // namespace

ShadowAsset decode_shadow_asset(const std::uint8_t* data, size_t size, const std::string& name) {
  check_glb_header(data, size, name);
  const tinygltf::Model model =
      load_gltf(std::vector<std::uint8_t>(data, data + size), true, "", no_external_files(), name);
  return AssetDecoder(model, name).decode();
}

ShadowAsset read_shadow_asset(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) throw InputError(name + ": no such file");
  if (std::filesystem::file_size(file) > (std::uintmax_t{1} << 32) - 1)
    throw InputError(name + ": larger than a .glb can be");
  const std::vector<std::uint8_t> bytes = read_file_bytes(file);
  return decode_shadow_asset(bytes.data(), bytes.size(), name);
}

}  // namespace wedge
