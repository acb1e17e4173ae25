#include "lutgen/light_shape.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <numbers>

#include "core/errors.h"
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

// ---- disk -------------------------------------------------------------------------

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

double RectLight::fraction_of(const Polygon2& convex_inside_square) const {
  return std::abs(signed_area(convex_inside_square)) / 4.0;
}

// ---- textured square ----------------------------------------------------------------

TexturedLight::TexturedLight(LightTexture texture) : texture_(std::move(texture)) {
  const int w = texture_.width;
  const int h = texture_.height;
  summed_area_.assign(static_cast<size_t>(h + 1) * (w + 1), 0.0);
  for (int r = 0; r < h; ++r) {
    double row_total = 0;
    for (int c = 0; c < w; ++c) {
      row_total += texture_.at(c, r);
      summed_area_[static_cast<size_t>(r + 1) * (w + 1) + c + 1] =
          summed_area_[static_cast<size_t>(r) * (w + 1) + c + 1] + row_total;
    }
  }
  texel_area_ = 4.0 / (static_cast<double>(w) * h);
  total_ = summed_area_.back() * texel_area_;
}

double TexturedLight::row_sum(int row, int first, int last) const {
  const size_t stride = static_cast<size_t>(texture_.width) + 1;
  const auto at = [&](int r, int c) { return summed_area_[static_cast<size_t>(r) * stride + c]; };
  return (at(row + 1, last) - at(row, last)) - (at(row + 1, first) - at(row, first));
}

double TexturedLight::texel_measure(const Polygon2& row_polygon, int column, int row) const {
  const double x0 = -1.0 + 2.0 * column / texture_.width;
  const double x1 = -1.0 + 2.0 * (column + 1) / texture_.width;
  Polygon2 piece = clip(row_polygon, {{1.0, 0.0}, x0});
  piece = clip(piece, {{-1.0, 0.0}, -x1});
  if (piece.size() < 3) return 0.0;
  return std::abs(signed_area(piece)) * texture_.at(column, row);
}

namespace {

// The x-interval where a convex polygon meets the horizontal line at height y, as
// {min, max}; {+inf, -inf} when it does not meet it.
std::pair<double, double> cross_section(const Polygon2& polygon, double y) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0, n = polygon.size(); i < n; ++i) {
    const glm::dvec2 p = polygon[i];
    const glm::dvec2 q = polygon[(i + 1) % n];
    if (p.y == y) {
      lo = std::min(lo, p.x);
      hi = std::max(hi, p.x);
    }
    if ((p.y - y) * (q.y - y) < 0) {
      const double x = p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  return {lo, hi};
}

}  // namespace

double TexturedLight::fraction_of(const Polygon2& convex_inside_square) const {
  const int w = texture_.width;
  const int h = texture_.height;
  double y_min = INFINITY, y_max = -INFINITY;
  for (const glm::dvec2& p : convex_inside_square) {
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
  }
  const auto row_of = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((1.0 - y) * 0.5 * h)), 0, h - 1);
  };
  const auto column_of = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x + 1.0) * 0.5 * w)), 0, w - 1);
  };
  double measure = 0;
  for (int row = row_of(y_max); row <= row_of(y_min); ++row) {
    const double top = 1.0 - 2.0 * row / h;
    const double bottom = 1.0 - 2.0 * (row + 1) / h;
    Polygon2 strip = clip(convex_inside_square, {{0.0, -1.0}, -top});
    strip = clip(strip, {{0.0, 1.0}, bottom});
    if (strip.size() < 3) continue;
    double x_min = INFINITY, x_max = -INFINITY;
    for (const glm::dvec2& p : strip) {
      x_min = std::min(x_min, p.x);
      x_max = std::max(x_max, p.x);
    }
    // Columns whose whole texel lies in the strip polygon: it spans the strip's height
    // there, so the column must lie inside both boundary cross-sections (convexity).
    const auto [top_lo, top_hi] = cross_section(strip, top);
    const auto [bottom_lo, bottom_hi] = cross_section(strip, bottom);
    const double full_lo = std::max(top_lo, bottom_lo);
    const double full_hi = std::min(top_hi, bottom_hi);
    int first_full = w, last_full = w;  // [first_full, last_full) is fully covered
    if (full_lo < full_hi) {
      first_full = static_cast<int>(std::ceil((full_lo + 1.0) * 0.5 * w));
      last_full = static_cast<int>(std::floor((full_hi + 1.0) * 0.5 * w));
      first_full = std::clamp(first_full, 0, w);
      last_full = std::clamp(last_full, first_full, w);
    }
    if (first_full < last_full) {
      measure += row_sum(row, first_full, last_full) * texel_area_;
    } else {
      first_full = last_full = column_of(x_max) + 1;
    }
    for (int c = column_of(x_min); c < first_full; ++c) measure += texel_measure(strip, c, row);
    for (int c = std::max(last_full, first_full); c <= column_of(x_max); ++c) {
      measure += texel_measure(strip, c, row);
    }
  }
  return measure / total_;
}

std::unique_ptr<LightShape> make_light_shape(const std::string& name, const LightTexture* texture) {
  if (name == "disk") return std::make_unique<DiskLight>();
  if (name == "rect") return std::make_unique<RectLight>();
  if (name == "textured") {
    if (!texture) throw UsageError("light 'textured' needs a texture (--texture IMG)");
    return std::make_unique<TexturedLight>(*texture);
  }
  throw UsageError("unknown light shape '" + name + "': expected disk, rect or textured");
}

}  // namespace wedge
