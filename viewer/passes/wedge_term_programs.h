// The programs of a set of stages that include wedge_term.glsl, one per light shape and
// per way of evaluating E. Both are compile-time constants there (WEDGE_LIGHT_SHAPE,
// WEDGE_COVERAGE_MODE), not uniforms: llvmpipe runs both sides of a branch on a uniform,
// masked, so every path a variant folds away is work saved on every fragment (the wedge
// pass of wedge-fused on the colonnade: 67 ms with the uniforms, 28 ms folded). A GPU
// would branch on a uniform cheaply; the variants cost it nothing either.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "viewer/gl/program.h"
#include "viewer/scene/coverage_table.h"
#include "viewer/scene/scene_gpu.h"

namespace wedge::viewer {

/// One program per (light shape, coverage mode), each built on first use.
class WedgeTermPrograms {
 public:
  /// `stages` as Program takes them; `name` appears in compile errors.
  WedgeTermPrograms(std::string name,
                    std::vector<std::reference_wrapper<const shaders::StageSource>> stages);

  /// The program for a light of shape `light_shape` (gpu::light_shape) whose E is
  /// evaluated as `coverage_mode` (gpu::coverage).
  const Program& variant(int light_shape, int coverage_mode);

  /// Builds the variants every light of `scene` needs with `coverage`, so that no timed
  /// frame compiles one (methods call it from prepare()).
  void build_for(const GpuScene& scene, const CoverageMode& coverage);

  /// The variant for light `light_index` of `scene` with E as `coverage` says for it
  /// (CoverageMode::for_light), in use, with wedge_term.glsl's uniforms set: the light's
  /// centre, radius and plane, and the table that serves it.
  const Program& use(const GpuScene& scene, std::uint32_t light_index,
                     const CoverageMode& coverage);

 private:
  // The variant for light `light_index` of `scene`, and the mode it evaluates E in.
  const Program& variant_for(const GpuScene& scene, std::uint32_t light_index,
                             const CoverageMode::ForLight& mode);
  std::string name_;
  std::vector<std::reference_wrapper<const shaders::StageSource>> stages_;
  std::map<std::pair<int, int>, std::unique_ptr<Program>> programs_;
};

}  // namespace wedge::viewer
