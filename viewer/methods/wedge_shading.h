// The wedge shading that `wedge-batched` and `wedge-loop` share: the hull draw (each
// instance one wedge, its 36 vertices the 12 triangles of its hull) and, per fragment, the
// edge's term E and the side sigma_e for the surface point the pixel shows, with the
// common-plane projection (LUT-CONVENTIONS 6) and E as the CoverageMode says.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "viewer/coverage_table.h"
#include "viewer/frame_targets.h"
#include "viewer/gl/program.h"
#include "viewer/shadow_method.h"
#include "viewer/wedges.h"

namespace wedge::viewer {

/// GLSL: the Wedge struct (viewer/wedges.h's layout) and the std430 storage buffer
/// `wedges[]` at binding 0.
extern const char* const kWedgeBufferGlsl;

/// A fragment shader of the wedge term: `index_declaration` declares `int wedge_index`
/// (a flat input or a uniform), and `main_body` defines `void main()`, which may call
/// `float wedge_term(out float sigma)` (see WedgeShader). The wedges are the std430
/// storage buffer at binding 0, the frame's positions the texture at unit 0.
std::string wedge_term_fragment_source(const char* index_declaration, const char* main_body);

/// Sets the term's uniforms for `light` and `coverage` in `program`, which is in use.
void set_wedge_term_uniforms(const Program& program, const AssetLight& light,
                             const CoverageMode& coverage);

/// A wedge program: the shared vertex stage and term, and a method's own `main`.
class WedgeShader {
 public:
  /// `main_body` is GLSL that defines `void main()`. It may call
  /// `float wedge_term(out float sigma)`, which discards the fragment where the wedge adds
  /// nothing (no surface, outside the hull, E = 0) and otherwise returns E with sigma = +1
  /// when the light's centre is on the loop's inner side of the edge, -1 when outer.
  WedgeShader(const std::string& name, const char* main_body, const CoverageMode& coverage);
  ~WedgeShader();
  WedgeShader(const WedgeShader&) = delete;
  WedgeShader& operator=(const WedgeShader&) = delete;

  /// Uploads a light's wedges for the draws that follow, bound at binding 0.
  void upload(const std::vector<Wedge>& wedges);
  /// Sets the state for drawing the hulls' far sides over the frame's surface: back faces
  /// only (each view ray meets one, also from inside a hull), depth test LEQUAL (reversed
  /// depth: at or behind) without writes (far side behind the surface: the point may be
  /// inside; in front: outside, dropped by the early depth test, thesis 4.1.3), depth
  /// clamp, the uniforms of `light`, and a vertex array without attributes (the hulls come
  /// from the storage buffer). Blending is left as the caller set it.
  void begin(const AssetLight& light, const glm::mat4& view_projection,
             const FrameTargets& frame) const;
  /// Draws wedges [first, first + count) of the uploaded ones in one instanced call.
  void draw(size_t first, size_t count, MethodCounters& counters) const;
  /// Restores face culling and depth clamping to off.
  void end() const;

 private:
  CoverageMode coverage_;
  Program program_;
  Buffer wedges_;
  GLuint vertex_array_ = 0;
};

}  // namespace wedge::viewer
