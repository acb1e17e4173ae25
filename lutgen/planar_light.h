// Planar lights (docs/scenes.md section 9): a rectangle, uniform or weighted by a texture,
// that emits from one side. Its light frame (x, y) in [-1, 1]^2 is the square the rect
// and textured per-edge terms (docs/coverage.md section 1) are defined on, so the wedge
// methods project silhouettes centrally from the receiver onto the light's plane and
// scale by the half sizes.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>

#include "formats/light_texture.h"
#include "lutgen/light_shape.h"
#include "lutgen/projection.h"

namespace wedge {

/// A rectangle light c + x hu u + y hv v, (x, y) in [-1, 1]^2, emitting towards
/// e = -(u x v). u and v are unit and orthogonal.
struct PlanarLight {
  glm::dvec3 center{0.0};
  glm::dvec3 u{1, 0, 0};
  glm::dvec3 v{0, 1, 0};
  glm::dvec2 half_size{0.5, 0.5};
  std::string texture_file;  ///< the texture's file name; empty for a uniform rectangle
  std::shared_ptr<const LightTexture> texture;  ///< its texels, when textured

  /// e = -(u x v), the side the light emits to.
  glm::dvec3 emission() const;
  /// True when p lies on the lit side: (p - c) . e > 0.
  bool lights(glm::dvec3 p) const;
  /// The world point of light-frame point (x, y).
  glm::dvec3 point_at(glm::dvec2 xy) const;
  /// The radius of the rectangle's bounding sphere about its centre.
  double bounding_radius() const;
  /// The measure the per-edge term uses: `rect`, or `textured` over the texture.
  std::unique_ptr<LightShape> shape() const;
  /// `rect` or `textured`: the `wedge.light` a matching ama4d table names.
  std::string shape_name() const { return texture ? "textured" : "rect"; }
};

/// Clips `loop` to the slab between the receiver p and the light's plane (geometry behind
/// p cannot be projected centrally, and geometry beyond the light cannot occlude it),
/// then projects it centrally from p onto the plane, in the light frame (x, y). p must be
/// on the lit side. Returns an empty polygon when nothing of the loop is left.
Polygon2 project_to_light_plane(const PlanarLight& light, glm::dvec3 p, const Loop3& loop);

/// Clips the positions of A and B along their line to the chord the line cuts from the
/// square [-1, 1]^2, which leaves E as it is (docs/coverage.md section 1): what a 4D table
/// lookup takes. Returns false when the line misses the square (E = 0).
bool clip_edge_to_square(glm::dvec2& a, glm::dvec2& b);

}  // namespace wedge
