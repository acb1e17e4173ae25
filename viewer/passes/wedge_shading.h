// The wedge shading that `wedge-batched` and `wedge-loop` share: the hull draw (each
// instance one wedge, its 36 vertices the 12 triangles of its hull) and, per fragment, the
// edge's term E and the side sigma_e for the surface point the pixel shows, with the
// common-plane projection (docs/coverage.md section 6) and E as the CoverageMode says
// (viewer/shaders/wedge_term.glsl).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "viewer/frame/frame_targets.h"
#include "viewer/geometry/penumbra_wedges.h"
#include "viewer/gl/program.h"
#include "viewer/methods/shadow_method.h"
#include "viewer/passes/wedge_term_programs.h"
#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {

/// A wedge program: the hull draw (wedge_hull.vert.glsl) and a method's fragment stage,
/// which includes wedge_term.glsl with `flat in int wedge_index`, in a variant per light
/// shape and coverage mode (WedgeTermPrograms).
class WedgeShader {
 public:
  /// `fragment` is the method's fragment stage; E comes as `coverage` says. `vertex` is
  /// wedge_hull.vert.glsl or a stage that does what it does and more
  /// (wedge_fused_hull.vert.glsl).
  WedgeShader(const std::string& name, const shaders::StageSource& fragment,
              const CoverageMode& coverage,
              const shaders::StageSource& vertex = shaders::wedge_hull_vert);
  ~WedgeShader();
  WedgeShader(const WedgeShader&) = delete;
  WedgeShader& operator=(const WedgeShader&) = delete;

  /// Builds the programs `scene`'s lights need (WedgeTermPrograms::build_for).
  void prepare(const GpuScene& scene) { programs_.build_for(scene, coverage_); }
  /// Sets the state for drawing the hulls' far sides over the frame's surface: back faces
  /// only (each view ray meets one, also from inside a hull), depth test LEQUAL (reversed
  /// depth: at or behind) without writes (far side behind the surface: the point may be
  /// inside; in front: outside, dropped by the early depth test, thesis 4.1.3), depth
  /// clamp, the uniforms of light `light_index`, and a vertex array without attributes (the hulls
  /// come from the storage buffer, which the caller binds: PreparedWedges::bind). Blending is left
  /// as the caller set it.
  void begin(const GpuScene& scene, std::uint32_t light_index, const glm::mat4& view_projection,
             const FrameTargets& frame);
  /// Draws wedges [first, first + count) of the bound ones in one instanced call.
  void draw(size_t first, size_t count, MethodCounters& counters) const;
  /// Restores face culling and depth clamping to off.
  void end() const;
  /// The program begin() put in use, for a method's own uniforms.
  const Program& program() const { return *current_; }

 private:
  CoverageMode coverage_;
  WedgeTermPrograms programs_;
  const Program* current_ = nullptr;
  GLuint vertex_array_ = 0;
};

}  // namespace wedge::viewer
