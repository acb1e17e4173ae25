// Writer of the shadow asset (.glb), per formats/WEDGE_shadow_asset.md.
#include <tiny_gltf.h>

#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/atomic_file.h"
#include "core/durable_file.h"
#include "core/errors.h"
#include "formats/detail/draco_codec.h"
#include "formats/detail/glb_builder.h"
#include "formats/detail/gltf_values.h"
#include "formats/shadow_asset.h"

namespace wedge {

namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::pair<std::vector<double>, std::vector<double>> float3_range(
    const std::vector<std::array<float, 3>>& values) {
  std::vector<double> lo(3, 0), hi(3, 0);
  for (size_t i = 0; i < values.size(); ++i) {
    for (size_t a = 0; a < 3; ++a) {
      lo[a] = i == 0 ? values[i][a] : std::min(lo[a], double(values[i][a]));
      hi[a] = i == 0 ? values[i][a] : std::max(hi[a], double(values[i][a]));
    }
  }
  return {lo, hi};
}

// The shadow mesh as an ordinary glTF primitive: POSITION, _FACE_NORMAL and indices,
// plain or inside KHR_draco_mesh_compression.
tinygltf::Primitive shadow_primitive(GlbBuilder& glb, const ShadowMeshData& shadow, bool draco,
                                     double& step) {
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  const auto [lo, hi] = float3_range(shadow.positions);
  const size_t vertices = shadow.positions.size();
  if (!draco) {
    primitive.attributes["POSITION"] =
        glb.add_accessor(glb.add_view(shadow.positions, kArrayBuffer),
                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, vertices, lo, hi);
    primitive.attributes["_FACE_NORMAL"] =
        glb.add_accessor(glb.add_view(shadow.face_normals, kArrayBuffer),
                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, vertices);
    primitive.indices = glb.add_accessor(glb.add_view(shadow.indices, kElementArrayBuffer),
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                         shadow.indices.size());
    return primitive;
  }
  const DracoEncoded encoded =
      encode_draco_mesh(shadow.positions, shadow.face_normals, shadow.indices);
  step = encoded.position_step;
  const int view = glb.add_owned_view(encoded.bytes);
  primitive.attributes["POSITION"] =
      glb.add_accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, vertices, lo, hi);
  primitive.attributes["_FACE_NORMAL"] =
      glb.add_accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, vertices);
  primitive.indices = glb.add_accessor(-1, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                       TINYGLTF_TYPE_SCALAR, shadow.indices.size());
  primitive.extensions["KHR_draco_mesh_compression"] = tinygltf::Value(JsonObject{
      {"bufferView", tinygltf::Value(view)},
      {"attributes",
       tinygltf::Value(JsonObject{{"POSITION", tinygltf::Value(encoded.position_id)},
                                  {"_FACE_NORMAL", tinygltf::Value(encoded.extra_id)}})}});
  glb.use_extension("KHR_draco_mesh_compression", true);
  return primitive;
}

// The edge table as five little-endian uint32 words per edge.
std::vector<std::uint8_t> flatten_edges(const std::vector<EdgeRecord>& edges) {
  std::vector<std::uint8_t> bytes(edges.size() * 5 * sizeof(std::uint32_t));
  std::uint8_t* at = bytes.data();
  for (const EdgeRecord& e : edges) {
    const std::uint32_t words[5] = {e.v0, e.v1, e.f0, e.f1, e.f0_forward ? 1u : 0u};
    std::memcpy(at, words, sizeof words);
    at += sizeof words;
  }
  return bytes;
}

// Adds `values` as a buffer view under `key`; an empty array gets no view (glTF forbids
// zero-length views), and readers take a missing key as empty.
template <typename T>
void put_view(JsonObject& object, GlbBuilder& glb, const std::string& key,
              const std::vector<T>& values) {
  if (!values.empty()) object[key] = tinygltf::Value(glb.add_view(values));
}

// The buffer views of a triangle mesh drawn as a glTF primitive.
struct TriangleViews {
  int positions = -1, triangles = -1;
};

// A TRIANGLES primitive of POSITION and uint32 indices over `positions` and `triangles`;
// `views` gets the two buffer views it reads.
tinygltf::Primitive triangle_primitive(GlbBuilder& glb,
                                       const std::vector<std::array<float, 3>>& positions,
                                       const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                       TriangleViews& views) {
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  const auto [lo, hi] = float3_range(positions);
  views.positions = glb.add_view(positions, kArrayBuffer);
  views.triangles = glb.add_view(triangles, kElementArrayBuffer);
  primitive.attributes["POSITION"] = glb.add_accessor(
      views.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, positions.size(), lo, hi);
  primitive.indices = glb.add_accessor(views.triangles, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                       TINYGLTF_TYPE_SCALAR, triangles.size() * 3);
  return primitive;
}

// The extension's entry of a caster. `welded` names the views of its welded mesh when its
// primitive draws them (version 4: the edge tables are derived, not stored).
JsonObject mesh_entry(GlbBuilder& glb, const AssetMesh& mesh, int gltf_mesh, int node, double step,
                      const std::optional<TriangleViews>& welded) {
  JsonObject entry{{"name", tinygltf::Value(mesh.name)},
                   {"mesh", tinygltf::Value(gltf_mesh)},
                   {"node", tinygltf::Value(node)},
                   {"closed", tinygltf::Value(mesh.closed)},
                   {"vertexCount", tinygltf::Value(static_cast<int>(mesh.positions.size()))},
                   {"triangleCount", tinygltf::Value(static_cast<int>(mesh.triangles.size()))},
                   {"edgeCount", tinygltf::Value(static_cast<int>(mesh.edges.size()))},
                   {"bounds", aabb_value(mesh.bounds)},
                   {"treeNode", tinygltf::Value(static_cast<int>(mesh.tree_node))},
                   {"shadowPositionStep", tinygltf::Value(step)}};
  if (welded) {
    entry["positions"] = tinygltf::Value(welded->positions);
    entry["triangles"] = tinygltf::Value(welded->triangles);
    return entry;
  }
  put_view(entry, glb, "positions", mesh.positions);
  put_view(entry, glb, "triangles", mesh.triangles);
  if (!mesh.edges.empty())
    entry["edges"] = tinygltf::Value(glb.add_owned_view(flatten_edges(mesh.edges)));
  put_view(entry, glb, "faceEdges", mesh.face_edges);
  return entry;
}

tinygltf::Value loops_entry(GlbBuilder& glb, const AssetLoops& loops) {
  JsonObject entry{{"light", tinygltf::Value(static_cast<int>(loops.light))},
                   {"mesh", tinygltf::Value(static_cast<int>(loops.mesh))},
                   {"loopCount", tinygltf::Value(static_cast<int>(loops.flags.size()))},
                   {"edgeCount", tinygltf::Value(static_cast<int>(loops.edges.size()))},
                   {"shadowBounds", aabb_value(loops.shadow_bounds)}};
  put_view(entry, glb, "offsets", loops.offsets);
  put_view(entry, glb, "edges", loops.edges);
  put_view(entry, glb, "flags", loops.flags);
  return tinygltf::Value(entry);
}

tinygltf::Value light_entry(const AssetLight& light, int node, int image) {
  JsonObject entry{{"name", tinygltf::Value(light.name)},
                   {"shape", tinygltf::Value(std::string(light_shape_name(light.shape)))},
                   {"node", tinygltf::Value(node)},
                   {"position", number_array(light.position)},
                   {"radius", tinygltf::Value(light.radius)},
                   {"range", tinygltf::Value(light.range)},
                   {"effectiveRange", tinygltf::Value(light.effective_range)}};
  if (light.shape == AssetLightShape::rect) {
    entry["u"] = number_array(light.axis_u);
    entry["v"] = number_array(light.axis_v);
    entry["halfSize"] = number_array(light.half_size);
    if (image >= 0) {
      entry["texture"] =
          tinygltf::Value(JsonObject{{"image", tinygltf::Value(image)},
                                     {"fileName", tinygltf::Value(light.texture.file_name)},
                                     {"sha256", tinygltf::Value(light.texture.sha256)}});
    }
  }
  return tinygltf::Value(entry);
}

// The node that places a light: a sphere's carries KHR_lights_punctual; a rectangle's
// carries its frame as the matrix (columns u, v, u x v and the centre: local -Z is the
// emission, local XY the light's plane) and extras.wedgeLight, as an input would.
tinygltf::Node light_node(tinygltf::Model& model, const AssetLight& light) {
  tinygltf::Node node;
  node.name = light.name;
  if (light.shape == AssetLightShape::rect) {
    const auto& u = light.axis_u;
    const auto& v = light.axis_v;
    const std::array<double, 3> w = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                     u[0] * v[1] - u[1] * v[0]};
    node.matrix = {u[0],
                   u[1],
                   u[2],
                   0,
                   v[0],
                   v[1],
                   v[2],
                   0,
                   w[0],
                   w[1],
                   w[2],
                   0,
                   light.position[0],
                   light.position[1],
                   light.position[2],
                   1};
    JsonObject extra{{"shape", tinygltf::Value(std::string(light_shape_name(light.shape)))},
                     {"size", number_array(std::array<double, 2>{2 * light.half_size[0],
                                                                 2 * light.half_size[1]})},
                     {"range", tinygltf::Value(light.range)}};
    node.extras = tinygltf::Value(JsonObject{{"wedgeLight", tinygltf::Value(extra)}});
    return node;
  }
  tinygltf::Light gltf_light;
  gltf_light.name = light.name;
  gltf_light.type = "point";
  gltf_light.range = light.range;
  gltf_light.color = {1, 1, 1};
  gltf_light.extras = tinygltf::Value(JsonObject{{"radius", tinygltf::Value(light.radius)}});
  model.lights.push_back(gltf_light);
  node.translation = {light.position[0], light.position[1], light.position[2]};
  node.extensions["KHR_lights_punctual"] = tinygltf::Value(
      JsonObject{{"light", tinygltf::Value(static_cast<int>(model.lights.size() - 1))}});
  return node;
}

// Embeds a textured light's PNG as a glTF image; returns its index, or -1 for none.
int add_light_image(GlbBuilder& glb, const AssetLight& light) {
  if (light.texture.png.empty()) return -1;
  tinygltf::Image image;
  image.name = light.texture.file_name;
  image.mimeType = "image/png";
  image.bufferView = glb.add_view(light.texture.png);
  glb.model().images.push_back(image);
  return static_cast<int>(glb.model().images.size() - 1);
}

// Adds `mesh` and a node that shows it (no transform: assets are in world space) to the
// scene; returns the mesh's and the node's indices.
std::pair<int, int> add_mesh_node(tinygltf::Model& model, tinygltf::Scene& scene,
                                  tinygltf::Mesh mesh) {
  tinygltf::Node node;
  node.name = mesh.name;
  model.meshes.push_back(std::move(mesh));
  node.mesh = static_cast<int>(model.meshes.size() - 1);
  model.nodes.push_back(node);
  scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  return {node.mesh, scene.nodes.back()};
}

// An ordinary glTF mesh of one TRIANGLES primitive (POSITION and uint32 indices, world
// space) shown by its own node; returns the mesh's and the node's indices.
std::pair<int, int> add_triangle_mesh_node(
    GlbBuilder& glb, tinygltf::Scene& scene, const std::string& name,
    const std::vector<std::array<float, 3>>& positions,
    const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = name;
  TriangleViews views;
  gltf_mesh.primitives.push_back(triangle_primitive(glb, positions, triangles, views));
  return add_mesh_node(glb.model(), scene, std::move(gltf_mesh));
}

// The `shadowLod` object of a caster with a shadow proxy.
tinygltf::Value lod_entry(const AssetShadowLod& lod, int render_mesh, int render_node) {
  return tinygltf::Value(JsonObject{
      {"renderMesh", tinygltf::Value(render_mesh)},
      {"renderNode", tinygltf::Value(render_node)},
      {"fullTriangleCount", tinygltf::Value(static_cast<int>(lod.render_triangles.size()))},
      {"tolerance", tinygltf::Value(JsonObject{{"min", tinygltf::Value(lod.min_tolerance)},
                                               {"max", tinygltf::Value(lod.max_tolerance)}})}});
}

// The GLB of `asset` into `glb`, its views pointing into the asset's arrays.
void build_asset_glb(GlbBuilder& glb, const ShadowAsset& asset, const AssetWriteOptions& options) {
  tinygltf::Model& model = glb.model();
  model.asset.version = "2.0";
  model.asset.generator = asset.generator;
  tinygltf::Scene scene;
  tinygltf::Value::Array meshes, lights, loops;
  const bool derived = options.written_layout() == ShadowMeshLayout::derived;
  for (const AssetMesh& mesh : asset.meshes) {
    tinygltf::Mesh gltf_mesh;
    gltf_mesh.name = mesh.name;
    double step = 0;
    std::optional<TriangleViews> welded;
    if (derived) {
      welded.emplace();
      gltf_mesh.primitives.push_back(
          triangle_primitive(glb, mesh.positions, mesh.triangles, *welded));
    } else {
      gltf_mesh.primitives.push_back(shadow_primitive(glb, mesh.shadow, options.draco, step));
    }
    const auto [gltf_index, node] = add_mesh_node(model, scene, std::move(gltf_mesh));
    JsonObject entry = mesh_entry(glb, mesh, gltf_index, node, step, welded);
    if (mesh.lod) {
      const auto [render_mesh, render_node] =
          add_triangle_mesh_node(glb, scene, mesh.name + " (render)", mesh.lod->render_positions,
                                 mesh.lod->render_triangles);
      entry["shadowLod"] = lod_entry(*mesh.lod, render_mesh, render_node);
    }
    meshes.push_back(tinygltf::Value(std::move(entry)));
  }
  tinygltf::Value::Array receivers;
  for (const AssetReceiver& receiver : asset.receivers) {
    const auto [gltf_index, node] =
        add_triangle_mesh_node(glb, scene, receiver.name, receiver.positions, receiver.triangles);
    receivers.push_back(tinygltf::Value(JsonObject{{"name", tinygltf::Value(receiver.name)},
                                                   {"mesh", tinygltf::Value(gltf_index)},
                                                   {"node", tinygltf::Value(node)}}));
  }
  for (const AssetLight& light : asset.lights) {
    model.nodes.push_back(light_node(model, light));
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    lights.push_back(light_entry(light, scene.nodes.back(), add_light_image(glb, light)));
  }
  for (const AssetLoops& entry : asset.loops) loops.push_back(loops_entry(glb, entry));
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  const AssetTree& tree = asset.tree;
  model.extensions["WEDGE_shadow_asset"] = tinygltf::Value(JsonObject{
      {"version", tinygltf::Value(derived ? kShadowAssetVersion : kStoredShadowMeshAssetVersion)},
      {"meshes", tinygltf::Value(meshes)},
      {"receivers", tinygltf::Value(receivers)},
      {"lights", tinygltf::Value(lights)},
      {"loops", tinygltf::Value(loops)},
      {"sceneTree",
       tinygltf::Value(JsonObject{{"bounds", aabb_value(tree.bounds)},
                                  {"leafSize", tinygltf::Value(tree.leaf_size)},
                                  {"depth", tinygltf::Value(static_cast<int>(tree.depth))}})}});
  glb.use_extension("WEDGE_shadow_asset", false);
  if (!model.lights.empty()) glb.use_extension("KHR_lights_punctual", false);
}

}  // namespace

EncodedAsset::EncodedAsset(const ShadowAsset& asset, const AssetWriteOptions& options)
    : glb_(std::make_unique<GlbBuilder>()) {
  build_asset_glb(*glb_, asset, options);
}

EncodedAsset::~EncodedAsset() = default;

std::vector<std::uint8_t> encode_shadow_asset(const ShadowAsset& asset,
                                              const AssetWriteOptions& options) {
  GlbBuilder glb;
  build_asset_glb(glb, asset, options);
  std::vector<std::uint8_t> bytes;
  glb.write(
      [&](const void* data, size_t size) {
        const auto* begin = static_cast<const std::uint8_t*>(data);
        bytes.insert(bytes.end(), begin, begin + size);
      },
      "the asset");
  return bytes;
}

size_t write_shadow_asset(const ShadowAsset& asset, const std::filesystem::path& file,
                          const AssetWriteOptions& options) {
  return EncodedAsset(asset, options).write(file);
}

size_t EncodedAsset::write(const std::filesystem::path& file) const {
  size_t size = 0;
  write_atomically(file, [&](const std::filesystem::path& temporary) {
    DurableFile out(temporary, file.string());
    size =
        glb_->write([&](const void* data, size_t bytes) { out.write(data, bytes); }, file.string());
    out.commit();
  });
  return size;
}

}  // namespace wedge
