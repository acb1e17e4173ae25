#include "viewer/passes/prepared_wedges.h"

#include "shader_interface.h"

namespace wedge::viewer {

void PreparedWedges::prepare(const GpuScene& scene) {
  std::vector<std::uint32_t> every(scene.asset->meshes.size());
  for (std::uint32_t m = 0; m < every.size(); ++m) every[m] = m;
  lights_.clear();
  buffers_.clear();
  for (std::uint32_t light = 0; light < scene.asset->lights.size(); ++light) {
    lights_.push_back(scene.wedges_of(light, every));
    buffers_.emplace_back(lights_.back().wedges);
  }
}

std::vector<size_t> PreparedWedges::kept_loops(std::uint32_t light,
                                               const std::vector<std::uint32_t>& casters) const {
  const LightWedges& wedges = lights_[light];
  std::vector<bool> kept_mesh;
  for (std::uint32_t mesh : casters) {
    if (mesh >= kept_mesh.size()) kept_mesh.resize(mesh + 1, false);
    kept_mesh[mesh] = true;
  }
  std::vector<size_t> loops;
  for (size_t loop = 0; loop < wedges.loops.size(); ++loop) {
    const std::uint32_t mesh = wedges.loops[loop].mesh;
    if (mesh < kept_mesh.size() && kept_mesh[mesh]) loops.push_back(loop);
  }
  return loops;
}

std::vector<size_t> PreparedWedges::wedges_of_loops(std::uint32_t light,
                                                    const std::vector<size_t>& loops) const {
  std::vector<size_t> wedges;
  for (size_t index : loops) {
    const WedgeLoop& loop = lights_[light].loops[index];
    for (size_t w = loop.first; w < loop.first + loop.count; ++w) wedges.push_back(w);
  }
  return wedges;
}

std::vector<WedgeRange> PreparedWedges::kept_ranges(std::uint32_t light,
                                                    const std::vector<size_t>& loops) const {
  std::vector<WedgeRange> ranges;
  for (size_t index : loops) {
    const WedgeLoop& loop = lights_[light].loops[index];
    if (loop.count == 0) continue;
    if (!ranges.empty() && ranges.back().first + ranges.back().count == loop.first)
      ranges.back().count += loop.count;
    else
      ranges.push_back({loop.first, loop.count});
  }
  return ranges;
}

void PreparedWedges::bind(std::uint32_t light) const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::storage_buffer::wedges, buffers_[light].id());
}

}  // namespace wedge::viewer
