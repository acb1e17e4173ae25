#include "lutgen/light_shape.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <numbers>

#include "core/errors.h"
#include "core/suggest.h"
#include "lutgen/cap_edge_term.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/edge_line.h"

namespace wedge {

namespace {

const glm::dvec2 kOrigin(0.0, 0.0);

}  // namespace

double LightShape::edge_term(glm::dvec2 a, glm::dvec2 b) const {
  if (a == b || a == kOrigin || b == kOrigin) return 0.0;
  if (cross(a, b) == 0.0) {
    // O on the line: half the light (by the half-plane right of A->B) when O lies
    // between the endpoints, nothing otherwise.
    return glm::dot(a, b) < 0 ? half_plane_fraction(right_normal(a, b)) : 0.0;
  }
  return general_edge_term(a, b);
}

double LightShape::triangle_fraction(glm::dvec2 a, glm::dvec2 b) const {
  const double c = cross(a, b);
  if (c == 0.0) return 0.0;
  const double signed_sector = c > 0 ? sector_fraction(a, b) : -sector_fraction(b, a);
  return signed_sector - (c > 0 ? 1 : -1) * edge_term(a, b);
}

// ---- disk -------------------------------------------------------------------------

double DiskLight::triangle_fraction(glm::dvec2 a, glm::dvec2 b) const {
  return cross(a, b) / (2 * std::numbers::pi);
}

double DiskLight::general_edge_term(glm::dvec2 a, glm::dvec2 b) const {
  const EdgeLine line = edge_line(a, b);
  return disk_edge_term(line.d0, line.a, line.b);
}

double CapLight::general_edge_term(glm::dvec2 a, glm::dvec2 b) const {
  const EdgeLine line = edge_line(a, b);
  return cap_edge_term(line.d0, line.a, line.b, tan_cone_);
}

double RoundLight::half_plane_fraction(glm::dvec2) const { return 0.5; }

double RoundLight::sector_fraction(glm::dvec2 from, glm::dvec2 to) const {
  const double angle = std::atan2(cross(from, to), glm::dot(from, to));
  return std::max(0.0, angle) / (2 * std::numbers::pi);
}

glm::dvec2 RoundLight::clamp_into(glm::dvec2 point) const {
  const double length = glm::length(point);
  return length > 1 ? point / length : point;
}

// ---- square-based lights ----------------------------------------------------------

double SquareLightBase::general_edge_term(glm::dvec2 a, glm::dvec2 b) const {
  if (cross(a, b) < 0) std::swap(a, b);  // now B is counter-clockwise of A, O left of A->B
  const glm::dvec2 d = b - a;
  const HalfPlane beyond_edge{{d.y, -d.x}, d.y * a.x - d.x * a.y};  // H: the side away from O
  Polygon2 region = clip(unit_square(), left_of_ray(a));
  region = clip(region, {{b.y, -b.x}, 0.0});  // right of the ray along B
  region = clip(region, beyond_edge);
  return region.size() < 3 ? 0.0 : fraction_of(region);
}

double SquareLightBase::half_plane_fraction(glm::dvec2 normal) const {
  const Polygon2 region = clip(unit_square(), {normal, 0.0});
  return region.size() < 3 ? 0.0 : fraction_of(region);
}

double SquareLightBase::sector_fraction(glm::dvec2 from, glm::dvec2 to) const {
  Polygon2 region = clip(unit_square(), left_of_ray(from));
  region = clip(region, {{to.y, -to.x}, 0.0});
  return region.size() < 3 ? 0.0 : fraction_of(region);
}

glm::dvec2 SquareLightBase::clamp_into(glm::dvec2 point) const {
  return glm::clamp(point, glm::dvec2(-1.0), glm::dvec2(1.0));
}

double SquareLightBase::triangle_fraction(glm::dvec2 a, glm::dvec2 b) const {
  const double c = cross(a, b);
  if (c == 0.0) return 0.0;
  const double measure = fraction_of(c > 0 ? Polygon2{kOrigin, a, b} : Polygon2{kOrigin, b, a});
  return c > 0 ? measure : -measure;
}

double RectLight::fraction_of(const Polygon2& convex_inside_square) const {
  return std::abs(signed_area(convex_inside_square)) / 4.0;
}

// ---- textured square ----------------------------------------------------------------

TexturedLight::TexturedLight(LightTexture texture) : texture_(std::move(texture)) {
  const int w = texture_.width;
  const int h = texture_.height;
  texel_width_ = 2.0 / w;
  row_prefix_.assign(static_cast<size_t>(h) * (w + 1), 0.0);
  double sum = 0;
  for (int r = 0; r < h; ++r) {
    double* prefix = &row_prefix_[static_cast<size_t>(r) * (w + 1)];
    for (int c = 0; c < w; ++c) prefix[c + 1] = prefix[c] + texture_.at(c, r) * texel_width_;
    sum += prefix[w];
  }
  total_ = sum * (2.0 / h);
}

double TexturedLight::boundary_integral(glm::dvec2 p, glm::dvec2 q) const {
  if (p.y == q.y) return 0.0;  // dy = 0 along the whole edge
  const int w = texture_.width;
  const int h = texture_.height;
  // Texel coordinates: u across the columns, v down the rows (row 0 is the top, y = 1).
  const double u0 = (p.x + 1) * 0.5 * w, du = (q.x - p.x) * 0.5 * w;
  const double v0 = (1 - p.y) * 0.5 * h, dv = (p.y - q.y) * 0.5 * h;
  const int step_u = du > 0 ? 1 : -1, step_v = dv > 0 ? 1 : -1;
  // The texel the edge starts into, and the next column and row lines it crosses; t of a
  // line that is never reached is 2.
  int column = static_cast<int>(step_u > 0 ? std::floor(u0) : std::ceil(u0) - 1);
  int row = static_cast<int>(step_v > 0 ? std::floor(v0) : std::ceil(v0) - 1);
  const auto first_crossing = [](double start, double delta, int step) {
    if (delta == 0) return 2.0;
    const double line = step > 0 ? std::floor(start) + 1 : std::ceil(start) - 1;
    return (line - start) / delta;
  };
  double t_u = first_crossing(u0, du, step_u), t_v = first_crossing(v0, dv, step_v);
  const double dt_u = du != 0 ? std::abs(1 / du) : 0, dt_v = dv != 0 ? std::abs(1 / dv) : 0;
  double t = 0, integral = 0;
  glm::dvec2 start = p;
  while (t < 1) {
    const double next = std::min({t_u, t_v, 1.0});
    const glm::dvec2 end = next >= 1 ? q : p + next * (q - p);
    // The piece lies in one texel: G is linear in x there, so the trapezoid is exact.
    const int c = std::clamp(column, 0, w - 1), r = std::clamp(row, 0, h - 1);
    const double left = -1.0 + c * texel_width_;
    const double prefix = row_prefix_[static_cast<size_t>(r) * (w + 1) + c];
    const double weight = texture_.at(c, r);
    integral += (end.y - start.y) * (prefix + weight * (0.5 * (start.x + end.x) - left));
    if (t_u == next) {
      t_u += dt_u;
      column += step_u;
    }
    if (t_v == next) {
      t_v += dt_v;
      row += step_v;
    }
    t = next;
    start = end;
  }
  return integral;
}

std::vector<glm::dvec2> TexturedLight::normalized_texels() const {
  const int w = texture_.width;
  std::vector<glm::dvec2> texels;
  texels.reserve(texture_.texels.size());
  for (int r = 0; r < texture_.height; ++r)
    for (int c = 0; c < w; ++c)
      texels.emplace_back(texture_.at(c, r) / total_,
                          row_prefix_[static_cast<size_t>(r) * (w + 1) + c] / total_);
  return texels;
}

double TexturedLight::fraction_of(const Polygon2& polygon_inside_square) const {
  // Green's theorem: the integral of T over P is the boundary integral of G dy, with
  // G(x, y) = integral of T(s, y) ds from -1 to x. T is constant per texel, so G is
  // piecewise linear in x and every boundary piece inside one texel integrates exactly;
  // the cost is the number of texel lines the boundary crosses, not the texels inside.
  double integral = 0;
  for (size_t i = 0, n = polygon_inside_square.size(); i < n; ++i)
    integral += boundary_integral(polygon_inside_square[i], polygon_inside_square[(i + 1) % n]);
  return std::abs(integral) / total_;  // T >= 0: the sign is the polygon's orientation
}

std::unique_ptr<LightShape> make_light_shape(const std::string& name, const LightTexture* texture) {
  if (name == "disk") return std::make_unique<DiskLight>();
  if (name == "rect") return std::make_unique<RectLight>();
  if (name == "textured") {
    if (!texture) throw UsageError("light 'textured' needs a texture (--texture IMG)");
    return std::make_unique<TexturedLight>(*texture);
  }
  throw UsageError("unknown light shape '" + name + "'" +
                   did_you_mean(name, {"disk", "rect", "textured"}) +
                   ": expected disk, rect or textured");
}

}  // namespace wedge
