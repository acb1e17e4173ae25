// Light shapes Q in the light's 2D frame (docs/coverage.md section 1) and their exact
// per-edge term E(A, B) = mu(Q ∩ S ∩ H) / mu(Q). The disk and the cap use closed forms; the
// square and the textured square clip convex polygons exactly.
#pragma once

#include <glm/vec2.hpp>
#include <memory>
#include <string>
#include <vector>

#include "formats/light_texture.h"
#include "lutgen/convex_polygon.h"

namespace wedge {

/// A light shape Q with measure mu. O, the light's centre, is the origin.
class LightShape {
 public:
  virtual ~LightShape() = default;

  /// `disk`, `rect` or `textured` (the `wedge.light` attribute value), or `cap`.
  virtual std::string name() const = 0;

  /// E(A, B) with the limiting values of docs/coverage.md section 1: 0 when A = B, A = O
  /// or B = O; mu(Q ∩ half-plane right of A->B)/mu(Q) when O lies on the line between A
  /// and B; 0 when O lies on the line outside [A, B]. This is what a table stores.
  double edge_term(glm::dvec2 a, glm::dvec2 b) const;

  /// mu(Q ∩ {x : dot(normal, x) > 0}) / mu(Q): a half-plane through O.
  virtual double half_plane_fraction(glm::dvec2 normal) const = 0;

  /// mu(Q ∩ sector) / mu(Q) for the sector swept counter-clockwise from direction `from`
  /// to direction `to`, which must be less than pi apart.
  virtual double sector_fraction(glm::dvec2 from, glm::dvec2 to) const = 0;

  /// Moves a point into Q the way the ama4d baker clamps texel centres (section 3):
  /// radially for the disk, coordinate-wise for the square.
  virtual glm::dvec2 clamp_into(glm::dvec2 point) const = 0;

  /// T(A, B): the signed measure of the triangle (O, A, B) over mu(Q), positive when B is
  /// counter-clockwise of A, so T(B, A) = -T(A, B) and T is continuous everywhere,
  /// vanishing as A or B nears O or as O nears the line. For A, B in Q it satisfies
  /// E = sigma (S - T), S the sector's measure swept from A to B in the direction sigma
  /// (the sector-triangle layout, docs/tables.md section 3). This base version uses that
  /// identity; shapes override it with a direct form.
  virtual double triangle_fraction(glm::dvec2 a, glm::dvec2 b) const;

 protected:
  /// E for A != B, both != O, and O not on the line through them (cross(A, B) != 0).
  virtual double general_edge_term(glm::dvec2 a, glm::dvec2 b) const = 0;
};

/// Rotationally symmetric lights over the unit disk: every half-plane through O holds half
/// the measure and a sector its share of the full angle.
class RoundLight : public LightShape {
 public:
  double half_plane_fraction(glm::dvec2 normal) const override;
  double sector_fraction(glm::dvec2 from, glm::dvec2 to) const override;
  glm::dvec2 clamp_into(glm::dvec2 point) const override;
};

/// The uniform unit disk: a sphere light seen from the fragment. Closed form E.
class DiskLight final : public RoundLight {
 public:
  std::string name() const override { return "disk"; }
  /// cross(A, B) / (2 pi), also beyond the disk: this extension is multilinear in the
  /// four coordinates, so the quadrilinear lookup reproduces it exactly.
  double triangle_fraction(glm::dvec2 a, glm::dvec2 b) const override;

 protected:
  double general_edge_term(glm::dvec2 a, glm::dvec2 b) const override;
};

/// The sphere light measured in solid angle: the spherical cap of tan(theta_max) =
/// tan_cone it subtends, seen through the unit disk of the common plane (cap_edge_term.h).
class CapLight final : public RoundLight {
 public:
  /// tan_cone = rho / D for the fragment's common-plane frame; must be > 0.
  explicit CapLight(double tan_cone) : tan_cone_(tan_cone) {}
  std::string name() const override { return "cap"; }

 protected:
  double general_edge_term(glm::dvec2 a, glm::dvec2 b) const override;

 private:
  double tan_cone_;
};

/// Lights over the square [-1,1]^2 whose measure of a convex polygon is computed exactly.
class SquareLightBase : public LightShape {
 public:
  double half_plane_fraction(glm::dvec2 normal) const override;
  double sector_fraction(glm::dvec2 from, glm::dvec2 to) const override;
  glm::dvec2 clamp_into(glm::dvec2 point) const override;
  /// The measure of the triangle itself, which lies in the square with A and B.
  double triangle_fraction(glm::dvec2 a, glm::dvec2 b) const override;

  /// mu(polygon) / mu(Q) for a convex polygon already inside the square.
  virtual double fraction_of(const Polygon2& convex_inside_square) const = 0;

 protected:
  double general_edge_term(glm::dvec2 a, glm::dvec2 b) const override;
};

/// The uniform square light [-1,1]^2 (`rect`): measure is area.
class RectLight final : public SquareLightBase {
 public:
  std::string name() const override { return "rect"; }
  double fraction_of(const Polygon2& convex_inside_square) const override;
};

/// A square light weighted by a texture that is piecewise constant over its texels
/// (AAM03's textured light). Texel (column c, row r) covers
/// x in [-1 + 2c/W, -1 + 2(c+1)/W], y in [1 - 2(r+1)/H, 1 - 2r/H] (row 0 at the top).
/// Integration is exact: a summed-area table covers the texels fully inside a polygon and
/// the partial texels are clipped exactly.
class TexturedLight final : public SquareLightBase {
 public:
  /// Takes the texel weights; `texture` must be non-empty with a positive sum.
  explicit TexturedLight(LightTexture texture);
  std::string name() const override { return "textured"; }
  /// The exact texture integral over the polygon (any simple one inside the square) over
  /// the whole light's, by Green's theorem (see light_shape.cpp).
  double fraction_of(const Polygon2& polygon_inside_square) const override;

  /// What the exact shader term reads (viewer/shaders/textured_light_term.glsl): per
  /// texel (column c, row r) at index r * W + c, its weight per unit area and G at its left
  /// edge, both over the whole light's measure, so that the light's measure is 1.
  std::vector<glm::dvec2> normalized_texels() const;

  int width() const { return texture_.width; }
  int height() const { return texture_.height; }

 private:
  /// The integral of G dy along the edge from p to q, G(x, y) = integral of T(s, y) ds
  /// from -1 to x.
  double boundary_integral(glm::dvec2 p, glm::dvec2 q) const;

  LightTexture texture_;
  std::vector<double> row_prefix_;  // H x (W+1): per row, G at each column's left edge
  double texel_width_ = 0;
  double total_ = 0;
};

/// Builds the shape named by `wedge.light`: "disk", "rect", or "textured" (which needs
/// the texture). Throws UsageError for another name.
std::unique_ptr<LightShape> make_light_shape(const std::string& name, const LightTexture* texture);

}  // namespace wedge
