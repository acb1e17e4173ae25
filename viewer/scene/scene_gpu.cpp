#include "viewer/scene/scene_gpu.h"

#include <array>
#include <cmath>

#include "lutgen/asset_planar_light.h"
#include "meshprep/scene_build.h"
#include "meshprep/shadow_bounds.h"

namespace wedge::viewer {

namespace {

using Float3 = std::array<float, 3>;

GLuint make_vertex_array(const Buffer& positions, const Buffer& normals) {
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  glVertexArrayVertexBuffer(vao, 0, positions.id(), 0, sizeof(Float3));
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, 0, 0);
  glEnableVertexArrayAttrib(vao, 0);
  glVertexArrayVertexBuffer(vao, 1, normals.id(), 0, sizeof(Float3));
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, 1, 1);
  glEnableVertexArrayAttrib(vao, 1);
  return vao;
}

void append_flat(const std::vector<Float3>& positions,
                 const std::vector<std::array<std::uint32_t, 3>>& triangles,
                 std::vector<Float3>& out_positions, std::vector<Float3>& out_normals) {
  for (const auto& t : triangles) {
    const Float3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Float3 n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length > 0) n = {n[0] / length, n[1] / length, n[2] / length};
    for (const Float3* p : {&a, &b, &c}) {
      out_positions.push_back(*p);
      out_normals.push_back(n);
    }
  }
}

}  // namespace

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : vertex_array(other.vertex_array),
      positions(std::move(other.positions)),
      normals(std::move(other.normals)),
      indices(std::move(other.indices)),
      count(other.count),
      indexed(other.indexed) {
  other.vertex_array = 0;
}

GpuMesh::~GpuMesh() {
  if (vertex_array != 0) glDeleteVertexArrays(1, &vertex_array);
}

void GpuMesh::draw() const {
  glBindVertexArray(vertex_array);
  if (indexed)
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  else
    glDrawArrays(GL_TRIANGLES, 0, count);
}

double GpuScene::extrusion_length(const AssetLight& light) const {
  return meshprep::effective_range(bounds, light.position, 0);
}

WedgeReach GpuScene::wedge_reach(const AssetLight& light) const {
  WedgeReach reach{extrusion_length(light), bounds};
  if (bounds.empty()) return reach;
  double diagonal = 0;
  for (size_t axis = 0; axis < 3; ++axis)
    diagonal = std::max(diagonal, bounds.max[axis] - bounds.min[axis]);
  const double margin = 1e-3 * diagonal + 1e-4;
  for (size_t axis = 0; axis < 3; ++axis) {
    reach.receivers.min[axis] -= margin;
    reach.receivers.max[axis] += margin;
  }
  return reach;
}

LightWedges GpuScene::wedges_of(std::uint32_t light_index,
                                const std::vector<std::uint32_t>& casters) const {
  return wedges_for_light(*asset, light_index, casters, wedge_reach(asset->lights[light_index]));
}

size_t GpuScene::draw_shadow_meshes(const std::vector<std::uint32_t>& meshes) const {
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  std::vector<GLint> bases;
  size_t triangles = 0;
  for (std::uint32_t mesh : meshes) {
    const ShadowRange& range = shadow_ranges[mesh];
    counts.push_back(range.index_count);
    offsets.push_back(reinterpret_cast<const void*>(range.first_index * sizeof(std::uint32_t)));
    bases.push_back(range.base_vertex);
    triangles += size_t(range.index_count) / 3;
  }
  glBindVertexArray(shadow_volumes.vertex_array);
  glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                                GLsizei(counts.size()), bases.data());
  return triangles;
}

GpuScene upload_scene(const ShadowAsset& asset) {
  GpuScene scene;
  scene.asset = &asset;
  scene.tree = std::make_unique<meshprep::SceneTree>(meshprep::scene_tree_of(asset));
  for (const AssetLight& light : asset.lights) {
    const bool textured = light.shape == AssetLightShape::rect && !light.texture.png.empty();
    scene.light_tables.push_back(textured ? own_coverage_of(light) : nullptr);
  }
  for (const AssetMesh& mesh : asset.meshes) scene.bounds.add(render_bounds(mesh));
  for (const AssetReceiver& receiver : asset.receivers)
    for (const auto& p : receiver.positions)
      scene.bounds.add(std::array<double, 3>{p[0], p[1], p[2]});
  std::vector<Float3> positions, normals;
  for (const AssetMesh& mesh : asset.meshes)
    append_flat(render_positions(mesh), render_triangles(mesh), positions, normals);
  for (const AssetReceiver& receiver : asset.receivers)
    append_flat(receiver.positions, receiver.triangles, positions, normals);
  scene.geometry.positions = Buffer(positions);
  scene.geometry.normals = Buffer(normals);
  scene.geometry.vertex_array = make_vertex_array(scene.geometry.positions, scene.geometry.normals);
  scene.geometry.count = static_cast<GLsizei>(positions.size());
  std::vector<Float3> shadow_positions, shadow_normals;
  std::vector<std::uint32_t> shadow_indices;
  for (const AssetMesh& mesh : asset.meshes) {
    scene.shadow_ranges.push_back({shadow_indices.size(),
                                   static_cast<GLsizei>(mesh.shadow.indices.size()),
                                   static_cast<GLint>(shadow_positions.size())});
    shadow_positions.insert(shadow_positions.end(), mesh.shadow.positions.begin(),
                            mesh.shadow.positions.end());
    shadow_normals.insert(shadow_normals.end(), mesh.shadow.face_normals.begin(),
                          mesh.shadow.face_normals.end());
    shadow_indices.insert(shadow_indices.end(), mesh.shadow.indices.begin(),
                          mesh.shadow.indices.end());
    scene.shadow_triangles += mesh.shadow.indices.size() / 3;
  }
  GpuMesh& volumes = scene.shadow_volumes;
  volumes.positions = Buffer(shadow_positions);
  volumes.normals = Buffer(shadow_normals);
  volumes.indices = Buffer(shadow_indices);
  volumes.vertex_array = make_vertex_array(volumes.positions, volumes.normals);
  glVertexArrayElementBuffer(volumes.vertex_array, volumes.indices.id());
  volumes.count = static_cast<GLsizei>(shadow_indices.size());
  volumes.indexed = true;
  return scene;
}

}  // namespace wedge::viewer
