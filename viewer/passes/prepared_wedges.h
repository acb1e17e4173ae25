// Every light's penumbra wedges for one scene, built and uploaded once (ShadowMethod::
// prepare), and the part of them a frame keeps after culling. The wedge methods share it.
#pragma once

#include <cstdint>
#include <vector>

#include "viewer/geometry/penumbra_wedges.h"
#include "viewer/gl/program.h"
#include "viewer/scene/scene_gpu.h"

namespace wedge::viewer {

/// A run of consecutive wedges, [first, first + count).
struct WedgeRange {
  size_t first = 0, count = 0;
};

/// The wedges of every light of a scene.
class PreparedWedges {
 public:
  /// Builds every light's wedges over all casters, to the scene's wedge_reach(), and
  /// uploads each light's storage buffer. Needs a current GL context.
  void prepare(const GpuScene& scene);
  /// Light `light`'s wedges, loop after loop in the asset's table order.
  const LightWedges& of(std::uint32_t light) const { return lights_[light]; }
  /// The loops of light `light` (indices into of(light).loops) whose caster is in
  /// `casters`, in order.
  std::vector<size_t> kept_loops(std::uint32_t light,
                                 const std::vector<std::uint32_t>& casters) const;
  /// The wedges of those loops, each index into of(light).wedges, in order.
  std::vector<size_t> wedges_of_loops(std::uint32_t light, const std::vector<size_t>& loops) const;
  /// The wedges of those loops as the fewest runs: one when consecutive loops are kept.
  std::vector<WedgeRange> kept_ranges(std::uint32_t light, const std::vector<size_t>& loops) const;
  /// Binds light `light`'s buffer as the wedge storage buffer (wedge_buffer.glsl).
  void bind(std::uint32_t light) const;

 private:
  std::vector<LightWedges> lights_;
  std::vector<Buffer> buffers_;
};

}  // namespace wedge::viewer
