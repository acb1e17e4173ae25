// The per-wedge passes of the original penumbra-wedge algorithm (thesis 4.1, 4.2.2,
// 4.3.3; AAM03, docs/references.md): each wedge is split by its hard-shadow plane into an inner and
// an outer half; per half, a z-fail stencil pass finds the pixels whose surface point lies inside
// it and a second pass adds (outer) or subtracts (inner) that edge's E. Four draws per wedge.
// `wedge-thesis` uses them for every wedge with the thesis's per-edge lightPlane projection;
// `wedge-loop` for the loops its per-loop rule cannot take, with the common plane and E as its
// CoverageMode says, like its per-loop wedges.
#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <optional>

#include "viewer/geometry/penumbra_wedges.h"
#include "viewer/geometry/split_wedges.h"
#include "viewer/gl/program.h"
#include "viewer/methods/shadow_method.h"
#include "viewer/passes/prepared_wedges.h"
#include "viewer/passes/wedge_term_programs.h"
#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {

/// The split-half passes.
class SplitWedgePasses {
 public:
  /// With `common_plane`, E comes from the shared wedge term (viewer/methods/
  /// wedge_shading.h) under that coverage; without, from the thesis projection and the
  /// analytic disk term.
  explicit SplitWedgePasses(const std::optional<CoverageMode>& common_plane = std::nullopt);
  ~SplitWedgePasses();
  SplitWedgePasses(const SplitWedgePasses&) = delete;
  SplitWedgePasses& operator=(const SplitWedgePasses&) = delete;

  /// Splits the wedges of every light in `wedges` once, those of the loops `needs_halves`
  /// accepts (all when it is empty), and uploads each light's halves in one buffer, as the
  /// thesis sent a frame's wedges at once. draw() takes only wedges that were split.
  void prepare(const GpuScene& scene, const PreparedWedges& wedges,
               const std::function<bool(const WedgeLoop&)>& needs_halves = {});
  /// Adds the signed E of wedge i of light `light_index`, for every i in `which`, into the
  /// current colour target (under StencilVolumes::begin_coverage blending), where the
  /// stencil is 0 on entry; leaves the stencil 0. Four draws per wedge. `positions` is the
  /// frame's position texture. With the common plane, the light's wedges must be bound as
  /// the wedge storage buffer (PreparedWedges::bind).
  void draw(const GpuScene& scene, std::uint32_t light_index, const std::vector<size_t>& which,
            const PreparedWedges& wedges, const glm::mat4& view_projection, GLuint positions,
            MethodCounters& counters);

 private:
  void draw_half(GLint first, GLsizei count, float sign, MethodCounters& counters);

  /// One light's halves: the triangles, and per wedge (outer first, count, inner first,
  /// count) in vertices.
  struct LightHalves {
    Buffer triangles;
    std::vector<std::array<GLint, 4>> ranges;
  };

  std::optional<CoverageMode> common_plane_;
  Program marker_;
  WedgeTermPrograms shading_;
  const Program* shader_ = nullptr;  // the shading variant of the light being drawn
  GLuint vertex_array_ = 0;
  std::vector<LightHalves> halves_;
};

}  // namespace wedge::viewer
